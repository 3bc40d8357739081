// SPDX-License-Identifier: MIT
#include "control/scu.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

scu::scu(sc_core::sc_module_name name, unsigned nodes, const bus_config& host_bus)
    : sc_module(name),
      host_in("host_in"),
      bus_out("bus_out"),
      m_nodes(nodes),
      m_host_bus(host_bus),
      m_regs("SCU")
{
    m_regs.on_write(RV_SCU_CTRL, [this](uint32_t v) {
        if (v & RV_SCU_CTRL_RESET) {
            reset();
        }
        m_regs.set(RV_SCU_CTRL, v & RV_SCU_CTRL_IRQ_EN);
        update_irq();
    });
    m_regs.on_read(RV_SCU_STATUS, [this] { return status(); });
    m_regs.on_write(RV_SCU_IRQ_STATUS, [this](uint32_t) { update_irq(); });
    m_regs.on_write(RV_SCU_CMD, [this](uint32_t v) { push_command(v); });
    m_regs.on_read(RV_SCU_CMD_FREE, [this] {
        return static_cast<uint32_t>(RV_SCU_CMD_FIFO_DEPTH - m_fifo.size());
    });
    m_regs.on_read(RV_SCU_NODES, [this] { return m_nodes; });
    m_regs.on_read(RV_SCU_STREAM_LEFT, [this] {
        return static_cast<uint32_t>(std::min<uint64_t>(m_stream_left, UINT32_MAX));
    });
    host_in.register_b_transport(this, &scu::b_transport);
    host_in.register_transport_dbg(this, &scu::transport_dbg);
    SC_METHOD(on_complete);
    sensitive << m_complete_event;
    dont_initialize();
}

uint32_t scu::status() const
{
    uint32_t s = 0;
    if (m_activity != activity::idle || !m_fifo.empty()) s |= RV_SCU_STATUS_BUSY;
    if (m_volume_valid) s |= RV_SCU_STATUS_VOLUME_VALID;
    if (m_lut_valid) s |= RV_SCU_STATUS_LUT_VALID;
    if (m_frame_valid) s |= RV_SCU_STATUS_FRAME_VALID;
    if (m_activity == activity::volume_stream || m_activity == activity::lut_stream) {
        s |= RV_SCU_STATUS_STREAM;
    }
    if (m_regs.get(RV_SCU_IRQ_STATUS) & RV_SCU_IRQ_ERROR) s |= RV_SCU_STATUS_ERROR;
    return s;
}

void scu::update_irq()
{
    bool level = (m_regs.get(RV_SCU_CTRL) & RV_SCU_CTRL_IRQ_EN) &&
                 (m_regs.get(RV_SCU_IRQ_STATUS) & (RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR));
    if (level != m_irq) {
        m_irq = level;
        if (m_irq_handler) {
            m_irq_handler(level);
        }
    }
}

void scu::reset()
{
    ++m_generation;
    m_complete_event.cancel();
    m_regs.reset();
    m_fifo.clear();
    m_activity = activity::idle;
    m_stream_left = 0;
    m_plane.clear();
    m_plane_fill = 0;
    m_lut_carry.clear();
    m_volume_valid = m_lut_valid = m_frame_valid = m_rendering = false;
    m_engine_time = m_now;
}

// ---------------------------------------------------------------------------------------------
// Host side
// ---------------------------------------------------------------------------------------------
void scu::b_transport(tlm::tlm_generic_payload& gp, sc_time& delay)
{
    tlm::tlm_response_status st = check_plain_payload(gp);
    if (st != tlm::TLM_OK_RESPONSE) {
        gp.set_response_status(st);
        return;
    }
    m_now = sc_time_stamp() + delay;
    const uint64_t addr = gp.get_address();
    const bool is_write = gp.get_command() == tlm::TLM_WRITE_COMMAND;
    unsigned char* data = gp.get_data_ptr();
    const unsigned len = gp.get_data_length();
    static_assert(RV_HOST_SCU_REGS_BASE == 0, "the register block starts the host map");
    if (addr < RV_HOST_SCU_REGS_SIZE) {
        st = m_regs.access(is_write, static_cast<uint32_t>(addr - RV_HOST_SCU_REGS_BASE), data,
                           len, false);
    } else if (addr >= RV_HOST_STREAM_BASE && addr < RV_HOST_STREAM_BASE + RV_HOST_STREAM_SIZE) {
        st = is_write ? stream_in(data, len, delay) : tlm::TLM_COMMAND_ERROR_RESPONSE;
    } else if (addr >= RV_HOST_FRAME_BASE && addr < RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE) {
        if (is_write) {
            st = tlm::TLM_COMMAND_ERROR_RESPONSE;
        } else {
            // The frame window is passed through to the frame buffer's memory.
            m_engine_time = std::max(m_engine_time, m_now);
            st = internal(tlm::TLM_READ_COMMAND, RV_FB_MEM_BASE + (addr - RV_HOST_FRAME_BASE),
                          data, len)
                     ? tlm::TLM_OK_RESPONSE
                     : tlm::TLM_ADDRESS_ERROR_RESPONSE;
            delay = m_engine_time - sc_time_stamp();
        }
    } else {
        st = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    }
    gp.set_response_status(st);
}

