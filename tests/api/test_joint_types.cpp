// The joint types beyond the first four, each against a closed form: a screw jack, a Scotch yoke on a
// point-on-line joint, a planar table held by two rods (distance joints) at their circles'
// intersection, a planar five-bar's pin on a planar joint at its rods' circles' intersection,
// delta19 with its telescope as one cylindrical joint against the dummy-link version.
#include "support.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using namespace kjtest;

namespace {

// A screw jack: the shaft turns in the frame (revolute, driven), the platform slides in the frame
// (prismatic), and the thread between them lifts the platform lead mm per turn of the platform
// relative to the shaft, that is by -lead * turns of the shaft.
struct ScrewJack {
    MechanismHandle m;
    int32_t shaft = -1, platform = -1, crank = -1, thread = -1;
    explicit ScrewJack(double lead) {
        shaft = add_body(m, "shaft", Vec3::Zero());
        platform = add_body(m, "platform", Vec3(0, 0, 50));
        crank = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, shaft, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
        add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, platform, Vec3(80, 0, 50), Vec3(80, 0, 0), Vec3::UnitZ()));
        kj_joint_def screw = joint_def(KJ_JOINT_SCREW, shaft, platform, Vec3(0, 0, 50), Vec3::Zero(), Vec3::UnitZ());
        screw.lead = lead;
        thread = add_joint(m, screw);
    }
};

}  // namespace

TEST(ScrewJoint, AScrewJackLiftsItsPlatformLeadPerTurnAcrossTurns) {
    for (double lead : {5.0, -3.0}) {  // right- and left-handed
        ScrewJack jack(lead);
        const kj_validation_report v = validate(jack.m);
        EXPECT_EQ(v.mobility, 1);
        EXPECT_EQ(v.grubler_dof, 12 - 3 * 5);
        EXPECT_EQ(v.redundant_constraints, 4);  // the thread's axis rows repeat what the frame's joints hold
        for (double crank = 0.0; crank <= 1080.0; crank += 45.0) {
            KJ_ASSERT_OK(kj_joint_set_drive(jack.m, jack.crank, crank));
            const kj_solve_report r = solve(jack.m);
            ASSERT_TRUE(r.converged) << lead << " " << crank;
            EXPECT_LT(r.structural_residual_mm, 1e-9);
            const BodyPose platform = pose_of(jack.m, jack.platform);
            EXPECT_NEAR(platform.position.z(), 50.0 - lead * crank / 360.0, 1e-9) << lead << " " << crank;
            EXPECT_NEAR(platform.rotation.angularDistance(Quat::Identity()), 0.0, 1e-12);
            EXPECT_NEAR(joint_value(jack.m, jack.thread), -crank, 1e-9);  // continuous across turns
        }
    }
}

