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
    // Compliant phases: after each step, pull the pose back onto the joints before judging it, so the
    // curvature of the joints' manifold does not make every step look worse than it is.
    bool restore_structure = false;
    // Hold every limited joint (active ones too) at its limit as soon as a step carries it past.
    bool limits_within_phase = false;
    // A fresh factorization whose step changes the cost by less than this (relative) ends the phase.
    double stall_ratio = 1e-6;
    // Proximal rounds: a reused factorization's step that barely helps also ends the phase (the next
    // round re-anchors anyway), instead of paying for a fresh factorization to confirm the minimum.
    bool stall_without_refactor = false;
    bool operator==(const RowWeights&) const = default;
};

}  // namespace kj