unsigned scu::transport_dbg(tlm::tlm_generic_payload& gp)
{
    const uint64_t addr = gp.get_address();
    if (addr >= RV_HOST_SCU_REGS_BASE + RV_HOST_SCU_REGS_SIZE) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return 0; // the windows have side effects: no debug access
    }
    tlm::tlm_response_status st = m_regs.access(gp.get_command() == tlm::TLM_WRITE_COMMAND,
                                                static_cast<uint32_t>(addr), gp.get_data_ptr(),
                                                gp.get_data_length(), true);
    gp.set_response_status(st);
    return st == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
}

// ---------------------------------------------------------------------------------------------
// Commands
// ---------------------------------------------------------------------------------------------
void scu::push_command(uint32_t code)
{
    if (m_fifo.size() >= RV_SCU_CMD_FIFO_DEPTH) {
        fail(RV_SCU_ERR_FIFO_FULL);
        return;
    }
    m_fifo.push_back(code);
    if (m_activity == activity::idle) {
        m_engine_time = std::max(m_engine_time, m_now);
        start_next();
    }
}

void scu::start_next()
{
    while (m_activity == activity::idle && !m_fifo.empty()) {
        uint32_t code = m_fifo.front();
        m_fifo.pop_front();
        switch (code) {
        case RV_SCU_CMD_NOP:
            break;
        case RV_SCU_CMD_UPLOAD_VOLUME:
            start_upload();
            break;
        case RV_SCU_CMD_LOAD_LUT:
            start_lut_load();
            break;
        case RV_SCU_CMD_RENDER:
            start_render();
            break;
        default:
            fail(RV_SCU_ERR_BAD_COMMAND);
            break;
        }
    }
}

void scu::fail(uint32_t error)
{
    // A failed command flushes the FIFO: later commands depended on it.
    m_fifo.clear();
    m_activity = activity::idle;
    m_stream_left = 0;
    m_regs.set(RV_SCU_ERROR, error);
    m_regs.set(RV_SCU_IRQ_STATUS, m_regs.get(RV_SCU_IRQ_STATUS) | RV_SCU_IRQ_ERROR);
    update_irq();
}

void scu::complete_at(const sc_time& when)
{
    m_pending_generation = m_generation;
    m_complete_event.notify(when > sc_time_stamp() ? when - sc_time_stamp() : sc_core::SC_ZERO_TIME);
}

void scu::on_complete()
{
    if (m_pending_generation != m_generation || m_activity != activity::draining) {
        return;
    }
    m_activity = activity::idle;
    m_regs.set(RV_SCU_IRQ_STATUS, m_regs.get(RV_SCU_IRQ_STATUS) | RV_SCU_IRQ_DONE);
    update_irq();
    m_now = sc_time_stamp();
    m_engine_time = std::max(m_engine_time, m_now);
    start_next();
}

