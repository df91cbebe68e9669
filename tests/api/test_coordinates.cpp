// A joint's scalar coordinates one by one: a cylindrical joint's turn and slide and a planar joint's
// x, y and angle, each driven, limited, read, made active for inverse mode and held by assembly,
// against closed forms (a sleeve on a shaft, a slider-crank whose slide is the cylinder's).
#include "support.hpp"

#include <cstring>
#include <string>
#include <vector>

using namespace kjtest;

namespace {

kj_coordinate_state coordinate_state(kj_mechanism_id m, int32_t joint, int32_t coordinate) {
    kj_coordinate_state s{};
    s.struct_size = sizeof s;
    EXPECT_EQ(kj_joint_get_coordinate_state(m, joint, coordinate, &s), KJ_OK) << kj_last_error_message();
    return s;
}

// A sleeve on a shaft along z through the origin: its point (30, 0, 0) turns and slides with it.
struct Sleeve {
    MechanismHandle m;
    int32_t body = -1, joint = -1;
    Sleeve() {
        body = add_body(m, "sleeve", Vec3::Zero());
        kj_joint_def def = joint_def(KJ_JOINT_CYLINDRICAL, KJ_WORLD, body, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ());
        def.name = "shaft";
        joint = add_joint(m, def);
    }
};

Vec3 sleeve_point(double angle_deg, double slide) {
    return Vec3(30.0 * std::cos(angle_deg * kDeg), 30.0 * std::sin(angle_deg * kDeg), slide);
}

// A crank of 20 mm about z at the origin and a rod of 60 mm from its pin to a slider on a cylindrical
// joint along x, assembled at crank 0 with the slider at x = 80: x(theta) = 20 cos theta +
// sqrt(60^2 - (20 sin theta)^2), and the slide is x - 80.
struct SliderCrank {
    MechanismHandle m;
    int32_t crank = -1, slider = -1, pin = -1, guide = -1;
    SliderCrank() {
        crank = add_body(m, "crank", Vec3::Zero());
        slider = add_body(m, "slider", Vec3(80, 0, 0));
        pin = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
        guide = add_joint(m, joint_def(KJ_JOINT_CYLINDRICAL, KJ_WORLD, slider, Vec3(80, 0, 0), Vec3::Zero(), Vec3::UnitX()));
        add_joint(m, joint_def(KJ_JOINT_DISTANCE, crank, slider, Vec3(20, 0, 0), Vec3::Zero(), Vec3::UnitZ()));
    }
    static double slide_at(double crank_deg) {
        const double t = crank_deg * kDeg;
        return 20.0 * std::cos(t) + std::sqrt(3600.0 - 400.0 * std::sin(t) * std::sin(t)) - 80.0;
    }
};

}  // namespace

TEST(Coordinates, ACylindricalJointsTurnAndSlideAreDrivenEachOnItsOwn) {
    Sleeve s;
    int32_t count = -1;
    KJ_ASSERT_OK(kj_joint_scalar_coordinate_count(s.m, s.joint, &count));
    EXPECT_EQ(count, 2);
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 0, 30.0));
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 1, 12.0));
    ASSERT_TRUE(solve(s.m).converged);
    EXPECT_LT((pose_of(s.m, s.body).world(Vec3(30, 0, 0)) - sleeve_point(30.0, 12.0)).norm(), 1e-9);
    const kj_validation_report v = validate(s.m);
    EXPECT_EQ(v.drive_count, 2);
    EXPECT_EQ(v.undriven_dof, 0);
    // The turn let go stays where it is while the slide moves on.
    KJ_ASSERT_OK(kj_joint_clear_coordinate_drive(s.m, s.joint, 0));
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 1, -8.0));
    ASSERT_TRUE(solve(s.m).converged);
    EXPECT_LT((pose_of(s.m, s.body).world(Vec3(30, 0, 0)) - sleeve_point(30.0, -8.0)).norm(), 1e-9);
    const kj_coordinate_state turn = coordinate_state(s.m, s.joint, 0), slide = coordinate_state(s.m, s.joint, 1);
    EXPECT_EQ(turn.is_angle, 1);
    EXPECT_EQ(turn.driven, 0);
    EXPECT_NEAR(turn.value, 30.0, 1e-9);
    EXPECT_EQ(slide.is_angle, 0);
    EXPECT_EQ(slide.driven, 1);
    EXPECT_EQ(slide.drive_request, -8.0);
    EXPECT_NEAR(slide.value, -8.0, 1e-9);
    double coordinates[6];
    KJ_ASSERT_OK(kj_joint_get_coordinates(s.m, s.joint, coordinates, 6, &count));
    EXPECT_EQ(coordinates[0], turn.value);
    EXPECT_EQ(coordinates[1], slide.value);
    // Angles stay continuous across turns: two and a half turns on.
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 0, 30.0 + 900.0));
    ASSERT_TRUE(solve(s.m).converged);
    EXPECT_NEAR(coordinate_state(s.m, s.joint, 0).value, 930.0, 1e-9);
    EXPECT_LT((pose_of(s.m, s.body).world(Vec3(30, 0, 0)) - sleeve_point(210.0, -8.0)).norm(), 1e-9);
}

