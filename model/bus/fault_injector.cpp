// SPDX-License-Identifier: MIT
// The host bus's fault injector (fault_injector.h).
#include "bus/fault_injector.h"

#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

fault_injector::fault_injector(sc_core::sc_module_name name, fault_plan& plan)
    : sc_module(name), in("in"), out("out"), m_plan(plan)
{
    in.register_b_transport(this, &fault_injector::b_transport);
    in.register_transport_dbg(this, &fault_injector::transport_dbg);
    in.register_get_direct_mem_ptr(this, &fault_injector::get_direct_mem_ptr);
    out.register_invalidate_direct_mem_ptr(this, &fault_injector::invalidate_direct_mem_ptr);
}

void fault_injector::watch_command(const tlm::tlm_generic_payload& gp)
{
    if (gp.get_command() != tlm::TLM_WRITE_COMMAND || gp.get_data_length() != 4 ||
        gp.get_data_ptr() == nullptr) {
        return;
    }
    const unsigned char* d = gp.get_data_ptr();
    const uint32_t value = static_cast<uint32_t>(d[0]) | (static_cast<uint32_t>(d[1]) << 8) |
                           (static_cast<uint32_t>(d[2]) << 16) |
                           (static_cast<uint32_t>(d[3]) << 24);
    if (gp.get_address() == RV_HOST_SCU_REGS_BASE + RV_SCU_CMD) {
        m_volume_stream = value == RV_SCU_CMD_UPLOAD_VOLUME;
    } else if (gp.get_address() == RV_HOST_SCU_REGS_BASE + RV_SCU_CTRL &&
               (value & RV_SCU_CTRL_RESET)) {
        m_volume_stream = false;
    }
}

void fault_injector::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    if (m_plan.strike(fault_kind::bus_error)) {
        gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE); // not served
        return;
    }
    watch_command(gp);
    if (m_plan.armed() != fault_kind::bad_burst) {
        out->b_transport(gp, delay);
        return;
    }
    const uint64_t addr = gp.get_address();
    const bool stream = gp.get_command() == tlm::TLM_WRITE_COMMAND && addr >= RV_HOST_STREAM_BASE &&
                        addr < RV_HOST_STREAM_BASE + RV_HOST_STREAM_SIZE;
    if (!stream || !m_volume_stream || gp.get_data_length() == 0 ||
        !m_plan.strike(fault_kind::bad_burst)) {
        out->b_transport(gp, delay);
        return;
    }
    // In transit: the SCU receives a copy with the top bit of the burst's middle byte flipped;
    // the host's buffer is left as it sent it.
    unsigned char* sent = gp.get_data_ptr();
    m_copy.assign(sent, sent + gp.get_data_length());
    m_copy[m_copy.size() / 2] ^= 0x80;
    gp.set_data_ptr(m_copy.data());
    out->b_transport(gp, delay);
    gp.set_data_ptr(sent);
}

unsigned fault_injector::transport_dbg(tlm::tlm_generic_payload& gp)
{
    return out->transport_dbg(gp);
}

bool fault_injector::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi)
{
    return out->get_direct_mem_ptr(gp, dmi);
}

void fault_injector::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end)
{
    in->invalidate_direct_mem_ptr(start, end);
}

} // namespace rv
