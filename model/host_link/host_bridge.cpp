// SPDX-License-Identifier: MIT
// The host side of the host bus, driven from the host program's thread (host_bridge.h).
#include "host_link/host_bridge.h"

#include <algorithm>

namespace rv {

host_bridge::host_bridge(sc_core::sc_module_name name, const bus_config& bus)
    : sc_module(name), out("out"), irq("irq"), m_max_burst(bus.max_burst_bytes)
{
    SC_METHOD(irq_changed);
    sensitive << irq;
    dont_initialize();
}

void host_bridge::sync()
{
    if (m_local > sc_core::SC_ZERO_TIME) {
        sc_core::sc_start(m_local);
        m_local = sc_core::SC_ZERO_TIME;
    }
    // sc_start(t) leaves events due exactly at the new time pending, and a host access can
    // change a signal (the interrupt line): run the delta cycles now, so that what the host
    // reads next reflects everything up to its own time.
    while (sc_core::sc_pending_activity_at_current_time()) {
        sc_core::sc_start(sc_core::SC_ZERO_TIME);
    }
}

bool host_bridge::transport(tlm::tlm_command cmd, uint32_t address, unsigned char* data,
                            unsigned len)
{
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(address);
    gp.set_data_ptr(data);
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    out->b_transport(gp, m_local);
    return gp.is_response_ok();
}

bool host_bridge::read32(uint32_t address, uint32_t& value)
{
    sync();
    unsigned char b[4] = {0, 0, 0, 0};
    bool ok = transport(tlm::TLM_READ_COMMAND, address, b, 4);
    value = static_cast<uint32_t>(b[0]) | (static_cast<uint32_t>(b[1]) << 8) |
            (static_cast<uint32_t>(b[2]) << 16) | (static_cast<uint32_t>(b[3]) << 24);
    sync();
    return ok;
}

bool host_bridge::write32(uint32_t address, uint32_t value)
{
    sync();
    unsigned char b[4] = {static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
                          static_cast<unsigned char>(value >> 16),
                          static_cast<unsigned char>(value >> 24)};
    bool ok = transport(tlm::TLM_WRITE_COMMAND, address, b, 4);
    sync();
    return ok;
}

bool host_bridge::write_block(uint32_t address, const void* data, size_t len)
{
    // Stream writes run ahead of the kernel (temporal decoupling); the SCU computes its own
    // times from the annotated delay, so the result does not depend on when we synchronise.
    auto* p = static_cast<unsigned char*>(const_cast<void*>(data));
    for (size_t done = 0; done < len;) {
        unsigned n = static_cast<unsigned>(std::min<size_t>(m_max_burst, len - done));
        if (!transport(tlm::TLM_WRITE_COMMAND, address + static_cast<uint32_t>(done), p + done,
                       n)) {
            sync();
            return false;
        }
        done += n;
        if (m_local > sc_core::sc_time(1, sc_core::SC_MS)) {
            sync();
        }
    }
    return true;
}

bool host_bridge::read_block(uint32_t address, void* data, size_t len)
{
    sync();
    auto* p = static_cast<unsigned char*>(data);
    for (size_t done = 0; done < len;) {
        unsigned n = static_cast<unsigned>(std::min<size_t>(m_max_burst, len - done));
        if (!transport(tlm::TLM_READ_COMMAND, address + static_cast<uint32_t>(done), p + done, n)) {
            sync();
            return false;
        }
        done += n;
    }
    sync();
    return true;
}

void host_bridge::irq_changed()
{
    const bool line = irq.read();
    if (line && !m_line && m_faults != nullptr && m_faults->strike(fault_kind::lost_irq)) {
        m_lost = true; // this edge never reaches the host's interrupt controller
    }
    if (!line) m_lost = false;
    m_line = line;
    const bool level = line && !m_lost;
    m_irq = level;
    // Hand control back to the host thread waiting in wait_irq. Only then: in a simulation of
    // the user's own (sc_main with a test bench on the host bus) nobody waits here, and a pause
    // would end the user's sc_start early.
    if (level && m_waiting && sc_core::sc_get_status() == sc_core::SC_RUNNING) {
        sc_core::sc_pause();
    }
}

bool host_bridge::wait_irq(const sc_core::sc_time& timeout)
{
    sync();
    if (m_irq) {
        return true;
    }
    const sc_core::sc_time deadline = sc_core::sc_time_stamp() + timeout;
    m_waiting = true;
    while (!m_irq && sc_core::sc_time_stamp() < deadline) {
        sc_core::sc_start(deadline - sc_core::sc_time_stamp());
    }
    m_waiting = false;
    // An interrupt due exactly at the deadline: its delta cycles (the SCU's write, the line's
    // update, this bridge's method) all run at the deadline's time.
    while (!m_irq && sc_core::sc_pending_activity_at_current_time()) {
        sc_core::sc_start(sc_core::SC_ZERO_TIME);
    }
    return m_irq;
}

} // namespace rv