// x and y slide along two perpendicular directions of the plane (x cross y along the normal), the
// angle turns about the normal: whatever way the plane lies.
TEST(Coordinates, APlanarJointsXYAndAngleMoveItsBodyInThePlane) {
    MechanismHandle m;
    const Vec3 start(10, 20, 30);
    const int32_t puck = add_body(m, "puck", start);
    const Vec3 normal = Vec3(0, 1, 1).normalized();
    const int32_t plane = add_joint(m, joint_def(KJ_JOINT_PLANAR, KJ_WORLD, puck, start, Vec3::Zero(), Vec3(0, 1, 1)));
    const auto displacement = [&](double x, double y, double angle) {
        EXPECT_EQ(kj_joint_set_coordinate_drive(m, plane, 0, x), KJ_OK) << kj_last_error_message();
        EXPECT_EQ(kj_joint_set_coordinate_drive(m, plane, 1, y), KJ_OK) << kj_last_error_message();
        EXPECT_EQ(kj_joint_set_coordinate_drive(m, plane, 2, angle), KJ_OK) << kj_last_error_message();
        EXPECT_TRUE(solve(m).converged);
        return pose_of(m, puck);
    };
    const Vec3 d1 = displacement(10, 0, 0).position - start;
    const Vec3 d2 = displacement(0, 10, 0).position - start;
    EXPECT_NEAR(d1.norm(), 10.0, 1e-9);
    EXPECT_NEAR(d2.norm(), 10.0, 1e-9);
    EXPECT_NEAR(d1.dot(d2), 0.0, 1e-9);
    EXPECT_NEAR(d1.dot(normal), 0.0, 1e-9);
    EXPECT_NEAR(d1.cross(d2).dot(normal), 100.0, 1e-9);
    const BodyPose p = displacement(7, -3, 40);
    EXPECT_LT((p.position - start - (0.7 * d1 - 0.3 * d2)).norm(), 1e-9);
    EXPECT_LT(p.rotation.angularDistance(Quat(Eigen::AngleAxisd(40.0 * kDeg, normal))), 1e-12);
    EXPECT_NEAR(coordinate_state(m, plane, 0).value, 7.0, 1e-9);
    EXPECT_NEAR(coordinate_state(m, plane, 1).value, -3.0, 1e-9);
    EXPECT_NEAR(coordinate_state(m, plane, 2).value, 40.0, 1e-9);
}

// The slide, passive, limited to -30 .. 0 mm: the crank turns it to the closed form, and past the
// limit (x = 50 at cos theta = -0.35) the slide is held there and the crank stops short, unreachable.
TEST(Coordinates, APassiveSlideIsHeldAtItsLimitAndTheCrankStopsWhereTheLimitIs) {
    SliderCrank sc;
    KJ_ASSERT_OK(kj_joint_set_coordinate_limits(sc.m, sc.guide, 1, 1, -30.0, 0.0));
    KJ_ASSERT_OK(kj_joint_set_drive(sc.m, sc.pin, 90.0));
    kj_solve_report r = solve(sc.m);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(coordinate_state(sc.m, sc.guide, 1).value, SliderCrank::slide_at(90.0), 1e-9);
    EXPECT_EQ(coordinate_state(sc.m, sc.guide, 1).limit_active, 0);
    KJ_ASSERT_OK(kj_joint_set_drive(sc.m, sc.pin, 180.0));
    r = solve(sc.m);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.termination, KJ_TERMINATION_UNREACHABLE);
    EXPECT_LT(r.structural_residual_mm, 1e-9);
    EXPECT_EQ(r.active_limit_count, 1);
    const kj_coordinate_state slide = coordinate_state(sc.m, sc.guide, 1);
    EXPECT_EQ(slide.limit_active, 1);
    EXPECT_NEAR(slide.value, -30.0, 1e-9);
    EXPECT_NEAR(joint_value(sc.m, sc.pin), std::acos(-0.35) / kDeg, 1e-6);
}

