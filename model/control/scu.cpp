// SPDX-License-Identifier: MIT
// The SCU (s.4.1): its registers, the host side, the command FIFO, the interrupt and the internal
// bus; the stream commands are in scu_stream.cpp, RENDER in scu_render.cpp (scu.h).
#include "control/scu.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

scu::scu(sc_core::sc_module_name name, unsigned nodes, const bus_config& host_bus)
    : sc_module(name), host_in("host_in"), bus_out("bus_out"), irq("irq"),
      frame_done_in("frame_done_in"), frames_aborted_in("frames_aborted_in"), m_nodes(nodes),
      m_host_bus(host_bus), m_regs("SCU")
{
    m_regs.on_write(RV_SCU_CTRL, [this](uint32_t v) {
        if (v & RV_SCU_CTRL_RESET) {
            reset();
        }
        m_regs.set(RV_SCU_CTRL, v & (RV_SCU_CTRL_IRQ_EN | RV_SCU_CTRL_VERIFY));
        update_irq();
    });
    m_regs.on_read(RV_SCU_STATUS, [this] { return status(); });
    m_regs.on_write(RV_SCU_IRQ_STATUS, [this](uint32_t) { update_irq(); });
    m_regs.on_write(RV_SCU_CMD, [this](uint32_t v) { push_command(v); });
    m_regs.on_read(RV_SCU_CMD_FREE,
                   [this] { return static_cast<uint32_t>(RV_SCU_CMD_FIFO_DEPTH - m_fifo.size()); });
    m_regs.on_read(RV_SCU_NODES, [this] { return m_nodes; });
    m_regs.on_read(RV_SCU_STREAM_LEFT, [this] {
        return static_cast<uint32_t>(std::min<uint64_t>(m_stream_left, UINT32_MAX));
    });
    host_in.register_b_transport(this, &scu::b_transport);
    host_in.register_transport_dbg(this, &scu::transport_dbg);
    SC_METHOD(on_complete);
    sensitive << m_complete_event;
    dont_initialize();
    SC_METHOD(frame_done);
    sensitive << frame_done_in;
    dont_initialize();
    SC_METHOD(frame_aborted);
    sensitive << frames_aborted_in;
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
        irq.write(level);
    }
}

void scu::reset()
{
    stop_frame();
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
        st = m_regs.access(is_write, static_cast<uint32_t>(addr - RV_HOST_SCU_REGS_BASE), data, len,
                           false);
    } else if (addr >= RV_HOST_STREAM_BASE && addr < RV_HOST_STREAM_BASE + RV_HOST_STREAM_SIZE) {
        st = is_write ? stream_in(data, len, delay) : tlm::TLM_COMMAND_ERROR_RESPONSE;
    } else if (addr >= RV_HOST_FRAME_BASE && addr < RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE) {
        if (is_write) {
            st = tlm::TLM_COMMAND_ERROR_RESPONSE;
        } else {
            // The frame window is passed through to the frame buffer's memory.
            m_engine_time = std::max(m_engine_time, m_now);
            st = internal(tlm::TLM_READ_COMMAND, RV_FB_MEM_BASE + (addr - RV_HOST_FRAME_BASE), data,
                          len)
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
    tlm::tlm_response_status st =
        m_regs.access(gp.get_command() == tlm::TLM_WRITE_COMMAND, static_cast<uint32_t>(addr),
                      gp.get_data_ptr(), gp.get_data_length(), true);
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
        case RV_SCU_CMD_NOP: break;
        case RV_SCU_CMD_UPLOAD_VOLUME: start_upload(); break;
        case RV_SCU_CMD_LOAD_LUT: start_lut_load(); break;
        case RV_SCU_CMD_RENDER: start_render(); break;
        default: fail(RV_SCU_ERR_BAD_COMMAND); break;
        }
    }
}

// A frame still in the pipeline when the SCU resets or a command fails: the ray generator
// issues no further row, so no row reads the banks of a volume uploaded after it (the SCU, idle
// again, takes the next command at once).
void scu::stop_frame()
{
    if (!m_rendering) return;
    m_rendering = false;
    m_frame_valid = false;
    // The engine has been idle since the frame's parameters: it writes at the access's time.
    m_engine_time = std::max(m_engine_time, m_now);
    (void)internal_write32s(RV_RAYGEN_BASE + RV_RAYGEN_CTRL, {RV_RAYGEN_CTRL_ABORT});
}

void scu::fail(uint32_t error)
{
    // A failed command flushes the FIFO: later commands depended on it; a frame running ends.
    stop_frame();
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
    m_complete_event.notify(when > sc_time_stamp() ? when - sc_time_stamp()
                                                   : sc_core::SC_ZERO_TIME);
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
