// SPDX-License-Identifier: MIT
// Frame buffer: RGBA float32 pixels, row 0 at the top, read back by the host through the SCU.
#ifndef RV_MODEL_FRAME_FRAME_BUFFER_H
#define RV_MODEL_FRAME_FRAME_BUFFER_H

#include <vector>

#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"

namespace rv {

class frame_buffer : public mmio_unit {
public:
    tlm_utils::simple_target_socket<frame_buffer> pixels_in; // from the shading unit

    explicit frame_buffer(sc_core::sc_module_name name);

    uint32_t width() const { return m_width; }
    uint32_t height() const { return m_height; }

private:
    void pixel_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset, unsigned char* data,
                                          unsigned len, bool debug) override;
    uint32_t m_width = 0, m_height = 0;
    std::vector<float> m_pixels; // 4 floats per pixel
};

} // namespace rv

#endif
