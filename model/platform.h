// SPDX-License-Identifier: MIT
// The whole machine (Fig. 2): host bridge -> host bus -> SCU -> internal bus -> units.
#ifndef RV_MODEL_PLATFORM_H
#define RV_MODEL_PLATFORM_H

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "bus/fault_injector.h"
#include "bus/system_bus.h"
#include "common/bus_config.h"
#include "common/fault_plan.h"
#include "common/link_monitor.h"
#include "common/protocol_checker.h"
#include "common/simulation.h"
#include "common/trace.h"
#include "control/scu.h"
#include "frame/frame_buffer.h"
#include "host_link/host_bridge.h"
#include "pixel/vcp_tree.h"
#include "raygen/ray_generator.h"
#include "shading/shading_unit.h"
#include "voxel/c_alpha_lut.h"
#include "voxel/vmu_array.h"
#include "voxel/vmu_node.h"

namespace rv {

struct platform_config {
    unsigned nodes = 512;                        // VMU nodes: the largest volume side
    bus_config host_bus{};                       // default: 32-bit, 33 MHz, 4 KiB bursts
    bus_config internal_bus{8, 66.0e6, 1, 4096}; // 64-bit, 66 MHz
    simulation_config simulation{};              // the simulator's threads and approximations
    // A TLM-2.0 base-protocol checker in every socket binding (protocol_checker.h); a broken
    // rule aborts with the binding and the transaction named. Test builds set it through the
    // environment (REVOLVER_PROTOCOL_CHECK=1); off, the bindings are direct.
    bool check_protocol = protocol_check_requested();
    void validate() const;
};

class platform : public sc_core::sc_module {
public:
    // The simulator's own state (no part of the machine): built first, the units use it.
    rv::simulation simulation;
    // The fault armed for injection (none unless a test or --inject arms one; fault_plan.h).
    fault_plan faults;
    host_bridge host;
    system_bus host_bus;
    fault_injector host_faults; // in front of the SCU: the host bus's faults
    scu control;
    system_bus internal_bus;
    ray_generator raygen;
    sc_core::sc_vector<vmu_node> nodes;
    vmu_array vmu;
    c_alpha_lut lut;
    vcp_tree vcp;
    shading_unit shading;
    frame_buffer frame;
    // The pipeline's point-to-point links, in the order of Fig. 2.
    link_monitor link_rays, link_values, link_leaves, link_pixels, link_frame;

    // The wires (signals, not transactions): the host interrupt and the frame-done report.
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> irq_line;
    sc_core::sc_signal<frame_report> frame_done_line;
    sc_core::sc_signal<uint64_t> frames_aborted_line;

    // Debug port on the internal bus (transport_dbg only: no time, no side effects).
    tlm_utils::simple_initiator_socket<platform> debug_port;

    platform(sc_core::sc_module_name name, const platform_config& config);

    // transport_dbg through the internal bus; returns the bytes transferred (0 on error).
    unsigned debug_access(tlm::tlm_command command, uint64_t address, void* data, unsigned len);

    // Record every bus transaction into `sink` (nullptr stops recording).
    void set_trace(trace_sink* sink);
    // Transactions served per unit since the platform was built, bus and link ones together
    // (the 512 nodes count as one unit, "vmu"). Always counted, traced or not.
    std::map<std::string, uint64_t> transaction_counts() const;
    // Both address maps, as printed at start.
    std::string describe_address_map() const;
    const platform_config& config() const { return m_config; }
    // The checkers spliced into the bindings (none unless config().check_protocol).
    const std::vector<std::unique_ptr<protocol_checker>>& protocol_checkers() const
    {
        return m_checkers;
    }

private:
    // Binds `from` to `to`, through a checker named check_<what> when asked for.
    template <class From, class To>
    void connect(From& from, To& to, const std::string& what, const protocol_target& target);
    // Maps [base, base + size) of `bus` to out[index] and binds `socket` there.
    template <class To>
    void attach(system_bus& bus, unsigned index, uint64_t base, uint64_t size,
                const std::string& name, To& socket);

    const platform_config m_config;
    protocol_log m_protocol{protocol_log::policy::abort};
    std::vector<std::unique_ptr<protocol_checker>> m_checkers;
};

} // namespace rv

#endif
