// SPDX-License-Identifier: MIT
// Address-decoding router (Accellera SimpleBusLT shape): decodes from the shared map, strips the
// base, adds the transfer latency of bus_config and answers ADDRESS_ERROR for holes.
#ifndef RV_MODEL_BUS_SYSTEM_BUS_H
#define RV_MODEL_BUS_SYSTEM_BUS_H

#include <map>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include "common/bus_config.h"
#include "common/trace.h"

namespace rv {

class system_bus : public sc_core::sc_module {
public:
    tlm_utils::multi_passthrough_target_socket<system_bus> in;     // initiators bind here
    tlm_utils::multi_passthrough_initiator_socket<system_bus> out; // targets bind here

    system_bus(sc_core::sc_module_name name, const bus_config& config);

    // Declare that out[target_index] serves [base, base + size); base is stripped.
    void map(unsigned target_index, uint64_t base, uint64_t size, const std::string& target_name);
    // Name the initiator bound to in[initiator_index] (for traces).
    void name_initiator(unsigned initiator_index, const std::string& name);
    void set_trace(trace_sink* sink) { m_trace = sink; }
    const bus_config& config() const { return m_config; }
    // Transactions served so far, added to `counts` by target name ("unmapped" for holes).
    void add_counts(std::map<std::string, uint64_t>& counts) const;
    // The address map, one line per range.
    std::string describe_map() const;

private:
    struct range {
        uint64_t base;
        uint64_t size;
        unsigned target;
        std::string name;
    };
    const range* decode(uint64_t address, uint64_t length) const;
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    const std::string& initiator_name(int id) const;

    const bus_config m_config;
    std::map<uint64_t, range> m_ranges; // by base
    std::vector<std::string> m_initiators;
    trace_sink* m_trace = nullptr;
    std::vector<uint64_t> m_served; // per target index
    uint64_t m_unmapped = 0;
};

} // namespace rv

#endif
