#include "debug_draw.hpp"

#include "../joints/joint_type.hpp"
#include "../math/portable_math.hpp"
#include "../model/joint_values.hpp"
#include "joint_readout.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

namespace kj {

namespace {

constexpr int kCircleSegments = 16;
constexpr int kArcSegmentsPerTurn = 24;

// One joint's drawing: where it is, how big its symbols are, how it stands.
class JointDrawing {
public:
    JointDrawing(const Model& model, const State& state, const DrawOptions& options, DrawSink& sink, int joint, double length_scale)
        : model_(model),
          state_(state),
          options_(options),
          sink_(sink),
          joint_(joint),
          spec_(model.joints()[joint].spec),
          geometry_(model.joints()[joint].geometry),
          readout_(read_joint(model, state, joint, length_scale)),
          size_(options.symbol_mm > 0.0 ? options.symbol_mm : 0.1 * length_scale) {
        const Frame a = state.frame(spec_.body_a), b = state.frame(spec_.body_b);
        perp_a1_ = a.rotation * geometry_.perp_a1;
        perp_a2_ = a.rotation * geometry_.perp_a2;
        perp_b1_ = b.rotation * geometry_.perp_b1;
        rotation_a_ = a.rotation;
        style_ = readout_.open ? kStyleOpen : 0;
        const JointTypeOps& ops = joint_type_ops(spec_.type);
        for (int k = 0; k < ops.scalar_coordinates; ++k) {
            const int slot = model.coordinate_slot(joint, k);
            if (state.joint_states()[slot].driven) style_ |= kStyleDriven;
            if (near_limit(slot)) style_ |= kStyleNearLimit;
        }
    }

    void draw() {
        switch (spec_.type) {
            case JointType::Revolute:
            case JointType::Screw:
                turn(0);
                break;
            case JointType::Cylindrical:
                turn(0);
                slide(1);
                break;
            case JointType::Prismatic:
            case JointType::PointOnLine:
                slide(0);
                break;
            case JointType::Spherical:
                for (int k = 0; k < 3; ++k)
                    circle(readout_.anchor_a, rotation_a_.col((k + 1) % 3), rotation_a_.col((k + 2) % 3), size_ / 3, DrawKind::Symbol, 0);
                break;
            case JointType::Universal:
                line(readout_.anchor_a - 0.5 * size_ * readout_.axis_a, readout_.anchor_a + 0.5 * size_ * readout_.axis_a, DrawKind::Axis,
                     kStyleBodyA);
                line(readout_.anchor_b - 0.5 * size_ * readout_.axis_b, readout_.anchor_b + 0.5 * size_ * readout_.axis_b, DrawKind::Axis,
                     kStyleBodyB);
                break;
            case JointType::Planar:
            case JointType::PointInPlane:
                square();
                break;
            case JointType::Distance:
                line(readout_.anchor_a, readout_.anchor_b, DrawKind::Symbol, 0);
                break;
        }
        anchors_and_connectors();
        if (options_.labels) value_label();
    }

private:
    const Model& model_;
    const State& state_;
    const DrawOptions& options_;
    DrawSink& sink_;
    int joint_;
    const JointSpec& spec_;
    const JointGeometry& geometry_;
    JointReadout readout_;
    double size_;
    Vec3 perp_a1_, perp_a2_, perp_b1_;
    Mat3 rotation_a_;
    int style_ = 0;

    bool near_limit(int slot) const {
        const CoordinateSlot& s = model_.coordinate_slots()[slot];
        if (!s.use_limits) return false;
        const double value = slot_value(model_, state_, slot);
        return std::min(value - s.lower, s.upper - value) <= options_.near_share * (s.upper - s.lower);
    }

