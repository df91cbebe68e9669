// SDFormat import through libsdformat: Drake's four-bar (SDFormat 1.7 frames; its fourth pin is
// closed here through the C API, as Drake closes it in code) against its upstream closed form, and
// Cassie's joint graph (SDFormat 1.6; links with two parent joints) closed at its declared poses.
#include "models.hpp"

#include <cstdio>
#include <string>

#include <unistd.h>

namespace kjtest {
namespace {

kj_mechanism_id import(const std::string& text) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[2048];
    EXPECT_EQ(kj_mechanism_import_sdformat(text.data(), text.size(), &m, notes, sizeof notes), KJ_OK) << notes;
    return m;
}

TEST(Sdformat, DrakeFourBarMeetsItsClosedForm) {
    const kj_mechanism_id m = import(read_model("drake/four_bar/four_bar.sdf"));
    const int32_t a = body_named(m, "A"), b = body_named(m, "B"), c = body_named(m, "C");
    EXPECT_LT((pose_of(m, a).position - Vec3(0, 0, 0)).norm(), 1e-12);
    EXPECT_LT((pose_of(m, b).position - Vec3(4000, 100, 0)).norm(), 1e-9);
    EXPECT_LT((pose_of(m, c).position - Vec3(-2000, 200, 0)).norm(), 1e-9);
    // The bushing frames Bc (B's far end) and Cb (C's far end) differ by a constant 100 mm along the
    // pin axis, the model's y: close the pin at Bc's point of C's pin axis.
    kj_joint_def pin;
    KJ_ASSERT_OK(kj_joint_def_init(&pin, sizeof pin));
    pin.name = "joint_BC";
    pin.body_a = b;
    pin.body_b = c;
    pin.anchor_a = {4000, 0, 0};
    pin.anchor_b = {4000, -100, 0};
    pin.axis_a = {0, 1, 0};
    pin.axis_b = {0, 1, 0};
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, &pin, nullptr));
    EXPECT_EQ(validate(m).loop_count, 1);
    // The file's zero configuration is straight and open: pick the upstream branch by driving both
    // ground joints once, then let C follow. Upstream closed form: qA = atan(sqrt(15)), qB = qC = pi - qA.
    const double qa = std::atan(std::sqrt(15.0));
    const int32_t wa = joint_named(m, "joint_WA"), ab = joint_named(m, "joint_AB"), wc = joint_named(m, "joint_WC");
    KJ_ASSERT_OK(kj_joint_set_drive(m, wa, qa / kDeg));
    KJ_ASSERT_OK(kj_joint_set_drive(m, wc, (M_PI - qa) / kDeg));
    ASSERT_TRUE(solve(m).converged);
    KJ_ASSERT_OK(kj_joint_clear_drive(m, wc));
    ASSERT_TRUE(solve(m).converged);
    EXPECT_NEAR(joint_value(m, ab) * kDeg, M_PI - qa, 1e-10);
    EXPECT_NEAR(joint_value(m, wc) * kDeg, M_PI - qa, 1e-10);
    // A Grashof drag-link: the crank turns fully and C follows the circle intersection in the x-z
    // plane (a positive angle turns +x toward -z), never locking.
    double previous_qc = M_PI - qa;
    for (double step = 1; step <= 180; ++step) {
        const double q = qa + step * 2.0 * kDeg;
        KJ_ASSERT_OK(kj_joint_set_drive(m, wa, q / kDeg));
        ASSERT_TRUE(solve(m).converged) << q;
        const Eigen::Vector2d p(4 * std::cos(q), -4 * std::sin(q)), o(-2, 0);  // A's far end, C's pivot
        const Eigen::Vector2d d = p - o;
        const double half = d.norm() / 2, h = std::sqrt(16 - half * half);
        const Eigen::Vector2d mid = o + d / 2, normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
        double best = 1e9;
        for (double side : {1.0, -1.0}) {
            const Eigen::Vector2d end = mid + side * h * normal;
            const double qc = std::atan2(-end.y(), end.x() - o.x());
            best = std::min(best, std::abs(std::remainder(qc - previous_qc, 2 * M_PI)) < 0.5
                                      ? std::abs(std::remainder(qc - joint_value(m, wc) * kDeg, 2 * M_PI))
                                      : best);
        }
        EXPECT_LT(best, 1e-9) << "crank at " << q;
        previous_qc = joint_value(m, wc) * kDeg;
    }
    kj_mechanism_destroy(m);
}

