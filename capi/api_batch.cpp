// Batch solving across a persistent worker pool. Each mechanism is solved whole by one thread, with
// the same code as kj_mechanism_solve, so results are bit-identical for any thread count and order.
#include "convert.hpp"
#include "worker_pool.hpp"

#include "../src/solve/constraint_singularity.hpp"
#include "../src/solve/solver.hpp"

#include <algorithm>
#include <exception>
#include <thread>

using namespace kj;
using namespace kj::api;

namespace {

struct BatchJob {
    Entry** entries;
    kj_solve_report* out;
    uint32_t out_stride;  // the caller's size of one report
    std::exception_ptr* errors;
};

// Reused across calls: the batch path allocates only when a larger batch than ever before arrives.
struct BatchBuffers {
    std::vector<Entry*> entries;
    std::vector<std::exception_ptr> errors;
    std::vector<kj_mechanism_id> sorted_ids;
};

BatchBuffers& buffers() {
    static BatchBuffers b;
    return b;
}

void solve_one(void* context, int32_t i) {
    BatchJob& job = *static_cast<BatchJob*>(context);
    try {
        Entry& entry = *job.entries[i];
        kj::solve(entry.mechanism.model(), entry.mechanism.mutable_state(), entry.workspaces);
        if (job.out) {
            const SolveReport& report =
                solve_report_singularity(entry.mechanism.model(), entry.mechanism.mutable_state(), entry.workspaces);
            write_output(output_element(job.out, job.out_stride, i), to_abi_report(report), job.out_stride);
        }
    } catch (...) {
        job.errors[i] = std::current_exception();
    }
}

}  // namespace

extern "C" {

KJ_API kj_status kj_solve_batch(const kj_mechanism_id* mechanisms, int32_t count, int32_t threads, kj_solve_report* out) {
    static std::mutex batch_mutex;  // the shared buffers serve one batch at a time
    std::lock_guard<std::mutex> lock(batch_mutex);
    return guarded(__func__, [&] {
        if (count < 0) throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "count is negative");
        if (threads < 0) throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "threads is negative (0 = the hardware's concurrency)");
        if (count == 0) return;
        require_pointer(mechanisms, "mechanisms");
        BatchBuffers& b = buffers();
        b.sorted_ids.assign(mechanisms, mechanisms + count);
        std::sort(b.sorted_ids.begin(), b.sorted_ids.end());
        if (std::adjacent_find(b.sorted_ids.begin(), b.sorted_ids.end()) != b.sorted_ids.end()) {
            throw ApiError(KJ_ERROR_INVALID_ARGUMENT, "a mechanism appears twice in the batch; one mechanism is one thread's at a time");
        }
        b.entries.resize(count);
        for (int32_t i = 0; i < count; ++i) b.entries[i] = &lookup(mechanisms[i]);  // every id checked first
        b.errors.assign(count, nullptr);
        const int32_t hardware = static_cast<int32_t>(std::max(1u, std::thread::hardware_concurrency()));
        // The caller's size of the first report is the array's stride, read before any report is written.
        const uint32_t stride = out ? output_size<kj_solve_report>(out[0].struct_size) : 0;
        BatchJob job{b.entries.data(), out, stride, b.errors.data()};
        // Each worker is an OS thread kept until kj_shutdown: the pool never grows past the cap.
        const int32_t workers = std::min<int32_t>(threads == 0 ? hardware : threads, KJ_MAX_BATCH_THREADS);
        WorkerPool::instance().run(count, workers, solve_one, &job);
        for (int32_t i = 0; i < count; ++i) {
            if (b.errors[i]) std::rethrow_exception(b.errors[i]);  // the first failure, in batch order
        }
    });
}

KJ_API kj_status kj_shutdown(void) {
    return guarded(__func__, [&] { WorkerPool::instance().shutdown(); });
}

}  // extern "C"
