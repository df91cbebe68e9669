#include "driven_chains.hpp"

#include "../joints/joint_type.hpp"
#include "../kinematics/placement.hpp"

namespace kj {

namespace {

int slot_of(int body, int body_count) { return body == kGround ? body_count : body; }

}  // namespace

DrivenChains::DrivenChains(const Model& model) {
    const int body_count = static_cast<int>(model.bodies().size());
    const auto& joints = model.joints();
    first_joint_.assign(static_cast<size_t>(body_count) + 2, 0);
    for (const Joint& joint : joints) {
        ++first_joint_[slot_of(joint.spec.body_a, body_count) + 1];
        ++first_joint_[slot_of(joint.spec.body_b, body_count) + 1];
    }
    for (size_t k = 1; k < first_joint_.size(); ++k) first_joint_[k] += first_joint_[k - 1];
    joint_list_.resize(2 * joints.size());
    std::vector<int> fill(first_joint_.begin(), first_joint_.end() - 1);
    for (size_t j = 0; j < joints.size(); ++j) {
        for (int body : {joints[j].spec.body_a, joints[j].spec.body_b})
            joint_list_[fill[slot_of(body, body_count)]++] = static_cast<int>(j);
    }
    order_.reserve(body_count);
    chain_bodies_.reserve(body_count);
    parent_joint_.assign(body_count, -1);
    parent_body_.assign(body_count, kGround);
    determined_.assign(body_count, 0);
    coupled_.assign(body_count, 0);
}

// Marks the bodies that driven joints from `source` (placed: the world, fixed or determined) determine.
void DrivenChains::determine(const Model& model, const State& state, int source) {
    const int body_count = static_cast<int>(model.bodies().size());
    const int slot = slot_of(source, body_count);
    for (int k = first_joint_[slot]; k < first_joint_[slot + 1]; ++k) {
        const int j = joint_list_[k];
        const Joint& joint = model.joints()[j];
        if (!places_its_child(model, state, j)) continue;
        const int other = joint.spec.body_a == source ? joint.spec.body_b : joint.spec.body_a;
        if (other == kGround || model.bodies()[other].fixed || determined_[other]) continue;
        determined_[other] = 1;
        parent_joint_[other] = j;
        parent_body_[other] = source;
        order_.push_back(other);
    }
}

void DrivenChains::find_chains(const Model& model, const State& state) {
    const int body_count = static_cast<int>(model.bodies().size());
    for (int b : order_) determined_[b] = coupled_[b] = 0;
    order_.clear();
    determine(model, state, kGround);
    for (int b = 0; b < body_count; ++b) {
        if (model.bodies()[b].fixed) determine(model, state, b);
    }
    for (size_t next = 0; next < order_.size(); ++next) determine(model, state, order_[next]);
    chain_bodies_.clear();
    if (order_.empty()) return;

    // A body is coupled when one of its joints, other than its own and its children's tree joints,
    // leads anywhere: Newton then solves it with what it is tied to.
    for (int b : order_) {
        for (int k = first_joint_[b]; k < first_joint_[b + 1] && !coupled_[b]; ++k) {
            const int j = joint_list_[k];
            const Joint& joint = model.joints()[j];
            const int other = joint.spec.body_a == b ? joint.spec.body_b : joint.spec.body_a;
            const bool tree_joint = j == parent_joint_[b] || (other != kGround && determined_[other] && parent_joint_[other] == j);
            // A coupled joint's row ties its bodies to the other joint's.
            coupled_[b] = !tree_joint || model.joint_coupling_counts()[j] > 0;
        }
    }
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {  // children before parents
        const int parent = parent_body_[*it];
        if (coupled_[*it] && parent != kGround && determined_[parent]) coupled_[parent] = 1;
    }
    for (int b : order_) {
        if (!coupled_[b]) chain_bodies_.push_back(b);
    }
}

void DrivenChains::place(const Model& model, State& state, const std::vector<double>& step_target) {
    if (found_for_rows_version_ != kj::rows_version(model, state)) {
        find_chains(model, state);
        found_for_rows_version_ = kj::rows_version(model, state);
    }
    for (int b : chain_bodies_) {
        const int j = parent_joint_[b];
        const TreeEdge edge{
            j, parent_body_[b], b, model.joints()[j].spec.body_b == b, 0, joint_type_ops(model.joints()[j].spec.type).coordinate_count};
        place_child_at(model, state, edge, step_target[j]);
    }
}

}  // namespace kj
