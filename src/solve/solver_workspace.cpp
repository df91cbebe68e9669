#include "solver_workspace.hpp"

#include "../kinematics/floating_groups.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace kj {

SolverWorkspace::SolverWorkspace(const Model& model, State& state) : driven_chains(model), topology_version_(model.topology_version()) {
    const int body_count = static_cast<int>(model.bodies().size());
    const int joint_count = static_cast<int>(model.joints().size());
    length_scale = kj::length_scale(model, state);
    resolution_mm = kj::resolution_mm(length_scale);
    moving_index.assign(body_count, -1);
    for (int b = 0; b < body_count; ++b) {
        if (model.bodies()[b].fixed) continue;
        moving_index[b] = static_cast<int>(moving_bodies.size());
        moving_bodies.push_back(b);
    }
    auto block_of = [&](int body) { return body == kGround ? -1 : moving_index[body]; };

    joint_block_a.assign(joint_count, -1);
    joint_block_b.assign(joint_count, -1);
    joint_off_block.assign(joint_count, -1);
    joint_off_transposed.assign(joint_count, 0);
    pattern.block_count = static_cast<int>(moving_bodies.size());
    std::map<std::pair<int, int>, int> pair_slot;
    for (int j = 0; j < joint_count; ++j) {
        const int a = block_of(model.joints()[j].spec.body_a);
        const int b = block_of(model.joints()[j].spec.body_b);
        joint_block_a[j] = a;
        joint_block_b[j] = b;
        if (a < 0 || b < 0 || a == b) continue;
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        auto [it, inserted] = pair_slot.emplace(key, static_cast<int>(pattern.off_diagonal.size()));
        if (inserted) pattern.off_diagonal.push_back(key);
        joint_off_block[j] = it->second;
        joint_off_transposed[j] = a > b;
    }
    linearization.coupling_rows = coupling_pattern(model, moving_index, pattern, pair_slot);
    std::vector<char> fixed(body_count, 0);
    for (int b = 0; b < body_count; ++b) fixed[b] = model.bodies()[b].fixed;
    for (const FloatingGroup& group : floating_groups(model, fixed)) floating_root_blocks.push_back(moving_index[group.first_body]);
    std::vector<std::vector<int>> joints_of(body_count);
    std::vector<char> point_joints_only(body_count, 1);
    for (int j = 0; j < joint_count; ++j) {
        const JointSpec& spec = model.joints()[j].spec;
        const bool holds_points_only = spec.type == JointType::Spherical || spec.type == JointType::Distance;
        for (int body : {spec.body_a, spec.body_b}) {
            if (body == kGround) continue;
            joints_of[body].push_back(j);
            point_joints_only[body] = point_joints_only[body] && holds_points_only;
        }
    }
    for (int b : moving_bodies) {
        if (!point_joints_only[b] || joints_of[b].size() < 2) continue;
        spin_candidates.push_back(b);
        spin_candidate_joints.push_back(joints_of[b]);
    }
    idle_spins.resize(6 * static_cast<Eigen::Index>(moving_bodies.size()), static_cast<Eigen::Index>(spin_candidates.size()));
    singular_direction.resize(6 * static_cast<Eigen::Index>(moving_bodies.size()));
    singular_step.resizeLike(singular_direction);
    if (pattern.block_count > 0) {
        switch (model.settings().linear_backend) {
            case LinearBackend::Cholmod:
                linearization.system = make_cholmod_system(pattern);
                break;
            case LinearBackend::Dense:
                linearization.system = make_dense_system(pattern);
                break;
            case LinearBackend::BlockCholesky:
                linearization.system = make_block_cholesky_system(pattern);
                break;
        }
    }

    linearization.frames.resize(body_count);
    linearization.rows.resize(joint_count);
    const size_t slot_count = model.coordinate_slots().size();
    step_target.assign(slot_count, 0.0);
    linearization.slot_values.assign(slot_count, 0.0);
    linearization.other_slot_rows.resize(slot_count - static_cast<size_t>(joint_count));
    diagonal.assign(pattern.block_count, Mat6::Zero());
    off_diagonal.assign(pattern.off_diagonal.size(), Mat6::Zero());
    gradient = Eigen::VectorXd::Zero(6 * pattern.block_count);
    increment = Eigen::VectorXd::Zero(6 * pattern.block_count);
    for (Checkpoint* point : {&trial, &substep_start, &pass_start, &solve_start}) point->size_for(body_count, slot_count);
    held_limits.assign(slot_count, 0);
    active_joint_list.reserve(slot_count);
    base_increment = Eigen::VectorXd::Zero(6 * pattern.block_count);
    lambda = model.settings().damping;
}

}  // namespace kj
