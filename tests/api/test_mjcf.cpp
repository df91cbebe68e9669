// MJCF import on real third-party models (tests/models): the xArm hand's parallelograms, the
// Robotiq 2F-85's five-bars against the model's own closed-loop numbers, Cassie's idle rods, and
// bad files.
#include "models.hpp"

#include <string>

namespace kjtest {
namespace {

kj_mechanism_id import(const std::string& text, std::string* notes = nullptr) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char buffer[4096];
    EXPECT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), nullptr, &m, buffer, sizeof buffer), KJ_OK) << buffer;
    if (notes) *notes = buffer;
    return m;
}

// Both parallelograms: with the right driver at theta, the <equality><joint> coupling turns the left
// one with it; finger and inner knuckle follow at theta, the finger never turns, and its origin
// moves on the closed-form circle (README of the model).
TEST(Mjcf, XarmHandParallelogramsFollowTheDriver) {
    std::string notes;
    const kj_mechanism_id m = import(read_model("mujoco_menagerie/ufactory_xarm7_hand/hand.xml"), &notes);
    EXPECT_EQ(notes.find("coupling"), std::string::npos) << notes;  // imported, not noted as left out
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.loop_count, 2);
    EXPECT_EQ(v.mobility, 1);  // the drivers coupled
    for (double theta_deg = 0.0; theta_deg <= 0.85 * 180.0 / M_PI; theta_deg += 4.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, "right_driver_joint"), theta_deg));
        ASSERT_TRUE(solve(m).converged) << theta_deg;
        const double theta = theta_deg * kDeg;
        for (const char* side : {"left", "right"}) {
            const std::string s(side);
            EXPECT_NEAR(joint_value(m, joint_named(m, (s + "_finger_joint").c_str())), theta_deg, 1e-8) << side;
            EXPECT_NEAR(joint_value(m, joint_named(m, (s + "_inner_knuckle_joint").c_str())), theta_deg, 1e-8) << side;
            const BodyPose finger = pose_of(m, body_named(m, (s + "_finger").c_str()));
            EXPECT_LT(finger.rotation.angularDistance(Quat::Identity()), 1e-10) << side;
            const double sign = s == "left" ? 1.0 : -1.0;
            const Vec3 pivot(0, sign * 35.0, 59.098);
            const Vec3 offset(0, sign * 35.465, 42.039);
            const Vec3 expected = pivot + Eigen::AngleAxisd(sign * theta, Vec3::UnitX()) * offset;
            EXPECT_LT((finger.position - expected).norm(), 1e-8) << side << " at " << theta_deg;
        }
    }
    kj_mechanism_destroy(m);
}

// Five-bars: mobility 2 per finger (the spring DOF is reported, not hidden). Holding the spring link
// at 0 and driving both drivers reproduces the model README's closed-loop solutions.
TEST(Mjcf, Robotiq2f85FiveBarsMatchTheirSolutions) {
    const kj_mechanism_id m = import(read_model("mujoco_menagerie/robotiq_2f85/2f85.xml"));
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.loop_count, 2);
    EXPECT_EQ(v.mobility, 3);  // the drivers coupled; each finger's spring freedom
    // "base" has no joint: it is welded into base_mount, the fixed body. Its unnormalised
    // quat="1 0 0 -1" shows in the driver below it.
    EXPECT_LT((pose_of(m, body_named(m, "base_mount")).position - Vec3(0, 0, 7)).norm(), 1e-12);
    const BodyPose driver = pose_of(m, body_named(m, "right_driver"));
    EXPECT_LT((driver.position - Vec3(30.601, 0, 65.704)).norm(), 1e-3);  // the README rounds to 1e-6 m
    EXPECT_LT(driver.rotation.angularDistance(Quat(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitZ()))), 1e-12);
    EXPECT_LT((pose_of(m, body_named(m, "right_follower")).position - Vec3(68.2, 0, 109.2)).norm(), 1e-3);
    struct Row {
        double driver, coupler, follower;  // rad, from the model's README
    };
    for (const Row& row : {Row{0.2, -0.219961282, 0.331311498}, Row{0.4, -0.422784264, 0.662081074}}) {
        for (const char* side : {"left", "right"}) {
            const std::string s(side);
            KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, (s + "_driver_joint").c_str()), row.driver / kDeg));
            KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, (s + "_spring_link_joint").c_str()), 0.0));
        }
        ASSERT_TRUE(solve(m).converged);
        for (const char* side : {"left", "right"}) {
            const std::string s(side);
            EXPECT_NEAR(joint_value(m, joint_named(m, (s + "_coupler_joint").c_str())) * kDeg, row.coupler, 1e-8) << side;
            EXPECT_NEAR(joint_value(m, joint_named(m, (s + "_follower_joint").c_str())) * kDeg, row.follower, 1e-8) << side;
        }
    }
    kj_mechanism_destroy(m);
}

