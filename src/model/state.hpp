// The live state of a mechanism, as a value: what solving, assembly and inverse queries change.
// Undo is a copy of it taken before (Mechanism::save_state), put back on failure or after a query
// that must change nothing (Mechanism::restore_state).
#pragma once

#include "joint_model.hpp"
#include "settings.hpp"

#include <vector>

namespace kj {

struct State {
    std::vector<Pose> poses;         // per body: where it is now (unit rotation)
    std::vector<JointState> joints;  // per joint: drives, limits held, values with their turns
    SolveReport report;              // of the last solve
};

}  // namespace kj
