#include "assembler.hpp"

#include "../joints/joint_type.hpp"
#include "../model/state_guard.hpp"
#include "../solve/solver.hpp"
#include "tree.hpp"

#include <algorithm>

namespace kj {

namespace {

using assembly::Group;
using assembly::Topology;

// Van der Corput radical inverse: the Halton sequence's coordinate in one prime base.
double radical_inverse(unsigned index, unsigned base) {
    double result = 0.0, digit_weight = 1.0 / base;
    for (; index > 0; index /= base, digit_weight /= base) result += digit_weight * (index % base);
    return result;
}

std::vector<unsigned> first_primes(size_t count) {
    std::vector<unsigned> primes;
    for (unsigned candidate = 2; primes.size() < count; ++candidate) {
        if (std::none_of(primes.begin(), primes.end(), [&](unsigned p) { return candidate % p == 0; })) primes.push_back(candidate);
    }
    return primes;
}

class GroupSolver {
public:
    GroupSolver(const Model& model, State& state, const Topology& t, Group& g, double length_scale, const AssemblySettings& settings)
        : model_(model), state_(state), t_(t), g_(g), length_scale_(length_scale), settings_(settings) {}

    // Bounded Levenberg-Marquardt from the group's current values, until `work` reaches `work_end`;
    // returns the largest row error.
    double minimise(int& iterations, double& work, double work_end) {
        const Eigen::Index n = static_cast<Eigen::Index>(g_.coordinates.size());
        const double tolerance = model_.settings().tolerance_mm;
        Eigen::VectorXd r, trial;
        Eigen::MatrixXd jacobian;
        assembly::evaluate_group(model_, state_, t_, g_, length_scale_, r, &jacobian);
        double cost = r.squaredNorm();
        double lambda = 1e-3;
        std::vector<Pose> before;
        const double rows = static_cast<double>(r.size());
        for (int it = 0; it < settings_.max_iterations && r.size() > 0 && r.lpNorm<Eigen::Infinity>() > tolerance && work < work_end;
             ++it) {
            ++iterations;
            const Eigen::VectorXd gradient = jacobian.transpose() * r;
            // Coordinates at a bound that the gradient pushes outwards stay there this iteration.
            std::vector<Eigen::Index> free;
            for (Eigen::Index c = 0; c < n; ++c) {
                const assembly::Coordinate& q = g_.coordinates[c];
                if (q.locked || (q.value <= q.lower && gradient(c) > 0.0) || (q.value >= q.upper && gradient(c) < 0.0)) continue;
                free.push_back(c);
            }
            if (free.empty()) break;
            Eigen::MatrixXd jf(jacobian.rows(), static_cast<Eigen::Index>(free.size()));
            for (size_t i = 0; i < free.size(); ++i) jf.col(static_cast<Eigen::Index>(i)) = jacobian.col(free[i]);
            const double width = static_cast<double>(free.size());
            work += rows * width * (width + 1.0);  // the Jacobian and the normal matrix
            const Eigen::MatrixXd normal = jf.transpose() * jf;
            const Eigen::VectorXd gf = jf.transpose() * r;
            const double largest = normal.diagonal().maxCoeff();
            if (!(largest > 0.0)) break;
            bool accepted = false;
            while (!accepted && lambda < 1e12 && work < work_end) {
                work += width * width * width / 3.0 + rows * static_cast<double>(n);  // a factorization and a trial
                Eigen::MatrixXd damped = normal;
                damped.diagonal().array() += lambda * (normal.diagonal().array() + 1e-9 * largest);
                const Eigen::VectorXd step = -damped.ldlt().solve(gf);
                Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
                for (size_t i = 0; i < free.size(); ++i) {
                    const assembly::Coordinate& q = g_.coordinates[free[i]];
                    delta(free[i]) = std::clamp(q.value + step(static_cast<Eigen::Index>(i)), q.lower, q.upper) - q.value;
                }
                if (!(delta.norm() > 1e-15)) return r.lpNorm<Eigen::Infinity>();  // stalled on the bounds
                save(before);
                assembly::move_group(model_, state_, t_, g_, delta);
                assembly::evaluate_group(model_, state_, t_, g_, length_scale_, trial, nullptr);
                const double trial_cost = trial.squaredNorm();
                if (trial_cost < cost) {
                    accepted = true;
                    const bool stalled = cost - trial_cost < 1e-12 * cost;
                    r = trial;
                    cost = trial_cost;
                    lambda = std::max(0.25 * lambda, 1e-12);
                    assembly::evaluate_group(model_, state_, t_, g_, length_scale_, r, &jacobian);
                    if (stalled && r.lpNorm<Eigen::Infinity>() > tolerance) return r.lpNorm<Eigen::Infinity>();
                } else {
                    restore(before);
                    for (Eigen::Index c = 0; c < n; ++c) g_.coordinates[c].value -= delta(c);
                    lambda *= 10.0;
                }
            }
            if (!accepted) break;
        }
        return r.size() > 0 ? r.lpNorm<Eigen::Infinity>() : 0.0;
    }

    // Moves the group from where it is to the values of one start (locked coordinates at their drive).
    void go_to_start(int start, const std::vector<double>& original, const std::vector<unsigned>& primes) {
        Eigen::VectorXd delta(static_cast<Eigen::Index>(original.size()));
        for (size_t c = 0; c < original.size(); ++c) {
            const assembly::Coordinate& q = g_.coordinates[c];
            double value = std::clamp(original[c], q.lower, q.upper);
            if (start > 0)
                value = q.sample_lower + radical_inverse(static_cast<unsigned>(start), primes[c]) * (q.sample_upper - q.sample_lower);
            if (q.locked) value = q.held_value;
            delta(static_cast<Eigen::Index>(c)) = value - q.value;
        }
        assembly::move_group(model_, state_, t_, g_, delta);
    }

