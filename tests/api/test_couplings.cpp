// Couplings against closed forms: a gear train of three wheels and one motor, a rack and pinion, a
// rack-and-pinion steering linkage, a planetary train against Willis' formula; counted in
// validation, met in inverse mode, conflicting ones ending at the closest pose unconverged; and every
// bad input refused, the mechanism unchanged.
#include "support.hpp"

#include <string>
#include <vector>

using namespace kjtest;

namespace {

int32_t add_wheel(kj_mechanism_id m, const char* name, const Vec3& centre, int32_t on = KJ_WORLD, const Vec3& anchor_on = Vec3::Zero()) {
    const int32_t b = add_body(m, name, centre);
    return add_joint(m, joint_def(KJ_JOINT_REVOLUTE, on, b, anchor_on, Vec3::Zero(), Vec3::UnitZ()));
}

// A slider on a prismatic joint to the world along `axis`; the joint's index.
int32_t add_slider(kj_mechanism_id m, const char* name, const Vec3& position, const Vec3& axis) {
    const int32_t b = add_body(m, name, position);
    return add_joint(m, joint_def(KJ_JOINT_PRISMATIC, KJ_WORLD, b, position, Vec3::Zero(), axis));
}

// Three meshing wheels of 20, 40 and 10 teeth; the motor turns the first.
struct GearTrain {
    MechanismHandle m;
    int32_t w1 = -1, w2 = -1, w3 = -1;
    GearTrain() {
        w1 = add_wheel(m, "w1", Vec3::Zero());
        w2 = add_wheel(m, "w2", Vec3(30, 0, 0), KJ_WORLD, Vec3(30, 0, 0));
        w3 = add_wheel(m, "w3", Vec3(55, 0, 0), KJ_WORLD, Vec3(55, 0, 0));
        add_coupling(m, KJ_COUPLING_GEAR, w1, w2, -20.0 / 40.0);
        add_coupling(m, KJ_COUPLING_GEAR, w2, w3, -40.0 / 10.0);
    }
};

}  // namespace

TEST(Coupling, AGearTrainTurnsEachWheelByItsTeethRatio) {
    GearTrain train;
    const kj_validation_report v = validate(train.m);
    EXPECT_EQ(v.grubler_dof, 18 - 15 - 2);  // a coupling is one row
    EXPECT_EQ(v.mobility, 1);
    EXPECT_EQ(v.redundant_constraints, 0);
    KJ_ASSERT_OK(kj_joint_set_drive(train.m, train.w1, 0.0));
    EXPECT_EQ(validate(train.m).undriven_dof, 0);
    for (double motor = 0.0; motor <= 720.0; motor += 30.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(train.m, train.w1, motor));
        const kj_solve_report r = solve(train.m);
        ASSERT_TRUE(r.converged) << motor;
        EXPECT_LT(r.structural_residual_mm, 1e-9);
        EXPECT_NEAR(joint_value(train.m, train.w2), -0.5 * motor, 1e-9);
        EXPECT_NEAR(joint_value(train.m, train.w3), 2.0 * motor, 1e-9);  // the idler's sign cancels
        EXPECT_NEAR(wrap_deg(planar_angle_deg(pose_of(train.m, 2)) - 2.0 * motor), 0.0, 1e-9) << motor;
    }
}

TEST(Coupling, ARackMovesItsLengthPerTurnOfThePinion) {
    MechanismHandle m;
    const double radius = 12.0, per_turn = 2.0 * M_PI * radius;
    const int32_t pinion = add_wheel(m, "pinion", Vec3::Zero());
    const int32_t track = add_slider(m, "rack", Vec3(0, -radius, 0), Vec3::UnitX());
    const int32_t rack = 1;  // the second body
    add_coupling(m, KJ_COUPLING_RACK_AND_PINION, pinion, track, per_turn);
    KJ_ASSERT_OK(kj_joint_set_drive(m, pinion, 0.0));
    for (double angle = -360.0; angle <= 720.0; angle += 45.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, pinion, angle));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_NEAR(pose_of(m, rack).position.x(), radius * angle * kDeg, 1e-9) << angle;  // the pitch circle rolls on the rack
    }
    // Inverse mode through the coupling: the rack to x = 50 turns the pinion 50 / r rad.
    int32_t reachable = 0;
    KJ_ASSERT_OK(kj_mechanism_drive_to_position(m, rack, kj_vec3{0, 0, 0}, kj_vec3{50, -radius, 0}, &reachable));
    EXPECT_EQ(reachable, 1);
    EXPECT_NEAR(joint_value(m, pinion), 50.0 / radius / kDeg, 1e-6);
}

