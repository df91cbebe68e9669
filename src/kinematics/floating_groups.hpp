// Groups of bodies attached to nothing placed: moving such a group rigidly changes no joint, so it
// can sit anywhere as a whole. The solver holds each group's first body (its normal matrix is
// singular along six directions per group), assembly places it, validation names the group.
#pragma once

#include "../model/joint_values.hpp"

#include <vector>

namespace kj {

struct FloatingGroup {
    int first_body = 0;  // the group's smallest body index
    int body_count = 0;
};

// The connected groups of unplaced bodies (joined by joints between unplaced bodies) that no joint
// ties to the world or to a placed body, in order of their first body. `placed`: per body.
std::vector<FloatingGroup> floating_groups(const Model& model, const std::vector<char>& placed);

}  // namespace kj
