// The SDFormat plugin (libkinematic_joints_sdformat.so): libsdformat and its dependencies cost
// engines 25-45 ms at every load of the main library, so they live here, loaded on first use.
// It builds the mechanism through the public C ABI alone.
#include "kinematic_joints/kj.h"

#include <console_bridge/console.h>
#include <sdf/Console.hh>
#include <sdf/Joint.hh>
#include <sdf/JointAxis.hh>
#include <sdf/Link.hh>
#include <sdf/Model.hh>
#include <sdf/Root.hh>
#include <sdf/SDFImpl.hh>
#include <sdf/parser.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using Pose = ignition::math::Pose3d;
using Vector = ignition::math::Vector3d;

constexpr double kMmPerM = 1000.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kUnlimited = 1e15;  // libsdformat's default limits are +-1e16

std::string describe(const sdf::Errors& errors) {
    std::ostringstream out;
    for (size_t k = 0; k < errors.size() && k < 3; ++k) {
        if (k) out << "; ";
        if (const auto line = errors[k].LineNumber()) out << "line " << *line << ": ";
        out << errors[k].Message();
    }
    return out.str();
}

struct ImportError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& sentence) { throw ImportError(sentence); }

void check(const sdf::Errors& errors, const std::string& what) {
    if (!errors.empty()) fail(what + ": " + describe(errors));
}

