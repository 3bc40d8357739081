// SPDX-License-Identifier: MIT
// The host bus's fault injector (docs/reliability.md, "Faults"): a pass-through in front of the
// SCU, always in place, that makes the faults of the host bus happen when the fault plan says:
// a transaction answered with an error and not served (bus_error), or a burst of volume data
// that reaches the SCU with a bit flipped (bad_burst). It watches the host's command writes to
// tell the bursts of a volume upload from others. With no fault armed it only forwards.
#ifndef RV_MODEL_BUS_FAULT_INJECTOR_H
#define RV_MODEL_BUS_FAULT_INJECTOR_H

#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/fault_plan.h"

namespace rv {

class fault_injector : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<fault_injector> in;
    tlm_utils::simple_initiator_socket<fault_injector> out;

    fault_injector(sc_core::sc_module_name name, fault_plan& plan);

private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);
    // Follows the host's SCU commands: whether stream data now is a volume's.
    void watch_command(const tlm::tlm_generic_payload& gp);

    fault_plan& m_plan;
    bool m_volume_stream = false;
    std::vector<unsigned char> m_copy; // the struck burst's data, one bit flipped
};

} // namespace rv

#endif
