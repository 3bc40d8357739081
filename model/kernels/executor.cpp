// SPDX-License-Identifier: MIT
// The simulator's threads over oneTBB (executor.h).
#include "kernels/executor.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>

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

// The chunks of `grain` items go to whichever thread asks next (an atomic counter), one task
// per thread. Not TBB's own splitting: that balances the load by stealing, and a thread that
// runs on a stack TBB does not know cannot steal (its check of the stack's depth fails), which
// is every SystemC process's coroutine stack. There the calling thread finished its half of a
// row and waited idle for the other's (the platform's stages were 1.2 to 1.5 times slower than
// the plain renderer's on 2 threads, and slower than on one). A task whose thread comes late
// finds the chunks taken and returns. Each item is computed alone into its own place, so who
// computes which changes no bit.
void executor::run(size_t n, size_t grain, chunk_fn fn, const void* body) const
{
    const size_t g = grain == 0 ? 1 : grain;
    const size_t chunks = (n + g - 1) / g;
    const size_t tasks = std::min<size_t>(m_threads, chunks);
    std::atomic<size_t> next{0};
    m_arena->a->execute([&] {
        tbb::parallel_for(
            size_t{0}, tasks,
            [&](size_t) {
                for (size_t c = next.fetch_add(1, std::memory_order_relaxed); c < chunks;
                     c = next.fetch_add(1, std::memory_order_relaxed)) {
                    const size_t lo = c * g;
                    fn(body, lo, std::min(n, lo + g));
                }
            },
            tbb::simple_partitioner());
    });
}

const executor& serial_executor()
{
    static const executor serial(1);
    return serial;
}

} // namespace rv::kernel