TEST(Sdformat, CassieJointGraphIsClosedAtItsDeclaredPoses) {
    const kj_mechanism_id m = import(read_model("example_robot_data/cassie_description/cassie_v2.sdf"));
    const kj_validation_report v = validate(m);
    EXPECT_EQ(v.body_count, 23);
    EXPECT_EQ(v.joint_count, 26);
    EXPECT_EQ(v.loop_count, 4);
    for (int32_t i = 0; i < v.message_count; ++i) {
        kj_message msg;
        KJ_ASSERT_OK(kj_mechanism_get_message(m, i, &msg));
        EXPECT_NE(msg.code, KJ_MESSAGE_NOT_ASSEMBLED) << msg.text;
    }
    // The README's libsdformat resolution, rounded to 1e-6 m.
    const BodyPose tarsus = pose_of(m, body_named(m, "left-tarsus"));
    EXPECT_LT((tarsus.position - Vec3(-351.66, 130.5, 402.0)).norm(), 1e-2);
    EXPECT_LT(tarsus.rotation.angularDistance(Quat(0.553387, 0.553389, 0.440183, -0.440184).normalized()), 1e-5);
    const BodyPose foot = pose_of(m, body_named(m, "left-foot"));
    EXPECT_LT((foot.position - Vec3(-298.86, 130.5, -4.536)).norm(), 1e-2);
    kj_mechanism_destroy(m);
}

// Cassie floats (no joint to the world) and each foot's plantar loop is a four-bar with one redundant
// row. Driving the left foot crank must follow that loop on the floating robot as it does on the
// same robot with its pelvis held (a grounded mechanism, where the loop's shape is the same), step
// by step, and leave the floating pelvis where it was: it is undriven freedom.
TEST(Sdformat, CassiesFootCrankFollowsItsLoopWhetherThePelvisFloatsOrIsHeld) {
    const std::string text = read_model("example_robot_data/cassie_description/cassie_v2.sdf");
    const kj_mechanism_id floating = import(text), held = import(text);
    KJ_ASSERT_OK(kj_body_set_fixed(held, body_named(held, "pelvis"), 1));
    for (kj_mechanism_id m : {floating, held}) {
        for (const char* side : {"left", "right"}) {  // the file's zero pose is outside these limits
            KJ_ASSERT_OK(kj_joint_set_limits(m, joint_named(m, std::string(side) + "-foot-op"), 0, 0, 0));
            KJ_ASSERT_OK(kj_joint_set_limits(m, joint_named(m, std::string(side) + "-tarsus-crank-joint"), 0, 0, 0));
        }
        ASSERT_TRUE(solve(m).converged);
    }
    const BodyPose pelvis_before = pose_of(floating, body_named(floating, "pelvis"));
    const char* followers[] = {"left-foot-op", "left-crank-rod-joint"};
    for (int angle = 0; angle >= -60; angle -= 2) {
        for (kj_mechanism_id m : {floating, held}) {
            KJ_ASSERT_OK(kj_joint_set_drive(m, joint_named(m, "left-tarsus-crank-joint"), angle));
            const kj_solve_report r = solve(m);
            ASSERT_TRUE(r.converged) << (m == floating ? "floating" : "held") << " at " << angle
                                     << " deg: " << kj_termination_string(r.termination);
        }
        for (const char* name : followers) {
            EXPECT_NEAR(joint_value(floating, joint_named(floating, name)), joint_value(held, joint_named(held, name)), 1e-6)
                << name << " at " << angle << " deg";
        }
    }
    const BodyPose pelvis_after = pose_of(floating, body_named(floating, "pelvis"));
    EXPECT_LT((pelvis_after.position - pelvis_before.position).norm(), 1e-6);  // mm, after 31 solves
    EXPECT_LT(pelvis_after.rotation.angularDistance(pelvis_before.rotation), 1e-9);
    kj_mechanism_destroy(floating);
    kj_mechanism_destroy(held);
}

