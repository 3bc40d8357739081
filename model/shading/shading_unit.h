// SPDX-License-Identifier: MIT
// Shading stage (s.4.1): turns each ray's composited (K, alpha) into a pixel over the background
// and writes it to the frame buffer; reports the end of the frame to the SCU.
#ifndef RV_MODEL_SHADING_SHADING_UNIT_H
#define RV_MODEL_SHADING_SHADING_UNIT_H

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

    explicit shading_unit(sc_core::sc_module_name name);

    // The frame-done wire to the SCU: called at the time the last pixel is written, with the
    // frame's ray and sample counts.
    void set_frame_done(std::function<void(const sc_core::sc_time&, uint64_t, uint64_t)> done)
    {
        m_frame_done = std::move(done);
    }

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    std::function<void(const sc_core::sc_time&, uint64_t, uint64_t)> m_frame_done;
    std::vector<float> m_row;
    uint64_t m_rays = 0, m_samples = 0;
};

} // namespace rv

#endif
