// Assembly moves a tree joint's child by finite steps of the joint's coordinates: every type's joint
// must hold exactly after such a step (not only to first order), whichever of its bodies is the
// child, and a drivable joint's value must move by its own coordinate's step.
#include "assembly/tree.hpp"
#include "joints/joint_type.hpp"
#include "model/mechanism.hpp"

#include <gtest/gtest.h>

namespace kj {
namespace {

struct TreeCase {
    JointType type;
    bool child_is_b;
};

class TreeMotion : public ::testing::TestWithParam<TreeCase> {};

TEST_P(TreeMotion, AFiniteStepOfEveryCoordinateKeepsTheJointExact) {
    const auto [type, child_is_b] = GetParam();
    const JointTypeOps& ops = joint_type_ops(type);
    Mechanism m;
    Pose pose;
    pose.position = Vec3(40, -10, 25);
    pose.rotation = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 2).normalized()));
    const int body = m.add_body("child", pose, false);
    JointSpec spec;
    spec.type = type;
    spec.body_a = child_is_b ? kGround : body;
    spec.body_b = child_is_b ? body : kGround;
    // The anchors meet at the world point (40, -10, 25) + the child's (5, 0, 0), except the rod's.
    const Vec3 meeting = pose.position + pose.rotation * Vec3(5, 0, 0);
    (child_is_b ? spec.anchor_b : spec.anchor_a) = Vec3(5, 0, 0);
    (child_is_b ? spec.anchor_a : spec.anchor_b) = meeting + (type == JointType::Distance ? Vec3(0, 0, 60) : Vec3::Zero());
    spec.axis_a = Vec3(0.2, -0.4, 1.0);
    if (type == JointType::Universal) {
        const Vec3 a_world = child_is_b ? spec.axis_a.normalized() : Vec3(pose.rotation * spec.axis_a.normalized());
        const Vec3 across = a_world.cross(Vec3::UnitX()).normalized();
        spec.axis_b = child_is_b ? Vec3(pose.rotation.conjugate() * across) : across;
    }
    spec.lead = 7.0;
    const int joint = m.add_joint(spec);
    assembly::Topology topology = assembly::build_topology(m.model(), m.mutable_state());
    ASSERT_EQ(topology.groups.size(), 1u);
    assembly::Group& group = topology.groups[0];
    ASSERT_EQ(group.edges.size(), 1u);
    ASSERT_EQ(group.edges[0].child_is_b, child_is_b);
    const int count = ops.coordinate_count;
    Eigen::VectorXd delta(count);
    for (int k = 0; k < count; ++k) {
        const bool length = ops.coordinate[k].quantity == Quantity::Length;
        delta(k) = length ? 20.0 - 7.0 * k : 0.45 - 0.2 * k;  // finite steps: tens of mm, tenths of a radian
    }
    const double value_before = ops.drivable() ? joint_value(m.model(), m.state(), joint) : 0.0;
    assembly::move_group(m.model(), m.mutable_state(), topology, group, delta);
    RowBlock rows;
    rows.residual.setZero();
    const Joint& j = m.model().joints()[joint];
    ops.structure(j.geometry, m.state().frame(j.spec.body_a), m.state().frame(j.spec.body_b), 100.0, rows);
    for (int r = 0; r < rows.count; ++r) EXPECT_NEAR(rows.residual(r), 0.0, 1e-10) << ops.name << " row " << r;
    if (ops.drivable()) {
        EXPECT_NEAR(joint_value(m.model(), m.state(), joint) - value_before, delta(ops.value_coordinate), 1e-12) << ops.name;
    }
}

std::vector<TreeCase> every_type_both_ways() {
    std::vector<TreeCase> cases;
    for (int t = 0; t < kJointTypeCount; ++t) {
        for (bool child_is_b : {true, false}) cases.push_back(TreeCase{static_cast<JointType>(t), child_is_b});
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryType, TreeMotion, ::testing::ValuesIn(every_type_both_ways()),
                         [](const ::testing::TestParamInfo<TreeCase>& info) {
                             return std::string(joint_type_ops(info.param.type).name) + (info.param.child_is_b ? "_child_b" : "_child_a");
                         });

}  // namespace
}  // namespace kj
