// Predictor for smooth drive trajectories: the last closed poses, extrapolated along the drive
// motion (up to a quartic through five), start the solve much closer to the answer than the last
// pose alone. On delta19's trajectory the quadratic left 2.4e-3 mm, which took two Newton iterations;
// the quartic leaves about 1e-5 mm, and one iteration reaches 1e-11 mm.
#pragma once

#include "../model/joint_values.hpp"

#include <array>
#include <vector>

namespace kj {

// The motion is measured in the solve's inputs: the drive targets of a forward solve, or the target
// points of a tracked (inverse) solve. A history only serves solves of its own kind. The history is
// the mechanism's (State::history); the predictor holds only scratch space.
class MotionPredictor {
public:
    // Sizes the history for `m`'s topology and forgets it: it belonged to the previous one.
    void reset(const Model& model, State& state);
    // Moves the bodies to the predicted pose when the history applies to this solve; false otherwise.
    // In a tracked solve the joints' values follow the predicted pose.
    bool predict(const Model& model, State& state) const;
    // After a solve: keep its result if it met its inputs, else forget the history.
    static void record(const Model& model, State& state, bool met);
    static void forget(State& state) { state.mutable_history().count = 0; }

private:
    static bool history_matches(const Model& model, const State& state);
    // Driven joints' values (forward) or target points (tracking); `requested`: the drive targets asked for.
    static void motion_coordinates(const State& state, bool requested, std::vector<double>& out);

    mutable std::vector<double> now_;  // this solve's inputs, sized once per input count
};

}  // namespace kj
