// What the MJCF and URDF importers share: frames in metres, errors that name the XML line, bodies in
// the ABI's mm, and couplings between joints given in SI units.
#pragma once

#include "format_error.hpp"

#include <tinyxml2.h>
#include <Eigen/Geometry>

#include <string>
#include <string_view>

namespace kj::formats::xml {

static_assert(TINYXML2_MAX_ELEMENT_DEPTH == KJ_MAX_XML_DEPTH, "the XML nesting limit is tinyxml2's");

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Element = tinyxml2::XMLElement;

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The rotation by `angle` (rad) about the unit `axis`, in the library's portable arithmetic (the
// same bits on every platform).
inline Quat axis_angle(double angle, const Vec3& axis) {
    kj_quat q;
    const kj_status status = kj_rotation_about_axis(kj_vec3{axis.x(), axis.y(), axis.z()}, angle * kDegPerRad, &q);
    if (status != KJ_OK) throw FormatError(status, kj_last_error_message());
    return Quat(q.w, q.x, q.y, q.z);
}

constexpr double kMmPerM = 1000.0;

struct Frame {  // a world frame at the model's initial configuration, metres
    Vec3 position = Vec3::Zero();
    Quat rotation = Quat::Identity();
    Vec3 to_world(const Vec3& local) const { return position + rotation * local; }
    Vec3 to_local(const Vec3& world) const { return rotation.conjugate() * (world - position); }
    Frame operator*(const Frame& child) const { return Frame{to_world(child.position), (rotation * child.rotation).normalized()}; }
    Frame inverse() const { return Frame{-(rotation.conjugate() * position), rotation.conjugate()}; }
};

[[noreturn]] inline void fail(const Element* e, const std::string& sentence) {
    const std::string where = e ? "line " + std::to_string(e->GetLineNum()) + ": <" + e->Name() + "> " : "";
    throw FormatError(KJ_ERROR_PARSE, where + sentence);
}

// The document's root element, which must be `root_name`.
inline const Element* parse(tinyxml2::XMLDocument& doc, std::string_view text, const char* root_name, const char* format) {
    const tinyxml2::XMLError parsed = doc.Parse(text.data(), text.size());
    if (parsed == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
        throw FormatError(KJ_ERROR_PARSE, "line " + std::to_string(doc.ErrorLineNum()) + ": elements nest deeper than " +
                                              std::to_string(KJ_MAX_XML_DEPTH) + " levels (KJ_MAX_XML_DEPTH)");
    }
    if (parsed != tinyxml2::XML_SUCCESS) {
        throw FormatError(KJ_ERROR_PARSE, "malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr());
    }
    const Element* root = doc.RootElement();
    if (!root || std::string(root->Name()) != root_name)
        fail(root, std::string("a ") + format + " file has <" + root_name + "> at its root");
    return root;
}

// A body at a frame in metres, as the ABI takes it (mm).
inline kj_body_def body_def(const char* name, const Frame& world, bool fixed) {
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    def.name = name;
    def.fixed = fixed ? 1 : 0;
    def.pose.position = {kMmPerM * world.position.x(), kMmPerM * world.position.y(), kMmPerM * world.position.z()};
    def.pose.rotation = {world.rotation.x(), world.rotation.y(), world.rotation.z(), world.rotation.w()};
    return def;
}

// The ABI's units (deg or mm) per SI unit (rad or m) of a joint's value.
inline double abi_units_per_si(kj_mechanism_id m, int32_t joint) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    kj_mechanism_get_joint_def(m, joint, &def);
    const bool slides = def.type == KJ_JOINT_PRISMATIC || def.type == KJ_JOINT_POINT_ON_LINE;
    return slides ? kMmPerM : 180.0 / 3.14159265358979323846;
}

// Couples joint `follower` to `leader` as the file says, in SI units: follower = ratio * leader +
// offset, or, when `from_assembly`, follower - its value at assembly = ratio * (leader - its value
// at assembly) + offset (MJCF's polycoef is about qpos0). Unknown joint names fail naming e's line.
inline void add_si_coupling(kj_mechanism_id m, const Element* e, const char* leader, const char* follower, double ratio, double offset,
                            bool from_assembly) {
    int32_t joints[2] = {-1, -1};
    const char* names[2] = {leader, follower};
    for (int k = 0; k < 2; ++k) {
        if (!names[k] || kj_mechanism_find_joint(m, names[k], &joints[k]) != KJ_OK)
            fail(e, std::string("no joint is named '") + (names[k] ? names[k] : "") + "'");
    }
    kj_coupling_def def;
    kj_coupling_def_init(&def, sizeof def);
    def.type = KJ_COUPLING_LINEAR;
    def.joint_a = joints[0];
    def.joint_b = joints[1];
    const double unit_a = abi_units_per_si(m, joints[0]), unit_b = abi_units_per_si(m, joints[1]);
    def.ratio = ratio * unit_b / unit_a;
    def.offset = offset * unit_b;
    if (from_assembly) {
        kj_joint_def a, b;
        kj_joint_def_init(&a, sizeof a);
        kj_joint_def_init(&b, sizeof b);
        kj_mechanism_get_joint_def(m, joints[0], &a);
        kj_mechanism_get_joint_def(m, joints[1], &b);
        def.offset += b.value_at_assembly - def.ratio * a.value_at_assembly;
    }
    if (kj_mechanism_add_coupling(m, &def, nullptr) != KJ_OK) fail(e, kj_last_error_message());
}

}  // namespace kj::formats::xml
