// kj_solve_batch: bit-identical to solving each mechanism alone, for any thread count and order.
#include "support.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

using namespace kjtest;

namespace {

struct DeltaFleet {
    std::vector<std::unique_ptr<MechanismHandle>> handles;
    std::vector<kjref_delta19> deltas;
    std::vector<kj_mechanism_id> ids;

    explicit DeltaFleet(int count) : deltas(count) {
        for (int j = 0; j < count; ++j) {
            handles.push_back(std::make_unique<MechanismHandle>());
            EXPECT_EQ(kjref_build_delta19(*handles.back(), &deltas[j]), KJ_OK);
            ids.push_back(*handles.back());
        }
    }

    // Copy j runs the forward trajectory with its phase shifted by 2 pi j / count.
    void drive(int k) {
        for (size_t j = 0; j < ids.size(); ++j) {
            double q[3], tcp;
            kjref_delta19_forward_step(k, 2 * M_PI * j / ids.size(), q, &tcp);
            for (int i = 0; i < 3; ++i) kj_joint_set_drive(ids[j], deltas[j].motor[i], q[i]);
            kj_joint_set_drive(ids[j], deltas[j].tcp_rot, tcp);
        }
    }

    std::vector<kj_pose> poses() const {
        std::vector<kj_pose> all;
        for (kj_mechanism_id id : ids) {
            kj_pose p[14];
            int32_t n = 0;
            kj_mechanism_get_body_poses(id, p, 14, &n);
            all.insert(all.end(), p, p + n);
        }
        return all;
    }
};

class Batch : public ::testing::TestWithParam<int> {};

TEST_P(Batch, BitIdenticalToSolvingEachAlone) {
    const int count = 24, threads = GetParam();
    DeltaFleet alone(count), batched(count);
    std::vector<kj_solve_report> reports(count);
    reports[0].struct_size = sizeof(kj_solve_report);
    std::vector<int> order(count);
    for (int j = 0; j < count; ++j) order[j] = j;
    for (int k = 0; k < 40; ++k) {
        alone.drive(k);
        batched.drive(k);
        for (kj_mechanism_id id : alone.ids) ASSERT_EQ(kj_mechanism_solve(id, nullptr), KJ_OK);
        // A different order every step: the order must not matter either.
        std::rotate(order.begin(), order.begin() + 5, order.end());
        std::vector<kj_mechanism_id> shuffled;
        for (int j : order) shuffled.push_back(batched.ids[j]);
        KJ_ASSERT_OK(kj_solve_batch(shuffled.data(), count, threads, reports.data()));
        for (int j = 0; j < count; ++j) ASSERT_TRUE(reports[j].converged) << "mechanism " << order[j] << " step " << k;
        const std::vector<kj_pose> a = alone.poses(), b = batched.poses();
        ASSERT_EQ(std::memcmp(a.data(), b.data(), sizeof(kj_pose) * a.size()), 0) << "step " << k << " threads " << threads;
    }
}

INSTANTIATE_TEST_SUITE_P(ThreadCounts, Batch, ::testing::Values(1, 2, 8, 0));

TEST(BatchInput, BadBatchesAreRefusedWithoutSolvingAnything) {
    DeltaFleet fleet(3);
    kj_mechanism_id twice[2] = {fleet.ids[0], fleet.ids[0]};
    EXPECT_EQ(kj_solve_batch(twice, 2, 2, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kj_last_error_message()).find("twice"), std::string::npos);
    kj_mechanism_id stale = 0;
    KJ_ASSERT_OK(kj_mechanism_create(&stale));
    KJ_ASSERT_OK(kj_mechanism_destroy(stale));
    kj_mechanism_id with_stale[2] = {fleet.ids[1], stale};
    EXPECT_EQ(kj_solve_batch(with_stale, 2, 2, nullptr), KJ_ERROR_INVALID_HANDLE);
    kj_solve_report r{};
    KJ_ASSERT_OK(kj_mechanism_get_solve_report(fleet.ids[1], &r));
    EXPECT_EQ(r.termination, KJ_TERMINATION_NO_SOLVE);  // the valid one was not solved either
    EXPECT_EQ(kj_solve_batch(nullptr, 2, 2, nullptr), KJ_ERROR_NULL_POINTER);
    EXPECT_EQ(kj_solve_batch(fleet.ids.data(), -1, 2, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(kj_solve_batch(fleet.ids.data(), 3, -2, nullptr), KJ_ERROR_INVALID_ARGUMENT);
    KJ_ASSERT_OK(kj_solve_batch(fleet.ids.data(), 0, 2, nullptr));
}

// kj_shutdown joins the pool; the next batch starts it again.
TEST(BatchInput, ShutdownThenBatchAgain) {
    DeltaFleet fleet(4);
    KJ_ASSERT_OK(kj_solve_batch(fleet.ids.data(), 4, 4, nullptr));
    KJ_ASSERT_OK(kj_shutdown());
    KJ_ASSERT_OK(kj_shutdown());
    fleet.drive(10);
    std::vector<kj_solve_report> reports(4);
    reports[0].struct_size = sizeof(kj_solve_report);
    KJ_ASSERT_OK(kj_solve_batch(fleet.ids.data(), 4, 4, reports.data()));
    for (const kj_solve_report& r : reports) EXPECT_TRUE(r.converged);
}

}  // namespace
