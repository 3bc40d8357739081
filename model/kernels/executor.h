// SPDX-License-Identifier: MIT
// The simulator's threads (not the machine's): the stage kernels spread a batch's rays over them
// with oneTBB inside one transaction, while the SystemC kernel stays single-threaded
// (docs/design.md, "Simulation speed"). Every ray is computed alone and written to its own
// place, so the bits do not depend on how many threads there are or how the rays are split.
#ifndef RV_MODEL_KERNELS_EXECUTOR_H
#define RV_MODEL_KERNELS_EXECUTOR_H

#include <cstddef>
#include <cstdint>
#include <memory>

namespace rv::kernel {

class executor {
public:
    // Samples below which for_each(n, grain, samples, body) runs serially by default.
    static constexpr uint64_t k_parallel_samples = 4096;
    // `threads` 0: every core the process may use. `parallel_samples`: see for_each below (0:
    // always parallel, as the tests of thread independence ask).
    explicit executor(unsigned threads = 1, uint64_t parallel_samples = k_parallel_samples);
    ~executor();
    executor(const executor&) = delete;
    executor& operator=(const executor&) = delete;

    unsigned threads() const { return m_threads; }
    uint64_t parallel_samples() const { return m_parallel_samples; }
    // The cores the process may use.
    static unsigned hardware_threads();

    // Calls body(begin, end) over [0, n) in chunks of about `grain` items, in parallel when this
    // executor has more than one thread; returns when all are done.
    template <class Body>
    void for_each(size_t n, size_t grain, const Body& body) const
    {
        if (m_threads <= 1 || n <= grain) {
            if (n != 0) body(size_t{0}, n);
            return;
        }
        run(
            n, grain,
            [](const void* b, size_t lo, size_t hi) { (*static_cast<const Body*>(b))(lo, hi); },
            &body);
    }

    // for_each for a batch whose work the caller estimates as `samples`: serial below the
    // executor's parallel_samples, where waking the other threads would cost more than they
    // save (a row of an empty volume's rays).
    template <class Body>
    void for_each(size_t n, size_t grain, uint64_t samples, const Body& body) const
    {
        if (samples < m_parallel_samples) {
            if (n != 0) body(size_t{0}, n);
            return;
        }
        for_each(n, grain, body);
    }

private:
    using chunk_fn = void (*)(const void* body, size_t begin, size_t end);
    void run(size_t n, size_t grain, chunk_fn fn, const void* body) const;

    unsigned m_threads;
    uint64_t m_parallel_samples;
    struct arena;
    std::unique_ptr<arena> m_arena;
};

// A serial executor, for callers that give none.
const executor& serial_executor();

} // namespace rv::kernel

#endif
