#include "floating_groups.hpp"

#include <algorithm>
#include <numeric>

namespace kj {

std::vector<FloatingGroup> floating_groups(const Model& model, const std::vector<char>& placed) {
    const int body_count = static_cast<int>(placed.size());
    const int anchored = body_count;  // one node for the world and every placed body
    std::vector<int> parent(static_cast<size_t>(body_count) + 1);
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int k) {
        while (parent[k] != k) k = parent[k] = parent[parent[k]];
        return k;
    };
    const auto node_of = [&](int body) { return body == kGround || placed[body] ? anchored : body; };
    for (const Joint& joint : model.joints()) {
        const int a = find(node_of(joint.spec.body_a)), b = find(node_of(joint.spec.body_b));
        if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smaller index roots: the first body, or the anchor
    }
    std::vector<int> group_of_root(static_cast<size_t>(body_count) + 1, -1);
    std::vector<FloatingGroup> groups;
    for (int body = 0; body < body_count; ++body) {
        if (placed[body]) continue;
        const int root = find(body);
        if (root == find(anchored)) continue;
        if (group_of_root[root] < 0) {
            group_of_root[root] = static_cast<int>(groups.size());
            groups.push_back(FloatingGroup{body, 0});
        }
        ++groups[group_of_root[root]].body_count;
    }
    return groups;
}

}  // namespace kj
