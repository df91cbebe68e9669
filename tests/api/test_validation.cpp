// Validation warnings for the structural faults a user can build.
#include "support.hpp"

#include <string>

using namespace kjtest;

namespace {

int32_t add_joint(kj_mechanism_id m, int32_t type, int32_t a, int32_t b, Vec3 anchor_a, Vec3 anchor_b, Vec3 axis_a = Vec3::UnitZ(),
                  Vec3 axis_b = Vec3::Zero()) {
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = type;
    def.body_a = a;
    def.body_b = b;
    def.anchor_a = {anchor_a.x(), anchor_a.y(), anchor_a.z()};
    def.anchor_b = {anchor_b.x(), anchor_b.y(), anchor_b.z()};
    def.axis_a = {axis_a.x(), axis_a.y(), axis_a.z()};
    def.axis_b = {axis_b.x(), axis_b.y(), axis_b.z()};
    int32_t joint = -1;
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, &joint), KJ_OK) << kj_last_error_message();
    return joint;
}

// A message longer than kj_message's text (a joint named with 300 bytes of UTF-8) is cut at a
// character boundary and marked "...", and kj_mechanism_get_message_text gives the whole sentence.
TEST(Validation, ALongMessageIsCutAtACharacterAndMarkedAndReadsWholeByItsOwnCall) {
    MechanismHandle m;
    const int32_t body = add_body(m, "arm", Vec3::Zero());
    std::string name;
    while (name.size() < 300) name += "\xC3\xA9";  // e acute, two bytes each
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = KJ_JOINT_REVOLUTE;
    def.body_a = KJ_WORLD;
    def.body_b = body;
    def.name = name.c_str();
    def.use_limits = 1;
    def.lower_limit = 10.0;
    def.upper_limit = 20.0;
    int32_t joint = -1;
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, &def, &joint));
    const kj_validation_report r = validate(m);
    int32_t index = -1;
    for (int32_t i = 0; i < r.message_count; ++i) {
        kj_message msg{};
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        if (msg.code == KJ_MESSAGE_OUTSIDE_LIMITS) index = i;
    }
    ASSERT_GE(index, 0);
    kj_message msg{};
    KJ_ASSERT_OK(kj_mechanism_get_message(m, index, &msg));
    const std::string cut = msg.text;
    ASSERT_LT(cut.size(), sizeof msg.text);
    EXPECT_EQ(cut.substr(cut.size() - 3), "...");
    const std::string kept = cut.substr(0, cut.size() - 3);
    EXPECT_EQ((kept.size() - std::string("joint '").size()) % 2, 0u) << "cut inside a two-byte character";
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_get_message_text(m, index, nullptr, 0, &needed), KJ_ERROR_CAPACITY);
    std::string whole(needed, '\0');
    KJ_ASSERT_OK(kj_mechanism_get_message_text(m, index, whole.data(), whole.size(), &needed));
    whole.resize(needed - 1);
    EXPECT_EQ(whole.rfind("joint '" + name + "' is at 0 deg", 0), 0u);
    EXPECT_EQ(whole.substr(0, kept.size()), kept);
    EXPECT_GT(whole.size(), sizeof msg.text);
    EXPECT_EQ(kj_mechanism_get_message_text(m, r.message_count, whole.data(), whole.size(), &needed), KJ_ERROR_OUT_OF_RANGE);
}

// A wide Jacobian (fewer rows than 6 per body) past the dense rank's size: 260 pendulums, each on a
// revolute joint to the world, the last on two coaxial ones 30 mm apart. Each swings (mobility 260)
// and the second joint's five rows depend on the first's.
TEST(Validation, RedundantRowsOfAWideLargeMechanismAreCounted) {
    MechanismHandle m;
    constexpr int kPendulums = 260;  // 1560 columns: the sparse rank's side of 1500
    for (int k = 0; k < kPendulums; ++k) {
        const Vec3 pivot(100.0 * k, 0, 0);
        const int32_t body = add_body(m, nullptr, pivot + Vec3(0, -50, 0));
        add_joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, body, pivot, Vec3(0, 50, 0));
        if (k == kPendulums - 1) add_joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, body, pivot + Vec3(0, 0, 30), Vec3(0, 50, 30));
    }
    const kj_validation_report r = validate(m);
    EXPECT_EQ(r.moving_body_count, kPendulums);
    EXPECT_EQ(r.mobility, kPendulums);
    EXPECT_EQ(r.redundant_constraints, 5);
    EXPECT_EQ(r.grubler_dof, kPendulums - 5);
}