// Driving the slide turns the crank (the slide is the input, the crank the output), from crank 30
// so that the start is no dead point.
TEST(Coordinates, ADrivenSlideTurnsTheCrankToTheClosedForm) {
    SliderCrank sc;
    KJ_ASSERT_OK(kj_joint_set_drive(sc.m, sc.pin, 30.0));
    ASSERT_TRUE(solve(sc.m).converged);
    KJ_ASSERT_OK(kj_joint_clear_drive(sc.m, sc.pin));
    for (double crank : {45.0, 90.0, 150.0}) {
        KJ_ASSERT_OK(kj_joint_set_coordinate_drive(sc.m, sc.guide, 1, SliderCrank::slide_at(crank)));
        ASSERT_TRUE(solve(sc.m).converged) << crank;
        EXPECT_NEAR(joint_value(sc.m, sc.pin), crank, 1e-6) << crank;
    }
}

// Assembly holds a driven slide: from the pose assembled at crank 0 (slide 0), the loop closes with
// the slide at its drive and the crank where the closed form puts it (cos theta = 0).
TEST(Coordinates, AssemblyHoldsADrivenSlideAndClosesTheLoopAroundIt) {
    SliderCrank sc;
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(sc.m, sc.guide, 1, SliderCrank::slide_at(90.0)));
    kj_assembly_report report{};
    report.struct_size = sizeof report;
    KJ_ASSERT_OK(kj_mechanism_assemble(sc.m, &report));
    EXPECT_EQ(report.closed, 1);
    EXPECT_NEAR(coordinate_state(sc.m, sc.guide, 1).value, SliderCrank::slide_at(90.0), 1e-9);
    EXPECT_NEAR(std::abs(wrap_deg(joint_value(sc.m, sc.pin))), 90.0, 1e-6);
}

