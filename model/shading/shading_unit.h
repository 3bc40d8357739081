// SPDX-License-Identifier: MIT
// Shading stage (s.4.1): turns each ray's composited (K, alpha) into a pixel over the background,
// with depth-gradient shading when it is on, writes the pixels to the frame buffer and reports
// the end of the frame to the SCU. Ray tracing (s.5.2): sums each pixel's rays and returns the
// higher-order rays to the ray generator in the batch (ray_batch::children), as the link's answer. The per-ray work is in kernels/shading_kernel.h; this
// unit owns its registers, the line buffer and the timing.
#ifndef RV_MODEL_SHADING_SHADING_UNIT_H
#define RV_MODEL_SHADING_SHADING_UNIT_H

#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/fault_plan.h"
#include "common/frame_report.h"
#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "kernels/shading_kernel.h"

namespace rv {

class shading_unit : public mmio_unit {
public:
    tlm_utils::simple_target_socket<shading_unit> pixels_in;    // from the VCP tree
    tlm_utils::simple_initiator_socket<shading_unit> frame_out; // to the frame buffer's pixels

    explicit shading_unit(sc_core::sc_module_name name);

    // The frame-done wire to the SCU: a new report when a frame's last pixel is written.
    sc_core::sc_out<frame_report> frame_done;
    // The modes as the registers hold them.
    kernel::shading_config config() const;
    // Fault injection: a no_answer fault keeps one frame's report off the wire.
    void set_faults(fault_plan& plan) { m_faults = &plan; }

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // Write `cur` (shaded with its neighbour rows, either may be null) to the frame buffer.
    bool emit_row(const kernel::shading_config& c, const kernel::shaded_row* up,
                  const kernel::shaded_row& cur, const kernel::shaded_row* down,
                  sc_core::sc_time& delay);
    void end_frame(const sc_core::sc_time& when);

    const reg_value<uint32_t> m_ctrl, m_weighting, m_cycle_ps, m_latency;
    const reg_field<bool> m_raytrace;
    kernel::line_buffer m_lines;
    std::vector<float> m_out;
    frame_report m_figures; // the frame in flight
    uint64_t m_frames = 0;
    kernel::trace_sums m_trace; // ray tracing: the row whose generations are in flight
    fault_plan* m_faults = nullptr;
};

} // namespace rv

#endif
