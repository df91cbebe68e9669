// Inputs found by fuzzing and by hostile hand-made cases: each call refuses with a status and a message
// and leaves the mechanism as it was, or gives a finite, honest answer.
#include "models.hpp"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

namespace kjtest {
namespace {

struct FourBar {
    MechanismHandle m;
    kjref_fourbar fb{};
    FourBar() { EXPECT_EQ(kjref_build_fourbar(m, 1, &fb), KJ_OK) << kj_last_error_message(); }
};

TEST(Reliability, PinningABodyThatHasATargetIsRefusedAndChangesNothing) {
    FourBar f;
    KJ_ASSERT_OK(kj_mechanism_set_target(f.m, f.fb.coupler, kj_vec3{0, 0, 0}, kj_vec3{10, 20, 0}));
    const std::vector<kj_pose> before = all_poses(f.m);
    EXPECT_EQ(kj_body_set_fixed(f.m, f.fb.coupler, 1), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("target"), std::string::npos) << kj_last_error_message();
    EXPECT_TRUE(same_bits(before, all_poses(f.m)));
    // The mechanism still solves, validates and assembles with its target on a moving body.
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_solve(f.m, &r));
    kj_validation_report v{};
    KJ_ASSERT_OK(kj_mechanism_validate(f.m, &v));
    kj_assembly_report a{};
    KJ_ASSERT_OK(kj_mechanism_assemble(f.m, &a));
    // Once the target is cleared, pinning is allowed.
    KJ_ASSERT_OK(kj_mechanism_clear_target(f.m, f.fb.coupler));
    KJ_ASSERT_OK(kj_body_set_fixed(f.m, f.fb.coupler, 1));
}

TEST(Reliability, PinningEveryBodyAfterATargetIsRefused) {
    FourBar f;
    KJ_ASSERT_OK(kj_mechanism_set_target(f.m, f.fb.rocker, kj_vec3{0, 0, 0}, kj_vec3{150, 90, 0}));
    for (int32_t b : {f.fb.crank, f.fb.coupler}) KJ_ASSERT_OK(kj_body_set_fixed(f.m, b, 1));
    EXPECT_EQ(kj_body_set_fixed(f.m, f.fb.rocker, 1), KJ_ERROR_INVALID_STATE);
    kj_solve_report r{};
    EXPECT_EQ(kj_mechanism_solve(f.m, &r), KJ_OK) << kj_last_error_message();
}

int32_t add_body(kj_mechanism_id m, kj_quat rotation, kj_vec3 position = kj_vec3{0, 0, 0}, kj_status expected = KJ_OK) {
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    def.pose.position = position;
    def.pose.rotation = rotation;
    int32_t id = -1;
    EXPECT_EQ(kj_mechanism_add_body(m, &def, &id), expected) << kj_last_error_message();
    return id;
}

// A crank about `axis` (any length), driven to 30 deg: its body must turn by 30 deg about the unit axis.
double crank_turn_deg(kj_vec3 axis) {
    MechanismHandle m;
    const int32_t crank = add_body(m, kj_quat{0, 0, 0, 1});
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = KJ_JOINT_REVOLUTE;
    def.body_a = KJ_WORLD;
    def.body_b = crank;
    def.axis_a = axis;
    int32_t joint = -1;
    EXPECT_EQ(kj_mechanism_add_joint(m, &def, &joint), KJ_OK) << kj_last_error_message();
    EXPECT_EQ(kj_joint_set_drive(m, joint, 30.0), KJ_OK);
    EXPECT_TRUE(solve(m).converged);
    const Quat q = pose_of(m, crank).rotation;
    return 2.0 * std::atan2(q.vec().norm(), q.w()) / kDeg;
}

TEST(Reliability, HugeButFiniteDirectionsNormaliseExactly) {
    MechanismHandle m;
    const int32_t b = add_body(m, kj_quat{1e200, 0, 0, 1e200});
    const Quat q = pose_of(m, b).rotation;
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_NEAR(q.x(), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(crank_turn_deg(kj_vec3{0, 0, 1e200}), 30.0, 1e-9);
    EXPECT_NEAR(crank_turn_deg(kj_vec3{0, 0, 1e-100}), 30.0, 1e-9);
    kj_pose p{};
    KJ_ASSERT_OK(kj_body_get_pose(m, b, &p));
    p.rotation = kj_quat{0, 1e300, 0, 0};
    KJ_ASSERT_OK(kj_body_set_pose(m, b, &p));
    EXPECT_NEAR(pose_of(m, b).rotation.y(), 1.0, 1e-15);
}

TEST(Reliability, NumbersBeyondTheAcceptedRangeAreRefusedWithTheLimit) {
    MechanismHandle m;
    add_body(m, kj_quat{0, 0, 0, 1}, kj_vec3{1e300, 0, 0}, KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("1e+09"), std::string::npos) << kj_last_error_message();
    FourBar f;
    kj_pose frame{};
    KJ_ASSERT_OK(kj_body_get_pose(f.m, f.fb.frame, &frame));
    const std::vector<kj_pose> before = all_poses(f.m);
    frame.position.x = 1e300;
    EXPECT_EQ(kj_body_set_pose(f.m, f.fb.frame, &frame), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(same_bits(before, all_poses(f.m)));
    kj_joint_def def;
    kj_joint_def_init(&def, sizeof def);
    def.type = KJ_JOINT_SPHERICAL;
    def.body_a = f.fb.crank;
    def.body_b = f.fb.rocker;
    def.anchor_a = kj_vec3{0, 0, 1e300};
    int32_t joint = -1;
    EXPECT_EQ(kj_mechanism_add_joint(f.m, &def, &joint), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_joint_set_drive(f.m, f.fb.ground_crank, 1e300), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_mechanism_set_target(f.m, f.fb.coupler, kj_vec3{0, 0, 0}, kj_vec3{1e300, 0, 0}), KJ_ERROR_INVALID_ARGUMENT);
    // Limits are checked whether or not they are in use.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(kj_joint_set_limits(f.m, f.fb.rocker_ground, 0, nan, 10.0), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_joint_set_limits(f.m, f.fb.rocker_ground, 0, 20.0, 10.0), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_TRUE(same_bits(before, all_poses(f.m)));
    EXPECT_TRUE(solve(f.m).converged);
}

TEST(Reliability, SettingsOutsideTheirDocumentedRangesAreRefused) {
    FourBar f;
    kj_solver_settings good;
    kj_solver_settings_init(&good, sizeof good);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(f.m, &good));
    auto refused = [&](auto change) {
        kj_solver_settings s = good;
        change(s);
        const kj_status status = kj_mechanism_set_solver_settings(f.m, &s);
        kj_solver_settings now;
        kj_solver_settings_init(&now, sizeof now);
        kj_mechanism_get_solver_settings(f.m, &now);
        return status == KJ_ERROR_INVALID_ARGUMENT && now.max_substeps == good.max_substeps &&
               now.max_drive_step_deg == good.max_drive_step_deg && now.max_iterations == good.max_iterations;
    };
    // One solve's work is bounded by these: no setting may make it run for ever.
    EXPECT_TRUE(refused([](kj_solver_settings& s) { s.max_substeps = 2147483647; }));
    EXPECT_TRUE(refused([](kj_solver_settings& s) { s.max_drive_step_deg = 1e-300; }));
    EXPECT_TRUE(refused([](kj_solver_settings& s) { s.max_drive_step_mm = 1e-300; }));
    EXPECT_TRUE(refused([](kj_solver_settings& s) { s.max_iterations = 100000; }));
    EXPECT_TRUE(refused([](kj_solver_settings& s) { s.tolerance_mm = 1e300; }));
    // The edges of the ranges are accepted.
    kj_solver_settings edge = good;
    edge.max_substeps = 10000;
    edge.max_iterations = 1000;
    edge.max_drive_step_deg = 1e-3;
    edge.max_drive_step_mm = 1e-3;
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(f.m, &edge));
}

TEST(Reliability, NamesMustBeValidUtf8) {
    FourBar f;
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    int32_t id = -1;
    for (const char* bad : {"x\xff\xfe", "\xc3", "\xe2\x82", "\xed\xa0\x80", "\xc0\xaf"}) {
        def.name = bad;
        EXPECT_EQ(kj_mechanism_add_body(f.m, &def, &id), KJ_ERROR_INVALID_ARGUMENT) << "accepted a name that is not UTF-8";
        EXPECT_NE(std::string(kj_last_error_message()).find("UTF-8"), std::string::npos);
    }
    def.name = "Gr\xc3\xbc\xc3\x9f \xe2\x9c\x93 \xf0\x9f\xa6\xbe";  // two-, three- and four-byte characters
    KJ_ASSERT_OK(kj_mechanism_add_body(f.m, &def, &id));
    size_t needed = 0;
    EXPECT_EQ(kj_mechanism_save_json(f.m, nullptr, 0, &needed), KJ_ERROR_CAPACITY);
    std::string text(needed, '\0');
    KJ_ASSERT_OK(kj_mechanism_save_json(f.m, text.data(), text.size(), &needed));
}

// Name lookups are a hash map (100,000 named bodies took 16 s to add through the linear scan); every
// name is still found and a duplicate still refused.
TEST(Reliability, ManyNamesAreFoundAndDuplicatesRefused) {
    MechanismHandle m;
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    for (int k = 0; k < 5000; ++k) {
        const std::string name = "body " + std::to_string(k);
        def.name = name.c_str();
        int32_t id = -1;
        KJ_ASSERT_OK(kj_mechanism_add_body(m, &def, &id));
    }
    for (int k = 0; k < 5000; k += 7) {
        int32_t found = -1;
        KJ_ASSERT_OK(kj_mechanism_find_body(m, ("body " + std::to_string(k)).c_str(), &found));
        EXPECT_EQ(found, k);
    }
    def.name = "body 4321";
    int32_t id = -1;
    EXPECT_EQ(kj_mechanism_add_body(m, &def, &id), KJ_ERROR_DUPLICATE_NAME);
    int32_t count = 0;
    KJ_ASSERT_OK(kj_mechanism_body_count(m, &count));
    EXPECT_EQ(count, 5000);
}

kj_status import_urdf_status(const std::string& text, std::string& message) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[1024] = "";
    const kj_status status = kj_mechanism_import_urdf(text.data(), text.size(), &m, notes, sizeof notes);
    message = notes;
    if (status == KJ_OK) kj_mechanism_destroy(m);
    return status;
}

