// Damped Gauss-Newton on the stacked rows, reusing one factorization across iterations and steps
// (chord / modified Newton) while it keeps contracting. Drives are sub-stepped for branch continuity,
// passive limits are an active set, and unreachable drives give way to the chain, never the reverse.
#include "solver.hpp"

#include "evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace kj {

namespace {

// Phases of one sub-step: drives as stiff as the chain (fast, well conditioned); drives compliant
// (closest achievable pose when they conflict); chain alone (projection back onto the constraints).
constexpr double kTrackingDriveWeight = 1.0;
constexpr double kCompliantDriveWeight = 1e-6;
constexpr double kProjectionDriveWeight = 0.0;

constexpr double kMaxRotationPerIteration = 0.35;  // rad: keeps each iterate in its basin
constexpr double kMaxTranslationPerIteration = 0.35;  // times the length scale
constexpr double kRefactorContraction = 0.25;  // refactor when the residual shrinks slower than 4x
constexpr double kMaxLambda = 1e8;
constexpr double kSingularRcond = 1e-14;

struct PhaseResult {
    bool structure_met = false;
    bool drives_met = false;
    ResidualNorms norms;
};

class SubstepSolver {
public:
    SubstepSolver(Mechanism& m, SolverWorkspace& ws, SolveReport& report)
        : m_(m), ws_(ws), report_(report), tolerance_(ws.tolerance(m.settings())) {}

    PhaseResult run_phase(double drive_weight) {
        PhaseResult result;
        ResidualNorms norms = evaluate_rows(m_, ws_, drive_weight);
        const int max_iterations = m_.settings().max_iterations;
        bool refactor = !ws_.factor_valid || ws_.factor_drive_weight != drive_weight || ws_.factor_rows_version != m_.rows_version();
        for (int iteration = 0; iteration < max_iterations; ++iteration) {
            if (met(norms, drive_weight)) break;
            bool fresh = false;
            if (refactor) {
                if (!factorize(drive_weight)) break;
                fresh = true;
                refactor = false;
            }
            assemble_gradient(m_, ws_);
            ws_.system->solve(ws_.gradient, ws_.increment);
            ws_.increment = -ws_.increment;  // in place: no temporary on the per-step path
            if (!ws_.increment.allFinite()) {
                ws_.factor_valid = false;
                break;
            }
            save(ws_.saved_poses, ws_.saved_values);
            apply_increment();
            ++report_.iterations;
            const ResidualNorms trial = evaluate_rows(m_, ws_, drive_weight);
            if (std::isfinite(trial.cost) && trial.cost < norms.cost) {
                commit_values();
                const double contraction = std::sqrt(trial.cost / norms.cost);
                const double improvement = norms.cost - trial.cost;
                norms = trial;
                if (contraction > kRefactorContraction) refactor = true;
                if (fresh && ws_.lambda > m_.settings().damping) {
                    ws_.lambda = std::max(m_.settings().damping, ws_.lambda * 0.1);
                }
                // A fresh factorization that barely helps: this is the minimum of the phase.
                if (fresh && improvement <= 1e-12 * norms.cost + 1e-30) break;
            } else {
                restore(ws_.saved_poses, ws_.saved_values);
                if (fresh) {
                    ws_.lambda = std::max(ws_.lambda * 10.0, 1e-12);
                    if (ws_.lambda > kMaxLambda) break;
                }
                refactor = true;
                norms = evaluate_rows(m_, ws_, drive_weight);
            }
        }
        result.norms = norms;
        result.structure_met = norms.structural <= tolerance_;
        result.drives_met = norms.drive <= tolerance_;
        return result;
    }

    void save(std::vector<Pose>& poses, std::vector<double>& values) const {
        for (size_t b = 0; b < poses.size(); ++b) poses[b] = m_.bodies()[b].pose;
        for (size_t j = 0; j < values.size(); ++j) values[j] = m_.joints()[j].state.value;
    }

    void restore(const std::vector<Pose>& poses, const std::vector<double>& values) {
        auto& bodies = m_.mutable_bodies();
        for (size_t b = 0; b < poses.size(); ++b) bodies[b].pose = poses[b];
        auto& joints = m_.mutable_joints();
        for (size_t j = 0; j < values.size(); ++j) joints[j].state.value = values[j];
    }

private:
    bool met(const ResidualNorms& norms, double drive_weight) const {
        return norms.structural <= tolerance_ && (drive_weight == 0.0 || norms.drive <= tolerance_);
    }

    bool factorize(double drive_weight) {
        assemble_normal_equations(m_, ws_);
        ws_.lambda = std::max(ws_.lambda, m_.settings().damping);  // settings may have raised the floor
        while (!ws_.system->factorize(ws_.diagonal, ws_.off_diagonal, ws_.lambda)) {
            ws_.lambda = std::max(ws_.lambda * 10.0, 1e-12);
            if (ws_.lambda > kMaxLambda) {
                ws_.factor_valid = false;
                return false;
            }
        }
        ++report_.factorizations;
        ws_.factor_valid = true;
        ws_.factor_drive_weight = drive_weight;
        ws_.factor_rows_version = m_.rows_version();
        if (drive_weight == kTrackingDriveWeight) ws_.last_tracking_rcond = ws_.system->reciprocal_condition();
        return true;
    }

