// The linear backends (kj_solver_settings.linear_backend): the block Cholesky, CHOLMOD and dense
// Eigen solve the same Newton systems, so every reference mechanism follows the same trajectory on
// each, to within the solve tolerance; the setting is checked, read back and saved.
#include "support.hpp"

#include <functional>
#include <string>
#include <vector>

namespace kjtest {
namespace {

constexpr int32_t kBackends[] = {KJ_LINEAR_BACKEND_BLOCK_CHOLESKY, KJ_LINEAR_BACKEND_CHOLMOD, KJ_LINEAR_BACKEND_DENSE};

void use_backend(kj_mechanism_id m, int32_t backend) {
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(m, &s));
    s.linear_backend = backend;
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(m, &s));
}

double largest_gap_mm(const std::vector<kj_pose>& a, const std::vector<kj_pose>& b) {
    double gap = 0.0;
    for (size_t k = 0; k < a.size(); ++k) {
        const Vec3 d(a[k].position.x - b[k].position.x, a[k].position.y - b[k].position.y, a[k].position.z - b[k].position.z);
        gap = std::max(gap, d.norm());
    }
    return gap;
}

// A reference mechanism and a trajectory of its drives: build returns the drives step k sets.
struct Trajectory {
    std::string name;
    std::function<std::vector<int32_t>(kj_mechanism_id)> build;
    std::function<void(kj_mechanism_id, const std::vector<int32_t>&, int)> step;
    int steps;
};

std::vector<Trajectory> reference_trajectories() {
    std::vector<Trajectory> out;
    out.push_back({"fourbar",
                   [](kj_mechanism_id m) {
                       kjref_fourbar f;
                       EXPECT_EQ(kjref_build_fourbar(m, 1, &f), KJ_OK);
                       return std::vector<int32_t>{f.ground_crank};
                   },
                   [](kj_mechanism_id m, const std::vector<int32_t>& d, int k) { kj_joint_set_drive(m, d[0], 60.0 + 7.0 * k); }, 50});
    out.push_back({"slidercrank",
                   [](kj_mechanism_id m) {
                       kjref_slidercrank s;
                       EXPECT_EQ(kjref_build_slidercrank(m, &s), KJ_OK);
                       return std::vector<int32_t>{s.ground_crank};
                   },
                   [](kj_mechanism_id m, const std::vector<int32_t>& d, int k) { kj_joint_set_drive(m, d[0], 90.0 + 11.0 * k); }, 40});
    out.push_back({"gripper",
                   [](kj_mechanism_id m) {
                       kjref_gripper g;
                       EXPECT_EQ(kjref_build_gripper(m, &g), KJ_OK);
                       return std::vector<int32_t>{g.plunger_slide};
                   },
                   [](kj_mechanism_id m, const std::vector<int32_t>& d, int k) { kj_joint_set_drive(m, d[0], 30.0 + 0.25 * k); }, 30});
    out.push_back({"scissor_10",
                   [](kj_mechanism_id m) {
                       kjref_scissor s;
                       EXPECT_EQ(kjref_build_scissor(m, 10, &s), KJ_OK);
                       return std::vector<int32_t>{s.span_drive};
                   },
                   [](kj_mechanism_id m, const std::vector<int32_t>& d, int k) { kj_joint_set_drive(m, d[0], 866.0 - 5.0 * k); }, 30});
    out.push_back({"delta19",
                   [](kj_mechanism_id m) {
                       kjref_delta19 d;
                       EXPECT_EQ(kjref_build_delta19(m, &d), KJ_OK);
                       return std::vector<int32_t>{d.motor[0], d.motor[1], d.motor[2], d.tcp_rot};
                   },
                   [](kj_mechanism_id m, const std::vector<int32_t>& d, int k) {
                       double q[3], tcp;
                       kjref_delta19_forward_step(k, 0.0, q, &tcp);
                       for (int i = 0; i < 3; ++i) kj_joint_set_drive(m, d[i], q[i]);
                       kj_joint_set_drive(m, d[3], tcp);
                   },
                   60});
    return out;
}

