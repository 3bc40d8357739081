// SPDX-License-Identifier: MIT
// A point-to-point pipeline link (s.4.1, Fig. 2) between two units: passes each transaction on
// unchanged, counts it, and hands it to the trace sink like a bus transaction. A link carries a
// batch of rays, so the traced length is the batch's ray count, not bytes.
#ifndef RV_MODEL_COMMON_LINK_MONITOR_H
#define RV_MODEL_COMMON_LINK_MONITOR_H

#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/ray_link.h"
#include "common/trace.h"

namespace rv {

class link_monitor : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<link_monitor> in;
    tlm_utils::simple_initiator_socket<link_monitor> out;

    // What the traced length counts.
    enum class payload { rays, bytes };

    link_monitor(sc_core::sc_module_name name, std::string initiator, std::string target,
                 payload kind)
        : sc_module(name), in("in"), out("out"), m_initiator(std::move(initiator)),
          m_target(std::move(target)), m_kind(kind)
    {
        in.register_b_transport(this, &link_monitor::b_transport);
    }

    void set_trace(trace_sink* sink) { m_trace = sink; }
    uint64_t transactions() const { return m_count; }
    const std::string& target() const { return m_target; }

private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
    {
        ++m_count;
        size_t id = 0;
        if (m_trace != nullptr) {
            const sc_core::sc_time begin = sc_core::sc_time_stamp() + delay;
            const uint32_t length = traced_length(gp);
            id = m_trace->begin(trace_event{m_initiator, m_target, gp.get_command(),
                                            gp.get_address(), length, begin, begin,
                                            tlm::TLM_INCOMPLETE_RESPONSE});
        }
        out->b_transport(gp, delay);
        if (m_trace != nullptr) {
            m_trace->end(id, sc_core::sc_time_stamp() + delay, gp.get_response_status());
        }
    }

    uint32_t traced_length(tlm::tlm_generic_payload& gp) const
    {
        const ray_batch* batch = m_kind == payload::bytes ? nullptr : batch_of(gp);
        if (batch == nullptr) return gp.get_data_length();
        return static_cast<uint32_t>(batch->rays.size());
    }

    const std::string m_initiator, m_target;
    const payload m_kind;
    trace_sink* m_trace = nullptr;
    uint64_t m_count = 0;
};

} // namespace rv

#endif