// Fixed joints make links one rigid body: a union-find over the links.
struct Groups {
    std::vector<size_t> parent;
    explicit Groups(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    size_t find(size_t i) {  // path halving: no recursion on the length of a chain of fixed joints
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void join(size_t a, size_t b) { parent[find(b)] = find(a); }
};

kj_vec3 mm(const Vector& v) { return {kMmPerM * v.X(), kMmPerM * v.Y(), kMmPerM * v.Z()}; }
kj_vec3 unit(const Vector& v) { return {v.X(), v.Y(), v.Z()}; }

// sdf::Root::LoadSdfString parses libsdformat's whole format description before every file (about
// 150 ms, most of an import). The description is parsed once here and each file reads into a copy:
// the same three steps LoadSdfString takes (initialise, read the string, load the document).
const sdf::ElementPtr& format_description() {
    static const sdf::ElementPtr description = [] {
        auto sdf = std::make_shared<sdf::SDF>();
        sdf::init(sdf);
        return sdf->Root();
    }();  // thread-safe initialisation; Clone only reads it
    return description;
}

sdf::Errors read_sdformat(const std::string& text, sdf::Root& root) {
    auto document = std::make_shared<sdf::SDF>();
    document->Root(format_description()->Clone());
    sdf::Errors errors;
    if (!sdf::readString(text, sdf::ParserConfig::GlobalConfig(), document, errors)) {
        if (errors.empty()) errors.emplace_back(sdf::ErrorCode::STRING_READ, "the text is not SDFormat");
        return errors;
    }
    sdf::Errors load_errors = root.Load(document, sdf::ParserConfig::GlobalConfig());
    errors.insert(errors.end(), load_errors.begin(), load_errors.end());
    return errors;
}

// A revolute joint as added, for the gearboxes that couple two of them.
struct TurningJoint {
    int32_t index;
    int32_t body_a, body_b;
    Vector world_axis;  // unit, at the assembled pose
    std::string name;
};

// theta, the turn from `reference` to `body` about `world_axis` (SDFormat's gearbox angle), as a
// sign times the value of the revolute between them.
struct GearboxAngle {
    int32_t joint;
    double sign;
};

GearboxAngle gearbox_angle(const std::string& gearbox, const std::vector<TurningJoint>& turning, int32_t reference, int32_t body,
                           const std::string& reference_name, const std::string& body_name, const Vector& world_axis) {
    for (const TurningJoint& t : turning) {
        const bool forward = t.body_a == reference && t.body_b == body;
        if (!forward && !(t.body_a == body && t.body_b == reference)) continue;
        const double along = t.world_axis.Dot(world_axis);
        if (std::abs(std::abs(along) - 1.0) > 1e-9)
            fail("gearbox '" + gearbox + "': its axis for '" + body_name + "' is not along revolute '" + t.name + "''s axis");
        return {t.index, (along > 0.0 ? 1.0 : -1.0) * (forward ? 1.0 : -1.0)};
    }
    fail("gearbox '" + gearbox + "': no revolute joint joins its gearbox_reference_body '" + reference_name + "' to '" + body_name +
         "'; kinematic-joints holds a gearbox as a coupling of those two revolutes");
}

// SDFormat's gearbox: theta_2 = -gearbox_ratio * theta_1, theta_1 the parent's turn from the reference
// body about <axis>, theta_2 the child's about <axis2>: a gear coupling of the two revolutes.
template <typename BodyOf>
void add_gearbox(const sdf::Joint& gearbox, const std::vector<TurningJoint>& turning, BodyOf body_of, kj_mechanism_id m) {
    const std::string name = gearbox.Name();
    const sdf::ElementPtr element = gearbox.Element();
    const std::string reference = element->Get<std::string>("gearbox_reference_body");
    const double ratio = element->Get<double>("gearbox_ratio");
    if (!std::isfinite(ratio) || ratio == 0.0) fail("gearbox '" + name + "' has a gearbox_ratio of " + std::to_string(ratio));
    const sdf::JointAxis* axis = gearbox.Axis(0);
    const sdf::JointAxis* axis2 = gearbox.Axis(1);
    if (!axis || !axis2) fail("gearbox '" + name + "' needs <axis> and <axis2>");
    Vector xyz, xyz2;
    check(axis->ResolveXyz(xyz, "__model__"), "gearbox '" + name + "' axis");
    check(axis2->ResolveXyz(xyz2, "__model__"), "gearbox '" + name + "' axis2");
    int32_t reference_body = KJ_WORLD;
    try {
        reference_body = body_of(reference);
    } catch (const ImportError&) {
        fail("gearbox '" + name + "': its gearbox_reference_body '" + reference + "' is no link of the model");
    }
    const GearboxAngle first = gearbox_angle(name, turning, reference_body, body_of(gearbox.ParentLinkName()), reference,
                                             gearbox.ParentLinkName(), xyz.Normalized());
    const GearboxAngle second = gearbox_angle(name, turning, reference_body, body_of(gearbox.ChildLinkName()), reference,
                                              gearbox.ChildLinkName(), xyz2.Normalized());
    kj_coupling_def def;
    kj_coupling_def_init(&def, sizeof def);
    def.name = name.c_str();
    def.type = KJ_COUPLING_GEAR;
    def.joint_a = first.joint;
    def.joint_b = second.joint;
    def.ratio = -ratio * first.sign * second.sign;
    if (kj_mechanism_add_coupling(m, &def, nullptr) != KJ_OK) fail("gearbox '" + name + "': " + kj_last_error_message());
}

// A joint's limits from one SDFormat axis, unless libsdformat's defaults (none given); `scale` is
// the joint's unit per SI unit.
void take_limits(const sdf::JointAxis& axis, double scale, kj_joint_def& def) {
    const double lower = axis.Lower(), upper = axis.Upper();
    if (std::abs(lower) >= kUnlimited || std::abs(upper) >= kUnlimited) return;
    def.use_limits = 1;
    def.lower_limit = lower * scale;
    def.upper_limit = upper * scale;
}

// The frame of `pose` seen from `in`: a point (mm) and a direction.
kj_vec3 local_point(const Pose& in, const Vector& point) { return mm(in.Rot().Inverse() * (point - in.Pos())); }
kj_vec3 local_direction(const Pose& in, const Vector& direction) { return unit(in.Rot().Inverse() * direction); }

// SDFormat's revolute2 turns the child about <axis> (on the parent) and then about <axis2> (on the
// child), whatever the angle between them (a steered wheel's hinge). A universal joint would hold
// the axes perpendicular and take neither drives nor limits: here it is two revolute joints through
// a body between them, NAME (about <axis>) and NAME_axis2, each driven and limited on its own.
void add_revolute2(const sdf::Joint& joint, const Pose& frame, int32_t parent, const Pose& parent_pose, int32_t child,
                   const Pose& child_pose, kj_mechanism_id m) {
    const std::string name = joint.Name();
    const sdf::JointAxis* axes[2] = {joint.Axis(0), joint.Axis(1)};
    if (!axes[0] || !axes[1]) fail("revolute2 joint '" + name + "' needs <axis> and <axis2>");
    Vector xyz[2];
    check(axes[0]->ResolveXyz(xyz[0], "__model__"), "joint '" + name + "' axis");
    check(axes[1]->ResolveXyz(xyz[1], "__model__"), "joint '" + name + "' axis2");
    const std::string between_name = name + "_between";
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    body.name = between_name.c_str();
    body.pose.position = mm(child_pose.Pos());
    const auto& q = child_pose.Rot();
    body.pose.rotation = {q.X(), q.Y(), q.Z(), q.W()};
    int32_t between = -1;
    if (kj_mechanism_add_body(m, &body, &between) != KJ_OK) fail("joint '" + name + "': " + kj_last_error_message());
    const std::string names[2] = {name, name + "_axis2"};
    const int32_t bodies[3] = {parent, between, child};
    const Pose poses[3] = {parent_pose, child_pose, child_pose};
    for (int k = 0; k < 2; ++k) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        def.name = names[k].c_str();
        def.type = KJ_JOINT_REVOLUTE;
        def.body_a = bodies[k];
        def.body_b = bodies[k + 1];
        def.anchor_a = local_point(poses[k], frame.Pos());
        def.anchor_b = local_point(poses[k + 1], frame.Pos());
        def.axis_a = local_direction(poses[k], xyz[k]);
        def.axis_b = local_direction(poses[k + 1], xyz[k]);
        take_limits(*axes[k], kDegPerRad, def);
        if (kj_mechanism_add_joint(m, &def, nullptr) != KJ_OK) fail("joint '" + names[k] + "': " + kj_last_error_message());
    }
}

std::string import_sdformat(std::string_view text, kj_mechanism_id m) {
    // libsdformat (and urdfdom, which it tries when a file is not SDFormat) print errors to the host's
    // console; they reach the caller in the message instead.
    sdf::Console::Instance()->SetQuiet(true);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    sdf::Root root;
    check(read_sdformat(std::string(text), root), "libsdformat could not read the file");
    const sdf::Model* model = root.Model();
    if (!model) fail("the file holds no <model>");
    std::ostringstream notes;
    if (root.WorldCount() > 0 || model->ModelCount() > 0) notes << "only the first top-level model is imported, without nested models\n";

    const size_t links = model->LinkCount();
    std::map<std::string, size_t> index;
    std::vector<Pose> link_pose(links);
    for (size_t l = 0; l < links; ++l) {
        const sdf::Link* link = model->LinkByIndex(l);
        index[link->Name()] = l;
        check(link->SemanticPose().Resolve(link_pose[l], "__model__"), "link '" + link->Name() + "'");
    }
    auto link_of = [&](const std::string& name, const sdf::Joint* joint) -> long {
        if (name == "world") return -1;
        const auto it = index.find(name);
        if (it == index.end()) fail("joint '" + joint->Name() + "' names no link '" + name + "'");
        return static_cast<long>(it->second);
    };

    Groups groups(links);
    std::vector<char> fixed_to_world(links, 0);
    for (size_t j = 0; j < model->JointCount(); ++j) {
        const sdf::Joint* joint = model->JointByIndex(j);
        if (joint->Type() != sdf::JointType::FIXED) continue;
        const long parent = link_of(joint->ParentLinkName(), joint), child = link_of(joint->ChildLinkName(), joint);
        if (parent < 0 || child < 0)
            fixed_to_world[parent < 0 ? child : parent] = 1;
        else
            groups.join(parent, child);
    }
    // One body per group, in the frame of its first link.
    std::vector<int32_t> body_of(links, -1);
    std::vector<Pose> body_pose(links);
    for (size_t l = 0; l < links; ++l) {
        const size_t g = groups.find(l);
        if (body_of[g] < 0) {
            bool fixed = false;
            for (size_t k = 0; k < links; ++k) fixed = fixed || (groups.find(k) == g && fixed_to_world[k]);
            kj_body_def def;
            kj_body_def_init(&def, sizeof def);
            const std::string name = model->LinkByIndex(g)->Name();
            def.name = name.c_str();
            def.fixed = fixed ? 1 : 0;
            def.pose.position = mm(link_pose[g].Pos());
            const auto& q = link_pose[g].Rot();
            def.pose.rotation = {q.X(), q.Y(), q.Z(), q.W()};
            if (kj_mechanism_add_body(m, &def, &body_of[g]) != KJ_OK) fail("link '" + name + "': " + kj_last_error_message());
            body_pose[g] = link_pose[g];
        }
        body_of[l] = body_of[g];
        body_pose[l] = body_pose[g];
    }

    std::vector<TurningJoint> turning;
    std::vector<const sdf::Joint*> gearboxes;
    for (size_t j = 0; j < model->JointCount(); ++j) {
        const sdf::Joint* joint = model->JointByIndex(j);
        const sdf::JointType type = joint->Type();
        if (type == sdf::JointType::FIXED) continue;
        if (type == sdf::JointType::GEARBOX) {  // a coupling of two revolutes, added once they are
            gearboxes.push_back(joint);
            continue;
        }
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        const std::string name = joint->Name();
        def.name = name.c_str();
        const long parent = link_of(joint->ParentLinkName(), joint), child = link_of(joint->ChildLinkName(), joint);
        if (child < 0) fail("joint '" + name + "' has the world as its child");
        Pose frame;
        check(joint->SemanticPose().Resolve(frame, "__model__"), "joint '" + name + "'");
        const Pose parent_pose = parent < 0 ? Pose() : body_pose[parent], child_pose = body_pose[child];
        def.body_a = parent < 0 ? KJ_WORLD : body_of[parent];
        def.body_b = body_of[child];
        if (type == sdf::JointType::REVOLUTE2) {
            add_revolute2(*joint, frame, def.body_a, parent_pose, def.body_b, child_pose, m);
            continue;
        }
        switch (type) {
            case sdf::JointType::REVOLUTE:
            case sdf::JointType::CONTINUOUS:
                def.type = KJ_JOINT_REVOLUTE;
                break;
            case sdf::JointType::PRISMATIC:
                def.type = KJ_JOINT_PRISMATIC;
                break;
            case sdf::JointType::BALL:
                def.type = KJ_JOINT_SPHERICAL;
                break;
            case sdf::JointType::UNIVERSAL:
                def.type = KJ_JOINT_UNIVERSAL;
                break;
            case sdf::JointType::SCREW:
                // libsdformat 12 gives <thread_pitch> as Gazebo reads it: rad per m, positive for a
                // left-handed thread. kinematic-joints' lead is mm per turn, positive right-handed.
                if (joint->ThreadPitch() == 0.0) fail("screw joint '" + name + "' has a thread_pitch of 0");
                def.type = KJ_JOINT_SCREW;
                def.lead = -2.0 * std::numbers::pi / joint->ThreadPitch() * kMmPerM;
                break;
            default:
                fail("joint '" + name +
                     "': its type is not supported (revolute, continuous, prismatic, ball, universal, revolute2, screw, gearbox, fixed)");
        }
        def.anchor_a = local_point(parent_pose, frame.Pos());
        def.anchor_b = local_point(child_pose, frame.Pos());
        if (def.type != KJ_JOINT_SPHERICAL) {  // a ball joint's <axis> means nothing
            const sdf::JointAxis* axis = joint->Axis(0);
            if (!axis) fail("joint '" + name + "' needs an <axis>");
            Vector xyz;
            check(axis->ResolveXyz(xyz, "__model__"), "joint '" + name + "' axis");
            def.axis_a = local_direction(parent_pose, xyz);
            def.axis_b = local_direction(child_pose, xyz);
            if (def.type == KJ_JOINT_UNIVERSAL) {
                const sdf::JointAxis* second = joint->Axis(1);
                if (!second) fail("universal joint '" + name + "' needs <axis2>");
                Vector xyz2;
                check(second->ResolveXyz(xyz2, "__model__"), "joint '" + name + "' axis2");
                def.axis_b = local_direction(child_pose, xyz2);
                kj_joint_def limited = def;
                take_limits(*axis, 1.0, limited);
                take_limits(*second, 1.0, limited);
                if (limited.use_limits)
                    notes << "universal joint '" << name << "': its axes' limits are left out (a universal joint takes none; "
                          << "a revolute2 joint imports as two limited revolutes)\n";
            }
            if (type != sdf::JointType::CONTINUOUS && def.type != KJ_JOINT_UNIVERSAL && def.type != KJ_JOINT_SCREW)
                take_limits(*axis, def.type == KJ_JOINT_REVOLUTE ? kDegPerRad : kMmPerM, def);
        }
        int32_t added = -1;
        if (kj_mechanism_add_joint(m, &def, &added) != KJ_OK) fail("joint '" + name + "': " + kj_last_error_message());
        if (def.type == KJ_JOINT_REVOLUTE) {
            Vector xyz;
            check(joint->Axis(0)->ResolveXyz(xyz, "__model__"), "joint '" + name + "' axis");
            turning.push_back({added, def.body_a, def.body_b, xyz.Normalized(), name});
        }
    }
    for (const sdf::Joint* gearbox : gearboxes)
        add_gearbox(
            *gearbox, turning,
            [&](const std::string& link) -> int32_t {
                return link == "world" ? KJ_WORLD : body_of[static_cast<size_t>(link_of(link, gearbox))];
            },
            m);
    return notes.str();
}

}  // namespace

// The plugin's one entry point: builds `text` into the fresh mechanism `m`. Returns KJ_OK with the
// notes in `message`, or KJ_ERROR_PARSE with the error; never throws.
extern "C" __attribute__((visibility("default"))) kj_status kj_sdformat_plugin_import(const char* text, size_t length, kj_mechanism_id m,
                                                                                      char* message, size_t capacity) {
    std::string out;
    kj_status status = KJ_OK;
    try {
        out = import_sdformat(std::string_view(text, length), m);
    } catch (const std::exception& e) {
        out = e.what();
        status = KJ_ERROR_PARSE;
    } catch (...) {
        out = "libsdformat failed in an unknown way";
        status = KJ_ERROR_PARSE;
    }
    if (message && capacity > 0) {
        const size_t n = std::min(out.size(), capacity - 1);
        std::memcpy(message, out.data(), n);
        message[n] = '\0';
    }
    return status;
}