TEST(Backends, EveryReferenceMechanismFollowsTheSameTrajectoryOnAllThree) {
    for (const Trajectory& t : reference_trajectories()) {
        MechanismHandle reference, other_a, other_b;
        const kj_mechanism_id runs[] = {reference, other_a, other_b};
        std::vector<int32_t> drives;
        for (int r = 0; r < 3; ++r) {
            drives = t.build(runs[r]);
            use_backend(runs[r], kBackends[r]);
        }
        double gap = 0.0;
        for (int k = 0; k < t.steps; ++k) {
            for (kj_mechanism_id m : runs) {
                t.step(m, drives, k);
                ASSERT_TRUE(solve(m).converged) << t.name << " step " << k;
            }
            gap = std::max(
                {gap, largest_gap_mm(all_poses(reference), all_poses(other_a)), largest_gap_mm(all_poses(reference), all_poses(other_b))});
        }
        EXPECT_LT(gap, 1e-8) << t.name << ": the backends' poses differ by " << gap << " mm";
        // The trajectory really moved: a drive that did nothing would agree trivially.
        MechanismHandle start;
        t.build(start);
        EXPECT_GT(largest_gap_mm(all_poses(start), all_poses(reference)), 1.0) << t.name;
    }
}

TEST(Backends, TheSettingIsCheckedReadBackAndSaved) {
    MechanismHandle m;
    kjref_fourbar f;
    KJ_ASSERT_OK(kjref_build_fourbar(m, 1, &f));
    kj_solver_settings s;
    kj_solver_settings_init(&s, sizeof s);
    EXPECT_EQ(s.linear_backend, KJ_LINEAR_BACKEND_BLOCK_CHOLESKY);
    EXPECT_EQ(s.use_dense_backend, 0);
    for (int32_t backend : kBackends) {
        use_backend(m, backend);
        kj_solver_settings back;
        kj_solver_settings_init(&back, sizeof back);
        KJ_ASSERT_OK(kj_mechanism_get_solver_settings(m, &back));
        EXPECT_EQ(back.linear_backend, backend);
        EXPECT_EQ(back.use_dense_backend, backend == KJ_LINEAR_BACKEND_DENSE ? 1 : 0);
        size_t needed = 0;
        kj_mechanism_save_json(m, nullptr, 0, &needed);
        std::string text(needed, '\0');
        KJ_ASSERT_OK(kj_mechanism_save_json(m, text.data(), text.size(), &needed));
        kj_mechanism_id loaded = KJ_NULL_MECHANISM;
        KJ_ASSERT_OK(kj_mechanism_load_json(text.c_str(), needed - 1, &loaded, nullptr, 0));
        kj_solver_settings reloaded;
        kj_solver_settings_init(&reloaded, sizeof reloaded);
        KJ_ASSERT_OK(kj_mechanism_get_solver_settings(loaded, &reloaded));
        EXPECT_EQ(reloaded.linear_backend, backend) << text;
        kj_mechanism_destroy(loaded);
    }
    // ABI 1's switch still selects the dense backend.
    kj_solver_settings_init(&s, sizeof s);
    s.use_dense_backend = 1;
    KJ_ASSERT_OK(kj_mechanism_set_solver_settings(m, &s));
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(m, &s));
    EXPECT_EQ(s.linear_backend, KJ_LINEAR_BACKEND_DENSE);
    // Unknown values and a contradiction are refused, and change nothing.
    s.use_dense_backend = 0;
    for (int32_t bad : {-1, 3, 1000}) {
        s.linear_backend = bad;
        EXPECT_EQ(kj_mechanism_set_solver_settings(m, &s), KJ_ERROR_INVALID_ARGUMENT) << bad;
        EXPECT_NE(std::string(kj_last_error_message()).find("KJ_LINEAR_BACKEND_"), std::string::npos) << kj_last_error_message();
    }
    s.use_dense_backend = 1;
    s.linear_backend = KJ_LINEAR_BACKEND_CHOLMOD;
    EXPECT_EQ(kj_mechanism_set_solver_settings(m, &s), KJ_ERROR_INVALID_ARGUMENT);
    KJ_ASSERT_OK(kj_mechanism_get_solver_settings(m, &s));
    EXPECT_EQ(s.linear_backend, KJ_LINEAR_BACKEND_DENSE);
    const std::string bad_file = R"({"format": "kinematic-joints", "version": 1, "solver": {"linear_backend": "lu"}})";
    kj_mechanism_id none = KJ_NULL_MECHANISM;
    char error[256] = "";
    EXPECT_EQ(kj_mechanism_load_json(bad_file.c_str(), bad_file.size(), &none, error, sizeof error), KJ_ERROR_PARSE);
    EXPECT_NE(std::string(error).find("/solver/linear_backend"), std::string::npos) << error;
}

}  // namespace
}  // namespace kjtest
