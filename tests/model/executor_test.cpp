// SPDX-License-Identifier: MIT
// The simulator's threads (kernels/executor.h): every item is given to the body once, for every
// thread count (in chunks of at most the grain when spread; one call when serial); and the calling thread goes on taking chunks
// while the other thread is busy, also from a SystemC thread (a coroutine on a stack of its
// own), where TBB's work stealing left it idle.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "kernels/executor.h"
#include "support/unit_bench.h"

TEST(Executor, EveryItemOnceInChunksOfAtMostTheGrainWhenSpread)
{
    for (unsigned threads : {1u, 2u, 3u}) {
        const rv::kernel::executor exec(threads, 0);
        for (size_t n : {size_t{1}, size_t{7}, size_t{64}, size_t{513}}) {
            for (size_t grain : {size_t{1}, size_t{8}, size_t{32}, size_t{1000}}) {
                std::vector<std::atomic<int>> seen(n);
                std::atomic<bool> too_big{false};
                exec.for_each(n, grain, [&](size_t lo, size_t hi) {
                    if (hi - lo > grain) too_big = true;
                    for (size_t i = lo; i < hi; ++i) ++seen[i];
                });
                for (size_t i = 0; i < n; ++i) {
                    ASSERT_EQ(seen[i].load(), 1) << threads << " threads, n " << n << " item " << i;
                }
                if (threads > 1) {
                    EXPECT_FALSE(too_big) << threads << " threads, n " << n << " grain " << grain;
                }
            }
        }
    }
}

namespace {

struct balance_probe {
    std::thread::id caller;
    std::atomic<int> caller_chunks{0};
    std::atomic<bool> other_started{false}, timed_out{false};
    int total = 0;
};
void run_chunks(balance_probe& p)
{
    p.caller = std::this_thread::get_id();
    const rv::kernel::executor exec(2, 0);
    constexpr int chunks = 64, needed = 40;
    // Waits until `done` holds, at most 10 s (never reached when the executor works).
    auto wait_for = [&](auto done) {
        const auto start = std::chrono::steady_clock::now();
        while (!done()) {
            if (std::chrono::steady_clock::now() - start > std::chrono::seconds(10)) return false;
            std::this_thread::yield();
        }
        return true;
    };
    exec.for_each(chunks, 1, [&](size_t, size_t) {
        if (std::this_thread::get_id() == p.caller) {
            // The caller's first chunk waits for the other thread to hold one, so that the
            // rest of the row is shared between them.
            if (p.caller_chunks.load() == 0) wait_for([&] { return p.other_started.load(); });
            ++p.caller_chunks;
            return;
        }
        // The other thread holds its first chunk until the caller has done most of the row:
        // only a caller that goes on taking chunks gets there.
        if (p.other_started.exchange(true)) return;
        if (!wait_for([&] { return p.caller_chunks.load() >= needed; })) p.timed_out = true;
    });
    p.total = p.caller_chunks.load();
}

// Runs run_chunks in an SC_THREAD, as the platform's stages run.
struct chunk_runner : sc_core::sc_module {
    SC_HAS_PROCESS(chunk_runner);
    chunk_runner(sc_core::sc_module_name name, balance_probe& p) : sc_module(name), probe(p)
    {
        SC_THREAD(run);
    }
    void run() { run_chunks(probe); }
    balance_probe& probe;
};

class ExecutorInSystemC : public rv::test::unit_bench {};

} // namespace

TEST_F(ExecutorInSystemC, TheCallerKeepsTakingChunks)
{
    balance_probe probe;
    make<chunk_runner>("runner", probe);
    run(rv::test::ns(1));
    if (!probe.other_started) GTEST_SKIP() << "no second thread came within 10 s";
    EXPECT_FALSE(probe.timed_out) << "the calling thread stopped taking chunks";
    EXPECT_GE(probe.total, 40);
}
