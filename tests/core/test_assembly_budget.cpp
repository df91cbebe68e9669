// One kj_mechanism_assemble call's work is bounded: a group no start can close stops at its share of
// the call's budget of dense arithmetic (an unclosable 100-link loop took 256 starts and 19.5 s), and
// the budget never takes a group's share from another.
#include "assembly/assembler.hpp"
#include "model/mechanism.hpp"

#include <gtest/gtest.h>

namespace kj {
namespace {

// A planar chain of `links` revolute links of 10 mm from the world, its end pinned to the world at
// (reach, 0, 0): unclosable when reach exceeds the chain's length.
void add_pinned_chain(Mechanism& m, int links, double reach, double y) {
    const int first = static_cast<int>(m.model().bodies().size());
    for (int k = 0; k < links; ++k) {
        Pose pose;
        pose.position = Vec3(10.0 * k, y, 0.0);
        m.add_body("", pose, false);
        JointSpec joint;
        joint.type = JointType::Revolute;
        joint.body_a = k == 0 ? kGround : first + k - 1;
        joint.body_b = first + k;
        joint.anchor_a = k == 0 ? Vec3(0.0, y, 0.0) : Vec3(10.0, 0.0, 0.0);
        joint.axis_a = Vec3::UnitZ();
        m.add_joint(joint);
    }
    JointSpec end;
    end.type = JointType::Revolute;
    end.body_a = first + links - 1;
    end.body_b = kGround;
    end.anchor_a = Vec3(10.0, 0.0, 0.0);
    end.anchor_b = Vec3(reach, y, 0.0);
    end.axis_a = Vec3::UnitZ();
    m.add_joint(end);
}

TEST(AssemblyBudget, AnUnclosableLoopStopsAtItsBudget) {
    Mechanism m;
    add_pinned_chain(m, 100, 5000.0, 0.0);  // 1,000 mm of chain, 5,000 mm away
    const AssemblySettings settings;
    Workspaces workspaces;
    const AssemblyReport report = assemble(m.model(), m.mutable_state(), workspaces, settings);
    EXPECT_FALSE(report.closed);
    EXPECT_EQ(report.open_group_count, 1);
    EXPECT_LE(report.work, settings.work_budget * 1.05);  // one iteration may run past the line
    EXPECT_LT(report.starts, settings.max_starts);
}

TEST(AssemblyBudget, AnUnclosableGroupLeavesTheOthersTheirShare) {
    Mechanism m;
    add_pinned_chain(m, 100, 5000.0, 0.0);  // unclosable
    add_pinned_chain(m, 4, 30.0, 500.0);    // a small closable loop beside it
    Workspaces workspaces;
    const AssemblyReport report = assemble(m.model(), m.mutable_state(), workspaces, AssemblySettings{});
    EXPECT_EQ(report.group_count, 2);
    EXPECT_EQ(report.open_group_count, 1) << "the closable group was starved";
}

}  // namespace
}  // namespace kj
