// Predictor for smooth drive trajectories: the last closed poses, extrapolated along the drive
// motion (up to a quartic through five), start the solve much closer to the answer than the last
// pose alone. On delta19's trajectory the quadratic left 2.4e-3 mm, which took two Newton iterations;
// the quartic leaves about 1e-5 mm, and one iteration reaches 1e-11 mm.
#pragma once

#include "../model/mechanism.hpp"

#include <array>
#include <vector>

namespace kj {

// The motion is measured in the solve's inputs: the drive targets of a forward solve, or the target
// points of a tracked (inverse) solve. A history only serves solves of its own kind.
class MotionPredictor {
public:
    void resize(size_t body_count, size_t joint_count);
    // Moves the bodies to the predicted pose when the history applies to this solve; false otherwise.
    // In a tracked solve the joints' values follow the predicted pose.
    bool predict(Mechanism& m) const;
    // After a solve: keep its result if it met its inputs, else forget the history.
    void record(const Mechanism& m, bool met);
    void forget() { count_ = 0; }

private:
    struct Closed {
        std::vector<Pose> poses;
        std::vector<double> inputs;  // the motion coordinates this pose met
    };
    bool history_matches(const Mechanism& m) const;
    // Driven joints' values (forward) or target points (tracking); `requested`: the drive targets asked for.
    static void motion_coordinates(const Mechanism& m, bool requested, std::vector<double>& out);
    static constexpr int kDepth = 5;  // closed solves kept
    const Closed& back(int age) const { return history_[(newest_ + kDepth - age) % kDepth]; }  // age 0: the last solve

    std::array<Closed, kDepth> history_;
    mutable std::vector<double> now_;  // this solve's inputs, sized once per input count
    bool tracking_ = false;            // the kind of solve the history holds
    int newest_ = 0;
    int count_ = 0;  // valid entries, 0..kDepth
    unsigned rows_version_ = 0;
};

}  // namespace kj
