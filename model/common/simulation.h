// SPDX-License-Identifier: MIT
// The simulator's own state, not a part of the machine (docs/design.md, "Simulation speed"):
// the threads the stage kernels spread a batch over, the acceleration structure that lets the
// functional model leave out what cannot change the image, the opt-in approximations, and
// what it computed. The platform owns one and hands it to the VMU beam, the LUT and the VCP
// tree; none of it changes the simulated time, the transaction counts or the trace.
#ifndef RV_MODEL_COMMON_SIMULATION_H
#define RV_MODEL_COMMON_SIMULATION_H

#include <cstdint>
#include <stdexcept>
#include <string>

#include "kernels/executor.h"
#include "kernels/occupancy.h"
#include "kernels/ray_batch.h"

namespace rv {

struct simulation_config {
    unsigned threads = 0;           // 0: every core
    bool exhaustive = false;        // compute every sample (for checking the acceleration)
    float early_termination = 0.0f; // 0: off; else stop a ray's reads below this transparency
    // A stage whose batch has fewer samples to work on runs on one thread (0: always spread).
    uint32_t parallel_samples = static_cast<uint32_t>(kernel::executor::k_parallel_samples);

    void validate() const
    {
        if (threads > 1024) {
            throw std::invalid_argument("simulation: threads must be 0 (all cores) .. 1024, not " +
                                        std::to_string(threads));
        }
        if (!(early_termination >= 0.0f && early_termination < 1.0f)) {
            throw std::invalid_argument(
                "simulation: early termination must be a transparency in [0, 1), not " +
                std::to_string(early_termination));
        }
    }
};

class simulation {
public:
    explicit simulation(const simulation_config& c = {})
        : m_config(checked(c)), exec(c.threads, c.parallel_samples)
    {
    }
    const simulation_config& config() const { return m_config; }
    const kernel::executor& executor() const { return exec; }
    kernel::occupancy& occupancy() { return m_occupancy; }
    // The batch a frame's rows go through, one row after another, kept from frame to frame:
    // its buffers (a row's samples, leaves and spans: megabytes at 512 x 512) grow once, not
    // again in every frame. Whoever renders a frame rewrites what it uses in every row.
    ray_batch& row_batch() { return m_row_batch; }

    // The samples the VMU computed in the frame now running (or the last one).
    uint64_t computed_samples = 0;

private:
    static const simulation_config& checked(const simulation_config& c)
    {
        c.validate();
        return c;
    }
    simulation_config m_config;
    kernel::executor exec;
    kernel::occupancy m_occupancy;
    ray_batch m_row_batch;
};

} // namespace rv

#endif
