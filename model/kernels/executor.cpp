// SPDX-License-Identifier: MIT
// The simulator's threads over oneTBB (executor.h).
#include "kernels/executor.h"

#include <map>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rv::kernel {

// One arena per thread count, shared by every executor of that count in the process (TBB's
// workers are a process-wide pool; arenas that each asked for their own would be refused).
// Asking for more threads than cores raises the process's limit to that count.
struct executor::arena {
    tbb::task_arena* a = nullptr;
};

namespace {

tbb::task_arena* shared_arena(unsigned threads)
{
    static std::mutex lock;
    static std::map<unsigned, std::unique_ptr<tbb::task_arena>> arenas;
    static std::unique_ptr<tbb::global_control> limit;
    static unsigned limit_threads = 0;
    const std::lock_guard<std::mutex> hold(lock);
    if (threads > executor::hardware_threads() && threads > limit_threads) {
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      threads);
        limit_threads = threads;
    }
    std::unique_ptr<tbb::task_arena>& a = arenas[threads];
    if (!a) a = std::make_unique<tbb::task_arena>(static_cast<int>(threads));
    return a.get();
}

} // namespace

unsigned executor::hardware_threads()
{
    const int n = tbb::info::default_concurrency();
    return n > 0 ? static_cast<unsigned>(n) : 1u;
}

executor::executor(unsigned threads, uint64_t parallel_samples)
    : m_threads(threads == 0 ? hardware_threads() : threads), m_parallel_samples(parallel_samples)
{
    if (m_threads > 1) {
        m_arena = std::make_unique<arena>();
        m_arena->a = shared_arena(m_threads);
    }
}

executor::~executor() = default;

void executor::run(size_t n, size_t grain, chunk_fn fn, const void* body) const
{
    m_arena->a->execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, n, grain),
            [&](const tbb::blocked_range<size_t>& r) { fn(body, r.begin(), r.end()); });
    });
}

const executor& serial_executor()
{
    static const executor serial(1);
    return serial;
}

} // namespace rv::kernel