TEST(ScrewJoint, InverseModeFindsTheCrankTurnsThatLiftThePlatformToATarget) {
    ScrewJack jack(4.0);
    KJ_ASSERT_OK(kj_joint_set_drive(jack.m, jack.crank, 0.0));  // the crank is the inverse solve's unknown
    int32_t reachable = 0;
    // 2.5 turns of the shaft lower the platform 10 mm.
    KJ_ASSERT_OK(kj_mechanism_drive_to_position(jack.m, jack.platform, kj_vec3{0, 0, 0}, kj_vec3{0, 0, 40}, &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_NEAR(pose_of(jack.m, jack.platform).position.z(), 40.0, 1e-7);
    EXPECT_NEAR(joint_value(jack.m, jack.crank), 900.0, 1e-5);
}

TEST(ScrewJoint, AssemblyPutsTheNutOnTheThreadAtTheShaftsTurn) {
    ScrewJack jack(6.0);
    KJ_ASSERT_OK(kj_joint_set_drive(jack.m, jack.crank, 120.0));
    kj_pose far{kj_vec3{3, -2, 71}, kj_quat{0, 0, 0, 1}};
    KJ_ASSERT_OK(kj_body_set_pose(jack.m, jack.platform, &far));
    kj_assembly_report report{};
    report.struct_size = sizeof report;
    KJ_ASSERT_OK(kj_mechanism_assemble(jack.m, &report));
    EXPECT_EQ(report.closed, 1);
    // On some turn of the thread: the height is 50 - 2 mm, less a whole number of 6 mm leads.
    const double z = pose_of(jack.m, jack.platform).position.z();
    const double turns = (50.0 - 6.0 * 120.0 / 360.0 - z) / 6.0;
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << z;
    EXPECT_LT(solve(jack.m).structural_residual_mm, 1e-9);
}

TEST(PointOnLineJoint, AScotchYokeSlidesAsTheCranksCosine) {
    MechanismHandle m;
    const double r = 40.0;
    const int32_t crank = add_body(m, "crank", Vec3::Zero());
    const int32_t yoke = add_body(m, "yoke", Vec3(r, 0, 0));
    const int32_t motor = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, crank, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
    const int32_t slide = add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, yoke, Vec3(r, 0, 0), Vec3::Zero(), Vec3::UnitX()));
    // The crank's pin runs in the yoke's slot, a line along y through the yoke's origin.
    add_joint(m, joint_def(KJ_JOINT_POINT_ON_LINE, yoke, crank, Vec3::Zero(), Vec3(r, 0, 0), Vec3::UnitY()));
    EXPECT_EQ(validate(m).mobility, 1);
    for (double angle = 0.0; angle <= 720.0; angle += 20.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, motor, angle));
        ASSERT_TRUE(solve(m).converged) << angle;
        EXPECT_NEAR(pose_of(m, yoke).position.x(), r * std::cos(angle * kDeg), 1e-9) << angle;
        EXPECT_NEAR(joint_value(m, slide), r * std::cos(angle * kDeg) - r, 1e-9) << angle;
    }
}

// A table on a planar joint (its turn driven), its pin held by two rods from fixed points: the pin
// sits where the rods' circles meet, on the side it started.
TEST(PlanarAndDistanceJoints, ATableHeldByTwoRodsSitsAtTheirCirclesIntersection) {
    MechanismHandle m;
    const Vec3 g1(0, 0, 0), g2(100, 0, 0);
    const Vec3 pin(40, 60, 0);
    const int32_t table = add_body(m, "table", pin);
    const int32_t turn = add_joint(m, joint_def(KJ_JOINT_PLANAR, KJ_WORLD, table, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ()));
    add_joint(m, joint_def(KJ_JOINT_DISTANCE, KJ_WORLD, table, g1, Vec3::Zero(), Vec3::UnitZ()));
    kj_joint_def second = joint_def(KJ_JOINT_DISTANCE, KJ_WORLD, table, g2, Vec3::Zero(), Vec3::UnitZ());
    const double r1 = (pin - g1).norm();
    second.distance = 80.0;  // the given length, not the assembled one (72.1 mm): the first solve moves the pin
    add_joint(m, second);
    EXPECT_EQ(validate(m).mobility, 1);  // planar 3 - two rods
    const double r2 = 80.0;
    // Circles |p - g1| = r1 and |p - g2| = r2 with d = |g2 - g1| along x.
    const double d = 100.0;
    const double x = (d * d + r1 * r1 - r2 * r2) / (2 * d);
    const double y = std::sqrt(r1 * r1 - x * x);
    for (double alpha : {0.0, 30.0, -75.0, 400.0}) {
        KJ_ASSERT_OK(kj_joint_set_coordinate_drive(m, turn, 2, alpha));  // the angle
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << alpha;
        const BodyPose p = pose_of(m, table);
        EXPECT_NEAR(p.position.x(), x, 1e-9);
        EXPECT_NEAR(p.position.y(), y, 1e-9);
        EXPECT_NEAR(p.position.z(), 0.0, 1e-12);
        EXPECT_NEAR(wrap_deg(planar_angle_deg(p) - alpha), 0.0, 1e-9) << alpha;
        double coordinates[6];
        int32_t count = 0;
        KJ_ASSERT_OK(kj_joint_get_coordinates(m, turn, coordinates, 6, &count));
        ASSERT_EQ(count, 3);
        // x, y: the slides since assembly along the plane's two directions.
        EXPECT_NEAR(std::hypot(coordinates[0], coordinates[1]), std::hypot(x - pin.x(), y - pin.y()), 1e-9);
        EXPECT_NEAR(coordinates[2], alpha, 1e-9);  // the turn, continuous
    }
}