// Inverse mode moves both driven coordinates: the sleeve's point to a target at 50 deg and 20 mm.
TEST(Coordinates, InverseModeFindsATurnAndASlideOfOneJoint) {
    Sleeve s;
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 0, 0.0));
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 1, 0.0));
    int32_t joints[2] = {-1, -1}, coordinates[2] = {-1, -1}, count = 0;
    KJ_ASSERT_OK(kj_mechanism_get_active_joints(s.m, joints, 2, &count));
    ASSERT_EQ(count, 2);
    EXPECT_EQ(joints[0], s.joint);
    EXPECT_EQ(joints[1], s.joint);
    KJ_ASSERT_OK(kj_mechanism_get_active_coordinates(s.m, coordinates, 2, &count));
    EXPECT_EQ(coordinates[0], 0);
    EXPECT_EQ(coordinates[1], 1);
    EXPECT_EQ(kj_mechanism_get_active_coordinates(s.m, coordinates, 1, &count), KJ_ERROR_CAPACITY);
    double values[2] = {0, 0};
    int32_t reachable = 0;
    KJ_ASSERT_OK(kj_mechanism_solve_inverse(s.m, s.body, to_abi(Vec3(30, 0, 0)), to_abi(sleeve_point(50.0, 20.0)), values, 2, &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_NEAR(values[0], 50.0, 1e-7);
    EXPECT_NEAR(values[1], 20.0, 1e-7);
    KJ_ASSERT_OK(kj_mechanism_drive_to_position(s.m, s.body, to_abi(Vec3(30, 0, 0)), to_abi(sleeve_point(-120.0, 5.0)), &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_NEAR(coordinate_state(s.m, s.joint, 1).drive_request, 5.0, 1e-7);
    EXPECT_NEAR(wrap_deg(coordinate_state(s.m, s.joint, 0).drive_request + 120.0), 0.0, 1e-7);
    // Tracking a target along a helix, frame by frame (the motion predictor extrapolates both).
    for (int frame = 1; frame <= 12; ++frame) {
        const double angle = -120.0 + 10.0 * frame, slide = 5.0 + 1.5 * frame;
        KJ_ASSERT_OK(kj_mechanism_set_target(s.m, s.body, to_abi(Vec3(30, 0, 0)), to_abi(sleeve_point(angle, slide))));
        const kj_solve_report r = solve(s.m);
        ASSERT_TRUE(r.reachable) << frame;
        EXPECT_NEAR(coordinate_state(s.m, s.joint, 1).value, slide, 1e-7) << frame;
        EXPECT_NEAR(coordinate_state(s.m, s.joint, 0).value, angle, 1e-7) << frame;  // continuous from -120
    }
}

TEST(Coordinates, OneCoordinateCallsRefuseAJointWithSeveralAndNameItsCoordinates) {
    Sleeve s;
    const auto refused = [&](kj_status status, kj_status expected, const char* part) {
        EXPECT_EQ(status, expected) << part;
        EXPECT_NE(std::string(kj_last_error_message()).find(part), std::string::npos) << kj_last_error_message();
    };
    refused(kj_joint_set_drive(s.m, s.joint, 1.0), KJ_ERROR_INVALID_STATE, "0 (angle) and 1 (slide); give the coordinate");
    refused(kj_joint_clear_drive(s.m, s.joint), KJ_ERROR_INVALID_STATE, "kj_joint_clear_coordinate_drive");
    refused(kj_joint_set_limits(s.m, s.joint, 1, 0.0, 1.0), KJ_ERROR_INVALID_STATE, "kj_joint_set_coordinate_limits");
    const int32_t joints[1] = {s.joint};
    const double values[1] = {1.0};
    refused(kj_mechanism_set_drive_values(s.m, joints, values, 1), KJ_ERROR_INVALID_STATE, "entry 0");
    kj_joint_def def = joint_def(KJ_JOINT_PLANAR, KJ_WORLD, s.body, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ());
    def.use_limits = 1;
    def.upper_limit = 1.0;
    refused(kj_mechanism_add_joint(s.m, &def, nullptr), KJ_ERROR_INVALID_ARGUMENT, "per coordinate");
    EXPECT_EQ(coordinate_state(s.m, s.joint, 0).driven, 0);
    EXPECT_EQ(coordinate_state(s.m, s.joint, 1).driven, 0);
}

// Reading is never ambiguous: a joint's primary value (a cylindrical joint's angle, a planar one's
// rotation) is what the bulk read gives for it and what its value coordinate says.
TEST(Coordinates, TheValueOfAJointWithSeveralCoordinatesIsItsPrimaryOneEverywhere) {
    Sleeve s;
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 0, 30.0));
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 1, 12.0));
    kj_joint_def def = joint_def(KJ_JOINT_PLANAR, KJ_WORLD, s.body, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ());
    int32_t planar = -1;
    KJ_ASSERT_OK(kj_mechanism_add_joint(s.m, &def, &planar));
    KJ_ASSERT_OK(kj_joint_clear_coordinate_drive(s.m, s.joint, 0));
    KJ_ASSERT_OK(kj_joint_clear_coordinate_drive(s.m, s.joint, 1));
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, planar, 2, 25.0));
    ASSERT_TRUE(solve(s.m).converged);
    std::vector<double> values(4, 0.0);
    int32_t count = 0;
    KJ_ASSERT_OK(kj_mechanism_get_joint_values(s.m, values.data(), 4, &count));
    for (const auto& [joint, coordinate] : {std::pair{s.joint, 0}, std::pair{planar, 2}}) {
        double value = 0.0;
        KJ_ASSERT_OK(kj_joint_get_value(s.m, joint, &value));
        EXPECT_EQ(value, values[joint]) << "joint " << joint;
        EXPECT_NEAR(value, coordinate_state(s.m, joint, coordinate).value, 1e-12) << "joint " << joint;
    }
    double angle = 0.0;
    KJ_ASSERT_OK(kj_joint_get_value(s.m, planar, &angle));
    EXPECT_NEAR(angle, 25.0, 1e-9);
}