    void save(std::vector<Pose>& out) const {
        out.resize(g_.edges.size());
        for (size_t k = 0; k < g_.edges.size(); ++k) out[k] = state_.poses()[g_.edges[k].child];
    }
    void restore(const std::vector<Pose>& poses) {
        for (size_t k = 0; k < g_.edges.size(); ++k) state_.mutable_poses()[g_.edges[k].child] = poses[k];
    }

private:
    const Model& model_;
    State& state_;
    const Topology& t_;
    Group& g_;
    double length_scale_;
    const AssemblySettings& settings_;
};

}  // namespace

namespace {

AssemblyReport assemble_from_snapshot(const Model& model, State& state, Workspaces& workspaces, const AssemblySettings& settings,
                                      const State& initial) {
    AssemblyReport report;
    const auto restore_initial = [&](const std::vector<int>* bodies) {
        if (!bodies) return state.restore(initial);
        for (int b : *bodies) state.mutable_poses()[b] = initial.poses()[b];
    };

    const double length_scale = kj::length_scale(model, state);
    // Closed when within the solve's tolerance, or at roundoff for a mechanism this size: the solve
    // that follows finishes the pose.
    const double closed_within = std::max(model.settings().tolerance_mm, 1e-9 * length_scale);
    Topology t = assembly::build_topology(model, state);
    report.group_count = static_cast<int>(t.groups.size());
    size_t widest = 0;
    for (const Group& g : t.groups) widest = std::max(widest, g.coordinates.size());
    const std::vector<unsigned> primes = first_primes(widest);

    const auto& joints = model.joints();
    int groups_to_search = 0;
    for (const Group& g : t.groups) groups_to_search += static_cast<int>(g.coordinates.size()) <= settings.max_group_coordinates ? 1 : 0;
    for (Group& group : t.groups) {
        // Tree coordinates make the Jacobian dense: past this size one iteration takes seconds, so such
        // a group is left to the finishing solve (sparse, from its tree put together exactly).
        if (static_cast<int>(group.coordinates.size()) > settings.max_group_coordinates) {
            ++report.unsearched_group_count;
            continue;
        }
        const double work_end = report.work + (settings.work_budget - report.work) / std::max(groups_to_search--, 1);
        GroupSolver solver(model, state, t, group, length_scale, settings);
        std::vector<Pose> original_poses;
        solver.save(original_poses);
        std::vector<double> original_values;
        for (const assembly::Coordinate& q : group.coordinates) original_values.push_back(q.value);
        double residual = HUGE_VAL;
        for (int start = 0; start < settings.max_starts && residual > closed_within && report.work < work_end; ++start) {
            if (start > 0) {
                solver.restore(original_poses);
                for (size_t c = 0; c < original_values.size(); ++c) group.coordinates[c].value = original_values[c];
            }
            ++report.starts;
            solver.go_to_start(start, original_values, primes);
            residual = solver.minimise(report.iterations, report.work, work_end);
        }
        if (residual > closed_within) {
            std::vector<int> bodies;
            for (const TreeEdge& e : group.edges) bodies.push_back(e.child);
            restore_initial(&bodies);
            ++report.open_group_count;
            Eigen::VectorXd r;
            assembly::evaluate_group(model, state, t, group, length_scale, r, nullptr);
            residual = r.size() > 0 ? r.lpNorm<Eigen::Infinity>() : 0.0;
        } else {
            for (const TreeEdge& e : group.edges) {
                const Joint& joint = joints[e.joint];
                const JointTypeOps& ops = joint_type_ops(joint.spec.type);
                if (!ops.drivable()) continue;
                for (int c = 0; c < ops.scalar_coordinates; ++c) {
                    const int slot = model.coordinate_slot(e.joint, c);
                    const CoordinateSlot& slot_info = model.coordinate_slots()[slot];
                    const int index = e.first_coordinate + c;
                    double value = group.coordinates[index].value;
                    // A start may have been drawn a turn away: an unlimited angle keeps the turn it was on.
                    const double before = original_values[index];
                    if (slot_info.wraps && !slot_info.use_limits) value = before + wrap_angle(value - before);
                    state.mutable_joint_states()[slot].value = value;
                }
            }
        }
        report.residual_mm = std::max(report.residual_mm, residual);
    }

    if (report.open_group_count == report.group_count && report.group_count > 0) {
        restore_initial(nullptr);  // nothing closed: leave the mechanism exactly as it was
        return report;
    }
    for (size_t s = 0; s < model.coordinate_slots().size(); ++s) {
        JointState& joint_state = state.mutable_joint_states()[s];
        joint_state.limit_active = false;
        if (model.coordinate_slots()[s].drivable) joint_state.value = slot_value(model, state, static_cast<int>(s));
    }
    const SolveReport& solved = solve_forward(model, state, workspaces);
    report.closed = report.open_group_count == 0 && solved.converged;
    return report;
}

}  // namespace

AssemblyReport assemble(const Model& model, State& state, Workspaces& workspaces, const AssemblySettings& settings) {
    StateGuard guard(state);  // a failed call changes nothing
    const AssemblyReport report = assemble_from_snapshot(model, state, workspaces, settings, guard.saved());
    guard.keep();
    return report;
}

}  // namespace kj
