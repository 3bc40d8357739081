// SPDX-License-Identifier: MIT
// The internal-bus target base: register block, memory above it, debug access (mmio_unit.h).
#include "common/mmio_unit.h"

namespace rv {

mmio_unit::mmio_unit(sc_core::sc_module_name name, const std::string& reg_unit, uint64_t regs_size)
    : sc_module(name), in("in"), m_regs(reg_unit), m_regs_size(regs_size)
{
    in.register_b_transport(this, &mmio_unit::b_transport);
    in.register_transport_dbg(this, &mmio_unit::transport_dbg);
}

tlm::tlm_response_status mmio_unit::serve_memory(bool, uint64_t, unsigned char*, unsigned, bool)
{
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
}

tlm::tlm_response_status mmio_unit::serve(tlm::tlm_generic_payload& gp, bool debug)
{
    tlm::tlm_response_status st = check_plain_payload(gp);
    if (st != tlm::TLM_OK_RESPONSE) {
        return st;
    }
    const bool is_write = gp.get_command() == tlm::TLM_WRITE_COMMAND;
    const uint64_t addr = gp.get_address();
    if (addr < m_regs_size) {
        return m_regs.access(is_write, static_cast<uint32_t>(addr), gp.get_data_ptr(),
                             gp.get_data_length(), debug);
    }
    return serve_memory(is_write, addr, gp.get_data_ptr(), gp.get_data_length(), debug);
}

void mmio_unit::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    m_access_time = sc_core::sc_time_stamp() + delay;
    gp.set_response_status(serve(gp, false));
}

unsigned mmio_unit::transport_dbg(tlm::tlm_generic_payload& gp)
{
    tlm::tlm_response_status st = serve(gp, true);
    gp.set_response_status(st);
    return st == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
}

} // namespace rv
