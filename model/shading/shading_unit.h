// SPDX-License-Identifier: MIT
// Shading stage (s.4.1): turns each ray's composited (K, alpha) into a pixel over the background,
// with depth-gradient shading when it is on, writes the pixels to the frame buffer and reports
// the end of the frame to the SCU.
#ifndef RV_MODEL_SHADING_SHADING_UNIT_H
#define RV_MODEL_SHADING_SHADING_UNIT_H

#include <deque>
#include <functional>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/ray_packet.h"

namespace rv {

class shading_unit : public mmio_unit {
public:
    tlm_utils::simple_target_socket<shading_unit> pixels_in;   // from the VCP tree
    tlm_utils::simple_initiator_socket<shading_unit> frame_out; // to the frame buffer's pixels
    // Ray tracing (s.4.1): the higher-order rays, back to the ray generator.
    tlm_utils::simple_initiator_socket<shading_unit> children_out;

    explicit shading_unit(sc_core::sc_module_name name);

    // What the frame-done wire reports to the SCU.
    struct frame_figures {
        uint64_t rays = 0, samples = 0, conflicts = 0, stall_cycles = 0;
    };
    // The frame-done wire to the SCU: called at the time the last pixel is written.
    void set_frame_done(std::function<void(const sc_core::sc_time&, const frame_figures&)> done)
    {
        m_frame_done = std::move(done);
    }

private:
    // One image row as the line buffer holds it.
    struct row {
        uint32_t first_pixel = 0;
        std::vector<eq::ka> composited;
        std::vector<eq::surface_point> points; // only with depth-gradient shading
    };

    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // Shade `cur` (with its neighbour rows, either may be null) and write it to the frame.
    void emit_row(const row* up, const row& cur, const row* down, sc_core::sc_time& delay);
    // Ray tracing: one generation of a row's rays; emits the row when it has no children.
    void trace_transport(const ray_batch& batch, sc_core::sc_time& delay);

    std::function<void(const sc_core::sc_time&, const frame_figures&)> m_frame_done;
    std::deque<row> m_window; // depth-gradient shading needs the rows above and below
    std::vector<float> m_out;
    frame_figures m_figures;
    // Ray tracing: the pixel sums of the row whose generations are in flight.
    uint32_t m_trace_first_pixel = 0;
    std::vector<rt::pixel_sum> m_trace_sums;
    ray_batch m_children;
};

} // namespace rv

#endif
