// SPDX-License-Identifier: MIT
// Base of the internal-bus targets: a register block at offset 0 and, optionally, memory above
// it. Derived units add registers' hooks and serve their memory in serve_memory().
#ifndef RV_MODEL_COMMON_MMIO_UNIT_H
#define RV_MODEL_COMMON_MMIO_UNIT_H

#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "common/reg.h"

namespace rv {

class mmio_unit : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<mmio_unit> in; // internal bus

    mmio_unit(sc_core::sc_module_name name, const std::string& reg_unit, uint64_t regs_size);

    reg_bank& regs() { return m_regs; }

    // `cycles` machine cycles of `cycle_ps` each, as a SystemC time.
    static sc_core::sc_time cycles(uint64_t cycles, uint64_t cycle_ps)
    {
        return sc_core::sc_time(static_cast<double>(cycles * cycle_ps), sc_core::SC_PS);
    }

protected:
    // Memory above the register block; `offset` is relative to the unit's base.
    virtual tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset,
                                                  unsigned char* data, unsigned len, bool debug);
    reg_bank m_regs;
    // Simulated time of the access being served (kernel time plus the annotated delay), for
    // register hooks that start something.
    sc_core::sc_time m_access_time;

private:
    tlm::tlm_response_status serve(tlm::tlm_generic_payload& gp, bool debug);
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    const uint64_t m_regs_size;
};

} // namespace rv

#endif