std::string urdf_joint(const std::string& name, const std::string& parent, const std::string& child) {
    std::ostringstream s;
    s << "<joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\"" << child
      << "\"/><axis xyz=\"0 0 1\"/><origin xyz=\"0.1 0 0\"/></joint>";
    return s.str();
}

TEST(Reliability, UrdfJointsThatNoRootReachesAreErrorsNotDropped) {
    std::string message;
    const std::string links = R"(<link name="base"/><link name="a"/><link name="b"/>)";
    // a -> b -> a beside the root: no path from the root places them.
    EXPECT_EQ(
        import_urdf_status("<robot name=\"r\">" + links + urdf_joint("ab", "a", "b") + urdf_joint("ba", "b", "a") + "</robot>", message),
        KJ_ERROR_PARSE);
    EXPECT_NE(message.find("cycle"), std::string::npos) << message;
    EXPECT_EQ(
        import_urdf_status(R"(<robot name="r"><link name="base"/><link name="a"/>)" + urdf_joint("aa", "a", "a") + "</robot>", message),
        KJ_ERROR_PARSE);
    EXPECT_NE(message.find("itself"), std::string::npos) << message;
}

TEST(Reliability, UrdfChainsAreReadWithoutRecursion) {
    // 20,000 links overflowed the stack when each link was placed by a recursive call (1.1 KB each).
    std::ostringstream urdf;
    urdf << R"(<robot name="r"><link name="l0"/>)";
    constexpr int kLinks = 20000;
    for (int k = 1; k < kLinks; ++k) {
        std::ostringstream joint, parent, child;
        joint << 'j' << k;
        parent << 'l' << k - 1;
        child << 'l' << k;
        urdf << "<link name=\"" << child.str() << "\"/>" << urdf_joint(joint.str(), parent.str(), child.str());
    }
    urdf << "</robot>";
    const std::string text = urdf.str();
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[256];
    ASSERT_EQ(kj_mechanism_import_urdf(text.data(), text.size(), &m, notes, sizeof notes), KJ_OK) << notes;
    int32_t bodies = 0, joints = 0;
    KJ_ASSERT_OK(kj_mechanism_body_count(m, &bodies));
    KJ_ASSERT_OK(kj_mechanism_joint_count(m, &joints));
    EXPECT_EQ(bodies, kLinks);
    EXPECT_EQ(joints, kLinks - 1);
    // The last link sits 0.1 m further along x per joint, in mm.
    EXPECT_NEAR(pose_of(m, kLinks - 1).position.x(), 100.0 * (kLinks - 1), 1e-6 * kLinks);
    kj_mechanism_destroy(m);
}

