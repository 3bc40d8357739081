// SPDX-License-Identifier: MIT
// The SCU's RENDER command (s.4.1): the hardware's own checks of the frame's registers, each
// unit's parameters into that unit's registers, the ray generator's start; and frame-done.
#include "control/scu.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

// The machine cycle the frame's registers give (s.4.4: the voxel read time), 0 when out of range.
uint32_t scu::frame_cycle_ps() const
{
    const uint32_t mode = m_regs.get(RV_SCU_RENDER_MODE);
    const uint64_t cycle = rv_machine_cycle_ps(
        ((mode & RV_MODE_MODEL_MASK) >> RV_MODE_MODEL_SHIFT) == RV_MODE_MODEL_CONTINUOUS,
        m_regs.get(RV_SCU_DRAM_ACCESS_PS), m_regs.get(RV_SCU_DRAM_PAGE_PS),
        m_regs.get(RV_SCU_DRAM_LAYOUT), (mode & RV_MODE_RAYTRACE_MASK) != 0);
    return cycle > 0xFFFFFFFFull ? 0u : static_cast<uint32_t>(cycle);
}

// The hardware's own checks of a frame's registers, from the same RV_MODE_* field definitions
// the driver's rv_check_mode uses (the driver refuses first; this guards the register level).
// RV_SCU_ERR_NONE when the frame can start.
uint32_t scu::render_error() const
{
    if (!m_volume_valid) return RV_SCU_ERR_NO_VOLUME;
    if (!m_lut_valid) return RV_SCU_ERR_NO_LUT;
    const uint32_t mode_word = m_regs.get(RV_SCU_RENDER_MODE);
    const uint32_t index = (mode_word & RV_MODE_INDEX_MASK) >> RV_MODE_INDEX_SHIFT;
    // A pre-integrated table has an entry per pair of 8-bit values; 16-bit pairs have none.
    const uint32_t needed = index == RV_MODE_INDEX_PAIR
                                ? (m_voxel_bytes == 1 ? RV_LUT_ENTRIES_16BIT : 0u)
                            : m_voxel_bytes == 2 ? RV_LUT_ENTRIES_16BIT
                                                 : RV_LUT_ENTRIES_8BIT;
    if (m_lut_entries != needed) return RV_SCU_ERR_LUT_MISMATCH;
    const uint32_t w = m_regs.get(RV_SCU_IMG_WIDTH), h = m_regs.get(RV_SCU_IMG_HEIGHT);
    if (w == 0 || h == 0 || w > RV_MAX_IMAGE_SIDE || h > RV_MAX_IMAGE_SIDE) {
        return RV_SCU_ERR_BAD_VIEW;
    }
    const uint32_t mode = m_regs.get(RV_SCU_RENDER_MODE);
    if (((mode & RV_MODE_MEMORY_MASK) >> RV_MODE_MEMORY_SHIFT) > RV_MODE_MEMORY_SLICES ||
        (mode & ~RV_MODE_KNOWN_FIELDS) != 0 ||
        ((mode & RV_MODE_INDEX_MASK) >> RV_MODE_INDEX_SHIFT) > RV_MODE_INDEX_PAIR) {
        return RV_SCU_ERR_UNSUPPORTED;
    }
    const bool raytrace = (mode & RV_MODE_RAYTRACE_MASK) != 0;
    // Ray tracing classifies each sample on its own (s.5.1).
    if (raytrace && index == RV_MODE_INDEX_PAIR) return RV_SCU_ERR_UNSUPPORTED;
    // Gradient shading reads around a slice's point (principal-axis sampling), and one shading
    // at a time; its terms as the driver checks them (rv_check_mode).
    if ((mode & RV_MODE_GRADIENT_MASK) != 0) {
        auto f = [this](uint32_t offset) { return bits_to_float(m_regs.get(offset)); };
        if ((mode & (RV_MODE_SAMPLING_MASK | RV_MODE_SHADING_MASK)) != 0)
            return RV_SCU_ERR_UNSUPPORTED;
        bool finite = true;
        for (uint32_t r : {RV_SCU_SHADE_AMBIENT, RV_SCU_SHADE_DIFFUSE, RV_SCU_SHADE_SPECULAR,
                           RV_SCU_SHADE_SHININESS, RV_SCU_LIGHT_X, RV_SCU_LIGHT_Y, RV_SCU_LIGHT_Z})
            finite = finite && std::isfinite(f(r));
        if (!finite || !(f(RV_SCU_SHADE_AMBIENT) >= 0.0f) || !(f(RV_SCU_SHADE_DIFFUSE) >= 0.0f) ||
            !(f(RV_SCU_SHADE_SPECULAR) >= 0.0f) || !(f(RV_SCU_SHADE_SHININESS) >= 1.0f))
            return RV_SCU_ERR_BAD_VIEW;
    }
    // Ray tracing reads the crossed voxel and its 4 neighbours (s.4.2.2 (3)) of the machine's
    // own memory and sampling, composites in float and does no shading (s.4.1).
    if (raytrace && ((mode & RV_MODE_RAYTRACE_EXCLUDES) != 0 ||
                     (m_regs.get(RV_SCU_SECTION_CTRL) & RV_SECTION_ON) != 0)) {
        return RV_SCU_ERR_UNSUPPORTED;
    }
    if (raytrace) {
        const float delta = bits_to_float(m_regs.get(RV_SCU_RT_DELTA));
        const float reflect = bits_to_float(m_regs.get(RV_SCU_RT_REFLECT));
        const float transmit = bits_to_float(m_regs.get(RV_SCU_RT_TRANSMIT));
        if (!(delta > 0.0f) || !std::isfinite(delta) ||
            m_regs.get(RV_SCU_RT_BOUNCES) > RV_RT_MAX_BOUNCES ||
            m_regs.get(RV_SCU_RT_SKIP) > RV_RT_MAX_SKIP ||
            m_regs.get(RV_SCU_RT_WEIGHTING) > RV_RT_WEIGHT_FIXED || !(reflect >= 0.0f) ||
            !(transmit >= 0.0f) || !(reflect + transmit <= 1.0f) ||
            (m_regs.get(RV_SCU_RT_OPTIONS) & ~RV_RT_OPTIONS_KNOWN) != 0 ||
            rv_rt_supersample(m_regs.get(RV_SCU_RT_OPTIONS)) > RV_RT_MAX_SUPERSAMPLE ||
            uint64_t{m_regs.get(RV_SCU_IMG_WIDTH)} *
                    rv_rt_supersample(m_regs.get(RV_SCU_RT_OPTIONS)) *
                    rv_rt_supersample(m_regs.get(RV_SCU_RT_OPTIONS)) >
                RV_RT_MAX_ROW_RAYS) {
            return RV_SCU_ERR_BAD_RAYTRACE;
        }
    }
    if (m_regs.get(RV_SCU_CUT_COUNT) > RV_MAX_CUT_PLANES) return RV_SCU_ERR_BAD_VIEW;
    const uint32_t access_ps = m_regs.get(RV_SCU_DRAM_ACCESS_PS);
    const uint32_t page_ps = m_regs.get(RV_SCU_DRAM_PAGE_PS);
    if (access_ps == 0 || access_ps > RV_DRAM_TIME_MAX_PS || page_ps == 0 ||
        page_ps > RV_DRAM_TIME_MAX_PS || m_regs.get(RV_SCU_DRAM_LAYOUT) > RV_DRAM_LAYOUT_PAGE_ROW ||
        frame_cycle_ps() == 0) {
        return RV_SCU_ERR_BAD_TIMING;
    }
    return RV_SCU_ERR_NONE;
}

