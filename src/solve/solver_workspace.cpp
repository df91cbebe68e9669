#include "solver_workspace.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace kj {

namespace {

// The first block of each connected group of moving bodies with no joint to the world or a fixed body.
std::vector<int> floating_roots(const Mechanism& m, const std::vector<int>& moving_index, int block_count) {
    std::vector<int> parent(block_count);
    for (int k = 0; k < block_count; ++k) parent[k] = k;
    const auto find = [&](int k) {
        while (parent[k] != k) k = parent[k] = parent[parent[k]];
        return k;
    };
    std::vector<char> grounded(block_count, 0);
    for (const Joint& joint : m.joints()) {
        const int a = joint.spec.body_a == kGround ? -1 : moving_index[joint.spec.body_a];
        const int b = joint.spec.body_b == kGround ? -1 : moving_index[joint.spec.body_b];
        if (a < 0 && b >= 0) grounded[b] = 1;
        if (b < 0 && a >= 0) grounded[a] = 1;
        if (a >= 0 && b >= 0) {
            const int ra = find(a), rb = find(b);
            if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);  // the smaller block roots the group
        }
    }
    std::vector<char> group_grounded(block_count, 0);
    for (int k = 0; k < block_count; ++k) group_grounded[find(k)] |= grounded[k];
    std::vector<int> roots;
    for (int k = 0; k < block_count; ++k) {
        if (find(k) == k && !group_grounded[k]) roots.push_back(k);
    }
    return roots;
}

}  // namespace

SolverWorkspace::SolverWorkspace(Mechanism& m) : driven_chains(m), topology_version_(m.topology_version()) {
    const int body_count = static_cast<int>(m.bodies().size());
    const int joint_count = static_cast<int>(m.joints().size());
    length_scale = m.length_scale();
    resolution_mm = 64.0 * std::numeric_limits<double>::epsilon() * length_scale;
    moving_index.assign(body_count, -1);
    for (int b = 0; b < body_count; ++b) {
        if (m.bodies()[b].fixed) continue;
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
        const int a = block_of(m.joints()[j].spec.body_a);
        const int b = block_of(m.joints()[j].spec.body_b);
        joint_block_a[j] = a;
        joint_block_b[j] = b;
        if (a < 0 || b < 0 || a == b) continue;
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        auto [it, inserted] = pair_slot.emplace(key, static_cast<int>(pattern.off_diagonal.size()));
        if (inserted) pattern.off_diagonal.push_back(key);
        joint_off_block[j] = it->second;
        joint_off_transposed[j] = a > b;
    }
    linearization.coupling_rows = coupling_pattern(m, moving_index, pattern, pair_slot);
    floating_root_blocks = floating_roots(m, moving_index, static_cast<int>(moving_bodies.size()));
    if (pattern.block_count > 0) {
        switch (m.settings().linear_backend) {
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
    const size_t slot_count = m.coordinate_slots().size();
    step_target.assign(slot_count, 0.0);
    linearization.slot_values.assign(slot_count, 0.0);
    linearization.other_slot_rows.resize(slot_count - static_cast<size_t>(joint_count));
    diagonal.assign(pattern.block_count, Mat6::Zero());
    off_diagonal.assign(pattern.off_diagonal.size(), Mat6::Zero());
    gradient = Eigen::VectorXd::Zero(6 * pattern.block_count);
    increment = Eigen::VectorXd::Zero(6 * pattern.block_count);
    saved_poses.resize(body_count);
    substep_start_poses.resize(body_count);
    solve_start_poses.resize(body_count);
    saved_values.resize(slot_count);
    substep_start_values.resize(slot_count);
    solve_start_values.resize(slot_count);
    held_limits.assign(slot_count, 0);
    start_states.resize(slot_count);
    substep_start_states.resize(slot_count);
    pass_start_poses.resize(body_count);
    pass_start_values.resize(slot_count);
    pass_start_states.resize(slot_count);
    active_joint_list.reserve(slot_count);
    base_increment = Eigen::VectorXd::Zero(6 * pattern.block_count);
    lambda = m.settings().damping;
}

}  // namespace kj
