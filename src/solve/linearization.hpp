// The rows of the constraints evaluated at one pose and the normal matrix factorized from them,
// tagged with the mechanism's state epoch they were made from. Within a solve the phases reuse a
// factorization across iterations (chord steps) on purpose; across solves and for read-outs only one
// made from the state as it is now counts (`factorization_is_current`), so that what a solve does
// depends on the State alone: a restored state can never be served another state's factorization.
#pragma once

#include "../joints/joint_type.hpp"
#include "../linear/block_system.hpp"
#include "../model/joint_values.hpp"
#include "coupling_rows.hpp"
#include "phases.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace kj {

enum class ExtraRow : int { None, Drive, Limit };

struct JointRows {
    RowBlock block;
    Eigen::Matrix<double, kMaxJointRows, 1> weight = Eigen::Matrix<double, kMaxJointRows, 1>::Zero();
    int structural = 0;
    int extra_count = 0;  // drive and limit rows after the structural ones, one per slot that has one
    ExtraRow extra[kMaxScalarCoordinates] = {};
    bool extra_is_angle[kMaxScalarCoordinates] = {};  // the row is L times an angle (the report's units)
    int extra_slot[kMaxScalarCoordinates] = {};       // the slot each extra row holds
    double extra_scale[kMaxScalarCoordinates] = {};   // its row scale (mm per unit of value)
    JointValueRow value_row;                          // the value's row at the evaluated pose (drivable joints): couplings read it
};

struct TargetRows {
    int block = -1;
    int count = 3;
    double weight = 0.0;
    Eigen::Matrix<double, 6, 1> residual = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 6> jacobian = Eigen::Matrix<double, 6, 6>::Zero();  // on the body's [dp, L dtheta]
};

struct Linearization {
    // The rows, at the pose of state epoch `rows_epoch` (src/solve/evaluation.hpp fills them).
    std::vector<Frame> frames;               // per body
    std::vector<JointRows> rows;             // per joint
    std::vector<TargetRows> target_rows;     // per target, while targets are evaluated
    std::vector<CouplingRow> coupling_rows;  // per coupling
    std::vector<double> slot_values;         // per slot: its continuous value at the evaluated pose (drivable slots)
    // The rows of the slots after the joints' values (slot - joint count): couplings read them.
    std::vector<JointValueRow> other_slot_rows;
    const JointValueRow& slot_row(int slot) const {
        const int joints = static_cast<int>(rows.size());
        return slot < joints ? rows[slot].value_row : other_slot_rows[slot - joints];
    }
    std::uint64_t rows_epoch = 0;
    Phase rows_phase = Phase::Tracking;  // the phase whose rows (and weights) they are

    // The normal matrix of those rows (with the phase's weights), factorized with damping `lambda`.
    std::unique_ptr<BlockSystem> system;
    bool factored = false;
    Phase phase = Phase::Tracking;
    unsigned rows_version = ~0u;  // the mechanism's rows and targets it was made for
    unsigned targets_version = ~0u;
    double lambda = 0.0;
    std::uint64_t factor_epoch = 0;  // the state epoch of the rows it was made from
    // Of the last factorization of the tracking rows in this solve (or of the current one it carried
    // over); NaN until there is one.
    double tracking_rcond = std::numeric_limits<double>::quiet_NaN();

    bool factorization_is_current(const State& state) const { return factored && factor_epoch == state.epoch(); }
    // Current, and of `phase`'s rows as the mechanism has them: the exact Newton matrix at this state.
    bool exact_for(const Model& model, const State& state, Phase of_phase) const {
        return factorization_is_current(state) && phase == of_phase && rows_version == kj::rows_version(model, state) &&
               targets_version == state.targets_version();
    }
    // A solve starts here: a factorization carries over only when it was made from the state as it is
    // now with the damping a new solve starts with, where reusing it gives the bits a fresh one would.
    void begin_solve(const Model& model, const State& state) {
        factored = factorization_is_current(state) && lambda == model.settings().damping;
        if (!factored || phase != Phase::Tracking) tracking_rcond = std::numeric_limits<double>::quiet_NaN();
    }
};

}  // namespace kj