    void apply_increment() {
        const double L = ws_.length_scale;
        double largest_rotation = 0.0, largest_translation = 0.0;
        const int blocks = static_cast<int>(ws_.moving_bodies.size());
        for (int k = 0; k < blocks; ++k) {
            largest_translation = std::max(largest_translation, ws_.increment.segment<3>(6 * k).norm());
            largest_rotation = std::max(largest_rotation, ws_.increment.segment<3>(6 * k + 3).norm() / L);
        }
        double scale = 1.0;
        if (largest_rotation > kMaxRotationPerIteration) scale = kMaxRotationPerIteration / largest_rotation;
        if (largest_translation * scale > kMaxTranslationPerIteration * L) scale = kMaxTranslationPerIteration * L / largest_translation;
        auto& bodies = m_.mutable_bodies();
        for (int k = 0; k < blocks; ++k) {
            Pose& pose = bodies[ws_.moving_bodies[k]].pose;
            pose.position += scale * ws_.increment.segment<3>(6 * k);
            pose.rotation = (quat_exp((scale / L) * ws_.increment.segment<3>(6 * k + 3)) * pose.rotation).normalized();
        }
    }

    // Joint values follow the accepted pose, so revolutes stay continuous across turns.
    void commit_values() {
        auto& joints = m_.mutable_joints();
        for (size_t j = 0; j < joints.size(); ++j) {
            if (joint_type_ops(joints[j].spec.type).drivable) joints[j].state.value = ws_.rows[j].value;
        }
    }

    Mechanism& m_;
    SolverWorkspace& ws_;
    SolveReport& report_;
    double tolerance_;
};

bool within_limits(const Joint& joint, double value, double slack) {
    return !joint.spec.use_limits || (value >= joint.spec.lower_limit - slack && value <= joint.spec.upper_limit + slack);
}

// Passive joints past a limit get held there; returns whether the active set grew.
bool activate_violated_limits(Mechanism& m, double slack) {
    bool changed = false;
    for (Joint& joint : m.mutable_joints()) {
        if (!joint.spec.use_limits || joint.state.driven || joint.state.limit_active) continue;
        if (within_limits(joint, joint.state.value, slack)) continue;
        joint.state.limit_active = true;
        joint.state.limit_bound = joint.state.value > joint.spec.upper_limit ? joint.spec.upper_limit : joint.spec.lower_limit;
        changed = true;
    }
    return changed;
}

bool any_limit_active(const Mechanism& m) {
    return std::any_of(m.joints().begin(), m.joints().end(), [](const Joint& j) { return j.state.limit_active; });
}

// Hold (or release, with an empty `active`) the limits recorded in `active`.
void set_limits_active(Mechanism& m, const std::vector<char>* active) {
    auto& joints = m.mutable_joints();
    for (size_t j = 0; j < joints.size(); ++j) joints[j].state.limit_active = active != nullptr && (*active)[j] != 0;
}

class StepSolver {
public:
    StepSolver(Mechanism& m, SolverWorkspace& ws, SolveReport& report) : m_(m), ws_(ws), report_(report), sub_(m, ws, report) {}

    // One sub-step towards ws.step_target. False if the chain could not be closed (pose restored).
    PhaseResult run() {
        sub_.save(ws_.substep_start_poses, ws_.substep_start_values);
        PhaseResult result = try_release_limits();
        if (!result.structure_met || !result.drives_met) result = solve_with_active_set();
        return result;
    }

private:
    // While limits hold joints, first see whether the drives now pull them back inside.
    PhaseResult try_release_limits() {
        PhaseResult none;
        if (!any_limit_active(m_)) return none;
        std::vector<char>& active = ws_.held_limits;
        for (size_t j = 0; j < active.size(); ++j) active[j] = m_.joints()[j].state.limit_active;
        set_limits_active(m_, nullptr);
        bump_rows();
        const PhaseResult released = sub_.run_phase(kTrackingDriveWeight);
        if (released.structure_met && released.drives_met && !violates_limits()) return released;
        sub_.restore(ws_.substep_start_poses, ws_.substep_start_values);
        set_limits_active(m_, &active);
        bump_rows();
        return none;
    }

    PhaseResult solve_with_active_set() {
        PhaseResult result;
        const int passes = 2 + static_cast<int>(m_.joints().size());
        for (int pass = 0; pass < passes; ++pass) {
            result = sub_.run_phase(kTrackingDriveWeight);
            if (!result.structure_met || !result.drives_met) {
                // The drives conflict with the chain: start again from the last closed pose with compliant drives.
                sub_.restore(ws_.substep_start_poses, ws_.substep_start_values);
                result = sub_.run_phase(kCompliantDriveWeight);
                if (!result.structure_met) result = sub_.run_phase(kProjectionDriveWeight);
            }
            if (!activate_violated_limits(m_, limit_slack())) break;
            bump_rows();
        }
        if (!result.structure_met) {
            sub_.restore(ws_.substep_start_poses, ws_.substep_start_values);
            result.norms = evaluate_rows(m_, ws_, kTrackingDriveWeight);
        }
        return result;
    }

