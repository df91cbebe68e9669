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