void scu::start_upload()
{
    const uint32_t dims[3] = {m_regs.get(RV_SCU_VOL_DIM_X), m_regs.get(RV_SCU_VOL_DIM_Y),
                              m_regs.get(RV_SCU_VOL_DIM_Z)};
    for (uint32_t d : dims) {
        if (d == 0 || d > m_nodes) {
            fail(RV_SCU_ERR_BAD_DIMS);
            return;
        }
    }
    const uint32_t format = m_regs.get(RV_SCU_VOL_FORMAT);
    if (format != RV_VOL_FORMAT_U8 && format != RV_VOL_FORMAT_U16) {
        fail(RV_SCU_ERR_BAD_FORMAT);
        return;
    }
    m_volume_valid = false;
    std::copy(dims, dims + 3, m_dims);
    m_voxel_bytes = format == RV_VOL_FORMAT_U16 ? 2u : 1u;
    // Tell every node that holds (or held) a slice the new geometry; each allocates its banks.
    const unsigned used = std::max({dims[0], dims[1], dims[2]});
    const unsigned touch = std::max(used, m_configured_nodes);
    for (unsigned i = 0; i < touch; ++i) {
        if (!internal_write32s(RV_VMU_NODE_BASE(i) + RV_VMU_DIM_X,
                               {dims[0], dims[1], dims[2], format, RV_VMU_BANK_CTRL_CONFIGURE})) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    m_configured_nodes = used;
    m_plane.assign(static_cast<size_t>(dims[0]) * dims[1] * m_voxel_bytes, 0);
    m_gather.assign(static_cast<size_t>(dims[1]) * m_voxel_bytes, 0);
    m_plane_fill = 0;
    m_plane_z = 0;
    m_stream_left = m_plane.size() * dims[2];
    m_activity = activity::volume_stream;
}

void scu::start_lut_load()
{
    const uint32_t entries = m_regs.get(RV_SCU_LUT_ENTRIES);
    if (entries != RV_LUT_ENTRIES_8BIT && entries != RV_LUT_ENTRIES_16BIT) {
        fail(RV_SCU_ERR_BAD_LUT_SIZE);
        return;
    }
    m_lut_valid = false;
    if (!internal_write32s(RV_LUT_BASE + RV_LUT_ENTRIES, {entries})) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_lut_entries = entries;
    m_lut_offset = 0;
    m_lut_carry.clear();
    m_stream_left = static_cast<uint64_t>(entries) * RV_LUT_ENTRY_BYTES;
    m_activity = activity::lut_stream;
}

void scu::start_render()
{
    if (!m_volume_valid) {
        fail(RV_SCU_ERR_NO_VOLUME);
        return;
    }
    if (!m_lut_valid) {
        fail(RV_SCU_ERR_NO_LUT);
        return;
    }
    const uint32_t needed = m_voxel_bytes == 2 ? RV_LUT_ENTRIES_16BIT : RV_LUT_ENTRIES_8BIT;
    if (m_lut_entries != needed) {
        fail(RV_SCU_ERR_LUT_MISMATCH);
        return;
    }
    const uint32_t w = m_regs.get(RV_SCU_IMG_WIDTH), h = m_regs.get(RV_SCU_IMG_HEIGHT);
    if (w == 0 || h == 0 || w > RV_MAX_IMAGE_SIDE || h > RV_MAX_IMAGE_SIDE) {
        fail(RV_SCU_ERR_BAD_VIEW);
        return;
    }
    const uint32_t mode = m_regs.get(RV_SCU_RENDER_MODE);
    const bool shaded = (mode & RV_MODE_SHADING_MASK) != 0;
    if (((mode & RV_MODE_MEMORY_MASK) >> RV_MODE_MEMORY_SHIFT) > RV_MODE_MEMORY_SLICES ||
        (mode & ~(RV_MODE_MODEL_MASK | RV_MODE_PROJ_MASK | RV_MODE_INDEX_MASK |
                  RV_MODE_SHADING_MASK | RV_MODE_SAMPLING_MASK | RV_MODE_MEMORY_MASK |
                  RV_MODE_ACCOUNT_MASK | RV_MODE_OPACITY_CORRECT_MASK |
                  RV_MODE_PRECISION_MASK | RV_MODE_RAYTRACE_MASK)) != 0 ||
        ((mode & RV_MODE_INDEX_MASK) >> RV_MODE_INDEX_SHIFT) > RV_MODE_INDEX_DIFFERENCE) {
        fail(RV_SCU_ERR_UNSUPPORTED);
        return;
    }
    const bool raytrace = (mode & RV_MODE_RAYTRACE_MASK) != 0;
    // Ray tracing reads the crossed voxel and its 4 neighbours (s.4.2.2 (3)) of the machine's
    // own memory and sampling, composites in float and does no shading (s.4.1).
    if (raytrace && ((mode & RV_MODE_RAYTRACE_EXCLUDES) != 0 ||
                     (m_regs.get(RV_SCU_SECTION_CTRL) & RV_SECTION_ON) != 0)) {
        fail(RV_SCU_ERR_UNSUPPORTED);
        return;
    }
    if (raytrace) {
        const float delta = bits_to_float(m_regs.get(RV_SCU_RT_DELTA));
        const float reflect = bits_to_float(m_regs.get(RV_SCU_RT_REFLECT));
        const float transmit = bits_to_float(m_regs.get(RV_SCU_RT_TRANSMIT));
        if (!(delta > 0.0f) || !std::isfinite(delta) ||
            m_regs.get(RV_SCU_RT_BOUNCES) > RV_RT_MAX_BOUNCES ||
            m_regs.get(RV_SCU_RT_SKIP) > RV_RT_MAX_SKIP ||
            m_regs.get(RV_SCU_RT_WEIGHTING) > RV_RT_WEIGHT_FIXED || !(reflect >= 0.0f) ||
            !(transmit >= 0.0f) || !(reflect + transmit <= 1.0f)) {
            fail(RV_SCU_ERR_BAD_RAYTRACE);
            return;
        }
    }
    if (m_regs.get(RV_SCU_CUT_COUNT) > RV_MAX_CUT_PLANES) {
        fail(RV_SCU_ERR_BAD_VIEW);
        return;
    }
    const uint32_t access_ps = m_regs.get(RV_SCU_DRAM_ACCESS_PS);
    const uint32_t page_ps = m_regs.get(RV_SCU_DRAM_PAGE_PS);
    const uint32_t layout = m_regs.get(RV_SCU_DRAM_LAYOUT);
    if (access_ps == 0 || access_ps > RV_DRAM_TIME_MAX_PS || page_ps == 0 ||
        page_ps > RV_DRAM_TIME_MAX_PS || layout > RV_DRAM_LAYOUT_PAGE_ROW) {
        fail(RV_SCU_ERR_BAD_TIMING);
        return;
    }
    m_frame_valid = false;
    // Pass the parameters on to the units, then start the ray generator (s.4.1).
    const bool continuous = ((mode & RV_MODE_MODEL_MASK) >> RV_MODE_MODEL_SHIFT) ==
                            RV_MODE_MODEL_CONTINUOUS;
    // Machine cycle = voxel read time (s.4.4).
    const uint64_t cycle64 = rv_machine_cycle_ps(continuous, access_ps, page_ps, layout, raytrace);
    if (cycle64 > 0xFFFFFFFFull) {
        fail(RV_SCU_ERR_BAD_TIMING);
        return;
    }
    const uint32_t cycle_ps = static_cast<uint32_t>(cycle64);
    m_frame_cycle_ps = cycle_ps;
    const sc_time render_start = m_engine_time;
    auto reg = [this](uint32_t offset) { return m_regs.get(offset); };
    // Each unit gets the RENDER_MODE fields it uses in its own mode register (the shared
    // header's RV_<UNIT>_..._FIELDS), and the machine cycle its latency is counted in.
    const uint32_t section = reg(RV_SCU_SECTION_CTRL);
    const uint32_t lut_mode = (mode & RV_LUT_MODE_FIELDS) |
                              ((section & RV_SECTION_OVER_VOLUME) ? RV_LUT_MODE_SECTION_OVER : 0u);
    const bool ok =
        internal_write32s(RV_FB_BASE + RV_FB_WIDTH, {w, h, RV_FB_CTRL_CONFIGURE}) &&
        internal_write32s(RV_BEAM_BASE + RV_BEAM_MODE,
                          {mode & RV_BEAM_MODE_FIELDS, reg(RV_SCU_RT_DELTA), cycle_ps}) &&
        internal_write32s(RV_LUT_BASE + RV_LUT_MODE, {lut_mode, cycle_ps}) &&
        // The depth channel is composited only when the shading stage needs it.
        internal_write32s(RV_VCP_BASE + RV_VCP_CTRL,
                          {(shaded ? RV_VCP_CTRL_DEPTH : 0u) | (mode & RV_VCP_CTRL_FIELDS), cycle_ps}) &&
        internal_write32s(RV_SHADE_BASE + RV_SHADE_CTRL,
                          {(shaded ? RV_SHADE_CTRL_DEPTH_GRADIENT : 0u) | (mode & RV_SHADE_CTRL_FIELDS),
                           reg(RV_SCU_BG_R), reg(RV_SCU_BG_G), reg(RV_SCU_BG_B),
                           reg(RV_SCU_SHADE_AMBIENT), reg(RV_SCU_SHADE_DIFFUSE), cycle_ps,
                           reg(RV_SCU_SPACING_X), reg(RV_SCU_SPACING_Y), reg(RV_SCU_SPACING_Z)}) &&
        // The ray-tracing parameters only when they are used.
        (!raytrace ||
         (internal_write32s(RV_LUT_BASE + RV_LUT_RT_DELTA, {reg(RV_SCU_RT_DELTA)}) &&
          internal_write32s(RV_SHADE_BASE + RV_SHADE_RT_WEIGHTING,
                            {reg(RV_SCU_RT_WEIGHTING), reg(RV_SCU_RT_REFLECT), reg(RV_SCU_RT_TRANSMIT),
                             m_dims[0], m_dims[1], m_dims[2]}) &&
          internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_RT_BOUNCES,
                            {reg(RV_SCU_RT_BOUNCES), reg(RV_SCU_RT_SKIP)}))) &&
        internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_MODE,
                          {mode, w, h, m_dims[0], m_dims[1], m_dims[2], cycle_ps}) &&
        internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_EYE_X,
                          {reg(RV_SCU_EYE_X), reg(RV_SCU_EYE_Y), reg(RV_SCU_EYE_Z),
                           reg(RV_SCU_CENTER_X), reg(RV_SCU_CENTER_Y), reg(RV_SCU_CENTER_Z),
                           reg(RV_SCU_UP_X), reg(RV_SCU_UP_Y), reg(RV_SCU_UP_Z),
                           reg(RV_SCU_FOV_DEG), reg(RV_SCU_VIEW_HEIGHT), reg(RV_SCU_SPACING_X),
                           reg(RV_SCU_SPACING_Y), reg(RV_SCU_SPACING_Z)}) &&
        forward_cut_planes() &&
        internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_SECTION_CTRL,
                          {section, reg(RV_SCU_SECTION_PX), reg(RV_SCU_SECTION_PY),
                           reg(RV_SCU_SECTION_PZ), reg(RV_SCU_SECTION_NX), reg(RV_SCU_SECTION_NY),
                           reg(RV_SCU_SECTION_NZ)}) &&
        internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_CTRL, {RV_RAYGEN_CTRL_START});
    if (!ok) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_frame_start = m_engine_time;
    m_regs.set(RV_SCU_FRAME_PARAM_NS, static_cast<uint32_t>(
                                          (m_frame_start - render_start).to_seconds() * 1e9 + 0.5));
    m_rendering = true;
    m_activity = activity::draining;
}

