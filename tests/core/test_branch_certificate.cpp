// Whatever the motion predictor proposes, a forward step keeps the branch its last closed pose is
// on: a history doctored so that the extrapolation lands exactly on the slider crank's other branch
// (the slider on the far side of the crank) must still end on this one.
#include "model/joint_values.hpp"
#include "slider_crank.hpp"
#include "solve/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kj {
namespace {

constexpr double kCrank = 50.0, kRod = 150.0;

double slider_x(double crank_deg, double side) {
    const double a = crank_deg / kDegPerRad;
    return kCrank * std::cos(a) + side * std::sqrt(kRod * kRod - std::pow(kCrank * std::sin(a), 2));
}

Quat about_z(double rad) { return Quat(Eigen::AngleAxisd(rad, Vec3::UnitZ())); }

// Every body's pose with the slider on `side` (+1 the assembled branch, -1 the other one).
std::vector<Pose> branch_poses(const SliderCrank& s, double crank_deg, double side) {
    const double a = crank_deg / kDegPerRad;
    const Vec3 pin(kCrank * std::cos(a), kCrank * std::sin(a), 0.0);
    const Vec3 slider(slider_x(crank_deg, side), 0.0, 0.0);
    const Vec3 rod_local(std::sqrt(kRod * kRod - kCrank * kCrank), -kCrank, 0.0);  // pin to slider, at assembly
    const Vec3 rod_world = slider - pin;
    std::vector<Pose> poses = s.m.state().poses();
    poses[s.crank] = Pose{Vec3::Zero(), about_z(a - std::numbers::pi / 2)};
    poses[s.crank + 1] = Pose{pin, about_z(std::atan2(rod_world.y(), rod_world.x()) - std::atan2(rod_local.y(), rod_local.x()))};
    poses[s.crank + 2] = Pose{slider, Quat::Identity()};
    return poses;
}

// A linear extrapolation to 102 deg through the newest entry and a doctored older one, chosen so
// that it gives the other branch's pose at 102 deg: 2 * (98 deg) - older = other(102). (A tracked
// solve measures the motion in its target points, on a circle here: its extrapolation lands within
// a fraction of a millimetre of that pose.)
void point_history_at_the_other_branch(SliderCrank& s) {
    const std::vector<Pose> other = branch_poses(s, 102.0, -1.0);
    MotionHistory& h = s.m.mutable_state().mutable_history();
    ASSERT_GE(h.count, 2);
    h.count = 2;
    MotionHistory::Closed& older = h.closed[(h.newest + MotionHistory::kDepth - 1) % MotionHistory::kDepth];
    for (size_t b = 0; b < other.size(); ++b) {
        const Pose& now = s.m.state().poses()[b];
        const Quat& far = other[b].rotation;
        const double side = now.rotation.coeffs().dot(far.coeffs()) < 0.0 ? -1.0 : 1.0;
        older.poses[b].position = 2.0 * now.position - other[b].position;
        older.poses[b].rotation.coeffs() = 2.0 * now.rotation.coeffs() - side * far.coeffs();
    }
}

Target crank_pin_at(const SliderCrank& s, double crank_deg) {
    Target t;
    t.body = s.crank;
    t.local_point = Vec3(0, kCrank, 0);
    t.world_point = Vec3(kCrank * std::cos(crank_deg / kDegPerRad), kCrank * std::sin(crank_deg / kDegPerRad), 0.0);
    return t;
}

TEST(BranchCertificate, APredictionOnTheOtherBranchIsNotAccepted) {
    SliderCrank s;
    for (double drive : {94.0, 98.0}) {
        s.m.set_drive(s.crank_pivot, drive);
        ASSERT_TRUE(solve(s.m.model(), s.m.mutable_state(), s.workspaces).converged);
        ASSERT_NEAR(s.m.state().poses()[s.crank + 2].position.x(), slider_x(drive, 1.0), 1e-9);
    }
    // The model of the test: our own closed form gives this branch's poses.
    const std::vector<Pose> here = branch_poses(s, 98.0, 1.0);
    for (size_t b = 0; b < here.size(); ++b) ASSERT_LT((here[b].position - s.m.state().poses()[b].position).norm(), 1e-9) << "body " << b;
    ASSERT_LT(here[s.crank + 1].rotation.angularDistance(s.m.state().poses()[s.crank + 1].rotation), 1e-9);

    point_history_at_the_other_branch(s);
    s.m.set_drive(s.crank_pivot, 102.0);
    const SolveReport& report = solve(s.m.model(), s.m.mutable_state(), s.workspaces);
    ASSERT_TRUE(report.converged);
    EXPECT_NEAR(s.m.state().poses()[s.crank + 2].position.x(), slider_x(102.0, 1.0), 1e-9)
        << "the step followed the prediction onto the other branch (slider at " << slider_x(102.0, -1.0) << ")";
}

// The same for tracking: the crank pin follows a target, and the inverse starts from the prediction.
TEST(BranchCertificate, ATrackedStepFromAPredictionOnTheOtherBranchKeepsItsBranch) {
    SliderCrank s;
    s.m.set_drive(s.crank_pivot, 90.0);  // the active joint the target moves
    for (double crank : {94.0, 98.0}) {
        s.m.set_target(crank_pin_at(s, crank));
        const SolveReport& report = solve(s.m.model(), s.m.mutable_state(), s.workspaces);
        ASSERT_TRUE(report.converged && report.reachable);
        ASSERT_NEAR(s.m.state().poses()[s.crank + 2].position.x(), slider_x(crank, 1.0), 1e-8);
    }
    ASSERT_TRUE(s.m.state().history().tracking);
    point_history_at_the_other_branch(s);
    s.m.set_target(crank_pin_at(s, 102.0));
    const SolveReport& report = solve(s.m.model(), s.m.mutable_state(), s.workspaces);
    ASSERT_TRUE(report.converged && report.reachable);
    EXPECT_NEAR(joint_value(s.m.model(), s.m.state(), s.crank_pivot) * kDegPerRad, 102.0, 1e-8);
    EXPECT_NEAR(s.m.state().poses()[s.crank + 2].position.x(), slider_x(102.0, 1.0), 1e-8)
        << "the tracked step followed the prediction onto the other branch (slider at " << slider_x(102.0, -1.0) << ")";
}

}  // namespace
}  // namespace kj