    bool violates_limits() const {
        for (const Joint& joint : m_.joints()) {
            if (!joint.state.driven && !within_limits(joint, joint.state.value, limit_slack())) return true;
        }
        return false;
    }

    double limit_slack() const { return ws_.tolerance(m_.settings()) / ws_.length_scale; }

    void bump_rows() { ws_.factor_valid = false; }

    Mechanism& m_;
    SolverWorkspace& ws_;
    SolveReport& report_;
    SubstepSolver sub_;
};

// Clamp each drive request into its limits and report how many were clamped.
int clamp_drive_targets(Mechanism& m) {
    int clamped = 0;
    for (Joint& joint : m.mutable_joints()) {
        if (!joint.state.driven) continue;
        double target = joint.state.drive_request;
        if (joint.spec.use_limits) target = std::clamp(target, joint.spec.lower_limit, joint.spec.upper_limit);
        joint.state.drive_clamped = target != joint.state.drive_request;
        joint.state.drive_target = target;
        clamped += joint.state.drive_clamped ? 1 : 0;
    }
    return clamped;
}

int substep_count(const Mechanism& m, const SolverWorkspace& ws) {
    const SolverSettings& s = m.settings();
    const double step_mm = s.max_drive_step_mm > 0.0 ? s.max_drive_step_mm : 0.05 * ws.length_scale;
    double count = 1.0;
    for (const Joint& joint : m.joints()) {
        if (!joint.state.driven) continue;
        const double change = std::abs(joint.state.drive_target - joint.state.value);
        const double step = joint.spec.type == JointType::Revolute ? s.max_drive_step_rad : step_mm;
        count = std::max(count, std::ceil(change / step));
    }
    return static_cast<int>(std::min<double>(count, s.max_substeps));
}

}  // namespace

const SolveReport& solve(Mechanism& m) {
    const auto start = std::chrono::steady_clock::now();
    SolverWorkspace& ws = m.workspace();
    SolveReport report;
    report.clamped_drive_count = clamp_drive_targets(m);

    ResidualNorms norms;
    bool chain_closed = true;
    if (ws.moving_bodies.empty()) {
        norms = evaluate_rows(m, ws, kTrackingDriveWeight);
        chain_closed = norms.structural <= ws.tolerance(m.settings());
    } else {
        const int substeps = substep_count(m, ws);
        std::vector<double>& start_values = ws.solve_start_values;
        for (size_t j = 0; j < m.joints().size(); ++j) start_values[j] = m.joints()[j].state.value;
        StepSolver step(m, ws, report);
        for (int s = 1; s <= substeps; ++s) {
            const double t = static_cast<double>(s) / substeps;
            for (size_t j = 0; j < m.joints().size(); ++j) {
                const Joint& joint = m.joints()[j];
                if (!joint.state.driven) continue;
                ws.step_target[j] = s == substeps ? joint.state.drive_target
                                                  : start_values[j] + t * (joint.state.drive_target - start_values[j]);
            }
            ++report.substeps;
            const PhaseResult result = step.run();
            norms = result.norms;
            if (!result.structure_met) {
                chain_closed = false;
                break;
            }
            // Once the drives cannot follow, later sub-steps cannot do better: stop at the closest pose.
            if (!result.drives_met && s < substeps) {
                for (size_t j = 0; j < m.joints().size(); ++j) {
                    if (m.joints()[j].state.driven) ws.step_target[j] = m.joints()[j].state.drive_target;
                }
                norms = step.run().norms;
                chain_closed = norms.structural <= ws.tolerance(m.settings());
                break;
            }
        }
        // The report measures the final targets, not a sub-step's.
        for (size_t j = 0; j < m.joints().size(); ++j) {
            if (m.joints()[j].state.driven) ws.step_target[j] = m.joints()[j].state.drive_target;
        }
        norms = evaluate_rows(m, ws, kTrackingDriveWeight);
    }

    const double tolerance = ws.tolerance(m.settings());
    report.structural_residual_mm = norms.structural;
    report.drive_residual_mm = norms.drive;
    report.residual_mm = std::max(norms.structural, norms.drive);
    report.worst_joint = norms.worst_joint;
    report.singularity_measure = std::sqrt(std::max(0.0, ws.last_tracking_rcond));
    for (const Joint& joint : m.joints()) report.active_limit_count += joint.state.limit_active ? 1 : 0;
    report.converged = chain_closed && norms.structural <= tolerance && norms.drive <= tolerance;
    if (report.converged) {
        report.termination = Termination::Converged;
    } else if (!chain_closed || norms.structural > tolerance) {
        report.termination = Termination::Failed;
    } else {
        report.termination = ws.last_tracking_rcond < kSingularRcond ? Termination::Singular : Termination::Unreachable;
    }
    report.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    m.mutable_report() = report;
    return m.mutable_report();
}

}  // namespace kj