// Two threads on one mechanism are outside the contract, but destroy racing a solve must not free
// the mechanism under it: it is refused while the solve runs, and the solve's later calls see a
// stale id.
TEST(Reliability, DestroyRacingASolveIsRefusedNotAUseAfterFree) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    KJ_ASSERT_OK(kj_mechanism_create(&m));
    kjref_scissor sc{};
    KJ_ASSERT_OK(kjref_build_scissor(m, 30, &sc));
    std::atomic<bool> destroyed{false};
    std::atomic<int> solves{0};
    std::thread solver([&] {
        for (int k = 0; !destroyed.load(); ++k) {
            kj_joint_set_drive(m, sc.span_drive, 866.0 + 20.0 * std::sin(0.1 * k));
            kj_solve_report r{};
            const kj_status status = kj_mechanism_solve(m, &r);
            if (status == KJ_OK)
                solves.fetch_add(1);
            else
                EXPECT_EQ(status, KJ_ERROR_INVALID_HANDLE);
        }
    });
    int refusals = 0;
    while (solves.load() < 3) std::this_thread::yield();
    for (;;) {
        const kj_status status = kj_mechanism_destroy(m);
        if (status == KJ_OK) break;
        EXPECT_EQ(status, KJ_ERROR_INVALID_STATE);
        ++refusals;
    }
    destroyed.store(true);
    solver.join();
    kj_solve_report r{};
    EXPECT_EQ(kj_mechanism_solve(m, &r), KJ_ERROR_INVALID_HANDLE);
    // A mechanism that no other call is using is destroyed at once.
    kj_mechanism_id quiet = KJ_NULL_MECHANISM;
    KJ_ASSERT_OK(kj_mechanism_create(&quiet));
    KJ_ASSERT_OK(kjref_build_scissor(quiet, 3, &sc));
    solve(quiet);
    KJ_ASSERT_OK(kj_mechanism_destroy(quiet));
    RecordProperty("refusals", refusals);
}

