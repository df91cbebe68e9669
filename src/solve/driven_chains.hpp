// The open chains that fixed bodies and driven joints alone determine (a serial arm, a driven finger
// on a loop body) are placed by forward kinematics at the step's drive targets before Newton starts:
// exact at any length, so Newton sees only the loops. A 1,000-link driven chain otherwise took 64
// sub-steps and 196 iterations, and 10,000 links 645, as Newton's steps on a long chain shrink.
#pragma once

#include "../model/joint_values.hpp"

#include <vector>

namespace kj {

class DrivenChains {
public:
    explicit DrivenChains(const Model& model);  // the body-joint adjacency, once per topology

    // Places every determined body whose subtree no joint ties to a body the drives do not determine
    // (nor to a fixed body, nor across the tree), each at its joint's entry of step_target. No allocation.
    void place(const Model& model, State& state, const std::vector<double>& step_target);

private:
    void determine(const Model& model, const State& state, int source);
    void find_chains(const Model& model, const State& state);  // again whenever the drives or the fixed bodies change

    unsigned found_for_rows_version_ = ~0u;
    std::vector<int> chain_bodies_;  // the bodies to place, parents before children

    std::vector<int> first_joint_;  // per body + 1 (the world last): its joints in joint_list_
    std::vector<int> joint_list_;
    std::vector<int> order_;  // determined bodies, parents before children
    std::vector<int> parent_joint_, parent_body_;
    std::vector<char> determined_, coupled_;
};

}  // namespace kj