// Revolute crank, a rod between two spherical joints, a prismatic slider: the rod's spin is idle.
TEST(Validation, RodBetweenTwoSphericalJointsIsFlaggedAsIdleSpin) {
    MechanismHandle m;
    const int32_t crank = add_body(m, "crank", Vec3::Zero());
    const Vec3 tip(50, 0, 0), pin(50, 150, 40);
    const int32_t rod = add_body(m, "rod", tip);
    const int32_t slider = add_body(m, "slider", pin);
    const int32_t motor = add_joint(m, KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ());
    add_joint(m, KJ_JOINT_SPHERICAL, crank, rod, tip, Vec3::Zero());
    add_joint(m, KJ_JOINT_SPHERICAL, rod, slider, pin - tip, Vec3::Zero());
    add_joint(m, KJ_JOINT_PRISMATIC, KJ_WORLD, slider, pin, Vec3::Zero(), Vec3::UnitY());
    KJ_ASSERT_OK(kj_joint_set_drive(m, motor, 0.0));
    const kj_validation_report r = validate(m);
    EXPECT_EQ(r.mobility, 2);  // the crank's turn and the rod's idle spin
    EXPECT_EQ(r.undriven_dof, 1);
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_IDLE_SPIN, rod));
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_IDLE_SPIN, crank));
    // The idle spin does not stop the solver: the slider follows the crank.
    KJ_ASSERT_OK(kj_joint_set_drive(m, motor, 20.0));
    const kj_solve_report s = solve(m);
    EXPECT_TRUE(s.converged);
    const Vec3 tip_now = Eigen::AngleAxisd(20 * kDeg, Vec3::UnitZ()) * tip;
    EXPECT_NEAR((pose_of(m, slider).position - tip_now).norm(), (pin - tip).norm(), 1e-6);
}

TEST(Validation, UniversalWithSkewedAxesIsFlagged) {
    MechanismHandle m;
    const int32_t link = add_body(m, "link", Vec3::Zero());
    add_joint(m, KJ_JOINT_UNIVERSAL, KJ_WORLD, link, Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), Vec3(1, 1, 0));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_UNIVERSAL_NOT_PERPENDICULAR));
    MechanismHandle good;
    const int32_t link2 = add_body(good, "link", Vec3::Zero());
    add_joint(good, KJ_JOINT_UNIVERSAL, KJ_WORLD, link2, Vec3::Zero(), Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY());
    EXPECT_FALSE(has_message(good, KJ_MESSAGE_UNIVERSAL_NOT_PERPENDICULAR));
}

TEST(Validation, BodyNoJointReachesIsFlagged) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_UNCONNECTED_BODY));
    const int32_t loose = add_body(m, "loose", Vec3(0, 0, 100));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_UNCONNECTED_BODY, loose));
    EXPECT_TRUE(solve(m).converged);  // the rest still solves
}

TEST(Validation, TwoIndependentStaticBasesAreFlagged) {
    MechanismHandle m;
    const int32_t base = add_body(m, "base", Vec3::Zero(), 1);
    const int32_t other = add_body(m, "other_base", Vec3(500, 0, 0), 1);
    const int32_t link = add_body(m, "link", Vec3(250, 0, 0));
    add_joint(m, KJ_JOINT_REVOLUTE, base, link, Vec3::Zero(), Vec3(-250, 0, 0));
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_MULTIPLE_STATIC_BASES));
    add_joint(m, KJ_JOINT_SPHERICAL, other, link, Vec3::Zero(), Vec3(250, 0, 0));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_MULTIPLE_STATIC_BASES));
    // A configuration error: validation says it failed, with the report written and the error counted.
    kj_validation_report r{};
    r.struct_size = sizeof r;
    EXPECT_EQ(kj_mechanism_validate(m, &r), KJ_ERROR_VALIDATION);
    EXPECT_EQ(r.error_count, 1);
    EXPECT_NE(std::string(kj_last_error_message()).find("static bases"), std::string::npos) << kj_last_error_message();
    kj_message msg{};
    msg.struct_size = sizeof msg;
    bool error = false;
    for (int32_t i = 0; i < r.message_count; ++i) {
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        error = error || (msg.code == KJ_MESSAGE_MULTIPLE_STATIC_BASES && msg.severity == KJ_SEVERITY_ERROR);
    }
    EXPECT_TRUE(error);
    EXPECT_STREQ(kj_status_string(KJ_ERROR_VALIDATION), "validation failed");
}

