// SPDX-License-Identifier: MIT
// The frame buffer: RGBA float32 pixels the shading unit writes (frame_buffer.h).
#include "frame/frame_buffer.h"

#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

frame_buffer::frame_buffer(sc_core::sc_module_name name)
    : mmio_unit(name, "FB", RV_FB_SIZE), pixels_in("pixels_in")
{
    pixels_in.register_b_transport(this, &frame_buffer::pixel_transport);
    m_regs.on_write(RV_FB_CTRL, [this](uint32_t v) {
        if (!(v & RV_FB_CTRL_CONFIGURE)) {
            return;
        }
        uint32_t w = m_regs.get(RV_FB_WIDTH), h = m_regs.get(RV_FB_HEIGHT);
        if (w > RV_MAX_IMAGE_SIDE || h > RV_MAX_IMAGE_SIDE) {
            w = h = 0;
        }
        m_width = w;
        m_height = h;
        m_pixels.assign(static_cast<size_t>(w) * h * 4, 0.0f);
    });
}

// The shading unit's link addresses the pixel memory from 0.
void frame_buffer::pixel_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&)
{
    gp.set_response_status(serve_memory(true, gp.get_address() + (RV_FB_MEM_BASE - RV_FB_BASE),
                                        gp.get_data_ptr(), gp.get_data_length(), false));
}

tlm::tlm_response_status frame_buffer::serve_memory(bool is_write, uint64_t addr,
                                                    unsigned char* data, unsigned len, bool)
{
    const uint64_t mem_offset = RV_FB_MEM_BASE - RV_FB_BASE;
    if (addr < mem_offset) {
        return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    }
    const uint64_t off = addr - mem_offset;
    if (off + len > m_pixels.size() * sizeof(float)) {
        return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    }
    unsigned char* bytes = reinterpret_cast<unsigned char*>(m_pixels.data()) + off;
    if (is_write) {
        std::memcpy(bytes, data, len);
    } else {
        std::memcpy(data, bytes, len);
    }
    return tlm::TLM_OK_RESPONSE;
}

} // namespace rv
