// Universal: point coincidence and the cross row keeping axis A (on A) perpendicular to axis B (on B).
#include "rows.hpp"

namespace kj {
namespace {

void freeze(const JointSpec& spec, const Frame& a, const Frame& b, JointGeometry& g) {
    g.anchor_a = spec.anchor_a;
    g.anchor_b = spec.anchor_b;
    g.axis_a = spec.axis_a.normalized();
    g.axis_b = spec.axis_b.normalized();
    g.primary_ref_b = b.rotation.transpose() * (a.rotation * g.axis_a);
    g.secondary_ref_a = a.rotation.transpose() * (b.rotation * g.axis_b);
    g.relative_at_assembly = Quat(a.rotation.transpose() * b.rotation).normalized();
}

void structure(const JointGeometry& g, const Frame& a, const Frame& b, double length_scale, RowBlock& out) {
    rows::point_coincidence(rows::anchor(a, g.anchor_a), rows::anchor(b, g.anchor_b), length_scale, out);
    rows::direction_dot(a.rotation * g.axis_a, b.rotation * g.axis_b, length_scale, out);
}

// First angle: B's secondary axis turned about axis A; second: B turned about its secondary axis.
int coordinates(const JointGeometry& g, const Frame& a, const Frame& b, double out[3]) {
    const Vec3 n = a.rotation * g.axis_a;
    const Vec3 m = b.rotation * g.axis_b;
    out[0] = rows::angle_about(n, a.rotation * g.secondary_ref_a, m);
    out[1] = rows::angle_about(m, n, b.rotation * g.primary_ref_b);
    return 2;
}

}  // namespace

extern const JointTypeOps kUniversalOps{"universal", 4, 2, false, freeze, structure, nullptr, coordinates};

}  // namespace kj
