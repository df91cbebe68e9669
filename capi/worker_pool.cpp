#include "worker_pool.hpp"

#include <algorithm>

namespace kj::api {

WorkerPool& WorkerPool::instance() {
#if defined(_WIN32)
    // Windows ends every other thread before it destroys a DLL's statics, and destroys them under the
    // loader lock, where joining a thread waits forever: the pool is never destroyed, and kj_shutdown
    // (which a host calls before FreeLibrary) joins its threads.
    static WorkerPool& pool = *new WorkerPool;
#else
    static WorkerPool pool;  // destroyed, and its threads joined, when the library is unloaded
#endif
    return pool;
}

WorkerPool::~WorkerPool() { shutdown(); }

void WorkerPool::shutdown() {
    std::lock_guard<std::mutex> batch(run_mutex_);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
    workers_.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = false;
}

void WorkerPool::ensure_workers(int32_t workers) {
    while (static_cast<int32_t>(workers_.size()) < workers) {
        const uint64_t generation = generation_;
        const int32_t rank = static_cast<int32_t>(workers_.size()) + 1;  // fixed for the thread's life
        workers_.emplace_back([this, generation, rank] { worker_loop(generation, rank); });
    }
}

void WorkerPool::work() {
    for (int32_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) task_(context_, i);
}

void WorkerPool::worker_loop(uint64_t seen_generation, int32_t my_rank) {
    for (;;) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || generation_ != seen_generation; });
        if (stopping_) return;
        seen_generation = generation_;
        if (my_rank > active_workers_) continue;  // not asked to help with this batch
        lock.unlock();
        work();
        lock.lock();
        if (--busy_ == 0) done_.notify_one();
    }
}

void WorkerPool::run(int32_t count, int32_t threads, Task task, void* context) {
    std::lock_guard<std::mutex> batch(run_mutex_);
    const int32_t helpers = std::max<int32_t>(0, std::min(threads, count) - 1);
    if (helpers == 0) {
        for (int32_t i = 0; i < count; ++i) task(context, i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        ensure_workers(helpers);
        task_ = task;
        context_ = context;
        count_ = count;
        next_.store(0);
        active_workers_ = helpers;
        busy_ = helpers;
        ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
}

}  // namespace kj::api
