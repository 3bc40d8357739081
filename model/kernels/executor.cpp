// SPDX-License-Identifier: MIT
// The simulator's threads over oneTBB (executor.h).
#include "kernels/executor.h"

#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rv::kernel {

// Each platform (and each plain render) has its own arena, so that its thread count holds for
// its kernels alone.
struct executor::arena {
    explicit arena(unsigned threads) : a(static_cast<int>(threads)) {}
    tbb::task_arena a;
};

unsigned executor::hardware_threads()
{
    const int n = tbb::info::default_concurrency();
    return n > 0 ? static_cast<unsigned>(n) : 1u;
}

executor::executor(unsigned threads) : m_threads(threads == 0 ? hardware_threads() : threads)
{
    if (m_threads > 1) m_arena = std::make_unique<arena>(m_threads);
}

executor::~executor() = default;

void executor::run(size_t n, size_t grain, chunk_fn fn, const void* body) const
{
    m_arena->a.execute([&] {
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
