// A persistent pool of worker threads for kj_solve_batch: created on first use, grown to the largest
// thread count asked for, joined by kj_shutdown or when the library is unloaded. A batch hands out
// indices through one atomic counter; the calling thread works too. No allocation per batch once the
// pool has reached its size.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace kj::api {

class WorkerPool {
public:
    using Task = void (*)(void* context, int32_t index);

    ~WorkerPool();
    // Runs task(context, i) for every i in [0, count) on `threads` threads (the caller is one of them).
    void run(int32_t count, int32_t threads, Task task, void* context);
    void shutdown();

    static WorkerPool& instance();

private:
    void ensure_workers(int32_t workers);
    void worker_loop(uint64_t seen_generation, int32_t rank);  // rank 1.. among the workers
    void work();

    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::vector<std::thread> workers_;
    bool stopping_ = false;
    uint64_t generation_ = 0;     // one per batch
    int32_t active_workers_ = 0;  // workers taking part in the current batch
    int32_t busy_ = 0;            // workers not yet finished with it

    Task task_ = nullptr;
    void* context_ = nullptr;
    int32_t count_ = 0;
    std::atomic<int32_t> next_{0};
    std::mutex run_mutex_;  // one batch at a time
};

}  // namespace kj::api