TEST(Coordinates, BadCoordinateCallsAreRefusedAndChangeNothing) {
    Sleeve s;
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, s.joint, 1, 4.0));
    KJ_ASSERT_OK(kj_joint_set_coordinate_limits(s.m, s.joint, 1, 1, -10.0, 10.0));
    const int32_t ball = add_joint(
        s.m, joint_def(KJ_JOINT_SPHERICAL, KJ_WORLD, add_body(s.m, "ball", Vec3(0, 50, 0)), Vec3(0, 50, 0), Vec3::Zero(), Vec3::UnitZ()));
    const int32_t pin = add_joint(
        s.m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, add_body(s.m, "wheel", Vec3(0, -50, 0)), Vec3(0, -50, 0), Vec3::Zero(), Vec3::UnitZ()));
    const kj_coordinate_state before = coordinate_state(s.m, s.joint, 1);
    const auto refused = [&](kj_status status, kj_status expected, const char* part) {
        EXPECT_EQ(status, expected) << part;
        EXPECT_NE(std::string(kj_last_error_message()).find(part), std::string::npos) << kj_last_error_message();
        const kj_coordinate_state after = coordinate_state(s.m, s.joint, 1);
        EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0) << part;
    };
    refused(kj_joint_set_coordinate_drive(s.m, s.joint, 2, 1.0), KJ_ERROR_OUT_OF_RANGE, "coordinate = 2 is not one of");
    refused(kj_joint_set_coordinate_drive(s.m, s.joint, -1, 1.0), KJ_ERROR_OUT_OF_RANGE, "0 (angle) and 1 (slide)");
    refused(kj_joint_set_coordinate_drive(s.m, pin, 1, 1.0), KJ_ERROR_OUT_OF_RANGE, "0 (angle)");
    refused(kj_joint_set_coordinate_drive(s.m, ball, 0, 1.0), KJ_ERROR_INVALID_STATE, "spherical");
    refused(kj_joint_set_coordinate_drive(s.m, 99, 0, 1.0), KJ_ERROR_OUT_OF_RANGE, "joint = 99");
    refused(kj_joint_set_coordinate_drive(s.m, s.joint, 1, NAN), KJ_ERROR_INVALID_ARGUMENT, "drive value");
    refused(kj_joint_set_coordinate_drive(s.m, s.joint, 1, INFINITY), KJ_ERROR_INVALID_ARGUMENT, "drive value");
    refused(kj_joint_set_coordinate_limits(s.m, s.joint, 1, 1, 5.0, -5.0), KJ_ERROR_INVALID_ARGUMENT, "lower");
    refused(kj_joint_set_coordinate_limits(s.m, s.joint, 1, 1, NAN, 5.0), KJ_ERROR_INVALID_ARGUMENT, "");
    refused(kj_joint_clear_coordinate_drive(s.m, s.joint, 3), KJ_ERROR_OUT_OF_RANGE, "coordinate = 3");
    refused(kj_joint_get_coordinate_state(s.m, s.joint, 1, nullptr), KJ_ERROR_NULL_POINTER, "out_state");
    refused(kj_joint_scalar_coordinate_count(s.m, s.joint, nullptr), KJ_ERROR_NULL_POINTER, "out_count");
    refused(kj_joint_set_coordinate_drive(KJ_NULL_MECHANISM, s.joint, 1, 1.0), KJ_ERROR_INVALID_HANDLE, "");
    const char* name = nullptr;
    KJ_ASSERT_OK(kj_joint_coordinate_name(KJ_JOINT_PLANAR, 1, &name));
    EXPECT_STREQ(name, "y");
    KJ_ASSERT_OK(kj_joint_coordinate_name(KJ_JOINT_CYLINDRICAL, 1, &name));
    EXPECT_STREQ(name, "slide");
    refused(kj_joint_coordinate_name(KJ_JOINT_REVOLUTE, 1, &name), KJ_ERROR_OUT_OF_RANGE, "a revolute joint has 1 coordinate");
    refused(kj_joint_coordinate_name(KJ_JOINT_DISTANCE + 1, 0, &name), KJ_ERROR_INVALID_ARGUMENT, "not a known joint type");
    refused(kj_joint_coordinate_name(KJ_JOINT_PLANAR, 0, nullptr), KJ_ERROR_NULL_POINTER, "out_name");
    int32_t count = -1;
    KJ_ASSERT_OK(kj_joint_scalar_coordinate_count(s.m, ball, &count));
    EXPECT_EQ(count, 0);
    // On a joint of one coordinate, coordinate 0 is the joint's value: the same as the joint calls.
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(s.m, pin, 0, 25.0));
    kj_joint_state state{};
    KJ_ASSERT_OK(kj_joint_get_state(s.m, pin, &state));
    EXPECT_EQ(state.driven, 1);
    EXPECT_EQ(state.drive_request, 25.0);
    KJ_ASSERT_OK(kj_joint_set_limits(s.m, pin, 1, -10.0, 10.0));
    EXPECT_EQ(coordinate_state(s.m, pin, 0).use_limits, 1);
    EXPECT_EQ(coordinate_state(s.m, pin, 0).upper_limit, 10.0);
}

