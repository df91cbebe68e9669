// Mechanisms of the joint types and couplings beyond the reference cases, for kj_bench: each builder
// returns the joint its case drives (docs/performance.md).
#pragma once

#include "kinematic_joints/kj.h"

#include <string>

namespace kjbench {

// A shaft turning in the frame, a platform sliding in it, a 5 mm screw between them.
int32_t build_screw_jack(kj_mechanism_id m);
// Three meshing wheels (20, 40, 10 teeth) and a rack on the last; the first wheel is the motor.
int32_t build_gear_train(kj_mechanism_id m);
// The Robotiq 2F-85 from MuJoCo Menagerie's MJCF, its drivers coupled; the right driver.
int32_t build_robotiq_2f85(kj_mechanism_id m, const std::string& models_dir);

}  // namespace kjbench
