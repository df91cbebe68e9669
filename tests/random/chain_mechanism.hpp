// A random chain as a library mechanism: its bodies at their assembly poses, its joints, its drives at 0.
#pragma once

#include "kinematic_joints/kj.h"
#include "random_chain.hpp"

namespace kjrandom {

kj_vec3 v3(const Vec3& v);

// floating: the ground body moves too, so the whole chain floats with nothing tying it to the world.
// KJ_NULL_MECHANISM when the library refuses a body or joint (said on stdout).
kj_mechanism_id build_mechanism(const Chain& c, bool floating = false);

}  // namespace kjrandom