// Sun (Zs), one planet (Zp) on a carrier, a fixed ring (Zr = Zs + 2 Zp). Each mesh is a gear between
// joints relative to the carrier; Willis: (w_sun - w_carrier) / (w_ring - w_carrier) = -Zr / Zs.
TEST(Coupling, APlanetaryTrainMeetsWillisFormula) {
    MechanismHandle m;
    const double zs = 24, zp = 18, zr = zs + 2 * zp, module = 1.0;
    const double planet_radius = module * (zs + zp) / 2.0;
    const int32_t ring = add_body(m, "ring", Vec3::Zero(), true);
    const int32_t carrier = add_wheel(m, "carrier", Vec3::Zero(), ring);
    int32_t carrier_body = -1;
    kj_mechanism_find_body(m, "carrier", &carrier_body);
    const int32_t sun = add_wheel(m, "sun", Vec3::Zero(), carrier_body);
    const int32_t planet = add_wheel(m, "planet", Vec3(planet_radius, 0, 0), carrier_body, Vec3(planet_radius, 0, 0));
    add_coupling(m, KJ_COUPLING_GEAR, carrier, planet, -zr / zp);  // ring to carrier is minus the carrier's turn: internal mesh
    add_coupling(m, KJ_COUPLING_GEAR, planet, sun, -zp / zs);      // external mesh
    EXPECT_EQ(validate(m).mobility, 1);
    int32_t sun_body = -1;
    kj_mechanism_find_body(m, "sun", &sun_body);
    KJ_ASSERT_OK(kj_joint_set_drive(m, carrier, 0.0));
    for (double turn = 0.0; turn <= 360.0; turn += 15.0) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, carrier, turn));
        ASSERT_TRUE(solve(m).converged) << turn;
        const double sun_turn = turn + joint_value(m, sun);  // the sun's joint is relative to the carrier
        EXPECT_NEAR(sun_turn, turn * (1.0 + zr / zs), 1e-9) << turn;
        if (turn != 0.0) {
            EXPECT_NEAR((sun_turn - turn) / (0.0 - turn), -zr / zs, 1e-12) << turn;  // the ring stands still
        }
        EXPECT_NEAR(wrap_deg(planar_angle_deg(pose_of(m, sun_body)) - turn * (1.0 + zr / zs)), 0.0, 1e-9) << turn;
    }
}

