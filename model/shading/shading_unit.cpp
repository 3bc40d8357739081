// SPDX-License-Identifier: MIT
#include "shading/shading_unit.h"

#include "revolver/revolver_regs.h"

namespace rv {

shading_unit::shading_unit(sc_core::sc_module_name name)
    : mmio_unit(name, "SHADE", RV_SHADE_SIZE), pixels_in("pixels_in"), frame_out("frame_out")
{
    pixels_in.register_b_transport(this, &shading_unit::link_transport);
}

// Pixel = P + (prod alpha) x background, alpha channel = 1 - prod alpha (docs/design.md).
void shading_unit::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    const ray_batch& batch = *batch_of(gp.get_data_ptr());
    const float bg[3] = {bits_to_float(m_regs.get(RV_SHADE_BG_R)),
                         bits_to_float(m_regs.get(RV_SHADE_BG_G)),
                         bits_to_float(m_regs.get(RV_SHADE_BG_B))};
    m_row.resize(batch.rays.size() * 4);
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const eq::ka& p = batch.composited[r];
        m_row[4 * r + 0] = p.r + p.alpha * bg[0];
        m_row[4 * r + 1] = p.g + p.alpha * bg[1];
        m_row[4 * r + 2] = p.b + p.alpha * bg[2];
        m_row[4 * r + 3] = 1.0f - p.alpha;
        m_samples += static_cast<uint64_t>(batch.rays[r].slices.count);
    }
    m_rays += batch.rays.size();
    if (!batch.rays.empty()) {
        // A batch is one image row: its pixels are contiguous in the frame buffer.
        tlm::tlm_generic_payload wr;
        const unsigned bytes = static_cast<unsigned>(m_row.size() * sizeof(float));
        wr.set_command(tlm::TLM_WRITE_COMMAND);
        wr.set_address(static_cast<uint64_t>(batch.rays.front().pixel) * RV_FB_PIXEL_BYTES);
        wr.set_data_ptr(reinterpret_cast<unsigned char*>(m_row.data()));
        wr.set_data_length(bytes);
        wr.set_streaming_width(bytes);
        frame_out->b_transport(wr, delay);
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    if (batch.last) {
        if (m_frame_done) {
            m_frame_done(sc_core::sc_time_stamp() + delay, m_rays, m_samples);
        }
        m_rays = m_samples = 0;
    }
}

} // namespace rv
