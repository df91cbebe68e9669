// Secant predictor for smooth drive trajectories: the last two closed poses, extrapolated in
// proportion to how far the drives move now, start the solve much closer to the answer than the
// last pose alone, so the reused factorization converges in fewer chord steps.
#pragma once

#include "mechanism.hpp"

#include <vector>

namespace kj {

class MotionPredictor {
public:
    void resize(size_t body_count, size_t joint_count);
    // Moves the bodies along the secant when the history applies to this solve; false otherwise.
    bool predict(Mechanism& m) const;
    // After a solve: keep its result if it closed the chain on all drives, else forget the history.
    void record(const Mechanism& m, bool converged);
    void forget() { closed_solves_ = 0; }

private:
    bool history_matches(const Mechanism& m) const;

    int closed_solves_ = 0;  // how many of the two poses below are valid (0, 1 or 2)
    unsigned rows_version_ = 0;
    std::vector<Pose> last_poses_, earlier_poses_;
    std::vector<double> last_values_, earlier_values_;  // per joint; only driven joints are read
};

}  // namespace kj