// Rack-and-pinion steering: the pinion turns the rack r x angle, the rack's ends pull the tie rods
// (distance joints), the rods turn the two knuckles on their kingpins. Every knuckle's arm tip must sit
// at the intersection of its arm's and its rod's circles, the rack at r x the pinion's turn.
TEST(Coupling, ARackAndPinionSteeringLinkageTurnsEachKnuckleToItsCirclesIntersection) {
    MechanismHandle m;
    const double radius = 6.0;
    const int32_t pinion = add_wheel(m, "pinion", Vec3(0, -40, 0), KJ_WORLD, Vec3(0, -40, 0));
    const int32_t rack_track = add_slider(m, "rack", Vec3(0, -60, 0), Vec3::UnitX());
    const int32_t rack = 1;
    add_coupling(m, KJ_COUPLING_RACK_AND_PINION, pinion, rack_track, 2.0 * M_PI * radius);
    struct Knuckle {
        int32_t body;
        Vec3 kingpin, arm_local, rack_end_local;
        double side;
    };
    std::vector<Knuckle> knuckles;
    for (double mirror : {-1.0, 1.0}) {
        Knuckle k;
        k.kingpin = Vec3(mirror * 600, -150, 0);
        const Vec3 tip(mirror * 560, -60, 0);
        k.arm_local = tip - k.kingpin;
        k.rack_end_local = Vec3(mirror * 400, 0, 0);
        k.body = add_body(m, mirror < 0 ? "left_knuckle" : "right_knuckle", k.kingpin);
        add_joint(m, joint_def(KJ_JOINT_REVOLUTE, KJ_WORLD, k.body, k.kingpin, Vec3::Zero(), Vec3::UnitZ()));
        add_joint(m, joint_def(KJ_JOINT_DISTANCE, rack, k.body, k.rack_end_local, k.arm_local, Vec3::UnitZ()));  // the assembled length
        k.side = side_of_line(k.kingpin, Vec3(0, -60, 0) + k.rack_end_local, tip);
        knuckles.push_back(k);
    }
    EXPECT_EQ(validate(m).mobility, 1);  // pinion, rack, two knuckles; one coupling, two rods
    const double rod = 160.0;            // |(560, -60) - (400, -60)|
    std::vector<double> sweep;           // full lock one way, then the other: each knuckle stays on its branch
    for (double angle = 0.0; angle <= 225.0; angle += 15.0) sweep.push_back(angle);
    for (double angle = 210.0; angle >= -225.0; angle -= 15.0) sweep.push_back(angle);
    double turned = 0.0;
    for (double angle : sweep) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, pinion, angle));
        const kj_solve_report r = solve(m);
        ASSERT_TRUE(r.converged) << angle;
        EXPECT_LT(r.structural_residual_mm, 1e-9);
        const double slide = radius * angle * kDeg;
        EXPECT_NEAR(pose_of(m, rack).position.x(), slide, 1e-9) << angle;
        for (const Knuckle& k : knuckles) {
            const Vec3 rack_end = Vec3(slide, -60, 0) + k.rack_end_local;
            const Vec3 expected = circles_intersection(k.kingpin, k.arm_local.norm(), rack_end, rod, k.side);
            const BodyPose knuckle = pose_of(m, k.body);
            EXPECT_LT((knuckle.world(k.arm_local) - expected).norm(), 1e-9) << angle;
            EXPECT_LT((knuckle.position - k.kingpin).norm(), 1e-9);
            turned = std::max(turned, std::abs(planar_angle_deg(knuckle)));
        }
    }
    EXPECT_GT(turned, 10.0);  // the wheels did steer
}

TEST(Coupling, ConflictingDrivesEndUnconvergedAtTheClosestPose) {
    GearTrain train;
    KJ_ASSERT_OK(kj_joint_set_drive(train.m, train.w1, 40.0));
    KJ_ASSERT_OK(kj_joint_set_drive(train.m, train.w3, 40.0));  // the train asks for 80
    const kj_solve_report r = solve(train.m);
    EXPECT_EQ(r.converged, 0);
    EXPECT_GT(r.residual_mm, 1e-3);  // the drives and the coupling share the miss
    // The wheels stay on their axles: the revolute joints hold exactly.
    EXPECT_LT(pose_of(train.m, 1).position.norm() - 30.0, 1e-9);
}

TEST(Coupling, ALinearCouplingTiesASlideToATurnWithAnOffset) {
    MechanismHandle m;
    const int32_t crank = add_wheel(m, "crank", Vec3::Zero());
    const int32_t track = add_slider(m, "slider", Vec3(0, 50, 0), Vec3::UnitY());
    add_coupling(m, KJ_COUPLING_LINEAR, crank, track, 0.25, 3.0);  // mm per degree, mm
    for (double angle : {0.0, 10.0, -80.0, 370.0}) {
        KJ_ASSERT_OK(kj_joint_set_drive(m, crank, angle));
        ASSERT_TRUE(solve(m).converged);
        EXPECT_NEAR(joint_value(m, track), 0.25 * angle + 3.0, 1e-9) << angle;
    }
}

