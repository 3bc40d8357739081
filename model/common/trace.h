// SPDX-License-Identifier: MIT
// Transaction tracing: every bus and link transaction can be handed to a sink.
#ifndef RV_MODEL_COMMON_TRACE_H
#define RV_MODEL_COMMON_TRACE_H

#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>

namespace rv {

struct trace_event {
    std::string initiator; // unit that started the transaction
    std::string target;    // unit that served it
    tlm::tlm_command command;
    uint64_t address; // address on the bus that carried it (0 on point-to-point links)
    uint32_t length;  // bytes
    sc_core::sc_time begin;
    sc_core::sc_time end;
    tlm::tlm_response_status response;
};

// A sink sees a transaction twice: when it starts (so nested transactions are listed after the
// one that caused them) and when it ends.
class trace_sink {
public:
    virtual ~trace_sink() = default;
    virtual size_t begin(const trace_event& event) = 0;
    virtual void end(size_t id, const sc_core::sc_time& end, tlm::tlm_response_status response) = 0;
};

// Keeps every event in memory, in the order the transactions started.
class trace_recorder : public trace_sink {
public:
    size_t begin(const trace_event& event) override
    {
        m_events.push_back(event);
        return m_events.size() - 1;
    }
    void end(size_t id, const sc_core::sc_time& end, tlm::tlm_response_status response) override
    {
        m_events[id].end = end;
        m_events[id].response = response;
    }
    const std::vector<trace_event>& events() const { return m_events; }
    void clear() { m_events.clear(); }

private:
    std::vector<trace_event> m_events;
};

// "R"/"W" for reads and writes.
const char* command_letter(tlm::tlm_command command);

// One line per event: "<begin ns> <end ns> <initiator> -> <target> <R|W> 0x<address> <length>",
// the format of the golden sequences in docs/tracing.md.
std::string format_event(const trace_event& event);

} // namespace rv

#endif