// Cassie's zero pose has both feet's crank and foot joints outside their limits. Its pelvis floats, so
// assembly holds it and each leg is a group: the left leg's plantar loop closes with its joints inside
// their limits, the right one (whose loop starts at a dead point) is left exactly where it was.
TEST(Sdformat, AssemblyBringsCassiesLeftFootInsideItsLimitsLegByLeg) {
    const kj_mechanism_id m = import(read_model("example_robot_data/cassie_description/cassie_v2.sdf"));
    const std::vector<kj_pose> before = all_poses(m);
    kj_assembly_report a{};
    a.struct_size = sizeof a;
    KJ_ASSERT_OK(kj_mechanism_assemble(m, &a));
    EXPECT_EQ(a.group_count, 2);
    EXPECT_EQ(a.open_group_count, 1);
    for (const char* name : {"left-tarsus-crank-joint", "left-foot-op"}) {
        kj_joint_def def;
        KJ_ASSERT_OK(kj_joint_def_init(&def, sizeof def));
        KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, joint_named(m, name), &def));
        const double value = joint_value(m, joint_named(m, name));
        EXPECT_GE(value, def.lower_limit - 1e-6) << name;
        EXPECT_LE(value, def.upper_limit + 1e-6) << name;
    }
    // The left plantar rod's ball joint, measured on the poses: its two anchors meet.
    kj_joint_def ball;
    KJ_ASSERT_OK(kj_joint_def_init(&ball, sizeof ball));
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, joint_named(m, "left-plantar-foot-joint"), &ball));
    const Vec3 on_a = pose_of(m, ball.body_a).world(to_eigen(ball.anchor_a)), on_b = pose_of(m, ball.body_b).world(to_eigen(ball.anchor_b));
    EXPECT_LT((on_a - on_b).norm(), 1e-6);
    const std::vector<kj_pose> after = all_poses(m);
    for (const char* body : {"pelvis", "right-foot", "right-foot-crank", "right-plantar-rod"}) {
        const int32_t b = body_named(m, body);
        EXPECT_EQ(std::memcmp(&before[b], &after[b], sizeof(kj_pose)), 0) << body << " moved";
    }
    kj_mechanism_destroy(m);
}

// libsdformat 12's <thread_pitch> is Gazebo's: rad per m, positive for a left-handed thread. 100 rad/m
// is a right-handed lead of 2 pi / 100 m, 62.8 mm per turn, with the sign turned.
TEST(Sdformat, AScrewJointsThreadPitchBecomesItsLead) {
    const std::string text = R"(<sdf version="1.7"><model name="jack">
      <link name="nut"/>
      <joint name="thread" type="screw"><parent>world</parent><child>nut</child><thread_pitch>100</thread_pitch>
        <axis><xyz>0 0 1</xyz></axis></joint></model></sdf>)";
    const kj_mechanism_id m = import(text);
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, 0, &def));
    EXPECT_EQ(def.type, KJ_JOINT_SCREW);
    EXPECT_NEAR(def.lead, -2.0 * M_PI / 100.0 * 1000.0, 1e-9);
    KJ_ASSERT_OK(kj_joint_set_drive(m, 0, 180.0));
    ASSERT_TRUE(solve(m).converged);
    EXPECT_NEAR(pose_of(m, 0).position.z(), 0.5 * def.lead, 1e-9);
    kj_mechanism_destroy(m);
}

// Two wheels on revolutes to a base, a <gearbox> between them: SDFormat defines theta_2 = -ratio *
// theta_1, theta_1 the parent's turn from the reference body about <axis>, theta_2 the child's about
// <axis2>. axis2_z turns the second angle's sense, and so the child's turn.
std::string gearbox_model(double ratio, double axis2_z, const char* reference) {
    return std::string(R"(<sdf version="1.7"><model name="gears">
      <link name="base"/><link name="wheel_a"/><link name="wheel_b"><pose>0.1 0 0 0 0 0</pose></link>
      <link name="stray"/>
      <joint name="base_fixed" type="fixed"><parent>world</parent><child>base</child></joint>
      <joint name="stray_pin" type="revolute"><parent>world</parent><child>stray</child><axis><xyz>1 0 0</xyz></axis></joint>
      <joint name="axle_a" type="revolute"><parent>base</parent><child>wheel_a</child><axis><xyz>0 0 1</xyz></axis></joint>
      <joint name="axle_b" type="revolute"><parent>base</parent><child>wheel_b</child><axis><xyz>0 0 1</xyz></axis></joint>
      <joint name="mesh" type="gearbox"><parent>wheel_a</parent><child>wheel_b</child>
        <gearbox_reference_body>)") +
           reference + "</gearbox_reference_body><gearbox_ratio>" + std::to_string(ratio) +
           "</gearbox_ratio><axis><xyz>0 0 1</xyz></axis><axis2><xyz>0 0 " + std::to_string(axis2_z) +
           "</xyz></axis2></joint></model></sdf>";
}