TEST(Coupling, BadInputIsRefusedAndChangesNothing) {
    MechanismHandle m;
    const int32_t a = add_wheel(m, "a", Vec3::Zero());
    const int32_t b = add_wheel(m, "b", Vec3(10, 0, 0), KJ_WORLD, Vec3(10, 0, 0));
    const int32_t ball = add_body(m, "ball", Vec3(0, 20, 0));
    const int32_t spherical = add_joint(m, joint_def(KJ_JOINT_SPHERICAL, KJ_WORLD, ball, Vec3(0, 20, 0), Vec3::Zero(), Vec3::UnitZ()));

    const auto refused = [&](int32_t type, int32_t ja, int32_t jb, double ratio, kj_status status, const char* words) {
        kj_coupling_def def;
        kj_coupling_def_init(&def, sizeof def);
        def.type = type;
        def.joint_a = ja;
        def.joint_b = jb;
        def.ratio = ratio;
        int32_t out = 77;
        EXPECT_EQ(kj_mechanism_add_coupling(m, &def, &out), status) << words;
        EXPECT_NE(std::string(kj_last_error_message()).find(words), std::string::npos) << kj_last_error_message();
        EXPECT_EQ(out, 77);
        int32_t count = -1;
        kj_mechanism_coupling_count(m, &count);
        EXPECT_EQ(count, 0);
    };
    refused(KJ_COUPLING_GEAR, a, a, 2.0, KJ_ERROR_INVALID_ARGUMENT, "two different joints");
    refused(KJ_COUPLING_GEAR, a, 9, 2.0, KJ_ERROR_OUT_OF_RANGE, "joint_b = 9");
    refused(KJ_COUPLING_GEAR, -1, b, 2.0, KJ_ERROR_OUT_OF_RANGE, "joint_a = -1");
    refused(KJ_COUPLING_GEAR, a, spherical, 2.0, KJ_ERROR_INVALID_ARGUMENT, "no value to couple");
    refused(KJ_COUPLING_GEAR, a, b, 0.0, KJ_ERROR_INVALID_ARGUMENT, "ratio = 0");
    refused(KJ_COUPLING_GEAR, a, b, NAN, KJ_ERROR_INVALID_ARGUMENT, "ratio is not finite");
    refused(KJ_COUPLING_GEAR, a, b, INFINITY, KJ_ERROR_INVALID_ARGUMENT, "ratio is not finite");
    refused(KJ_COUPLING_RACK_AND_PINION, a, b, 2.0, KJ_ERROR_INVALID_ARGUMENT, "joint_b is the rack");
    refused(7, a, b, 2.0, KJ_ERROR_INVALID_ARGUMENT, "KJ_COUPLING_");

    EXPECT_EQ(kj_mechanism_add_coupling(m, nullptr, nullptr), KJ_ERROR_NULL_POINTER);
    kj_coupling_def uninitialised{};
    EXPECT_EQ(kj_mechanism_add_coupling(m, &uninitialised, nullptr), KJ_ERROR_STRUCT_SIZE);
    kj_coupling_def def;
    EXPECT_EQ(kj_coupling_def_init(&def, sizeof def - 8), KJ_ERROR_STRUCT_SIZE);
    KJ_ASSERT_OK(kj_coupling_def_init(&def, sizeof def));
    def.type = KJ_COUPLING_GEAR;
    def.joint_a = a;
    def.joint_b = b;
    def.name = "mesh";
    KJ_ASSERT_OK(kj_mechanism_add_coupling(m, &def, nullptr));
    EXPECT_EQ(kj_mechanism_add_coupling(m, &def, nullptr), KJ_ERROR_DUPLICATE_NAME);
    EXPECT_EQ(kj_mechanism_add_coupling(KJ_NULL_MECHANISM, &def, nullptr), KJ_ERROR_INVALID_HANDLE);
    kj_coupling_def read;
    kj_coupling_def_init(&read, sizeof read);
    EXPECT_EQ(kj_mechanism_get_coupling_def(m, 1, &read), KJ_ERROR_OUT_OF_RANGE);
    KJ_ASSERT_OK(kj_mechanism_get_coupling_def(m, 0, &read));
    EXPECT_STREQ(read.name, "mesh");
    EXPECT_EQ(read.joint_b, b);
    const char* name = nullptr;
    EXPECT_EQ(kj_coupling_type_name(3, &name), KJ_ERROR_INVALID_ARGUMENT);
    KJ_ASSERT_OK(kj_coupling_type_name(KJ_COUPLING_RACK_AND_PINION, &name));
    EXPECT_STREQ(name, "rack_and_pinion");
}

