// Predictor for smooth drive trajectories: the last closed poses, extrapolated along the drive
// motion (quadratically from three, along the secant from two), start the solve much closer to the
// answer than the last pose alone.
#pragma once

#include "mechanism.hpp"

#include <array>
#include <vector>

namespace kj {

class MotionPredictor {
public:
    void resize(size_t body_count, size_t joint_count);
    // Moves the bodies to the predicted pose when the history applies to this solve; false otherwise.
    bool predict(Mechanism& m) const;
    // After a solve: keep its result if it closed the chain on all drives, else forget the history.
    void record(const Mechanism& m, bool converged);
    void forget() { count_ = 0; }

private:
    struct Closed {
        std::vector<Pose> poses;
        std::vector<double> values;  // per joint; only driven joints are read
    };
    bool history_matches(const Mechanism& m) const;
    const Closed& back(int age) const { return history_[(newest_ + 3 - age) % 3]; }  // age 0: the last solve

    std::array<Closed, 3> history_;
    int newest_ = 0;
    int count_ = 0;  // valid entries, 0..3
    unsigned rows_version_ = 0;
};

}  // namespace kj