    int body_of(int side_style) const { return side_style == kStyleBodyB ? spec_.body_b : side_style == kStyleBodyA ? spec_.body_a : -1; }
    void line(const Vec3& from, const Vec3& to, DrawKind kind, int side) {
        sink_.segment(from, to, kind, style_ | side, joint_, body_of(side));
    }
    void circle(const Vec3& centre, const Vec3& u, const Vec3& v, double radius, DrawKind kind, int side) {
        Vec3 last = centre + radius * u;
        for (int k = 1; k <= kCircleSegments; ++k) {
            const double angle = 2.0 * std::numbers::pi * k / kCircleSegments;
            const portable::SinCos sc = portable::sin_cos(angle);
            const Vec3 next = centre + radius * (sc.cos * u + sc.sin * v);
            line(last, next, kind, side);
            last = next;
        }
    }

    // A turning coordinate: its axis, a disc on A, a needle on B at its value, its limits' arc.
    void turn(int coordinate) {
        const Vec3& anchor = readout_.anchor_a;
        line(anchor - size_ * readout_.axis_a, anchor + size_ * readout_.axis_a, DrawKind::Axis, 0);
        circle(anchor, perp_a1_, perp_a2_, 0.5 * size_, DrawKind::Symbol, kStyleBodyA);
        line(anchor, anchor + 0.5 * size_ * perp_b1_, DrawKind::Symbol, kStyleBodyB);
        const int slot = model_.coordinate_slot(joint_, coordinate);
        const CoordinateSlot& s = model_.coordinate_slots()[slot];
        if (!s.use_limits) return;
        // The needle stands at the value: the arc's ends are where it would stand at each limit.
        const double value = slot_value(model_, state_, slot);
        const double from = s.lower - value, span = std::min(s.upper - s.lower, 2.0 * std::numbers::pi);
        const int pieces = std::max(2, static_cast<int>(std::ceil(kArcSegmentsPerTurn * span / (2.0 * std::numbers::pi))));
        const Vec3& k = readout_.axis_a;  // perp_b1_ is perpendicular to it: Rodrigues' rotation without its last term
        const auto at = [&](double angle) {
            const portable::SinCos sc = portable::sin_cos(angle);
            return Vec3(anchor + 0.6 * size_ * (sc.cos * perp_b1_ + sc.sin * k.cross(perp_b1_)));
        };
        Vec3 last = at(from);
        line(anchor, last, DrawKind::Limit, 0);
        for (int k = 1; k <= pieces; ++k) {
            const Vec3 next = at(from + span * k / pieces);
            line(last, next, DrawKind::Limit, 0);
            last = next;
        }
        line(anchor, last, DrawKind::Limit, 0);
    }

    // A sliding coordinate: its line on A with end marks, and the limits' ticks where B's anchor
    // would stand at each.
    void slide(int coordinate) {
        const Vec3& axis = readout_.axis_a;
        const Vec3 tick = 0.25 * size_ * perp_a1_;
        const Vec3 start = readout_.anchor_a - size_ * axis, end = readout_.anchor_a + size_ * axis;
        line(start, end, DrawKind::Axis, kStyleBodyA);
        line(start - tick, start + tick, DrawKind::Symbol, kStyleBodyA);
        line(end - tick, end + tick, DrawKind::Symbol, kStyleBodyA);
        const int slot = model_.coordinate_slot(joint_, coordinate);
        const CoordinateSlot& s = model_.coordinate_slots()[slot];
        if (!s.use_limits) return;
        const double value = slot_value(model_, state_, slot);
        const Vec3 lower = readout_.anchor_b + (s.lower - value) * axis, upper = readout_.anchor_b + (s.upper - value) * axis;
        line(lower, upper, DrawKind::Limit, 0);
        line(lower - tick, lower + tick, DrawKind::Limit, 0);
        line(upper - tick, upper + tick, DrawKind::Limit, 0);
    }