TEST(Coupling, JsonCarriesCouplingsAndTheNewJointsParametersBothWays) {
    const std::string text = R"({"format": "kinematic-joints", "version": 1, "units": {"length": "m", "angle": "rad"},
      "bodies": [{"name": "pinion"}, {"name": "rack", "position": [0, -0.01, 0]}, {"name": "nut", "position": [0, 0.1, 0]}],
      "joints": [{"name": "spin", "type": "revolute", "body_b": "pinion", "drive": 3.141592653589793},
                 {"name": "track", "type": "prismatic", "body_b": "rack", "anchor_a": [0, -0.01, 0], "axis_a": [1, 0, 0]},
                 {"name": "thread", "type": "screw", "body_b": "nut", "anchor_a": [0, 0.1, 0], "lead": 0.002}],
      "couplings": [{"name": "mesh", "type": "rack_and_pinion", "joint_a": "spin", "joint_b": "track", "ratio": 0.06},
                    {"type": "linear", "joint_a": "spin", "joint_b": "thread", "ratio": -1, "offset": 0.5}]})";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char error[256] = "";
    ASSERT_EQ(kj_mechanism_load_json(text.data(), text.size(), &m, error, sizeof error), KJ_OK) << error;
    ASSERT_TRUE(solve(m).converged);
    EXPECT_NEAR(joint_value(m, 1), 30.0, 1e-9);                                          // 60 mm per turn, half a turn
    EXPECT_NEAR(joint_value(m, 2), -180.0 + 0.5 / kDeg, 1e-9);                           // rad to deg
    EXPECT_NEAR(pose_of(m, 2).position.z(), 2.0 * (-180.0 + 0.5 / kDeg) / 360.0, 1e-9);  // the nut on its 2 mm thread
    size_t needed = 0;
    kj_mechanism_save_json(m, nullptr, 0, &needed);
    std::string saved(needed, '\0');
    KJ_ASSERT_OK(kj_mechanism_save_json(m, saved.data(), saved.size(), &needed));
    kj_mechanism_id again = KJ_NULL_MECHANISM;
    ASSERT_EQ(kj_mechanism_load_json(saved.data(), saved.size() - 1, &again, error, sizeof error), KJ_OK) << error << saved;
    int32_t count = 0;
    kj_mechanism_coupling_count(again, &count);
    EXPECT_EQ(count, 2);
    kj_coupling_def def;
    kj_coupling_def_init(&def, sizeof def);
    KJ_ASSERT_OK(kj_mechanism_get_coupling_def(again, 0, &def));
    EXPECT_EQ(def.type, KJ_COUPLING_RACK_AND_PINION);
    EXPECT_NEAR(def.ratio, 60.0, 1e-12);
    kj_joint_def thread;
    kj_joint_def_init(&thread, sizeof thread);
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(again, 2, &thread));
    EXPECT_EQ(thread.type, KJ_JOINT_SCREW);
    EXPECT_NEAR(thread.lead, 2.0, 1e-12);
    ASSERT_TRUE(solve(again).converged);
    EXPECT_NEAR(joint_value(again, 1), 30.0, 1e-9);
    kj_mechanism_destroy(again);
    kj_mechanism_destroy(m);

    const std::string unknown =
        R"({"bodies": [{}, {}], "joints": [{"type": "revolute", "body_b": 0}, {"type": "revolute", "body_b": 1}],
            "couplings": [{"type": "belt", "joint_a": 0, "joint_b": 1}]})";
    EXPECT_EQ(kj_mechanism_load_json(unknown.data(), unknown.size(), &m, error, sizeof error), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(error).find("/couplings/0/type"), std::string::npos) << error;
}

