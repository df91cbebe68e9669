// Helpers for the GoogleTest suites that drive the library through its C ABI.
#pragma once

#include "kinematic_joints/kj.h"
#include "reference_mechanisms.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <vector>

namespace kjtest {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

constexpr double kDeg = M_PI / 180.0;

#define KJ_ASSERT_OK(call) ASSERT_EQ((call), KJ_OK) << #call << ": " << kj_last_error_message()

// Owns a mechanism for the length of a test.
class MechanismHandle {
public:
    MechanismHandle() { EXPECT_EQ(kj_mechanism_create(&id_), KJ_OK); }
    ~MechanismHandle() { kj_mechanism_destroy(id_); }
    MechanismHandle(const MechanismHandle&) = delete;
    MechanismHandle& operator=(const MechanismHandle&) = delete;
    operator kj_mechanism_id() const { return id_; }

private:
    kj_mechanism_id id_ = 0;
};

inline Vec3 to_eigen(const kj_vec3& v) { return Vec3(v.x, v.y, v.z); }

struct BodyPose {
    Vec3 position;
    Quat rotation;
    Vec3 world(const Vec3& local) const { return position + rotation * local; }
};

inline BodyPose pose_of(kj_mechanism_id m, int32_t body) {
    kj_pose p{};
    EXPECT_EQ(kj_body_get_pose(m, body, &p), KJ_OK) << kj_last_error_message();
    return BodyPose{to_eigen(p.position), Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)};
}

inline double joint_value(kj_mechanism_id m, int32_t joint) {
    double v = NAN;
    EXPECT_EQ(kj_joint_get_value(m, joint, &v), KJ_OK) << kj_last_error_message();
    return v;
}

inline kj_solve_report solve(kj_mechanism_id m) {
    kj_solve_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_solve(m, &r), KJ_OK) << kj_last_error_message();
    return r;
}

inline kj_validation_report validate(kj_mechanism_id m) {
    kj_validation_report r{};
    const kj_status status = kj_mechanism_validate(m, &r);
    EXPECT_EQ(status, r.error_count > 0 ? KJ_ERROR_VALIDATION : KJ_OK) << kj_last_error_message();
    return r;
}

// Whether the last validation said `code`, optionally about `body`.
inline bool has_message(kj_mechanism_id m, int32_t code, int32_t body = -2) {
    kj_validation_report r{};
    kj_mechanism_validate(m, &r);
    for (int32_t i = 0; i < r.message_count; ++i) {
        kj_message msg{};
        kj_mechanism_get_message(m, i, &msg);
        if (msg.code == code && (body == -2 || msg.body == body)) return true;
    }
    return false;
}

// Every body's pose, in one bulk read.
inline std::vector<kj_pose> all_poses(kj_mechanism_id m) {
    int32_t n = 0;
    kj_mechanism_get_body_poses(m, nullptr, 0, &n);
    std::vector<kj_pose> poses(n);
    kj_mechanism_get_body_poses(m, poses.data(), n, &n);
    return poses;
}

inline bool same_bits(const std::vector<kj_pose>& a, const std::vector<kj_pose>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(kj_pose) * a.size()) == 0;
}

// Rotation angle about z of a body whose rotation stays about z, in degrees.
inline double planar_angle_deg(const BodyPose& p) {
    const Vec3 x = p.rotation * Vec3::UnitX();
    return std::atan2(x.y(), x.x()) / kDeg;
}

inline double wrap_deg(double a) { return std::remainder(a, 360.0); }

// In the z = 0 plane: +1 if p lies left of the line from a to b, else -1.
inline double side_of_line(const Vec3& a, const Vec3& b, const Vec3& p) {
    const Vec3 u = b - a;
    return u.x() * (p.y() - a.y()) - u.y() * (p.x() - a.x()) > 0.0 ? 1.0 : -1.0;
}

// In the z = 0 plane: where the circle about a of radius ra meets the one about b of radius rb, on the
// `side` (side_of_line) of the line from a to b.
inline Vec3 circles_intersection(const Vec3& a, double ra, const Vec3& b, double rb, double side) {
    const double d = (b - a).norm();
    const Vec3 u = (b - a) / d;
    const Vec3 left(-u.y(), u.x(), 0.0);
    const double foot = (ra * ra - rb * rb + d * d) / (2.0 * d);
    return a + foot * u + side * std::sqrt(ra * ra - foot * foot) * left;
}

inline kj_vec3 to_abi(const Vec3& v) { return kj_vec3{v.x(), v.y(), v.z()}; }

// A body at `position` (mm, unrotated); its index.
inline int32_t add_body(kj_mechanism_id m, const char* name, const Vec3& position, bool fixed = false) {
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    def.name = name;
    def.fixed = fixed ? 1 : 0;
    def.pose.position = to_abi(position);
    int32_t body = -1;
    EXPECT_EQ(kj_mechanism_add_body(m, &def, &body), KJ_OK) << kj_last_error_message();
    return body;
}

inline kj_joint_def joint_def(int32_t type, int32_t a, int32_t b, const Vec3& anchor_a, const Vec3& anchor_b, const Vec3& axis) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = type;
    def.body_a = a;
    def.body_b = b;
    def.anchor_a = to_abi(anchor_a);
    def.anchor_b = to_abi(anchor_b);
    def.axis_a = to_abi(axis);
    return def;
}

inline int32_t add_joint(kj_mechanism_id m, const kj_joint_def& def) {
    int32_t joint = -1;
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, &joint), KJ_OK) << kj_last_error_message();
    return joint;
}

// A coupling value_b = ratio * value_a + offset (coordinate_b: a scalar coordinate of b, -1 its value); its index.
inline int32_t add_coupling(kj_mechanism_id m, int32_t type, int32_t a, int32_t b, double ratio, double offset = 0.0,
                            int32_t coordinate_b = -1) {
    kj_coupling_def def;
    kj_coupling_def_init(&def, sizeof def);
    def.type = type;
    def.joint_a = a;
    def.joint_b = b;
    def.ratio = ratio;
    def.offset = offset;
    def.coordinate_b = coordinate_b;
    int32_t c = -1;
    EXPECT_EQ(kj_mechanism_add_coupling(m, &def, &c), KJ_OK) << kj_last_error_message();
    return c;
}

}  // namespace kjtest
