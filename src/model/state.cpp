#include "state.hpp"

#include "input_checks.hpp"

#include <algorithm>
#include <string>

namespace kj {

void State::restore(const State& saved) {
    if (saved.poses_.size() != poses_.size() || saved.joints_.size() != joints_.size()) {
        fail(ErrorCode::InvalidState, "a saved state of another topology (" + std::to_string(saved.poses_.size()) + " bodies, " +
                                          std::to_string(saved.joints_.size()) + " joints) cannot be restored");
    }
    const auto same_rows = [](const Target& a, const Target& b) {
        return a.body == b.body && a.has_orientation == b.has_orientation && a.local_point == b.local_point;
    };
    const bool targets_changed =
        saved.targets_.size() != targets_.size() || !std::equal(saved.targets_.begin(), saved.targets_.end(), targets_.begin(), same_rows);
    bool drives_changed = false;
    for (size_t slot = 0; slot < joints_.size(); ++slot)
        drives_changed = drives_changed || saved.joints_[slot].driven != joints_[slot].driven;
    // The counters are the live state's lineage, not the snapshot's: they only move on.
    const std::uint64_t epoch = epoch_;
    const unsigned rows_version = rows_version_;
    const unsigned targets_version = targets_version_;
    *this = saved;
    epoch_ = epoch + 1;
    rows_version_ = rows_version + (drives_changed ? 1 : 0);
    targets_version_ = targets_version + (targets_changed ? 1 : 0);
    // The marks of what belonged to the snapshot's state, mapped onto the new counters (the history's
    // rows version keeps its distance from the state's: the model's part is the same).
    if (saved.velocities_.of_epoch == saved.epoch_) velocities_.of_epoch = epoch_;
    if (saved.accelerations_.of_epoch == saved.epoch_) accelerations_.of_epoch = epoch_;
    history_.rows_version = saved.history_.rows_version - saved.rows_version_ + rows_version_;
}

}  // namespace kj
