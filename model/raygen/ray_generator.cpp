// SPDX-License-Identifier: MIT
// The ray generator unit (s.4.1, s.4.2.1): registers, rows, generations (ray_generator.h).
#include "raygen/ray_generator.h"

#include <algorithm>

#include "common/ray_link.h"
#include "revolver/revolver_regs.h"

namespace rv {

ray_generator::ray_generator(sc_core::sc_module_name name)
    : mmio_unit(name, "RAYGEN", RV_RAYGEN_SIZE), out("out"), frames_aborted("frames_aborted"),
      m_projection(RV_REG_FIELD(uint32_t, m_regs, RV_RAYGEN_MODE, MODE_PROJ)),
      m_sampling(RV_REG_FIELD(uint32_t, m_regs, RV_RAYGEN_MODE, MODE_SAMPLING)),
      m_raytrace(RV_REG_FIELD(bool, m_regs, RV_RAYGEN_MODE, MODE_RAYTRACE)),
      m_supersample(RV_REG_FIELD(uint32_t, m_regs, RV_RAYGEN_MODE, RAYGEN_MODE_SUPERSAMPLE)),
      m_cycle_ps(m_regs, RV_RAYGEN_CYCLE_PS), m_bounces(m_regs, RV_RAYGEN_RT_BOUNCES),
      m_skip(m_regs, RV_RAYGEN_RT_SKIP), m_cut_count(m_regs, RV_RAYGEN_CUT_COUNT),
      m_section_ctrl(m_regs, RV_RAYGEN_SECTION_CTRL)
{
    m_regs.on_write(RV_RAYGEN_CTRL, [this](uint32_t v) {
        const sc_core::sc_time after = m_access_time - sc_core::sc_time_stamp();
        if ((v & RV_RAYGEN_CTRL_ABORT) && m_busy) {
            // A frame in the pipeline stops before its next row: the SCU resets, or a command
            // failed, and a later upload may reconfigure the banks the rows would read.
            m_busy = false;
            m_pending = false; // a frame asked for and not begun never begins
            m_start.cancel();
            if (m_in_frame) {
                m_abort = true;
                m_abort_event.notify(after);
            }
        }
        if ((v & RV_RAYGEN_CTRL_START) && !m_busy) {
            m_busy = true;
            m_pending = true;
            m_start_at = m_access_time;
            m_start.notify(after);
        }
        m_regs.set(RV_RAYGEN_CTRL, 0);
    });
    m_regs.on_read(RV_RAYGEN_STATUS, [this] { return m_busy ? RV_RAYGEN_STATUS_BUSY : 0u; });
    SC_THREAD(run);
}

kernel::raygen_config ray_generator::config() const
{
    auto f = [this](uint32_t reg) {
        return static_cast<double>(reg_value<float>(m_regs, reg).get());
    };
    auto vec = [&](uint32_t x) { return eq::vec3{f(x), f(x + 4), f(x + 8)}; };
    kernel::raygen_config c;
    eq::camera& cam = c.camera;
    cam.perspective = m_projection == RV_MODE_PROJ_PERSPECTIVE;
    cam.eye = vec(RV_RAYGEN_EYE_X);
    cam.center = vec(RV_RAYGEN_CENTER_X);
    cam.up = vec(RV_RAYGEN_UP_X);
    cam.fov_deg = f(RV_RAYGEN_FOV_DEG);
    cam.view_height = f(RV_RAYGEN_VIEW_HEIGHT);
    cam.width = m_regs.get(RV_RAYGEN_WIDTH);
    cam.height = m_regs.get(RV_RAYGEN_HEIGHT);
    c.dims[0] = m_regs.get(RV_RAYGEN_DIM_X);
    c.dims[1] = m_regs.get(RV_RAYGEN_DIM_Y);
    c.dims[2] = m_regs.get(RV_RAYGEN_DIM_Z);
    // Spacing as float32, like every camera value: the registers' precision.
    for (unsigned i = 0; i < 3; ++i) c.spacing[i] = f(RV_RAYGEN_SPACING_X + 4 * i);
    c.equal_step = m_sampling == RV_MODE_SAMPLING_EQUAL_STEP;
    c.raytrace = m_raytrace;
    c.max_bounces = m_bounces;
    c.skip = m_skip;
    c.supersample = std::clamp<uint32_t>(m_supersample, 1, RV_RT_MAX_SUPERSAMPLE);
    c.cut_count = std::min<uint32_t>(m_cut_count, RV_MAX_CUT_PLANES);
    for (unsigned i = 0; i < c.cut_count; ++i) {
        const uint32_t base = RV_RAYGEN_CUT_PX(i);
        c.cuts[i] = eq::plane{vec(base), vec(RV_RAYGEN_CUT_NX(i))};
    }
    c.section_on = (m_section_ctrl & RV_SECTION_ON) != 0;
    c.section_over = (m_section_ctrl & RV_SECTION_OVER_VOLUME) != 0;
    c.section = eq::plane{vec(RV_RAYGEN_SECTION_PX), vec(RV_RAYGEN_SECTION_NX)};
    return c;
}

void ray_generator::run()
{
    for (;;) {
        while (!m_pending) sc_core::wait(m_start);
        m_pending = false;
        m_in_frame = true; // from here an abort stops the frame
        // A START taken late (it came while an aborted frame wound down) waits for its time.
        if (m_start_at > sc_core::sc_time_stamp())
            sc_core::wait(m_start_at - sc_core::sc_time_stamp(), m_abort_event);
        if (!m_abort) generate_frame();
        m_in_frame = false;
        m_abort = false;
        m_abort_event.cancel(); // an abort due later than the frame's end wakes nothing next
        if (!m_pending) m_busy = false; // else the next frame was asked for meanwhile
    }
}

bool ray_generator::issue(ray_batch& batch, const sc_core::sc_time& cycle)
{
    sc_core::wait(cycle * static_cast<double>(batch.rays.size()), m_abort_event);
    if (m_abort) return false;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    return send_batch(out, batch, delay) == tlm::TLM_OK_RESPONSE;
}

// One batch per image row: the row's rays enter the pipeline one per machine cycle, so the row
// is handed on when its last ray has entered. Ray tracing: then the row's higher-order rays,
// generation by generation, until a generation has no children. The model issues a row's
// generations back to back; the machine would interleave them with the next rows' rays to hide
// the pipeline's round trip, so only the rays count, one cycle each (docs/design.md, "Timing").
// A stage that answers with an error ends the frame, and the frame-abort wire tells the SCU
// (which reports RV_SCU_ERR_INTERNAL_BUS instead of waiting for a frame-done that cannot come).
void ray_generator::generate_frame()
{
    const kernel::raygen_config c = config();
    const sc_core::sc_time cycle(static_cast<double>(m_cycle_ps.get()), sc_core::SC_PS);
    ray_batch& batch = m_sim->row_batch();
    m_failed = false;
    for (uint32_t row = 0; row < c.camera.height; ++row) {
        kernel::generate_row(c, row, batch, m_sim->executor());
        // Then the row's higher-order rays: the shading stage returned them in the batch (s.4.1).
        do {
            if (!issue(batch, cycle)) {
                if (m_abort) return; // the SCU stopped it: it knows
                m_failed = true;
                frames_aborted.write(++m_aborted);
                return;
            }
        } while (kernel::next_generation(c, batch));
    }
}

} // namespace rv