// A planar five-bar: two cranks on revolute joints to the ground, driven, and two rods (distance joints)
// from their tips to one pin, a body on a planar joint (its turn driven). The pin must be where the
// rods' circles about the crank tips meet, on the side it was assembled on, as both cranks move.
TEST(PlanarJoint, AFiveBarsPinSitsAtItsRodsCirclesIntersection) {
    MechanismHandle m;
    const Vec3 ground[2] = {Vec3(0, 0, 0), Vec3(120, 0, 0)};
    const double crank = 40.0;
    const Vec3 pin_start(60, 110, 0);
    int32_t cranks[2];
    for (int i = 0; i < 2; ++i) {
        const int32_t body = add_body(m, i == 0 ? "crank_1" : "crank_2", ground[i]);
        cranks[i] = add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, body, ground[i], Vec3::Zero(), Vec3::UnitZ()));
    }
    const int32_t pin = add_body(m, "pin", pin_start);
    const int32_t slide = add_joint(m, joint_def(KJ_JOINT_PLANAR, KJ_WORLD, pin, pin_start, Vec3::Zero(), Vec3::UnitZ()));
    for (int i = 0; i < 2; ++i) {
        add_joint(m, joint_def(KJ_JOINT_DISTANCE, i, pin, Vec3(0, crank, 0), Vec3::Zero(), Vec3::UnitZ()));  // assembled lengths
    }
    EXPECT_EQ(validate(m).mobility, 3);  // two cranks and the pin's turn
    const Vec3 tip_start[2] = {ground[0] + Vec3(0, crank, 0), ground[1] + Vec3(0, crank, 0)};
    const double rods[2] = {(pin_start - tip_start[0]).norm(), (pin_start - tip_start[1]).norm()};
    const double side = side_of_line(tip_start[0], tip_start[1], pin_start);
    KJ_ASSERT_OK(kj_joint_set_coordinate_drive(m, slide, 2, 0.0));
    std::vector<std::pair<double, double>> path;  // the cranks' turns from where they were assembled
    for (int k = 0; k <= 15; ++k) path.emplace_back(3.0 * k, -2.0 * k);
    for (int k = 15; k >= -15; --k) path.emplace_back(2.0 * k, -3.0 * k);
    for (const auto& [turn_1, turn_2] : path) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, cranks[0], turn_1));
        KJ_ASSERT_OK(kj_joint_set_drive(m, cranks[1], turn_2));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << turn_1 << " " << turn_2;
        EXPECT_LT(r.structural_residual_mm, 1e-9);
        Vec3 tips[2];
        const double turns[2] = {turn_1, turn_2};
        for (int i = 0; i < 2; ++i) {
            const double angle = (90.0 + turns[i]) * kDeg;
            tips[i] = ground[i] + crank * Vec3(std::cos(angle), std::sin(angle), 0.0);
        }
        const Vec3 expected = circles_intersection(tips[0], rods[0], tips[1], rods[1], side);
        const BodyPose p = pose_of(m, pin);
        EXPECT_LT((p.position - expected).norm(), 1e-9) << turn_1 << " " << turn_2;
        EXPECT_NEAR(wrap_deg(planar_angle_deg(p)), 0.0, 1e-9);
        double coordinates[3];
        int32_t count = 0;
        KJ_ASSERT_OK(kj_joint_get_coordinates(m, slide, coordinates, 3, &count));
        EXPECT_NEAR(std::hypot(coordinates[0], coordinates[1]), (expected - pin_start).norm(), 1e-9);
    }
}