int thread_count() {
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) n += entry.is_directory() ? 1 : 0;
    return n;
}

TEST(Reliability, BatchThreadsAreCappedAtTheDocumentedMaximum) {
    KJ_ASSERT_OK(kj_shutdown());
    const int before = thread_count();
    std::vector<std::unique_ptr<FourBar>> fleet;
    std::vector<kj_mechanism_id> ids;
    for (int k = 0; k < 100; ++k) {
        fleet.push_back(std::make_unique<FourBar>());
        ids.push_back(fleet.back()->m);
    }
    std::vector<kj_solve_report> reports(ids.size());
    reports[0].struct_size = sizeof(kj_solve_report);
    KJ_ASSERT_OK(kj_solve_batch(ids.data(), static_cast<int32_t>(ids.size()), 30000, reports.data()));
    EXPECT_LE(thread_count() - before, KJ_MAX_BATCH_THREADS);
    for (const kj_solve_report& r : reports) EXPECT_TRUE(r.converged);
    KJ_ASSERT_OK(kj_shutdown());
}

// A serial chain of revolute links along x, each joint at its link's start; all joints about z.
struct SerialChain {
    MechanismHandle m;
    int links = 0;
    double link_mm = 0.0;
    SerialChain(int count, double length) : links(count), link_mm(length) {
        kj_body_def body;
        kj_body_def_init(&body, sizeof body);
        kj_joint_def joint;
        kj_joint_def_init(&joint, sizeof joint);
        for (int k = 0; k < count; ++k) {
            body.pose.position = {k * length, 0, 0};
            int32_t id = -1;
            EXPECT_EQ(kj_mechanism_add_body(m, &body, &id), KJ_OK);
            joint.body_a = k == 0 ? KJ_WORLD : k - 1;
            joint.body_b = k;
            joint.anchor_a = {k == 0 ? 0.0 : length, 0, 0};
            joint.anchor_b = {0, 0, 0};
            EXPECT_EQ(kj_mechanism_add_joint(m, &joint, &id), KJ_OK);
        }
    }
    // Link k after every joint turned by `deg`: at the sum of the previous links, turned (k+1) deg.
    Eigen::Vector3d closed_form_start(int k, double deg) const {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (int i = 0; i < k; ++i) {
            const double angle = (i + 1) * deg * M_PI / 180.0;
            p += link_mm * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
        }
        return p;
    }
};

