// SPDX-License-Identifier: MIT
// The shading unit (s.4.1, s.5.2): registers, line buffer, frame writes (shading_unit.h).
#include "shading/shading_unit.h"

#include "common/ray_link.h"
#include "revolver/revolver_regs.h"

namespace rv {

shading_unit::shading_unit(sc_core::sc_module_name name)
    : mmio_unit(name, "SHADE", RV_SHADE_SIZE), pixels_in("pixels_in"), frame_out("frame_out"),
      frame_done("frame_done"), m_ctrl(m_regs, RV_SHADE_CTRL),
      m_weighting(m_regs, RV_SHADE_RT_WEIGHTING), m_cycle_ps(m_regs, RV_SHADE_CYCLE_PS),
      m_latency(m_regs, RV_SHADE_LATENCY),
      m_raytrace(RV_REG_FIELD(bool, m_regs, RV_SHADE_CTRL, MODE_RAYTRACE))
{
    pixels_in.register_b_transport(this, &shading_unit::link_transport);
    // The SCU writes CTRL when a frame starts: nothing of an earlier (perhaps aborted) frame, its
    // figures or the rows in the line buffer, carries over.
    m_regs.on_write(RV_SHADE_CTRL, [this](uint32_t) {
        m_figures = frame_report{};
        m_lines.clear();
        m_trace = kernel::trace_sums{};
    });
}

kernel::shading_config shading_unit::config() const
{
    auto f = [this](uint32_t reg) { return reg_value<float>(m_regs, reg).get(); };
    kernel::shading_config c;
    c.depth_gradient = (m_ctrl & RV_SHADE_CTRL_DEPTH_GRADIENT) != 0;
    for (unsigned i = 0; i < 3; ++i) {
        c.background[i] = f(RV_SHADE_BG_R + 4 * i);
        c.dims[i] = m_regs.get(RV_SHADE_DIM_X + 4 * i);
        c.spacing[i] = f(RV_SHADE_SPACING_X + 4 * i);
    }
    c.ambient = f(RV_SHADE_AMBIENT);
    c.diffuse = f(RV_SHADE_DIFFUSE);
    c.raytrace = m_raytrace;
    c.rt.weights =
        m_weighting == RV_RT_WEIGHT_FIXED ? rt::weighting::fixed : rt::weighting::fresnel;
    c.rt.reflect = f(RV_SHADE_RT_REFLECT);
    c.rt.transmit = f(RV_SHADE_RT_TRANSMIT);
    c.rt.normal_source = (m_ctrl & RV_SHADE_CTRL_RT_GRADIENT) != 0 ? rt::normals::gradient
                                                                   : rt::normals::parallel_rays;
    return c;
}

// Without shading a row is written as it arrives; with depth-gradient shading the line buffer
// holds it until its lower neighbour has arrived (kernel::line_buffer). Ray tracing: a row is
// written when a generation has no children; until then they go back to the ray generator in
// the batch the link returns.
void shading_unit::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch* in = batch_of(gp);
    if (in == nullptr) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    ray_batch& batch = *in;
    const kernel::shading_config c = config();
    delay += cycles(m_latency, m_cycle_ps);
    kernel::count_batch(batch, m_figures.rays, m_figures.samples);
    m_figures.conflicts += batch.conflicts;
    m_figures.stall_cycles += batch.stall_cycles;
    bool ok = true;
    if (c.raytrace) {
        kernel::shaded_row row;
        if (!kernel::trace_generation(c, m_trace, batch, row)) {
            gp.set_response_status(tlm::TLM_OK_RESPONSE); // the children go back in the batch
            return;
        }
        ok = emit_row(c, nullptr, row, nullptr, delay);
    } else {
        m_lines.push(
            c, batch,
            [&](const kernel::shaded_row* up, const kernel::shaded_row& cur,
                const kernel::shaded_row* down) { ok = emit_row(c, up, cur, down, delay) && ok; });
    }
    gp.set_response_status(ok ? tlm::TLM_OK_RESPONSE : tlm::TLM_GENERIC_ERROR_RESPONSE);
    if (batch.last) {
        // A frame whose last rows were refused is not done: the ray generator ends it on the
        // error answer and tells the SCU on its frame-abort wire, so no frame-done goes out.
        if (ok) {
            end_frame(sc_core::sc_time_stamp() + delay);
        } else {
            m_figures = frame_report{};
        }
    }
}

void shading_unit::end_frame(const sc_core::sc_time& when)
{
    m_figures.frame = ++m_frames;
    m_figures.done_at = when;
    // no_answer: the frame is in the frame buffer, but the SCU never hears of it.
    if (m_faults == nullptr || !m_faults->strike(fault_kind::no_answer)) {
        frame_done.write(m_figures);
    }
    m_figures = frame_report{};
}

bool shading_unit::emit_row(const kernel::shading_config& c, const kernel::shaded_row* up,
                            const kernel::shaded_row& cur, const kernel::shaded_row* down,
                            sc_core::sc_time& delay)
{
    kernel::shade_row(c, up, cur, down, m_out);
    // A row's pixels are contiguous in the frame buffer.
    tlm::tlm_generic_payload wr;
    const unsigned bytes = static_cast<unsigned>(m_out.size() * sizeof(float));
    wr.set_command(tlm::TLM_WRITE_COMMAND);
    wr.set_address(static_cast<uint64_t>(cur.first_pixel) * RV_FB_PIXEL_BYTES);
    wr.set_data_ptr(reinterpret_cast<unsigned char*>(m_out.data()));
    wr.set_data_length(bytes);
    wr.set_streaming_width(bytes);
    wr.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    frame_out->b_transport(wr, delay);
    return wr.is_response_ok();
}

} // namespace rv
