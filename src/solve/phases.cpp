#include "phases.hpp"

namespace kj {

namespace {

// In Phase order.
constexpr PhasePolicy kPolicies[] = {
    // Tracking
    {.drive = 1.0},
    // CompliantDrives
    {.drive = 1e-6, .restore_structure = true, .stall_ratio = 1e-13},
    // Projection
    {.drive = 0.0, .drives_required = false},
    // InverseTargets
    {.drive = 1e-6,
     .target = 1.0,
     .drives_required = false,
     .targets_required = true,
     .include_targets = true,
     .limits_within_phase = true,
     .stall_without_refactor = true},
    // InverseCompliantTargets
    {.drive = 1e-12,
     .target = 1e-6,
     .drives_required = false,
     .targets_required = true,
     .include_targets = true,
     .restore_structure = true,
     .limits_within_phase = true,
     .stall_ratio = 1e-13},
    // InverseProjection
    {.drive = 0.0, .drives_required = false, .include_targets = true, .limits_within_phase = true},
    // InverseCorrector
    {.drive = 1.0, .include_targets = true, .limits_within_phase = true},
    // CompliantRates
    {.drive = 1e-12, .drives_required = false},
};
static_assert(sizeof kPolicies / sizeof kPolicies[0] == static_cast<int>(Phase::CompliantRates) + 1, "one policy per phase");

}  // namespace

const PhasePolicy& policy(Phase phase) { return kPolicies[static_cast<int>(phase)]; }

}  // namespace kj
