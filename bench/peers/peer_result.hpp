// What a peer harness measures on delta19, in the same terms as kj_bench's own cases.
#pragma once

#include <string>

namespace kjbench {

struct PeerResult {
    std::string name;
    double median_us = 0, p99_us = 0;
    double max_residual_mm = 0;      // largest loop-closure error over the trajectory
    double max_motor_error_deg = 0;  // largest |driven joint - its target|
    int steps = 0;
};

PeerResult mujoco_delta19(int warmup, int steps);
PeerResult simbody_delta19_project(int warmup, int steps);
PeerResult simbody_delta19_assembler(int warmup, int steps);

}  // namespace kjbench