TEST(Coordinates, JsonGivesAJointWithSeveralCoordinatesItsDrivesAndLimitsByName) {
    const std::string text = R"({"bodies": [{"name": "sleeve"}],
      "joints": [{"name": "shaft", "type": "cylindrical", "body_a": null, "body_b": "sleeve", "axis_a": [0, 0, 1],
                  "drive": {"angle": 30, "slide": 12}, "limits": {"slide": [-5, 20]}}]})";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char error[512] = "";
    ASSERT_EQ(kj_mechanism_load_json(text.data(), text.size(), &m, error, sizeof error), KJ_OK) << error;
    const auto check = [](kj_mechanism_id mechanism) {
        const kj_coordinate_state turn = coordinate_state(mechanism, 0, 0), slide = coordinate_state(mechanism, 0, 1);
        EXPECT_EQ(turn.driven, 1);
        EXPECT_EQ(turn.drive_request, 30.0);
        EXPECT_EQ(turn.use_limits, 0);
        EXPECT_EQ(slide.driven, 1);
        EXPECT_EQ(slide.drive_request, 12.0);
        EXPECT_EQ(slide.use_limits, 1);
        EXPECT_EQ(slide.lower_limit, -5.0);
        EXPECT_EQ(slide.upper_limit, 20.0);
    };
    check(m);
    size_t needed = 0;
    kj_mechanism_save_json(m, nullptr, 0, &needed);
    std::string saved(needed, '\0');
    KJ_ASSERT_OK(kj_mechanism_save_json(m, saved.data(), saved.size(), &needed));
    kj_mechanism_destroy(m);
    m = KJ_NULL_MECHANISM;
    ASSERT_EQ(kj_mechanism_load_json(saved.c_str(), std::strlen(saved.c_str()), &m, error, sizeof error), KJ_OK) << error << saved;
    check(m);
    kj_mechanism_destroy(m);
    const auto load_error = [](const std::string& joint) {
        const std::string bad =
            R"({"bodies": [{"name": "sleeve"}], "joints": [{"type": "cylindrical", "body_b": "sleeve", )" + joint + "}]}";
        kj_mechanism_id none = KJ_NULL_MECHANISM;
        char message[512] = "";
        EXPECT_EQ(kj_mechanism_load_json(bad.data(), bad.size(), &none, message, sizeof message), KJ_ERROR_PARSE) << joint;
        EXPECT_EQ(none, KJ_NULL_MECHANISM);
        return std::string(message);
    };
    EXPECT_NE(load_error(R"("drive": {"spin": 3})").find("no coordinate 'spin' (angle, slide)"), std::string::npos);
    EXPECT_NE(load_error(R"("drive": 3)").find("an object keyed by coordinate name"), std::string::npos);
    EXPECT_NE(load_error(R"("limits": {"slide": [4, -4]})").find("/joints/0/limits/slide"), std::string::npos);
}