double turn_about_z(const kj_pose& pose) { return 2.0 * std::atan2(pose.rotation.z, pose.rotation.w) * 180.0 / M_PI; }

TEST(Sdformat, AGearboxCouplesItsTwoRevolutesAsSdformatDefinesIt) {
    for (const double axis2_z : {1.0, -1.0}) {
        const kj_mechanism_id m = import(gearbox_model(2.5, axis2_z, "base"));
        int32_t couplings = 0, count = 0;
        KJ_ASSERT_OK(kj_mechanism_coupling_count(m, &couplings));
        ASSERT_EQ(couplings, 1);
        KJ_ASSERT_OK(kj_mechanism_joint_count(m, &count));
        EXPECT_EQ(count, 3) << "the gearbox is a coupling, not a joint";
        int32_t axle_a = -1, wheel_b = -1;
        KJ_ASSERT_OK(kj_mechanism_find_joint(m, "axle_a", &axle_a));
        KJ_ASSERT_OK(kj_mechanism_find_body(m, "wheel_b", &wheel_b));
        KJ_ASSERT_OK(kj_joint_set_drive(m, axle_a, 30.0));
        ASSERT_TRUE(solve(m).converged);
        kj_pose pose;
        KJ_ASSERT_OK(kj_body_get_pose(m, wheel_b, &pose));
        EXPECT_NEAR(turn_about_z(pose), -2.5 * 30.0 * axis2_z, 1e-9) << axis2_z;
        kj_mechanism_destroy(m);
    }
}

TEST(Sdformat, AGearboxWithoutRevolutesToItsReferenceBodyIsRefusedByName) {
    for (const char* reference : {"stray", "nowhere"}) {
        const std::string text = gearbox_model(2.0, 1.0, reference);
        kj_mechanism_id m = KJ_NULL_MECHANISM;
        char buffer[1024];
        EXPECT_EQ(kj_mechanism_import_sdformat(text.data(), text.size(), &m, buffer, sizeof buffer), KJ_ERROR_PARSE) << reference;
        EXPECT_NE(std::string(buffer).find("gearbox 'mesh'"), std::string::npos) << buffer;
        EXPECT_NE(std::string(buffer).find(reference), std::string::npos) << buffer;
        EXPECT_EQ(m, KJ_NULL_MECHANISM);
    }
}

// A revolute2 joint with its axes 36.9 deg apart (cos 0.8): the hub turns about <axis> and then about
// <axis2> as it stood, R = R(axis, a) R(axis2, b), about the joint's point; <axis>'s limits hold.
// The joint's pose and axes are in the hub's frame (SDFormat 1.7), the hub turned 0.5 rad about z.
TEST(Sdformat, ARevolute2TurnsAboutItsTwoAxesAtTheirAngleEachDrivenAndLimited) {
    const kj_mechanism_id m = import(R"(<sdf version="1.7"><model name="hinge2">
      <link name="hub"><pose>0.1 0.2 0.3 0 0 0.5</pose></link>
      <joint name="steer" type="revolute2"><parent>world</parent><child>hub</child><pose>0.05 0 0 0 0 0</pose>
        <axis><xyz>0 0 1</xyz><limit><lower>-0.5</lower><upper>0.5</upper></limit></axis>
        <axis2><xyz>0.6 0 0.8</xyz></axis2></joint></model></sdf>)");
    int32_t joints = 0, steer = -1, spin = -1;
    KJ_ASSERT_OK(kj_mechanism_joint_count(m, &joints));
    EXPECT_EQ(joints, 2);
    KJ_ASSERT_OK(kj_mechanism_find_joint(m, "steer", &steer));
    KJ_ASSERT_OK(kj_mechanism_find_joint(m, "steer_axis2", &spin));
    const int32_t hub = body_named(m, "hub");
    const Quat hub_rotation(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
    const Vec3 hub_position(100, 200, 300);
    const Vec3 pivot = hub_position + hub_rotation * Vec3(50, 0, 0);
    const Vec3 first_axis = hub_rotation * Vec3::UnitZ(), second_axis = hub_rotation * Vec3(0.6, 0, 0.8);
    EXPECT_EQ(validate(m).mobility, 2);
    for (const auto& [a, b] : {std::pair{20.0, 70.0}, std::pair{-25.0, -200.0}, std::pair{0.0, 30.0}}) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, steer, a));
        KJ_ASSERT_OK(kj_joint_set_drive(m, spin, b));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << a << " " << b;
        const Quat turn = Quat(Eigen::AngleAxisd(a * kDeg, first_axis)) * Quat(Eigen::AngleAxisd(b * kDeg, second_axis));
        const BodyPose p = pose_of(m, hub);
        EXPECT_LT((p.position - (pivot + turn * (hub_position - pivot))).norm(), 1e-9) << a << " " << b;
        EXPECT_LT(p.rotation.angularDistance(turn * hub_rotation), 1e-12) << a << " " << b;
    }
    kj_coordinate_state state{};
    state.struct_size = sizeof state;
    KJ_ASSERT_OK(kj_joint_get_coordinate_state(m, steer, 0, &state));
    EXPECT_EQ(state.use_limits, 1);
    EXPECT_NEAR(state.upper_limit, 0.5 / kDeg, 1e-9);
    KJ_ASSERT_OK(kj_joint_set_drive(m, steer, 40.0));  // past <axis>'s limit: clamped to it
    solve(m);
    EXPECT_NEAR(joint_value(m, steer), 0.5 / kDeg, 1e-9);
    kj_mechanism_destroy(m);
}