// Cassie: four loops; each Achilles rod hangs between two ball joints and its idle spin is flagged.
TEST(Mjcf, CassieAchillesRodsSpinIdly) {
    const kj_mechanism_id m = import(read_model("mujoco_menagerie/agility_cassie/cassie.xml"));
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.loop_count, 4);
    int idle = 0, floating = 0;
    for (int32_t i = 0; i < v.message_count; ++i) {
        kj_message msg;
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        floating += msg.code == KJ_MESSAGE_FLOATING_GROUP ? 1 : 0;  // the free-floating robot is one group
        if (msg.code == KJ_MESSAGE_IDLE_SPIN) {
            char name[64];
            size_t needed = 0;
            KJ_ASSERT_OK(kj_body_get_name(m, msg.body, name, sizeof name, &needed));
            EXPECT_NE(std::string(name).find("achilles-rod"), std::string::npos) << name;
            ++idle;
        }
    }
    EXPECT_EQ(idle, 2);
    EXPECT_EQ(floating, 1);
    kj_mechanism_destroy(m);
}

kj_mechanism_id import_cassie(const char* keyframe) {
    const std::string text = read_model("mujoco_menagerie/agility_cassie/cassie.xml");
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[4096];
    EXPECT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), keyframe, &m, notes, sizeof notes), KJ_OK) << notes;
    return m;
}

// The pelvis pinned and hip, knee, shin, heel spring and foot held at their values: the tarsus,
// foot crank and plantar rod (and the Achilles ball) are what closes the loops.
void hold_cassie(kj_mechanism_id m) {
    KJ_ASSERT_OK(kj_body_set_fixed(m, body_named(m, "cassie-pelvis"), 1));
    for (const char* side : {"left", "right"}) {
        for (const char* held : {"hip-roll", "hip-yaw", "hip-pitch", "knee", "shin", "heel-spring", "foot"}) {
            const int32_t j = joint_named(m, (std::string(side) + "-" + held).c_str());
            KJ_ASSERT_OK(kj_joint_set_drive(m, j, joint_value(m, j)));
        }
    }
}

// MuJoCo's constraints are soft: the home keyframe is off its loops by up to 1.9 mm. Solving
// projects it onto them; the free joints land on the model README's projection.
TEST(Mjcf, CassieHomeKeyframeIsProjectedOntoItsLoops) {
    const kj_mechanism_id m = import_cassie("home");
    const kj_validation_report v = validate(m);
    bool open = false;
    for (int32_t i = 0; i < v.message_count; ++i) {
        kj_message msg;
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        open = open || msg.code == KJ_MESSAGE_NOT_ASSEMBLED;
    }
    EXPECT_TRUE(open) << "the home keyframe does not close the loops";
    EXPECT_NEAR(joint_value(m, joint_named(m, "left-tarsus")) * kDeg, 1.42671, 1e-9);  // placed at the key's qpos
    hold_cassie(m);
    const kj_solve_report r = solve(m);
    ASSERT_TRUE(r.converged) << r.residual_mm;
    for (const char* side : {"left", "right"}) {
        const std::string s(side);
        EXPECT_NEAR(joint_value(m, joint_named(m, (s + "-tarsus").c_str())) * kDeg, s == "left" ? 1.421148326 : 1.421146503, 1e-8) << side;
        EXPECT_NEAR(joint_value(m, joint_named(m, (s + "-foot-crank").c_str())) * kDeg, -1.488822196, 1e-8) << side;
        EXPECT_NEAR(joint_value(m, joint_named(m, (s + "-plantar-rod").c_str())) * kDeg, 1.470421451, 1e-8) << side;
    }
    kj_mechanism_destroy(m);
}

// The README's drive test: from qpos0, knee = -1.0 rad on both legs, the other joints held. The
// README computed it without joint ranges, and qpos0 puts each foot (0) outside its range (-140 to
// -30 deg), so the ranges are lifted here; with them, the held foot drive is clamped and reported so.
// The tarsus lands on the README's 1.223618511. The plantar loop sits at a tangency of foot-crank
// and plantar-rod there (at qpos0 both are 0): its residual grows with the square of their error, so
// a solve within 1e-10 mm fixes them only to about sqrt(1e-10 mm / 50 mm), 1.4e-6 rad.
TEST(Mjcf, CassieKneeDriveMeetsTheReadmeFromQpos0) {
    const kj_mechanism_id m = import_cassie(nullptr);
    int32_t joints = 0;
    KJ_ASSERT_OK(kj_mechanism_joint_count(m, &joints));
    hold_cassie(m);
    EXPECT_EQ(solve(m).clamped_drive_count, 2);  // both feet held outside their ranges
    kj_joint_state foot;
    KJ_ASSERT_OK(kj_joint_get_state(m, joint_named(m, "left-foot"), &foot));
    EXPECT_EQ(foot.drive_clamped, 1);
    kj_mechanism_destroy(m);

    const kj_mechanism_id free = import_cassie(nullptr);
    for (int32_t j = 0; j < joints; ++j) KJ_ASSERT_OK(kj_joint_set_limits(free, j, 0, 0.0, 0.0));
    hold_cassie(free);
    for (const char* side : {"left", "right"})
        KJ_ASSERT_OK(kj_joint_set_drive(free, joint_named(free, std::string(side) + "-knee"), -1.0 / kDeg));
    const kj_solve_report r = solve(free);
    ASSERT_TRUE(r.converged) << r.residual_mm;
    for (const char* side : {"left", "right"}) {
        const std::string s(side);
        EXPECT_NEAR(joint_value(free, joint_named(free, s + "-tarsus")) * kDeg, 1.223618511, 1e-8) << side;
        EXPECT_NEAR(joint_value(free, joint_named(free, s + "-foot-crank")) * kDeg, 0.0, 5e-6) << side;
        EXPECT_NEAR(joint_value(free, joint_named(free, s + "-plantar-rod")) * kDeg, 0.0, 5e-6) << side;
        EXPECT_NEAR(joint_value(free, joint_named(free, s + "-knee")) * kDeg, -1.0, 1e-9) << side;
    }
    kj_mechanism_destroy(free);
}

