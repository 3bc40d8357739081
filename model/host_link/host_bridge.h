// SPDX-License-Identifier: MIT
// The host side of the host bus: a TLM initiator driven from the host program's own thread
// (outside any SystemC process). Simulated time advances with sc_start(): the bridge runs ahead
// by its local offset only over stream writes and synchronises before every other access.
#ifndef RV_MODEL_HOST_LINK_HOST_BRIDGE_H
#define RV_MODEL_HOST_LINK_HOST_BRIDGE_H

#include <cstdint>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "common/bus_config.h"
#include "common/fault_plan.h"

namespace rv {

class host_bridge : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<host_bridge> out;

    SC_HAS_PROCESS(host_bridge);
    host_bridge(sc_core::sc_module_name name, const bus_config& bus);

    bool read32(uint32_t address, uint32_t& value);
    bool write32(uint32_t address, uint32_t value);
    // Split into bursts of at most max_burst_bytes at consecutive addresses.
    bool write_block(uint32_t address, const void* data, size_t len);
    bool read_block(uint32_t address, void* data, size_t len);
    // Runs the simulation until the interrupt line is high or `timeout` passes.
    bool wait_irq(const sc_core::sc_time& timeout);
    // The interrupt line from the SCU.
    sc_core::sc_in<bool> irq;
    // Simulated time as the host sees it (kernel time plus the local offset).
    sc_core::sc_time now() const { return sc_core::sc_time_stamp() + m_local; }
    // Brings the kernel up to the host's local time.
    void sync();
    // Fault injection: a lost_irq fault keeps one rising edge of the line from the host.
    void set_faults(fault_plan& plan) { m_faults = &plan; }

private:
    bool transport(tlm::tlm_command cmd, uint32_t address, unsigned char* data, unsigned len);
    void irq_changed();

    const unsigned m_max_burst;
    sc_core::sc_time m_local = sc_core::SC_ZERO_TIME;
    bool m_irq = false;  // the line as the host sees it
    bool m_line = false; // the line as the SCU drives it
    bool m_lost = false; // a lost edge: the host sees the line low until it falls
    fault_plan* m_faults = nullptr;
    bool m_waiting = false; // in wait_irq: a rising interrupt pauses the simulation
};

} // namespace rv

#endif