// A caller built against ABI 2 passes a joint def without lead and distance: still served.
TEST(JointDef, AnAbi2SizedDefIsServedWithTheNewFieldsAtTheirDefaults) {
    alignas(kj_joint_def) unsigned char storage[sizeof(kj_joint_def)];
    std::memset(storage, 0xAB, sizeof storage);
    auto* def = reinterpret_cast<kj_joint_def*>(storage);
    KJ_ASSERT_OK(kj_joint_def_init(def, KJ_JOINT_DEF_SIZE_ABI_2));
    EXPECT_EQ(def->struct_size, KJ_JOINT_DEF_SIZE_ABI_2);
    EXPECT_EQ(storage[KJ_JOINT_DEF_SIZE_ABI_2], 0xAB);  // nothing written past the caller's struct
    MechanismHandle m;
    def->body_b = add_body(m, "b", Vec3::Zero());
    def->type = KJ_JOINT_SCREW;  // a screw needs its lead, which this def cannot carry
    EXPECT_EQ(kj_mechanism_add_joint(m, def, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    def->type = KJ_JOINT_REVOLUTE;
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, def, nullptr));
    KJ_ASSERT_OK(kj_mechanism_get_joint_def(m, 0, def));
    EXPECT_EQ(storage[KJ_JOINT_DEF_SIZE_ABI_2], 0xAB);
}

TEST(JointDef, TheNewTypesParametersAreChecked) {
    MechanismHandle m;
    const int32_t b = add_body(m, "b", Vec3::Zero());
    const auto refused = [&](int32_t type, double lead, double distance, const char* words) {
        kj_joint_def def;
        kj_joint_def_init(&def, sizeof def);
        def.type = type;
        def.body_b = b;
        def.lead = lead;
        def.distance = distance;
        EXPECT_EQ(kj_mechanism_add_joint(m, &def, nullptr), KJ_ERROR_INVALID_ARGUMENT) << words;
        EXPECT_NE(std::string(kj_last_error_message()).find(words), std::string::npos) << kj_last_error_message();
        int32_t joints = -1;
        kj_mechanism_joint_count(m, &joints);
        EXPECT_EQ(joints, 0);
    };
    refused(KJ_JOINT_SCREW, 0.0, 0.0, "lead (mm per turn) other than 0");
    refused(KJ_JOINT_SCREW, 1e-9, 0.0, "finer than");
    refused(KJ_JOINT_SCREW, NAN, 0.0, "lead is not finite");
    refused(KJ_JOINT_DISTANCE, 0.0, -4.0, "negative");
    refused(KJ_JOINT_DISTANCE, 0.0, 0.0, "anchors coincide");
    refused(KJ_JOINT_DISTANCE, 0.0, INFINITY, "distance is not finite");
    refused(KJ_JOINT_DISTANCE + 1, 0.0, 0.0, "KJ_JOINT_");
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = KJ_JOINT_POINT_IN_PLANE;
    def.body_b = b;
    int32_t plane = -1;
    KJ_ASSERT_OK(kj_mechanism_add_joint(m, &def, &plane));
    EXPECT_EQ(kj_joint_set_drive(m, plane, 1.0), KJ_ERROR_INVALID_STATE);
    EXPECT_EQ(kj_joint_set_limits(m, plane, 1, 0.0, 1.0), KJ_ERROR_INVALID_STATE);
    double coordinates[6];
    int32_t count = 0;
    EXPECT_EQ(kj_joint_get_coordinates(m, plane, coordinates, 4, &count), KJ_ERROR_CAPACITY);
    KJ_ASSERT_OK(kj_joint_get_coordinates(m, plane, coordinates, 6, &count));
    EXPECT_EQ(count, 5);
    kj_joint_state state{};
    state.struct_size = sizeof state;
    KJ_ASSERT_OK(kj_joint_get_state(m, plane, &state));
    EXPECT_EQ(state.coordinate_count, 5);
}