TEST(Reliability, LongSerialChainsAreReachedExactly) {
    // 1,000 links each driven by 1 deg were reported unreachable (300 converged): the bodies the
    // drives determine are placed by forward kinematics before Newton starts.
    SerialChain chain(1000, 10.0);
    std::vector<int32_t> joints(1000);
    std::vector<double> values(1000, 1.0);
    for (int k = 0; k < 1000; ++k) joints[k] = k;
    KJ_ASSERT_OK(kj_mechanism_set_drive_values(chain.m, joints.data(), values.data(), 1000));
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_solve(chain.m, &r));
    EXPECT_TRUE(r.converged) << "residual " << r.residual_mm;
    // Placed exactly, the chain needs no Newton iteration (it took 64 sub-steps and 196 iterations).
    EXPECT_EQ(r.substeps, 1);
    EXPECT_LE(r.iterations, 1);
    for (int k : {1, 10, 500, 999}) {
        EXPECT_LT((pose_of(chain.m, k).position - chain.closed_form_start(k, 1.0)).norm(), 1e-8) << "link " << k;
    }
    // Driven further, a whole turn and a half of the chain's end: still exact.
    std::fill(values.begin(), values.end(), 1.5);
    KJ_ASSERT_OK(kj_mechanism_set_drive_values(chain.m, joints.data(), values.data(), 1000));
    KJ_ASSERT_OK(kj_mechanism_solve(chain.m, &r));
    EXPECT_TRUE(r.converged) << "residual " << r.residual_mm;
    EXPECT_LT((pose_of(chain.m, 999).position - chain.closed_form_start(999, 1.5)).norm(), 1e-8);
}

TEST(Reliability, ADrivenOpenChainOnALoopIsPlacedAndTheLoopStillCloses) {
    // The four-bar's coupler carries a three-link driven arm: the arm is an open chain on a loop body.
    FourBar f;
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    kj_joint_def joint;
    kj_joint_def_init(&joint, sizeof joint);
    int32_t previous = f.fb.coupler;
    const kj_pose coupler = all_poses(f.m)[static_cast<size_t>(f.fb.coupler)];
    const Eigen::Quaterniond coupler_rotation(coupler.rotation.w, coupler.rotation.x, coupler.rotation.y, coupler.rotation.z);
    std::vector<int32_t> arm_joints;
    for (int k = 0; k < 3; ++k) {
        // Link k starts 20 mm along the coupler's x per link before it, in line with the coupler.
        const Eigen::Vector3d start = pose_of(f.m, f.fb.coupler).position + coupler_rotation * Eigen::Vector3d(20.0 * k, 0, 0);
        body.pose = coupler;
        body.pose.position = {start.x(), start.y(), start.z()};
        int32_t id = -1;
        KJ_ASSERT_OK(kj_mechanism_add_body(f.m, &body, &id));
        joint.body_a = previous;
        joint.body_b = id;
        joint.anchor_a = {k == 0 ? 0.0 : 20.0, 0, 0};
        joint.anchor_b = {0, 0, 0};
        int32_t jid = -1;
        KJ_ASSERT_OK(kj_mechanism_add_joint(f.m, &joint, &jid));
        arm_joints.push_back(jid);
        previous = id;
    }
    for (int32_t j : arm_joints) KJ_ASSERT_OK(kj_joint_set_drive(f.m, j, 30.0));
    KJ_ASSERT_OK(kj_joint_set_drive(f.m, f.fb.ground_crank, 75.0));
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_solve(f.m, &r));
    EXPECT_TRUE(r.converged) << "residual " << r.residual_mm;
    for (int32_t j : arm_joints) {
        double value = 0.0;
        KJ_ASSERT_OK(kj_joint_get_value(f.m, j, &value));
        EXPECT_NEAR(value, 30.0, 1e-9);
    }
}