std::string import_error(const std::string& text) {
    kj_mechanism_id m = 777;
    char buffer[512];
    EXPECT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), nullptr, &m, buffer, sizeof buffer), KJ_ERROR_PARSE) << text;
    EXPECT_EQ(m, 777u);
    return buffer;
}

TEST(Mjcf, BadFilesNameTheLine) {
    EXPECT_NE(import_error("<mujoco>\n<worldbody>\n<body>\n</worldbody></mujoco>").find("line"), std::string::npos);
    EXPECT_NE(import_error("<robot/>").find("<mujoco>"), std::string::npos);
    EXPECT_NE(import_error("<mujoco><worldbody>\n<body name='a'><joint type='screw'/></body></worldbody></mujoco>").find("line 2"),
              std::string::npos);
    EXPECT_NE(import_error("<mujoco><worldbody><body name='a'><joint/></body></worldbody>\n<equality><connect body1='b' anchor='0 0 "
                           "0'/></equality></mujoco>")
                  .find("no body is named 'b'"),
              std::string::npos);
    EXPECT_NE(import_error("<mujoco><worldbody><body pos='1 2'/></worldbody></mujoco>").find("pos"), std::string::npos);
    EXPECT_NE(import_error("<mujoco><worldbody><body quat='1 0 0 0' euler='0 0 1'/></worldbody></mujoco>").find("more than one"),
              std::string::npos);
    EXPECT_NE(import_error("<mujoco><worldbody><body><joint axis='0 0 0'/></body></worldbody></mujoco>").find("axis"), std::string::npos);
    const std::string two_hinges =
        "<mujoco><worldbody><body name='a'><joint name='p'/><body name='b'><joint name='q'/></body></body></worldbody>";
    EXPECT_NE(import_error(two_hinges + "<equality>\n<joint joint1='p' joint2='q' polycoef='0 1 0.5 0 0'/></equality></mujoco>")
                  .find("line 2: <joint> polycoef=\"0 1 0.5 0 0\" couples the joints by a polynomial"),
              std::string::npos);
    EXPECT_NE(import_error(two_hinges + "<equality>\n<joint joint1='p' joint2='r'/></equality></mujoco>")
                  .find("line 2: <joint> no joint is named 'r'"),
              std::string::npos);
    EXPECT_NE(import_error(two_hinges + "<equality><joint joint1='p' joint2='p'/></equality></mujoco>").find("two different joints"),
              std::string::npos);
    const std::string text = "<mujoco><worldbody><body><joint/></body></worldbody><keyframe><key name='k' qpos='1 2'/></keyframe></mujoco>";
    kj_mechanism_id m = 3;
    char buffer[512];
    EXPECT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), "k", &m, buffer, sizeof buffer), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(buffer).find("more than the model's 1"), std::string::npos) << buffer;
    EXPECT_EQ(kj_mechanism_import_mjcf(text.data(), text.size(), "nope", &m, buffer, sizeof buffer), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(buffer).find("nope"), std::string::npos) << buffer;
}

// Degrees are MJCF's default angle unit, and euler follows <compiler eulerseq>.
TEST(Mjcf, AnglesFollowTheCompiler) {
    const kj_mechanism_id deg =
        import("<mujoco><worldbody><body name='a' euler='90 0 0'><joint name='j' range='-30 60' ref='10'/></body></worldbody></mujoco>");
    const kj_mechanism_id rad = import(
        "<mujoco><compiler angle='radian' eulerseq='XYZ'/><worldbody><body name='a' euler='1.5707963267948966 0 0'><joint name='j' "
        "range='-0.5235987755982988 1.0471975511965976' ref='0.17453292519943295'/></body></worldbody></mujoco>");
    for (kj_mechanism_id m : {deg, rad}) {
        const BodyPose a = pose_of(m, body_named(m, "a"));
        EXPECT_LT(a.rotation.angularDistance(Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()))), 1e-12);
        EXPECT_NEAR(joint_value(m, joint_named(m, "j")), 10.0, 1e-9);  // ref: the value of the initial pose
        KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, "j"), 100.0));
        solve(m);
        EXPECT_NEAR(joint_value(m, joint_named(m, "j")), 60.0, 1e-9);  // clamped into range
    }
    kj_mechanism_destroy(deg);
    kj_mechanism_destroy(rad);
}

}  // namespace
}  // namespace kjtest