// Each unit gets the RENDER_MODE fields it uses in its own mode register (the shared header's
// RV_<UNIT>_..._FIELDS) and the machine cycle its latency is counted in; then the ray generator
// starts (s.4.1). The order is the block diagram's, and the bursts are the header's checked runs.
bool scu::pass_parameters(uint32_t cycle_ps)
{
    auto reg = [this](uint32_t offset) { return m_regs.get(offset); };
    const uint32_t mode = reg(RV_SCU_RENDER_MODE);
    const bool shaded = (mode & RV_MODE_SHADING_MASK) != 0;
    const bool raytrace = (mode & RV_MODE_RAYTRACE_MASK) != 0;
    const bool gradient = (mode & RV_MODE_GRADIENT_MASK) != 0;
    const uint32_t section = reg(RV_SCU_SECTION_CTRL);
    // Ray tracing's what-ifs (RT_OPTIONS) travel as the units' own mode bits.
    const uint32_t options = raytrace ? reg(RV_SCU_RT_OPTIONS) : 0u;
    const bool rt_gradient = (options & RV_RT_OPTION_GRADIENT_NORMALS) != 0;
    const uint32_t supersample = rv_rt_supersample(options);
    const uint32_t lut_mode = (mode & RV_LUT_MODE_FIELDS) |
                              ((section & RV_SECTION_OVER_VOLUME) ? RV_LUT_MODE_SECTION_OVER : 0u);
    return internal_write32s(
               RV_FB_BASE + RV_FB_WIDTH,
               {reg(RV_SCU_IMG_WIDTH), reg(RV_SCU_IMG_HEIGHT), RV_FB_CTRL_CONFIGURE}) &&
           internal_write32s(
               RV_BEAM_BASE + RV_BEAM_MODE,
               {(mode & RV_BEAM_MODE_FIELDS) | (rt_gradient ? RV_BEAM_MODE_RT_GRADIENT : 0u),
                reg(RV_SCU_RT_DELTA), cycle_ps}) &&
           internal_write32s(RV_LUT_BASE + RV_LUT_MODE, {lut_mode, cycle_ps}) &&
           // Gradient shading's terms, light and spacing only when it is on.
           (!gradient || internal_write32s(RV_LUT_BASE + RV_LUT_SHADE_AMBIENT,
                                           {reg(RV_SCU_SHADE_AMBIENT), reg(RV_SCU_SHADE_DIFFUSE),
                                            reg(RV_SCU_SHADE_SPECULAR), reg(RV_SCU_SHADE_SHININESS),
                                            reg(RV_SCU_LIGHT_X), reg(RV_SCU_LIGHT_Y),
                                            reg(RV_SCU_LIGHT_Z), reg(RV_SCU_SPACING_X),
                                            reg(RV_SCU_SPACING_Y), reg(RV_SCU_SPACING_Z)})) &&
           // The depth channel is composited only when the shading stage needs it.
           internal_write32s(
               RV_VCP_BASE + RV_VCP_CTRL,
               {(shaded ? RV_VCP_CTRL_DEPTH : 0u) | (mode & RV_VCP_CTRL_FIELDS), cycle_ps}) &&
           internal_write32s(
               RV_SHADE_BASE + RV_SHADE_CTRL,
               {(shaded ? RV_SHADE_CTRL_DEPTH_GRADIENT : 0u) |
                    (rt_gradient ? RV_SHADE_CTRL_RT_GRADIENT : 0u) | (mode & RV_SHADE_CTRL_FIELDS),
                reg(RV_SCU_BG_R), reg(RV_SCU_BG_G), reg(RV_SCU_BG_B), reg(RV_SCU_SHADE_AMBIENT),
                reg(RV_SCU_SHADE_DIFFUSE), cycle_ps, reg(RV_SCU_SPACING_X), reg(RV_SCU_SPACING_Y),
                reg(RV_SCU_SPACING_Z)}) &&
           // The ray-tracing parameters only when they are used.
           (!raytrace ||
            (internal_write32s(RV_LUT_BASE + RV_LUT_RT_DELTA, {reg(RV_SCU_RT_DELTA)}) &&
             internal_write32s(RV_SHADE_BASE + RV_SHADE_RT_WEIGHTING,
                               {reg(RV_SCU_RT_WEIGHTING), reg(RV_SCU_RT_REFLECT),
                                reg(RV_SCU_RT_TRANSMIT), m_dims[0], m_dims[1], m_dims[2]}) &&
             internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_RT_BOUNCES,
                               {reg(RV_SCU_RT_BOUNCES), reg(RV_SCU_RT_SKIP)}))) &&
           internal_write32s(
               RV_RAYGEN_BASE + RV_RAYGEN_MODE,
               {mode | (supersample > 1 ? supersample << RV_RAYGEN_MODE_SUPERSAMPLE_SHIFT : 0u),
                reg(RV_SCU_IMG_WIDTH), reg(RV_SCU_IMG_HEIGHT), m_dims[0], m_dims[1], m_dims[2],
                cycle_ps}) &&
           internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_EYE_X,
                             {reg(RV_SCU_EYE_X), reg(RV_SCU_EYE_Y), reg(RV_SCU_EYE_Z),
                              reg(RV_SCU_CENTER_X), reg(RV_SCU_CENTER_Y), reg(RV_SCU_CENTER_Z),
                              reg(RV_SCU_UP_X), reg(RV_SCU_UP_Y), reg(RV_SCU_UP_Z),
                              reg(RV_SCU_FOV_DEG), reg(RV_SCU_VIEW_HEIGHT), reg(RV_SCU_SPACING_X),
                              reg(RV_SCU_SPACING_Y), reg(RV_SCU_SPACING_Z)}) &&
           forward_cut_planes() &&
           internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_SECTION_CTRL,
                             {section, reg(RV_SCU_SECTION_PX), reg(RV_SCU_SECTION_PY),
                              reg(RV_SCU_SECTION_PZ), reg(RV_SCU_SECTION_NX),
                              reg(RV_SCU_SECTION_NY), reg(RV_SCU_SECTION_NZ)}) &&
           internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_CTRL, {RV_RAYGEN_CTRL_START});
}

