// The mechanism as the caller described it, in the ABI's units (mm, degrees): what a saved file
// holds. Unit conversions do not round-trip bit for bit, so the values as given are kept here.
#pragma once

#include "kinematic_joints/kj.h"

#include <cmath>
#include <vector>

namespace kj::api {

struct ApiJointValues {
    double lower_limit = 0, upper_limit = 0, value_at_assembly = 0;
    double drive_request = 0;  // as last set through the ABI
};

struct Definition {
    std::vector<kj_pose> assembled_poses;  // per body, as given to kj_mechanism_add_body
    std::vector<ApiJointValues> joints;    // per joint
    double max_drive_step_deg = -1;        // as last set; < 0: never set
};

// The shortest decimal (to 15 places) that converts back to exactly `core`, else the plain product.
inline double shortest_abi_value(double core, double unit) {
    double scale = 1.0;
    for (int places = 0; places <= 15; ++places, scale *= 10.0) {
        const double candidate = std::round(core * unit * scale) / scale;
        if (candidate / unit == core) return candidate;
    }
    return core * unit;
}

// The ABI value of a core value: the one the caller gave whenever it converts to exactly the core's.
inline double abi_value(double given, double core, double unit) { return given / unit == core ? given : shortest_abi_value(core, unit); }

}  // namespace kj::api
