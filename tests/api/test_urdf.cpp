// URDF import with Drake's <loop_joint> (tests/models/drake/legacy_loop_joint): the four-bar
// assembles onto the model README's solutions, the Strandbeest's 42 loops are all read
// (test_strandbeest.cpp walks it).
#include "models.hpp"

#include <string>

namespace kjtest {
namespace {

std::string model(const char* file) { return read_model(std::string("drake/legacy_loop_joint/") + file); }

double wrapped_gap(double a_rad, double b_rad) { return std::abs(std::remainder(a_rad - b_rad, 2 * M_PI)); }

// Straight at the zero configuration, the loop is open by 10 m along the links and the Jacobian has
// rank 1 there: a solve is reported as failed with the chain kept as it was. Assembly closes it onto
// one of the README's two mirror branches, and driving on follows that branch's row at 0.3 rad.
TEST(Urdf, DrakeFourBarAssemblesOntoItsReferenceSolutions) {
    const kj_mechanism_id m = import_urdf(model("FourBar.urdf"));
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.loop_count, 1);
    EXPECT_EQ(v.joint_count, 4);
    const int32_t crank = joint_named(m, "joint_0"), j1 = joint_named(m, "joint_1"), j2 = joint_named(m, "joint_2");
    KJ_ASSERT_OK(kj_joint_set_drive(m, crank, 0.0));
    const kj_solve_report singular = solve(m);
    EXPECT_FALSE(singular.converged);
    EXPECT_NEAR(joint_value(m, j1), 0.0, 1e-12);  // held where it was, not torn
    kj_assembly_report a{};
    KJ_ASSERT_OK(kj_mechanism_assemble(m, &a));
    ASSERT_TRUE(a.closed);
    EXPECT_GT(a.starts, 1);  // the straight start itself cannot close
    const double sign = joint_value(m, j1) > 0 ? 1.0 : -1.0;
    EXPECT_LT(wrapped_gap(joint_value(m, j1) * kDeg, sign * 2.425514528), 1e-8);
    EXPECT_LT(wrapped_gap(joint_value(m, j2) * kDeg, sign * 1.856727856), 1e-8);
    KJ_ASSERT_OK(kj_joint_set_drive(m, crank, 0.3 / kDeg));
    ASSERT_TRUE(solve(m).converged);
    EXPECT_LT(wrapped_gap(joint_value(m, j1) * kDeg, sign > 0 ? 2.262481326 : -2.578389961), 1e-8);
    EXPECT_LT(wrapped_gap(joint_value(m, j2) * kDeg, sign * 1.874681438), 1e-8);
    kj_mechanism_destroy(m);
}

// 92 links, 18 of them welded by fixed joints; 73 moving joints plus 42 loop joints; 1 DOF.
TEST(Urdf, StrandbeestReadsEveryLoop) {
    const kj_mechanism_id m = import_urdf(model("Strandbeest.urdf"));
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.body_count, 92 - 18);
    EXPECT_EQ(v.joint_count, 73 + 42);
    EXPECT_EQ(v.loop_count, 42);
    EXPECT_EQ(v.mobility, 1);
    int32_t loop = -1;
    EXPECT_EQ(kj_mechanism_find_joint(m, "pair01_leg1_loop_f_g", &loop), KJ_OK);
    kj_mechanism_destroy(m);
}

// A <mimic> joint follows its leader (multiplier, offset in rad); a planar joint slides and turns in
// the plane normal to its axis.
TEST(Urdf, MimicJointsFollowTheirLeaderAndPlanarJointsMoveInTheirPlane) {
    const std::string text = R"(<robot name="r"><link name="base"/><link name="a"/><link name="b"/><link name="puck"/>
      <joint name="lead" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
      <joint name="follow" type="continuous"><parent link="base"/><child link="b"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
        <mimic joint="lead" multiplier="-2" offset="0.1"/></joint>
      <joint name="table" type="planar"><parent link="base"/><child link="puck"/><origin xyz="0 0.2 0"/><axis xyz="0 0 1"/></joint>
    </robot>)";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[512];
    ASSERT_EQ(kj_mechanism_import_urdf(text.data(), text.size(), &m, notes, sizeof notes), KJ_OK) << notes;
    int32_t count = 0;
    kj_mechanism_coupling_count(m, &count);
    EXPECT_EQ(count, 1);
    for (double angle : {0.0, 20.0, -100.0}) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, "lead"), angle));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_NEAR(joint_value(m, joint_named(m, "follow")), -2.0 * angle + 0.1 / kDeg, 1e-9) << angle;
    }
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(m, joint_named(m, "table"), 2, 35.0));  // the angle
    ASSERT_TRUE(solve(m).converged);
    const BodyPose puck = pose_of(m, body_named(m, "puck"));
    EXPECT_NEAR(planar_angle_deg(puck), 35.0, 1e-9);
    EXPECT_NEAR(puck.position.z(), 0.0, 1e-12);
    EXPECT_EQ(validate(m).mobility, 2 + 3 - 1);  // two turning joints coupled, the puck's three
    kj_mechanism_destroy(m);
    const auto error = [](const std::string& bad) {
        kj_mechanism_id none = KJ_NULL_MECHANISM;
        char buffer[512];
        EXPECT_EQ(kj_mechanism_import_urdf(bad.data(), bad.size(), &none, buffer, sizeof buffer), KJ_ERROR_PARSE) << bad;
        return std::string(buffer);
    };
    EXPECT_NE(error(R"(<robot><link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/>
                      <mimic joint="ghost"/></joint></robot>)")
                  .find("line 2: <mimic> no joint is named 'ghost'"),
              std::string::npos);
}

TEST(Urdf, BadFilesNameTheLine) {
    const auto error = [](const std::string& text) {
        kj_mechanism_id m = 55;
        char buffer[512];
        EXPECT_EQ(kj_mechanism_import_urdf(text.data(), text.size(), &m, buffer, sizeof buffer), KJ_ERROR_PARSE) << text;
        EXPECT_EQ(m, 55u);
        return std::string(buffer);
    };
    EXPECT_NE(error("<robot><link name='a'/>\n<joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>")
                  .find("line 2"),
              std::string::npos);
    EXPECT_NE(error("<robot><link name='a'/><link name='b'/>\n<joint type='screw'><parent link='a'/><child link='b'/></joint></robot>")
                  .find("screw"),
              std::string::npos);
    EXPECT_NE(error("<robot><link name='a'/>\n<loop_joint type='continuous'><link1 link='a'/><link2 link='zz'/></loop_joint></robot>")
                  .find("'zz'"),
              std::string::npos);
    EXPECT_NE(error("<mujoco/>").find("<robot>"), std::string::npos);
    EXPECT_NE(error("<robot><link name='a'>").find("malformed"), std::string::npos);
}

}  // namespace
}  // namespace kjtest
