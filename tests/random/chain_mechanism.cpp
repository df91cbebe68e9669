#include "chain_mechanism.hpp"

#include <cstdio>

namespace kjrandom {

kj_vec3 v3(const Vec3& v) { return kj_vec3{v.x(), v.y(), v.z()}; }

kj_mechanism_id build_mechanism(const Chain& c, bool floating) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    if (kj_mechanism_create(&m) != KJ_OK) return KJ_NULL_MECHANISM;
    for (size_t b = 0; b < c.assembly.size(); ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        const Quat q(c.assembly[b].linear());
        def.pose.position = v3(c.assembly[b].translation());
        def.pose.rotation = kj_quat{q.x(), q.y(), q.z(), q.w()};
        def.fixed = b == 0 && !floating;
        int32_t id = -1;
        if (kj_mechanism_add_body(m, &def, &id) != KJ_OK) return KJ_NULL_MECHANISM;
    }
    static constexpr int32_t kTypes[] = {KJ_JOINT_REVOLUTE, KJ_JOINT_PRISMATIC, KJ_JOINT_SPHERICAL, KJ_JOINT_UNIVERSAL};
    for (const JointSpec& s : c.joints) {
        const Eigen::Isometry3d& a = c.assembly[s.body_a];
        const Eigen::Isometry3d& b = c.assembly[s.body_b];
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        def.type = kTypes[static_cast<int>(s.type)];
        def.body_a = s.body_a;
        def.body_b = s.body_b;
        def.anchor_a = v3(a.inverse() * s.anchor);
        def.anchor_b = v3(b.inverse() * s.anchor);
        def.axis_a = v3(a.linear().transpose() * s.axis);
        if (s.type == Type::Universal) def.axis_b = v3(b.linear().transpose() * s.secondary_axis);
        int32_t id = -1;
        if (kj_mechanism_add_joint(m, &def, &id) != KJ_OK) {
            std::printf("seed %llu: add_joint failed: %s\n", static_cast<unsigned long long>(c.seed), kj_last_error_message());
            return KJ_NULL_MECHANISM;
        }
    }
    for (int d : c.drives) kj_joint_set_drive(m, d, 0.0);
    return m;
}

}  // namespace kjrandom