// A value past the accepted range in a later entry was refused only after the earlier entries'
// drives had been set (the range was checked per entry while setting).
TEST(Reliability, SetDriveValuesRefusedAsAWholeChangesNoDrive) {
    MechanismHandle m;
    kjref_slidercrank sc{};
    KJ_ASSERT_OK(kjref_build_slidercrank(m, &sc));
    kj_joint_state before{};
    KJ_ASSERT_OK(kj_joint_get_state(m, sc.ground_crank, &before));
    const int32_t joints[2] = {sc.ground_crank, sc.slider_track};
    const double values[2] = {120.0, 2e9};  // the slide is 2e9 mm: beyond the accepted +-1e9
    EXPECT_EQ(kj_mechanism_set_drive_values(m, joints, values, 2), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("1e+09"), std::string::npos) << kj_last_error_message();
    kj_joint_state after{};
    KJ_ASSERT_OK(kj_joint_get_state(m, sc.ground_crank, &after));
    EXPECT_EQ(after.driven, before.driven);
    EXPECT_EQ(after.drive_request, before.drive_request) << "the first entry's drive was set by a refused call";
}

// ---- Limits: each input past one is refused with a message that names it ---------------------------

std::string message_of_json_load(const std::string& text, kj_status& status) {
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char message[512] = "";
    status = kj_mechanism_load_json(text.data(), text.size(), &m, message, sizeof message);
    if (status == KJ_OK) kj_mechanism_destroy(m);
    return message;
}

TEST(InputLimits, NamesLongerThanTheLimitAreRefused) {
    FourBar f;
    kj_body_def body;
    kj_body_def_init(&body, sizeof body);
    const std::string longest(KJ_MAX_NAME_BYTES, 'n'), too_long(KJ_MAX_NAME_BYTES + 1, 'n');
    int32_t id = -1;
    body.name = longest.c_str();
    KJ_ASSERT_OK(kj_mechanism_add_body(f.m, &body, &id));
    body.name = too_long.c_str();
    EXPECT_EQ(kj_mechanism_add_body(f.m, &body, &id), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find(std::to_string(KJ_MAX_NAME_BYTES)), std::string::npos) << kj_last_error_message();
    kj_joint_def joint;
    kj_joint_def_init(&joint, sizeof joint);
    joint.body_a = KJ_WORLD;
    joint.body_b = id;
    joint.name = too_long.c_str();
    EXPECT_EQ(kj_mechanism_add_joint(f.m, &joint, &id), KJ_ERROR_INVALID_ARGUMENT);
}

TEST(InputLimits, FilesLargerThanTheLimitAreRefusedBeforeParsing) {
    std::string text = read_text(std::string(KJ_EXAMPLES_DIR) + "/fourbar.json");
    text.append(KJ_MAX_FILE_BYTES + 1 - text.size(), ' ');  // valid JSON, one byte too long
    kj_status status = KJ_OK;
    const std::string message = message_of_json_load(text, status);
    EXPECT_EQ(status, KJ_ERROR_PARSE);
    EXPECT_NE(message.find("MiB"), std::string::npos) << message;
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char notes[256] = "";
    EXPECT_EQ(kj_mechanism_import_urdf(text.data(), text.size(), &m, notes, sizeof notes), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(notes).find("MiB"), std::string::npos) << notes;
}

TEST(InputLimits, DeeplyNestedJsonIsAParseErrorNotACrash) {
    const std::string deep = "{\"comment\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    kj_status status = KJ_OK;
    const std::string message = message_of_json_load(deep, status);
    EXPECT_EQ(status, KJ_ERROR_PARSE);
    EXPECT_NE(message.find("nest"), std::string::npos) << message;
}

