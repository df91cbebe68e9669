// Rigid motions of the world and the instantaneous motion (twist) one joint coordinate gives a body:
// the algebra that assembly, the driven-chain placement and the solver's read-outs share.
#pragma once

#include "../math/math.hpp"

namespace kj {

// x -> rotation * x + translation
struct RigidMotion {
    Quat rotation = Quat::Identity();
    Vec3 translation = Vec3::Zero();
};

inline RigidMotion compose(const RigidMotion& outer, const RigidMotion& inner) {
    return RigidMotion{outer.rotation * inner.rotation, outer.rotation * inner.translation + outer.translation};
}

inline RigidMotion rotation_about(const Vec3& point, const Quat& rotation) { return RigidMotion{rotation, point - rotation * point}; }

inline void apply_motion(const RigidMotion& motion, Pose& pose) {
    pose.position = motion.rotation * pose.position + motion.translation;
    pose.rotation = (motion.rotation * pose.rotation).normalized();
}

// The instantaneous motion one coordinate gives the moving side of a joint: a rotation about a world
// axis through a point (advancing `pitch` mm along it per radian: a screw), or a translation along it;
// sign -1 when the moving side is the joint's body A.
struct CoordinateTwist {
    bool rotation = true;
    Vec3 axis = Vec3::UnitZ();
    Vec3 point = Vec3::Zero();
    double pitch = 0.0;
    double sign = 1.0;
};

// The moving side's rigid motion for coordinate increments `delta`, twists taken before anything
// moved; `rotation_vector`: the three coordinates are one rotation vector (a spherical joint).
RigidMotion motion_of_coordinates(const CoordinateTwist* twists, int count, const double* delta, bool rotation_vector);

}  // namespace kj