void scu::start_render()
{
    if (const uint32_t error = render_error(); error != RV_SCU_ERR_NONE) {
        fail(error);
        return;
    }
    m_frame_valid = false;
    m_frame_cycle_ps = frame_cycle_ps();
    const sc_time render_start = m_engine_time;
    if (!pass_parameters(m_frame_cycle_ps)) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_frame_start = m_engine_time;
    m_regs.set(RV_SCU_FRAME_PARAM_NS,
               static_cast<uint32_t>((m_frame_start - render_start).to_seconds() * 1e9 + 0.5));
    m_rendering = true;
    m_activity = activity::draining;
}

// The frame-abort wire changed: a unit answered the frame's rays with an error, so no frame-done
// will come. The command fails (IRQ ERROR) instead of leaving the SCU busy.
void scu::frame_aborted()
{
    if (!m_rendering) {
        return;
    }
    m_rendering = false;
    fail(RV_SCU_ERR_INTERNAL_BUS);
}

// The frame-done wire changed: the shading unit wrote the frame's last pixel at r.done_at.
void scu::frame_done()
{
    const frame_report& r = frame_done_in.read();
    const sc_time& when = r.done_at;
    const uint64_t rays = r.rays, samples = r.samples, conflicts = r.conflicts,
                   stall_cycles = r.stall_cycles;
    if (!m_rendering) {
        return;
    }
    m_rendering = false;
    const uint64_t ns = static_cast<uint64_t>((when - m_frame_start).to_seconds() * 1e9 + 0.5);
    m_regs.set(RV_SCU_FRAME_NS_LO, static_cast<uint32_t>(ns));
    m_regs.set(RV_SCU_FRAME_NS_HI, static_cast<uint32_t>(ns >> 32));
    m_regs.set(RV_SCU_FRAME_RAYS, static_cast<uint32_t>(rays));
    m_regs.set(RV_SCU_FRAME_CYCLE_PS, m_frame_cycle_ps);
    m_regs.set(RV_SCU_FRAME_CONFLICTS_LO, static_cast<uint32_t>(conflicts));
    m_regs.set(RV_SCU_FRAME_CONFLICTS_HI, static_cast<uint32_t>(conflicts >> 32));
    m_regs.set(RV_SCU_FRAME_STALLS_LO, static_cast<uint32_t>(stall_cycles));
    m_regs.set(RV_SCU_FRAME_STALLS_HI, static_cast<uint32_t>(stall_cycles >> 32));
    // Beyond one cycle per ray and the stalls: the pipeline's fill and drain.
    const double issue_ns = static_cast<double>(rays + stall_cycles) * m_frame_cycle_ps / 1e3;
    m_regs.set(RV_SCU_FRAME_FILL_NS, static_cast<uint32_t>(std::max(0.0, ns - issue_ns) + 0.5));
    m_regs.set(RV_SCU_FRAME_SAMPLES_LO, static_cast<uint32_t>(samples));
    m_regs.set(RV_SCU_FRAME_SAMPLES_HI, static_cast<uint32_t>(samples >> 32));
    m_frame_valid = true;
    m_engine_time = std::max(m_engine_time, when);
    complete_at(when);
}

// The cut planes go to the ray generator as one burst: the count, then 6 words a plane.
bool scu::forward_cut_planes()
{
    unsigned char buf[4 + RV_CUT_PLANE_STRIDE * RV_MAX_CUT_PLANES];
    const uint32_t count = m_regs.get(RV_SCU_CUT_COUNT);
    store_le32(buf, count);
    for (unsigned w = 0; w < RV_CUT_PLANE_WORDS * RV_MAX_CUT_PLANES; ++w) {
        store_le32(buf + 4 + 4 * w, m_regs.get(RV_SCU_CUT_BASE + 4 * w));
    }
    const unsigned len = 4 + RV_CUT_PLANE_STRIDE * std::min<uint32_t>(count, RV_MAX_CUT_PLANES);
    return internal(tlm::TLM_WRITE_COMMAND, RV_RAYGEN_BASE + RV_RAYGEN_CUT_COUNT, buf, len);
}

} // namespace rv