TEST(InputLimits, DeeplyNestedXmlNamesTheDepthLimit) {
    std::string mjcf = "<mujoco><worldbody>";
    for (int k = 0; k < KJ_MAX_XML_DEPTH; ++k) mjcf += "<body><joint type=\"hinge\"/>";
    for (int k = 0; k < KJ_MAX_XML_DEPTH; ++k) mjcf += "</body>";
    mjcf += "</worldbody></mujoco>";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char message[512] = "";
    EXPECT_EQ(kj_mechanism_import_mjcf(mjcf.data(), mjcf.size(), nullptr, &m, message, sizeof message), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(message).find(std::to_string(KJ_MAX_XML_DEPTH)), std::string::npos) << message;
}

std::string sdformat_chain(int links) {
    std::ostringstream s;
    s << R"(<?xml version="1.0"?><sdf version="1.9"><model name="chain"><link name="l0"/>)"
      << R"(<joint name="j0" type="fixed"><parent>world</parent><child>l0</child></joint>)";
    for (int k = 1; k < links; ++k) {
        s << "<link name=\"l" << k << "\"><pose relative_to=\"l" << k - 1 << "\">0.1 0 0 0 0 0</pose></link>"
          << "<joint name=\"j" << k << "\" type=\"revolute\"><pose relative_to=\"l" << k << "\"/><parent>l" << k - 1 << "</parent><child>l"
          << k << "</child><axis><xyz>0 0 1</xyz></axis></joint>";
    }
    s << "</model></sdf>";
    return s.str();
}

TEST(InputLimits, SdformatFilesPastTheLinkLimitAreRefusedBeforeLibsdformat) {
    // libsdformat took 19 s and gigabytes for 2,000 links: the count is checked on the text first.
    const std::string text = sdformat_chain(KJ_MAX_SDFORMAT_LINKS + 1);
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char message[512] = "";
    EXPECT_EQ(kj_mechanism_import_sdformat(text.data(), text.size(), &m, message, sizeof message), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(message).find(std::to_string(KJ_MAX_SDFORMAT_LINKS)), std::string::npos) << message;
    // Below the limit the same chain imports, or, in a build without libsdformat, is refused for that.
    const std::string small = sdformat_chain(8);
    const kj_status status = kj_mechanism_import_sdformat(small.data(), small.size(), &m, message, sizeof message);
    if (!KJ_TEST_WITH_SDFORMAT) {
        EXPECT_EQ(status, KJ_ERROR_INVALID_STATE);
        EXPECT_NE(std::string(message).find("SDFormat import"), std::string::npos) << message;
        return;
    }
    ASSERT_EQ(status, KJ_OK) << message;
    kj_mechanism_destroy(m);
}

TEST(InputLimits, SdformatIncludesAreRefused) {
    // An <include> would make libsdformat read other files (or ask a model server) on the host's behalf.
    const std::string text = R"(<?xml version="1.0"?><sdf version="1.9"><model name="m"><include><uri>model://x</uri></include>)"
                             R"(<link name="a"/></model></sdf>)";
    kj_mechanism_id m = KJ_NULL_MECHANISM;
    char message[512] = "";
    const kj_status status = kj_mechanism_import_sdformat(text.data(), text.size(), &m, message, sizeof message);
    if (status == KJ_ERROR_INVALID_STATE) GTEST_SKIP() << "no SDFormat plugin in this build";
    EXPECT_EQ(status, KJ_ERROR_PARSE);
    EXPECT_NE(std::string(message).find("include"), std::string::npos) << message;
}

#if !defined(__SANITIZE_ADDRESS__)  // a million bodies: seconds and a gigabyte under ASan
TEST(InputLimits, TheLargestMechanismIsTheDocumentedBodyCount) {
    MechanismHandle m;
    kj_body_def def;
    kj_body_def_init(&def, sizeof def);
    int32_t id = -1;
    for (int k = 0; k < KJ_MAX_BODIES; ++k) ASSERT_EQ(kj_mechanism_add_body(m, &def, &id), KJ_OK) << kj_last_error_message();
    EXPECT_EQ(kj_mechanism_add_body(m, &def, &id), KJ_ERROR_INVALID_STATE);
    EXPECT_NE(std::string(kj_last_error_message()).find("bodies"), std::string::npos) << kj_last_error_message();
}
#endif

}  // namespace
}  // namespace kjtest