namespace {

std::string read_text(const std::string& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

// delta19's definitions copied into `out`, its telescope's slide replaced: as one cylindrical joint,
// or as a prismatic joint to a dummy body and a revolute joint from it (what users of rigid-body
// engines build).
void copy_delta19(kj_mechanism_id source, kj_mechanism_id out, bool cylindrical) {
    int32_t bodies = 0, joints = 0;
    kj_mechanism_body_count(source, &bodies);
    kj_mechanism_joint_count(source, &joints);
    for (int32_t b = 0; b < bodies; ++b) {
        kj_body_def def;
        kj_body_def_init(&def, sizeof def);
        kj_mechanism_get_body_def(source, b, &def);
        kj_mechanism_add_body(out, &def, nullptr);
    }
    int32_t inner = -1;
    kj_mechanism_find_body(source, "tele_inner", &inner);
    kj_body_def dummy;
    kj_body_def_init(&dummy, sizeof dummy);
    kj_mechanism_get_body_def(source, inner, &dummy);
    dummy.name = "tele_dummy";
    int32_t dummy_body = -1;
    if (!cylindrical) kj_mechanism_add_body(out, &dummy, &dummy_body);
    for (int32_t j = 0; j < joints; ++j) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        kj_mechanism_get_joint_def(source, j, &def);
        const bool slide = std::string(def.name) == "tele_slide";
        if (slide) def.use_limits = 0;
        if (slide && cylindrical) def.type = KJ_JOINT_CYLINDRICAL;
        if (slide && !cylindrical) {
            def.body_b = dummy_body;
            add_joint(out, def);
            kj_joint_def spin = joint_def(KJ_JOINT_REVOLUTE, dummy_body, inner, Vec3::Zero(), Vec3::Zero(), -Vec3::UnitZ());
            spin.name = "tele_spin";
            add_joint(out, spin);
            continue;
        }
        int32_t added = -1;
        EXPECT_EQ(kj_mechanism_add_joint(out, &def, &added), KJ_OK) << kj_last_error_message();
        kj_joint_state state{};
        kj_joint_get_state(source, j, &state);
        if (state.driven) kj_joint_set_drive(out, added, state.drive_request);
    }
}

}  // namespace

TEST(CylindricalJoint, Delta19WithACylindricalTelescopeMovesAsTheDummyLinkVersion) {
    const std::string text = read_text(std::string(KJ_EXAMPLES_DIR) + "/delta19.json");
    kj_mechanism_id source = KJ_NULL_MECHANISM;
    char error[256] = "";
    ASSERT_EQ(kj_mechanism_load_json(text.data(), text.size(), &source, error, sizeof error), KJ_OK) << error;
    MechanismHandle cylinder, dummy;
    copy_delta19(source, cylinder, true);
    copy_delta19(source, dummy, false);
    // The inner tube may now spin in the outer one (its spherical joint to the platform lets it): one
    // freedom more than the prismatic telescope, in both versions.
    EXPECT_EQ(validate(cylinder).mobility, validate(source).mobility + 1);
    EXPECT_EQ(validate(dummy).mobility, validate(source).mobility + 1);
    kj_mechanism_destroy(source);
    int32_t platform = -1;
    kj_mechanism_find_body(cylinder, "platform", &platform);  // before the dummy body, so the same in both
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
        double q[3], tcp_deg = 0.0;
        kjref_delta19_forward_step(k, 0.0, q, &tcp_deg);
        for (kj_mechanism_id m : {static_cast<kj_mechanism_id>(cylinder), static_cast<kj_mechanism_id>(dummy)}) {
            int32_t joint = -1;
            for (int i = 0; i < 3; ++i) {
                kj_mechanism_find_joint(m, ("motor_" + std::to_string(i)).c_str(), &joint);
                KJ_ASSERT_OK(kj_joint_set_drive(m, joint, q[i]));
            }
            kj_mechanism_find_joint(m, "tcp_rot", &joint);
            KJ_ASSERT_OK(kj_joint_set_drive(m, joint, tcp_deg));
            const kj_solve_report r = solve(m);
            ASSERT_TRUE(r.converged) << k;
            EXPECT_LT(r.structural_residual_mm, 1e-9) << k;
        }
        const BodyPose a = pose_of(cylinder, platform), b = pose_of(dummy, platform);
        worst = std::max(worst, (a.position - b.position).norm());
        EXPECT_LT((a.position - b.position).norm(), 1e-9) << k;
        EXPECT_LT(a.rotation.angularDistance(b.rotation), 1e-12) << k;
    }
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
    RecordProperty("worst_platform_gap_mm", worst_text);
}

