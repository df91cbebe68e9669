// How the rows of one solver phase weigh against each other.
#pragma once

namespace kj {

// How the rows of one phase weigh against the structure's 1, and which of them must be met.
struct RowWeights {
    double drive = 1.0;
    double target = 0.0;
    bool drives_required = true;   // forward: drives are goals; inverse: they only hold what targets leave free
    bool targets_required = false;
    bool include_targets = false;  // evaluate target rows at all (inverse mode)
    bool operator==(const RowWeights&) const = default;
};

}  // namespace kj
