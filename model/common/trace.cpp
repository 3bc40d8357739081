// SPDX-License-Identifier: MIT
// The in-memory trace recorder and its one-line event format (trace.h).
#include "common/trace.h"

#include <cstdio>

namespace rv {

const char* command_letter(tlm::tlm_command command)
{
    switch (command) {
    case tlm::TLM_READ_COMMAND: return "R";
    case tlm::TLM_WRITE_COMMAND: return "W";
    default: return "I";
    }
}

std::string format_event(const trace_event& e)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.3f %.3f %s -> %s %s 0x%08llx %u%s",
                  e.begin.to_seconds() * 1e9, e.end.to_seconds() * 1e9, e.initiator.c_str(),
                  e.target.c_str(), command_letter(e.command),
                  static_cast<unsigned long long>(e.address), e.length,
                  e.response == tlm::TLM_OK_RESPONSE ? "" : " ERROR");
    return buf;
}

} // namespace rv