TEST(JointTypes, EveryTypeHasItsFileName) {
    const char* expected[] = {"revolute", "prismatic", "spherical",     "universal",      "cylindrical",
                              "planar",   "screw",     "point_on_line", "point_in_plane", "distance"};
    for (int32_t type = 0; type <= KJ_JOINT_DISTANCE; ++type) {
        const char* name = nullptr;
        KJ_ASSERT_OK(kj_joint_type_name(type, &name));
        EXPECT_STREQ(name, expected[type]);
    }
}

// What kj_joint_type_get_info says of a type is what the library does with a joint of it: built on a
// body moved off its assembled pose, the joint has that many coordinates and scalar coordinates, its
// value is its value coordinate in that unit, and the axes it calls required are refused when zero.
TEST(JointTypes, TheTypeInfoIsWhatAJointOfTheTypeDoes) {
    for (int32_t type = 0; type <= KJ_JOINT_DISTANCE; ++type) {
        kj_joint_type_info info;
        info.struct_size = sizeof info;
        KJ_ASSERT_OK(kj_joint_type_get_info(type, &info));
        EXPECT_EQ(info.struct_size, sizeof info);
        EXPECT_EQ(info.type, type);
        const char* name = nullptr;
        KJ_ASSERT_OK(kj_joint_type_name(type, &name));
        EXPECT_STREQ(info.name, name);
        ASSERT_GE(info.coordinate_count, 1);
        ASSERT_LE(info.coordinate_count, KJ_MAX_JOINT_COORDINATES);
        for (int32_t c = 0; c < KJ_MAX_JOINT_COORDINATES; ++c) {
            const char* coordinate = nullptr;
            const kj_status status = kj_joint_coordinate_name(type, c, &coordinate);
            if (c < info.coordinate_count) {
                EXPECT_EQ(status, KJ_OK);
                EXPECT_STREQ(info.coordinate_names[c], coordinate) << name << " " << c;
                EXPECT_TRUE(info.coordinate_units[c] == KJ_UNIT_DEG || info.coordinate_units[c] == KJ_UNIT_MM);
            } else {
                EXPECT_EQ(status, KJ_ERROR_OUT_OF_RANGE);
                EXPECT_EQ(info.coordinate_names[c], nullptr);
                EXPECT_EQ(info.coordinate_units[c], -1);
            }
        }

        MechanismHandle m;
        const int32_t body = add_body(m, "body", Vec3::Zero());
        kj_joint_def def = joint_def(type, KJ_WORLD, body, Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ());
        def.axis_b = to_abi(Vec3::UnitX());
        def.lead = 5.0;
        def.distance = type == KJ_JOINT_DISTANCE ? 10.0 : 0.0;
        def.anchor_b = to_abi(type == KJ_JOINT_DISTANCE ? Vec3(0, 0, -10) : Vec3::Zero());
        kj_joint_def zero_a = def, zero_b = def;
        zero_a.axis_a = to_abi(Vec3::Zero());
        zero_b.axis_b = to_abi(Vec3::Zero());
        int32_t unused = -1;
        EXPECT_EQ(kj_mechanism_add_joint(m, &zero_a, &unused) == KJ_OK, info.axis_a_use != KJ_AXIS_REQUIRED) << name;
        EXPECT_EQ(kj_mechanism_add_joint(m, &zero_b, &unused) == KJ_OK, info.axis_b_use != KJ_AXIS_REQUIRED) << name;
        MechanismHandle fresh;
        const int32_t moved = add_body(fresh, "body", Vec3::Zero());
        const int32_t joint = add_joint(fresh, def);
        // A small motion every type allows: a turn about z (every type turns about its axis or freely).
        kj_pose pose;
        KJ_ASSERT_OK(kj_body_get_pose(fresh, moved, &pose));
        const Quat turn(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
        pose.rotation = kj_quat{turn.x(), turn.y(), turn.z(), turn.w()};
        KJ_ASSERT_OK(kj_body_set_pose(fresh, moved, &pose));
        double coordinates[KJ_MAX_JOINT_COORDINATES];
        int32_t count = -1, scalar = -1;
        KJ_ASSERT_OK(kj_joint_get_coordinates(fresh, joint, coordinates, KJ_MAX_JOINT_COORDINATES, &count));
        EXPECT_EQ(count, info.coordinate_count) << name;
        KJ_ASSERT_OK(kj_joint_scalar_coordinate_count(fresh, joint, &scalar));
        EXPECT_EQ(scalar, info.scalar_coordinate_count) << name;
        if (info.scalar_coordinate_count == 0) continue;
        double value = 0.0;
        KJ_ASSERT_OK(kj_joint_get_value(fresh, joint, &value));
        EXPECT_NEAR(value, coordinates[info.value_coordinate], 1e-9) << name;
        EXPECT_EQ(info.value_unit, info.coordinate_units[info.value_coordinate]) << name;
        EXPECT_EQ(info.value_wraps, info.value_unit == KJ_UNIT_DEG ? 1 : 0) << name;
        for (int32_t c = 0; c < info.scalar_coordinate_count; ++c) {
            kj_coordinate_state state;
            state.struct_size = sizeof state;
            KJ_ASSERT_OK(kj_joint_get_coordinate_state(fresh, joint, c, &state));
            EXPECT_EQ(state.is_angle, info.coordinate_units[c] == KJ_UNIT_DEG ? 1 : 0) << name << " " << c;
        }
    }
}

TEST(JointTypes, TheTypeInfoOfAnUnknownTypeIsRefusedAndNothingWritten) {
    kj_joint_type_info info;
    std::memset(&info, 0xAB, sizeof info);
    info.struct_size = sizeof info;
    for (int32_t type : {-1, KJ_JOINT_DISTANCE + 1, 1 << 30}) {
        EXPECT_EQ(kj_joint_type_get_info(type, &info), KJ_ERROR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(kj_last_error_message()).find("not a known joint type"), std::string::npos);
        EXPECT_EQ(info.type, static_cast<int32_t>(0xABABABAB));
    }
    EXPECT_EQ(kj_joint_type_get_info(KJ_JOINT_REVOLUTE, nullptr), KJ_ERROR_NULL_POINTER);
}

// The importers' rotations come from the library's portable arithmetic; they are the rotation.
TEST(Rotations, ARotationAboutAnAxisIsEigensToRoundoffAndBadInputIsRefused) {
    for (const double angle : {-270.0, -30.0, 0.0, 45.0, 179.9, 720.5}) {
        const Vec3 axis(1.0, -2.0, 0.5);
        kj_quat q;
        KJ_ASSERT_OK(kj_rotation_about_axis(to_abi(axis), angle, &q));
        const Quat expected(Eigen::AngleAxisd(angle * kDeg, axis.normalized()));
        EXPECT_NEAR(std::abs(Quat(q.w, q.x, q.y, q.z).dot(expected)), 1.0, 1e-15) << angle;
    }
    kj_quat untouched{9, 9, 9, 9};
    EXPECT_EQ(kj_rotation_about_axis(to_abi(Vec3::Zero()), 10.0, &untouched), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_rotation_about_axis(to_abi(Vec3::UnitZ()), std::nan(""), &untouched), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_rotation_about_axis(to_abi(Vec3(INFINITY, 0, 0)), 1.0, &untouched), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(untouched.w, 9.0);
    EXPECT_EQ(kj_rotation_about_axis(to_abi(Vec3::UnitZ()), 1.0, nullptr), KJ_ERROR_NULL_POINTER);
}
