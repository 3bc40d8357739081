// SPDX-License-Identifier: MIT
// Ray generation stage (s.4.1, s.4.2.1): one ray per pixel, parallel or perspective, with its
// principal axis and the slices it samples. One ray enters the pipeline per machine cycle. The
// per-ray work is kernel::generate_row; this unit owns the frame's registers and the timing.
#ifndef RV_MODEL_RAYGEN_RAY_GENERATOR_H
#define RV_MODEL_RAYGEN_RAY_GENERATOR_H

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "common/simulation.h"
#include "kernels/raygen_kernel.h"

namespace rv {

class ray_generator : public mmio_unit {
public:
    tlm_utils::simple_initiator_socket<ray_generator> out; // link to the VMU nodes
    // The frame-abort wire to the SCU: counts the frames a stage's error answer ended.
    sc_core::sc_out<uint64_t> frames_aborted;

    SC_HAS_PROCESS(ray_generator);
    explicit ray_generator(sc_core::sc_module_name name);

    // The frame as the registers hold it.
    kernel::raygen_config config() const;
    // Whether the last frame stopped early because a later stage answered with an error.
    bool failed() const { return m_failed; }
    // The simulator state to use (the platform's; by default the unit's own).
    void attach(simulation& sim) { m_sim = &sim; }

private:
    void run();
    void generate_frame();
    // Issue `batch` to the VMU: its rays enter one per machine cycle. False on an error answer.
    bool issue(ray_batch& batch, const sc_core::sc_time& cycle);

    const reg_field<uint32_t> m_projection, m_sampling;
    const reg_field<bool> m_raytrace;
    const reg_field<uint32_t> m_supersample; // ray tracing's rays per pixel side (0: 1)
    const reg_value<uint32_t> m_cycle_ps, m_bounces, m_skip, m_cut_count, m_section_ctrl;
    sc_core::sc_event m_start, m_abort_event;
    sc_core::sc_time m_start_at; // when the frame asked for starts
    bool m_busy = false;         // a frame asked for and not aborted (STATUS.BUSY)
    bool m_pending = false;      // a START the thread has not taken yet
    bool m_in_frame = false;     // the thread is issuing a frame's rows
    bool m_abort = false;        // that frame is to stop: it issues no further row
    bool m_failed = false;
    uint64_t m_aborted = 0;
    simulation m_own_sim{simulation_config{1}}; // alone (a unit test): serial
    simulation* m_sim = &m_own_sim;
};

} // namespace rv

#endif