    // A plane on A: a square in it and its normal.
    void square() {
        const Vec3& c = readout_.anchor_a;
        const Vec3 u = 0.5 * size_ * perp_a1_, v = 0.5 * size_ * perp_a2_;
        const Vec3 corners[4] = {c + u + v, c - u + v, c - u - v, c + u - v};
        for (int k = 0; k < 4; ++k) line(corners[k], corners[(k + 1) % 4], DrawKind::Symbol, kStyleBodyA);
        line(c, c + 0.5 * size_ * readout_.axis_a, DrawKind::Axis, kStyleBodyA);
    }

    void anchors_and_connectors() {
        sink_.point(readout_.anchor_a, DrawKind::Anchor, style_ | kStyleBodyA, joint_, spec_.body_a);
        sink_.point(readout_.anchor_b, DrawKind::Anchor, style_ | kStyleBodyB, joint_, spec_.body_b);
        if ((style_ & kStyleOpen) && spec_.type != JointType::Distance) line(readout_.anchor_a, readout_.anchor_b, DrawKind::Gap, 0);
        if (!options_.connectors) return;
        if (spec_.body_a != kGround) line(state_.poses()[spec_.body_a].position, readout_.anchor_a, DrawKind::Connector, kStyleBodyA);
        if (spec_.body_b != kGround) line(state_.poses()[spec_.body_b].position, readout_.anchor_b, DrawKind::Connector, kStyleBodyB);
    }

    // The scalar coordinates' values (or a universal joint's two angles), at anchor A.
    void value_label() {
        const JointTypeOps& ops = joint_type_ops(spec_.type);
        const int count = spec_.type == JointType::Universal ? 2 : ops.scalar_coordinates;
        if (count == 0) return;
        char text[32] = {};
        char* out = text;
        char* const end = text + sizeof text - 1;
        for (int k = 0; k < count && out < end; ++k) {
            const bool angle = ops.coordinate[k].quantity == Quantity::Angle;
            const double value =
                k < ops.scalar_coordinates ? slot_value(model_, state_, model_.coordinate_slot(joint_, k)) : readout_.coordinates[k];
            if (k > 0 && out < end) *out++ = ' ';
            const std::to_chars_result r =
                std::to_chars(out, end, value * caller_unit(ops.coordinate[k].quantity), std::chars_format::fixed, 2);
            if (r.ec != std::errc()) break;
            out = r.ptr;
            const char* unit = angle ? " deg" : " mm";
            while (*unit && out < end) *out++ = *unit++;
        }
        *out = '\0';
        sink_.label(readout_.anchor_a, DrawKind::Value, style_, joint_, spec_.body_a, text);
    }
};

void draw_targets(const Model& model, const State& state, const DrawOptions& options, DrawSink& sink, double length_scale) {
    const double size = options.symbol_mm > 0.0 ? options.symbol_mm : 0.1 * length_scale;
    const double tolerance = solve_tolerance_mm(model.settings(), length_scale);
    for (const Target& t : state.targets()) {
        const Pose& pose = state.poses()[t.body];
        const Vec3 link_point = pose.rotation * t.local_point + pose.position;
        const int style = (link_point - t.world_point).norm() > tolerance ? kStyleUnreachable : 0;
        for (int k = 0; k < 3; ++k) {
            const Vec3 half = 0.5 * size * Vec3::Unit(k);
            sink.segment(t.world_point - half, t.world_point + half, DrawKind::Target, style, -1, t.body);
        }
        sink.segment(link_point, t.world_point, DrawKind::TargetLine, style, -1, t.body);
        sink.point(t.world_point, DrawKind::Target, style, -1, t.body);
    }
}

}  // namespace

void debug_draw(const Model& model, const State& state, const DrawOptions& options, DrawSink& sink) {
    const double scale = length_scale(model, state);
    for (size_t j = 0; j < model.joints().size(); ++j) JointDrawing(model, state, options, sink, static_cast<int>(j), scale).draw();
    draw_targets(model, state, options, sink, scale);
}

}  // namespace kj
