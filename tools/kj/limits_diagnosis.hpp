// When assembly cannot close a file's loops with every joint inside its limits: which of the joints
// that start outside their limits it can bring inside, and which it found no pose for.
#pragma once

#include "kinematic_joints/kj.h"

#include <string>
#include <vector>

namespace kjcli {

struct JointOutsideLimits {
    int32_t joint = -1;
    std::string text;  // "right-foot-op (at 0 deg, limits -140 .. -35 deg)"
};

// The limited joints whose value lies outside their limits at the current pose.
std::vector<JointOutsideLimits> joints_outside_limits(kj_mechanism_id m);

// Assembles a copy of `m` once per joint in `outside`, with the others' limits lifted, and prints to
// stderr which of them assembly brought inside their limits with the loops closed, and for which no
// start found such a pose.
void explain_limits_assembly_cannot_meet(kj_mechanism_id m, const std::vector<JointOutsideLimits>& outside);

}  // namespace kjcli
