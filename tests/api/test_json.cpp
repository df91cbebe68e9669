// The JSON format: save then load gives a bit-identical mechanism and bit-identical solves; files in
// other units describe the same mechanism; bad files name the position and create nothing.
#include "support.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace kjtest {
namespace {

std::string save(kj_mechanism_id m) {
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_save_json(m, nullptr, 0, &needed), KJ_ERROR_CAPACITY);
    std::string text(needed, '\0');
    EXPECT_EQ(kj_mechanism_save_json(m, text.data(), text.size(), &needed), KJ_OK) << kj_last_error_message();
    text.resize(needed - 1);
    return text;
}

kj_mechanism_id load(const std::string& text) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char error[512];
    EXPECT_EQ(kj_mechanism_load_json(text.data(), text.size(), &m, error, sizeof error), KJ_OK) << error;
    return m;
}

// The error a bad file gives; the out id must stay untouched.
std::string load_error(const std::string& text) {
    kj_mechanism_id m = 12345;
    char error[512] = "unset";
    EXPECT_EQ(kj_mechanism_load_json(text.data(), text.size(), &m, error, sizeof error), KJ_ERROR_PARSE) << text;
    EXPECT_EQ(m, 12345u);
    EXPECT_STREQ(error, kj_last_error_message());
    return error;
}

TEST(Json, Delta19RoundTripSolvesBitIdentically) {
    MechanismHandle original;
    kjref_delta19 d;
    KJ_ASSERT_OK(kjref_build_delta19(original, &d));
    kj_solver_settings s;
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(original, &s));
    s.max_drive_step_deg = 3.3;  // a value whose radians do not convert back to the same degrees by arithmetic alone
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(original, &s));
    KJ_ASSERT_OK(kj_joint_set_limits(original, d.motor[1], 1, -44.4, 71.7));
    const std::string text = save(original);
    const kj_mechanism_id loaded = load(text);
    EXPECT_EQ(save(loaded), text);  // the file is a fixed point
    kj_solver_settings t;
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(loaded, &t));
    EXPECT_EQ(std::memcmp(&s, &t, sizeof s), 0);
    for (int k = 0; k < 60; ++k) {
        double q[3], tcp;
        kjref_delta19_forward_step(k, 0.0, q, &tcp);
        for (kj_mechanism_id m : {static_cast<kj_mechanism_id>(original), loaded}) {
            for (int i = 0; i < 3; ++i) KJ_ASSERT_OK(kj_joint_set_drive(m, d.motor[i], q[i]));
            KJ_ASSERT_OK(kj_joint_set_drive(m, d.tcp_rot, tcp));
            ASSERT_TRUE(solve(m).converged);
        }
        ASSERT_TRUE(same_bits(all_poses(original), all_poses(loaded))) << "step " << k;
    }
    kj_mechanism_destroy(loaded);
}

TEST(Json, DrivesAndLimitsSurviveTheFile) {
    MechanismHandle original;
    kjref_fourbar f;
    KJ_ASSERT_OK(kjref_build_fourbar(original, 1, &f));
    KJ_ASSERT_OK(kj_joint_set_drive(original, f.ground_crank, 97.3));
    const kj_mechanism_id loaded = load(save(original));
    kj_joint_state a, b;
    KJ_ASSERT_OK(kj_joint_get_state(original, f.ground_crank, &a));
    KJ_ASSERT_OK(kj_joint_get_state(loaded, f.ground_crank, &b));
    EXPECT_EQ(b.driven, 1);
    EXPECT_EQ(b.drive_request, 97.3);
    EXPECT_EQ(a.drive_request, b.drive_request);
    solve(original);
    solve(loaded);
    EXPECT_TRUE(same_bits(all_poses(original), all_poses(loaded)));
    kj_mechanism_destroy(loaded);
}

