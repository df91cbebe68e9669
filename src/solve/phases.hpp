// The phases a solve runs, each named, with a policy: how its rows weigh against the structure's 1
// and which of them it must meet. A factorization belongs to the phase that made it.
#pragma once

namespace kj {

enum class Phase {
    // Forward solves (solver.cpp): drives as stiff as the chain (fast, well conditioned; its
    // factorization gives the singularity measure); drives compliant (the closest achievable pose
    // when they conflict); the chain alone (projection back onto the joints).
    Tracking,
    CompliantDrives,
    Projection,
    // Inverse solves (inverse.cpp): targets as stiff as the chain with the active joints held softly;
    // targets compliant; the chain alone with the targets measured; the forward corrector of the
    // drive-space Newton (drives stiff, targets measured, not acting).
    InverseTargets,
    InverseCompliantTargets,
    InverseProjection,
    InverseCorrector,
    // Velocities whose rates the chain cannot meet (src/motion/velocity.hpp): the drives' rows a
    // millionth of a millionth of the joints', so that the joints and held limits hold and the
    // drives give.
    CompliantRates,
};

struct PhasePolicy {
    double drive = 1.0;
    double target = 0.0;
    bool drives_required = true;  // forward: drives are goals; inverse: they only hold what targets leave free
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
};

const PhasePolicy& policy(Phase phase);

}  // namespace kj