// A coupling may take any scalar coordinate: a pinion (revolute, driven) moves a rack that is a
// cylindrical joint's slide by 12 mm per turn, and that joint's own turn follows its slide as a
// screw of 4 mm per turn would (a coupling of two coordinates of one joint).
TEST(Coordinates, ACouplingTiesACylindricalJointsSlideToAPinionAndItsTurnToItsSlide) {
    MechanismHandle m;
    const int32_t pinion = add_body(m, "pinion", Vec3::Zero());
    const int32_t rod = add_body(m, "rod", Vec3(0, 50, 0));
    const int32_t spin = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, pinion, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
    const int32_t guide = add_joint(m, joint_def(KJ_JOINT_CYLINDRICAL, KJ_WORLD, rod, Vec3(0, 50, 0), Vec3::Zero(), Vec3::UnitX()));
    kj_coupling_def rack;
    kj_coupling_def_init(&rack, sizeof rack);
    EXPECT_EQ(rack.coordinate_a, -1);
    EXPECT_EQ(rack.coordinate_b, -1);
    rack.type = KJ_COUPLING_RACK_AND_PINION;
    rack.joint_a = spin;
    rack.joint_b = guide;
    rack.coordinate_b = 1;  // the slide
    rack.ratio = 12.0;
    KJ_ASSERT_OK(kj_mechanism_add_coupling(m, &rack, nullptr));
    kj_coupling_def thread;
    kj_coupling_def_init(&thread, sizeof thread);
    thread.joint_a = guide;
    thread.joint_b = guide;
    thread.coordinate_a = 1;  // the slide, mm
    thread.coordinate_b = 0;  // the turn, deg: 90 deg per mm
    thread.ratio = 90.0;
    KJ_ASSERT_OK(kj_mechanism_add_coupling(m, &thread, nullptr));
    EXPECT_EQ(validate(m).mobility, 1);
    for (double turn : {90.0, 400.0, -30.0}) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, spin, turn));
        ASSERT_TRUE(solve(m).converged) << turn;
        const double slide = 12.0 * turn / 360.0;
        EXPECT_NEAR(coordinate_state(m, guide, 1).value, slide, 1e-9) << turn;
        EXPECT_NEAR(coordinate_state(m, guide, 0).value, 90.0 * slide, 1e-9) << turn;
        EXPECT_NEAR(pose_of(m, rod).position.x(), slide, 1e-9);
    }
    kj_coupling_def back;
    kj_coupling_def_init(&back, sizeof back);
    KJ_ASSERT_OK(kj_mechanism_get_coupling_def(m, 1, &back));
    EXPECT_EQ(back.coordinate_a, 1);
    EXPECT_EQ(back.coordinate_b, 0);
    // Refused: a coordinate to itself, one the joint does not have, a gear onto a slide.
    thread.coordinate_b = 1;
    EXPECT_EQ(kj_mechanism_add_coupling(m, &thread, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("two coordinates of one"), std::string::npos) << kj_last_error_message();
    thread.coordinate_b = 2;
    EXPECT_EQ(kj_mechanism_add_coupling(m, &thread, nullptr), KJ_ERROR_OUT_OF_RANGE);
    thread.coordinate_b = -2;
    EXPECT_EQ(kj_mechanism_add_coupling(m, &thread, nullptr), KJ_ERROR_OUT_OF_RANGE);
    kj_coupling_def gear = rack;
    gear.type = KJ_COUPLING_GEAR;
    EXPECT_EQ(kj_mechanism_add_coupling(m, &gear, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("slides"), std::string::npos) << kj_last_error_message();
    int32_t count = 0;
    KJ_ASSERT_OK(kj_mechanism_coupling_count(m, &count));
    EXPECT_EQ(count, 2);
    // JSON carries the coordinates by name.
    size_t needed = 0;
    kj_mechanism_save_json(m, nullptr, 0, &needed);
    std::string saved(needed, '\0');
    KJ_ASSERT_OK(kj_mechanism_save_json(m, saved.data(), saved.size(), &needed));
    EXPECT_NE(saved.find("\"coordinate_b\": \"slide\""), std::string::npos) << saved;
    kj_mechanism_id copy = KJ_NULL_MECHANISM;
    char error[256] = "";
    ASSERT_EQ(kj_mechanism_load_json(saved.c_str(), std::strlen(saved.c_str()), &copy, error, sizeof error), KJ_OK) << error;
    KJ_ASSERT_OK(kj_mechanism_get_coupling_def(copy, 1, &back));
    EXPECT_EQ(back.coordinate_a, 1);
    EXPECT_EQ(back.coordinate_b, 0);
    EXPECT_EQ(back.ratio, 90.0);
    kj_mechanism_destroy(copy);
}
