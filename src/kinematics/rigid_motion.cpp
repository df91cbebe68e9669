#include "rigid_motion.hpp"

namespace kj {

RigidMotion motion_of_coordinates(const CoordinateTwist* twists, int count, const double* delta, bool rotation_vector) {
    if (rotation_vector) {
        const Vec3 rotation_vector_delta = twists[0].sign * Vec3(delta[0], delta[1], delta[2]);
        return rotation_about(twists[0].point, quat_exp(rotation_vector_delta));
    }
    // B's motion relative to A is the first coordinate's step after the second's, and so on; the child
    // A takes its inverse, the steps reversed and undone, so that the joint holds exactly either way.
    RigidMotion motion;
    for (int k = 0; k < count; ++k) {
        const double amount = twists[k].sign * delta[k];
        RigidMotion step = RigidMotion{Quat::Identity(), amount * twists[k].axis};
        if (twists[k].rotation) {
            step = rotation_about(twists[k].point, axis_angle(amount, twists[k].axis));
            step.translation += twists[k].pitch * amount * twists[k].axis;
        }
        motion = twists[k].sign > 0.0 ? compose(motion, step) : compose(step, motion);
    }
    return motion;
}

}  // namespace kj