// A slider crank written by hand in metres and radians: the same mechanism as in mm and degrees.
TEST(Json, UnitsInTheFileAreHonoured) {
    const std::string metres = R"({"format": "kinematic-joints", "version": 1, "units": {"length": "m", "angle": "rad"},
      "bodies": [{"name": "crank"}, {"name": "rod", "position": [0, 0.05, 0]}, {"name": "slider", "position": [0.141421356237309515, 0, 0]}],
      "joints": [
        {"name": "crank_pivot", "type": "revolute", "body_b": "crank", "axis_a": [0, 0, 1], "drive": 0.5},
        {"type": "revolute", "body_a": "crank", "body_b": "rod", "anchor_a": [0, 0.05, 0], "axis_a": [0, 0, 1]},
        {"type": "revolute", "body_a": "rod", "body_b": "slider", "anchor_a": [0.141421356237309515, -0.05, 0], "axis_a": [0, 0, 1]},
        {"name": "slide", "type": "prismatic", "body_a": null, "body_b": "slider", "anchor_a": [0.141421356237309515, 0, 0], "axis_a": [1, 0, 0], "limits": [-0.3, 0.3]}]})";
    const kj_mechanism_id m = load(metres);
    int32_t slide = -1, crank = -1;
    KJ_ASSERT_OK(kj_mechanism_find_joint(m, "slide", &slide));
    KJ_ASSERT_OK(kj_mechanism_find_joint(m, "crank_pivot", &crank));
    kj_joint_state state;
    KJ_ASSERT_OK(kj_joint_get_state(m, crank, &state));
    EXPECT_DOUBLE_EQ(state.drive_request, 0.5 * 180.0 / M_PI);
    ASSERT_TRUE(solve(m).converged);
    // Slider-crank closed form, in mm: crank 50 assembled at 90 deg, turned by 0.5 rad.
    const double r = 50, l = 150, th = M_PI / 2 + 0.5;
    const double x = r * std::cos(th) + std::sqrt(l * l - r * r * std::sin(th) * std::sin(th));
    EXPECT_NEAR(joint_value(m, slide), x - std::sqrt(l * l - r * r), 1e-9);
    kj_mechanism_destroy(m);
}

TEST(Json, BadFilesNameThePositionAndCreateNothing) {
    EXPECT_NE(load_error("{\"bodies\": [\n  {\"name\": \"a\",}\n]}").find("line 2"), std::string::npos);
    EXPECT_NE(load_error(R"({"joints": [{"type": "hinge"}]})").find("/joints/0/type"), std::string::npos);
    EXPECT_NE(load_error(R"({"joints": [{"type": "revolute", "body_b": "missing"}]})").find("no body is named 'missing'"),
              std::string::npos);
    EXPECT_NE(
        load_error(R"({"bodies": [{"name": "a"}], "joints": [{"type": "revolute", "body_a": "a", "body_b": "a"}]})").find("/joints/0"),
        std::string::npos);
    EXPECT_NE(load_error(R"({"bodies": [{"name": "a"}], "joints": [{"type": "revolute", "body_b": "a", "axis_a": [0, 0, 0]}]})")
                  .find("/joints/0"),
              std::string::npos);
    EXPECT_NE(load_error(R"({"bodies": [{"name": "a", "mass": 3}]})").find("unknown key 'mass'"), std::string::npos);
    EXPECT_NE(load_error(R"({"units": {"length": "inch"}})").find("/units/length"), std::string::npos);
    EXPECT_NE(load_error(R"({"format": "urdf"})").find("/format"), std::string::npos);
    EXPECT_NE(load_error(R"({"bodies": [{"position": [1, 2]}]})").find("/bodies/0/position"), std::string::npos);
    EXPECT_NE(load_error("[1, 2, 3]").find("expected an object"), std::string::npos);
}

TEST(Json, OutOfRangeNumbersAreErrorsThatNameTheField) {
    const std::string two_bodies = R"("bodies": [{"name": "a"}, {"name": "b"}])";
    EXPECT_NE(load_error("{" + two_bodies + R"(, "joints": [{"type": "revolute", "body_a": 4294967296, "body_b": 4294967297}]})")
                  .find("/joints/0/body_a"),
              std::string::npos);
    EXPECT_NE(load_error(R"({"version": 4294967297})").find("/version"), std::string::npos);
    EXPECT_NE(load_error(R"({"solver": {"max_iterations": 4294967346}})").find("/solver/max_iterations"), std::string::npos);
    EXPECT_NE(load_error(R"({"solver": {"max_iterations": -9223372036854775807}})").find("/solver/max_iterations"), std::string::npos);
    // Beyond double's range: the file's parse error, with its position.
    EXPECT_NE(load_error(R"({"bodies": [{"position": [1e400, 0, 0]}]})").find("line 1"), std::string::npos);
}