TEST(Validation, GroupDetachedFromGroundIsFlagged) {
    MechanismHandle m;
    const int32_t a = add_body(m, "a", Vec3::Zero());
    const int32_t b = add_body(m, "b", Vec3(100, 0, 0));
    add_joint(m, KJ_JOINT_REVOLUTE, a, b, Vec3(50, 0, 0), Vec3(-50, 0, 0));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_FLOATING_GROUP, a));
}

TEST(Validation, PoseOffTheJointsIsFlaggedAndSolved) {
    MechanismHandle m;
    kjref_fourbar fb{};
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &fb));
    kj_pose moved{};
    moved.position = {5, 3, 0};
    moved.rotation.w = 1;
    KJ_ASSERT_OK(kj_body_set_pose(m, fb.coupler, &moved));
    EXPECT_TRUE(has_message(m, KJ_MESSAGE_NOT_ASSEMBLED));
    EXPECT_TRUE(solve(m).converged);
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_NOT_ASSEMBLED));
}

}  // namespace

// KJ_MESSAGE_JOINT_TO_ITSELF and KJ_MESSAGE_DEGENERATE_GEOMETRY are never given: such joints are
// refused when added, so no mechanism can hold one.
TEST(Validation, JointsNoMechanismMayHoldAreRefusedWhenAdded) {
    MechanismHandle m;
    const int32_t b = add_body(m, "lonely", Vec3(0, 0, 0));
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.body_a = b;
    def.body_b = b;
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("two different bodies"), std::string::npos) << kj_last_error_message();
    def.body_a = KJ_WORLD;
    def.axis_a = kj_vec3{0, 0, 0};
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("zero vector"), std::string::npos) << kj_last_error_message();
    def.axis_a = kj_vec3{0, 0, 1};
    def.anchor_a = kj_vec3{NAN, 0, 0};
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    int32_t joints = -1;
    KJ_ASSERT_OK(kj_mechanism_joint_count(m, &joints));
    EXPECT_EQ(joints, 0);
}

// A pose that puts a limited joint outside its range is reported, with the value and the limits as
// the caller gave them; inside the range it is not.
TEST(Validation, AJointOutsideItsLimitsAtThePoseIsReported) {
    MechanismHandle m;
    const int32_t crank = add_body(m, "crank", Vec3(0, 0, 0));
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.name = "pivot";
    def.body_b = crank;
    def.value_at_assembly = 90.0;  // the assembled pose stands for 90 deg
    def.use_limits = 1;
    def.lower_limit = -30.0;
    def.upper_limit = 45.0;
    int32_t pivot = -1;
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, &def, &pivot));
    const kj_validation_report r = validate(m);
    bool found = false;
    for (int32_t i = 0; i < r.message_count; ++i) {
        kj_message msg{};
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        if (msg.code != KJ_MESSAGE_OUTSIDE_LIMITS) continue;
        found = true;
        EXPECT_EQ(msg.joint, pivot);
        EXPECT_EQ(msg.severity, KJ_SEVERITY_WARNING);
        EXPECT_STREQ(msg.text,
                     "joint 'pivot' is at 90 deg at the current pose, outside its limits -30 .. 45 deg; a solve pulls it to "
                     "the nearer limit, where its loops may not close");
    }
    EXPECT_TRUE(found);
    // Driven to the middle of its range and solved, it is inside and the warning is gone.
    KJ_ASSERT_OK(kj_joint_set_drive(m, pivot, 10.0));
    EXPECT_TRUE(solve(m).converged);
    EXPECT_FALSE(has_message(m, KJ_MESSAGE_OUTSIDE_LIMITS));
    EXPECT_NEAR(joint_value(m, pivot), 10.0, 1e-9);
}