TEST(Sdformat, AUniversalJointsLimitsAreNotedAsLeftOut) {
    const std::string text = R"(<sdf version="1.7"><model name="cross"><link name="yoke"/>
      <joint name="cardan" type="universal"><parent>world</parent><child>yoke</child>
        <axis><xyz>0 0 1</xyz><limit><lower>-0.5</lower><upper>0.5</upper></limit></axis><axis2><xyz>1 0 0</xyz></axis2>
      </joint></model></sdf>)";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[2048];
    KJ_ASSERT_OK(kj_mechanism_import_sdformat(text.data(), text.size(), &m, notes, sizeof notes));
    EXPECT_NE(std::string(notes).find("universal joint 'cardan': its axes' limits are left out"), std::string::npos) << notes;
    kj_mechanism_destroy(m);
}

TEST(Sdformat, BadFilesGiveLibsdformatsReason) {
    const std::string bad =
        "<sdf version='1.7'><model name='m'><link name='a'/><joint name='j' "
        "type='revolute'><parent>a</parent><child>zz</child><axis><xyz>0 0 1</xyz></axis></joint></model></sdf>";
    kj_mechanism_id m = 9;
    char buffer[1024];
    EXPECT_EQ(kj_mechanism_import_sdformat(bad.data(), bad.size(), &m, buffer, sizeof buffer), KJ_ERROR_PARSE);
    EXPECT_EQ(m, 9u);
    EXPECT_NE(std::string(buffer).find("zz"), std::string::npos) << buffer;
    EXPECT_EQ(kj_mechanism_import_sdformat("<sdf", 4, &m, buffer, sizeof buffer), KJ_ERROR_PARSE);
}

// The library runs inside a host's process: a bad file's reasons go to the caller's message, never to
// the host's console (libsdformat, and urdfdom that it falls back to, printed them on stderr and stdout).
TEST(Sdformat, BadFilesPrintNothingOnTheHostsConsole) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::FILE* capture = std::tmpfile();
    ASSERT_NE(capture, nullptr);
    const int saved_out = dup(1), saved_err = dup(2);
    dup2(fileno(capture), 1);
    dup2(fileno(capture), 2);
    const std::string text = R"(<sdf version="1.9"><model name="m"><link name="a"><pose>1 2</pose></link></model></sdf>)";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char message[512] = "";
    const kj_status status = kj_mechanism_import_sdformat(text.data(), text.size(), &m, message, sizeof message);
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    const long printed = std::ftell(capture);
    std::fclose(capture);
    EXPECT_EQ(status, KJ_ERROR_PARSE);
    EXPECT_NE(std::string(message).find("<pose>"), std::string::npos) << message;
    EXPECT_EQ(printed, 0) << "bytes printed on the console";
}

}  // namespace
}  // namespace kjtest