TEST(Json, ArgumentsAreChecked) {
    kj_mechanism_id m = 0;
    EXPECT_EQ(kj_mechanism_load_json(nullptr, 3, &m, nullptr, 0), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_mechanism_load_json("{}", 2, nullptr, nullptr, 0), KJ_ERROR_NULL_POINTER);
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_save_json(KJ_NULL_MECHANISM, nullptr, 0, &needed), KJ_ERROR_INVALID_HANDLE);
    MechanismHandle empty;
    EXPECT_EQ(kj_mechanism_save_json(empty, nullptr, 0, nullptr), KJ_ERROR_NULL_POINTER);
    char small[8] = "keep";
    EXPECT_EQ(kj_mechanism_save_json(empty, small, sizeof small, &needed), KJ_ERROR_CAPACITY);
    EXPECT_STREQ(small, "keep");
    EXPECT_GT(needed, sizeof small);
}

// Each joint type's name, as kj_joint_type_name gives it, is what a saved file says and what a file
// is read by; the type comes back the same.
TEST(Json, JointTypeNamesAreTheFilesSpelling) {
    for (int32_t type = KJ_JOINT_REVOLUTE; type <= KJ_JOINT_DISTANCE; ++type) {
        const char* name = nullptr;
        KJ_ASSERT_OK(kj_joint_type_name(type, &name));
        ASSERT_NE(name, nullptr);
        MechanismHandle m;
        kj_body_def body;
        kj_body_def_init(&body, sizeof body);
        int32_t b = -1;
        KJ_ASSERT_OK(kj_mechanism_add_body(m, &body, &b));
        kj_joint_def joint;
        kj_joint_def_init(&joint, sizeof joint);
        joint.type = type;
        joint.body_a = KJ_WORLD;
        joint.body_b = b;
        joint.axis_b = type == KJ_JOINT_UNIVERSAL ? kj_vec3{1, 0, 0} : kj_vec3{0, 0, 0};
        joint.lead = type == KJ_JOINT_SCREW ? 3.0 : 0.0;
        joint.distance = type == KJ_JOINT_DISTANCE ? 5.0 : 0.0;
        int32_t j = -1;
        KJ_ASSERT_OK(kj_mechanism_add_joint(m, &joint, &j));
        const std::string text = save(m);
        EXPECT_NE(text.find(std::string("\"type\": \"") + name + "\""), std::string::npos) << text;
        const kj_mechanism_id copy = load(text);
        kj_joint_state state{};
        KJ_ASSERT_OK(kj_joint_get_state(copy, 0, &state));
        EXPECT_EQ(state.type, type) << name;
        kj_mechanism_destroy(copy);
    }
    const char* untouched = "untouched";
    const std::string all_types =
        "revolute, prismatic, spherical, universal, cylindrical, planar, screw, point_on_line, point_in_plane or distance";
    for (int32_t unknown : {-1, KJ_JOINT_DISTANCE + 1, 1000}) {
        EXPECT_EQ(kj_joint_type_name(unknown, &untouched), KJ_ERROR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(kj_last_error_message()).find(all_types), std::string::npos) << kj_last_error_message();
    }
    EXPECT_STREQ(untouched, "untouched");
    EXPECT_EQ(kj_joint_type_name(KJ_JOINT_REVOLUTE, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_NE(load_error(R"({"format": "kinematic-joints", "version": 1, "bodies": [{"name": "b"}],
                            "joints": [{"type": "hinge", "body_b": "b"}]})")
                  .find("unknown joint type 'hinge' (" + all_types + ")"),
              std::string::npos);
}

}  // namespace
}  // namespace kjtest