void scu::frame_done(const sc_time& when, uint64_t rays, uint64_t samples, uint64_t conflicts,
                     uint64_t stall_cycles)
{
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

// ---------------------------------------------------------------------------------------------
// Stream window
// ---------------------------------------------------------------------------------------------
tlm::tlm_response_status scu::stream_in(const unsigned char* data, unsigned len, sc_time& delay)
{
    if (m_activity != activity::volume_stream && m_activity != activity::lut_stream) {
        fail(RV_SCU_ERR_STRAY_DATA);
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    if (len > m_stream_left) {
        fail(RV_SCU_ERR_STRAY_DATA); // more data than the command announced
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    m_stream_left -= len;
    if (m_activity == activity::volume_stream) {
        // The burst's beats arrive one per host-bus cycle and its last beat at m_now; a plane
        // is complete when the beat holding its last byte has arrived.
        const uint64_t width = m_host_bus.width_bytes;
        const uint64_t beats = (len + width - 1) / width;
        const sc_time period(static_cast<double>(m_host_bus.period_ps()), sc_core::SC_PS);
        const sc_time data_end = m_now;
        sc_time stall = sc_core::SC_ZERO_TIME;
        unsigned consumed = 0;
        while (consumed < len) {
            const size_t take = std::min<size_t>(len - consumed, m_plane.size() - m_plane_fill);
            std::memcpy(m_plane.data() + m_plane_fill, data + consumed, take);
            m_plane_fill += take;
            consumed += static_cast<unsigned>(take);
            if (m_plane_fill == m_plane.size()) {
                const uint64_t beat = (consumed + width - 1) / width;
                const sc_time arrival = data_end - period * static_cast<double>(beats - beat) + stall;
                // Two plane buffers: the host waits only while the engine still drains the
                // plane before this one.
                if (m_engine_time > arrival) {
                    stall += m_engine_time - arrival;
                } else {
                    m_engine_time = arrival;
                }
                fan_out_plane();
                m_plane_fill = 0;
                ++m_plane_z;
            }
        }
        delay += stall;
        m_now += stall;
        if (m_stream_left == 0 && m_activity == activity::volume_stream) {
            m_volume_valid = true;
            m_activity = activity::draining;
            complete_at(m_engine_time);
        }
    } else {
        m_lut_carry.insert(m_lut_carry.end(), data, data + len);
        m_engine_time = std::max(m_engine_time, m_now);
        forward_lut_entries();
        if (m_stream_left == 0 && m_activity == activity::lut_stream) {
            m_lut_valid = true;
            m_activity = activity::draining;
            complete_at(m_engine_time);
        }
    }
    return tlm::TLM_OK_RESPONSE;
}

// Plane z holds voxels (x, y, z) with x fastest. Node x's X bank takes column x (y + ny z),
// node y's Y bank takes row y (x + nx z), node z's Z bank takes the whole plane (x + nx y).
void scu::fan_out_plane()
{
    const uint32_t nx = m_dims[0], ny = m_dims[1], z = m_plane_z;
    const unsigned vb = m_voxel_bytes;
    for (uint32_t x = 0; x < nx; ++x) {
        for (uint32_t y = 0; y < ny; ++y) {
            std::memcpy(&m_gather[y * vb], &m_plane[(x + static_cast<size_t>(nx) * y) * vb], vb);
        }
        if (!internal(tlm::TLM_WRITE_COMMAND,
                      RV_VMU_NODE_BASE(x) + RV_VMU_BANK_X_OFFSET +
                          static_cast<uint64_t>(ny) * z * vb,
                      m_gather.data(), ny * vb)) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    for (uint32_t y = 0; y < ny; ++y) {
        if (!internal(tlm::TLM_WRITE_COMMAND,
                      RV_VMU_NODE_BASE(y) + RV_VMU_BANK_Y_OFFSET +
                          static_cast<uint64_t>(nx) * z * vb,
                      &m_plane[static_cast<size_t>(nx) * y * vb], nx * vb)) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    if (!internal(tlm::TLM_WRITE_COMMAND, RV_VMU_NODE_BASE(z) + RV_VMU_BANK_Z_OFFSET,
                  m_plane.data(), static_cast<unsigned>(m_plane.size()))) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
    }
}

void scu::forward_lut_entries()
{
    const size_t whole = m_lut_carry.size() / RV_LUT_ENTRY_BYTES * RV_LUT_ENTRY_BYTES;
    if (whole == 0) {
        return;
    }
    if (!internal(tlm::TLM_WRITE_COMMAND, RV_LUT_TABLE_BASE + m_lut_offset, m_lut_carry.data(),
                  static_cast<unsigned>(whole))) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_lut_offset += whole;
    m_lut_carry.erase(m_lut_carry.begin(), m_lut_carry.begin() + static_cast<long>(whole));
}

// ---------------------------------------------------------------------------------------------
// Internal bus
// ---------------------------------------------------------------------------------------------
bool scu::internal(tlm::tlm_command cmd, uint64_t address, unsigned char* data, unsigned len)
{
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(address);
    gp.set_data_ptr(data);
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_time delay = m_engine_time - sc_time_stamp();
    bus_out->b_transport(gp, delay);
    m_engine_time = sc_time_stamp() + delay;
    return gp.is_response_ok();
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

bool scu::internal_write32s(uint64_t address, std::initializer_list<uint32_t> words)
{
    unsigned char buf[64];
    unsigned n = 0;
    for (uint32_t w : words) {
        store_le32(buf + n, w);
        n += 4;
    }
    return internal(tlm::TLM_WRITE_COMMAND, address, buf, n);
}

} // namespace rv
