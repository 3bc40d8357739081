// SPDX-License-Identifier: MIT
// Recorded transactions as Perfetto trace-event JSON (perfetto_writer.h, docs/tracing.md).
#include "common/perfetto_writer.h"

#include <cstdio>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace rv {

// Written one event at a time, each as nlohmann's dump() of it, in the order and with the
// separators the dump() of the whole document gives (its keys sorted: "displayTimeUnit" first),
// so that writing a trace needs the memory of one event, not of a document of them all.
void write_perfetto_json(std::ostream& out, const std::vector<trace_event>& events)
{
    out << "{\"displayTimeUnit\":\"ns\",\"traceEvents\":[";
    bool first = true;
    auto emit = [&](const nlohmann::json& e) {
        if (!first) out << ',';
        first = false;
        out << e.dump();
    };
    emit({{"ph", "M"}, {"name", "process_name"}, {"pid", 1}, {"args", {{"name", "revolver"}}}});
    std::map<std::string, int> tracks;
    for (const trace_event& e : events) {
        // A unit's track is named just before its first event.
        auto [it, inserted] = tracks.emplace(e.target, static_cast<int>(tracks.size()) + 1);
        if (inserted) {
            emit({{"ph", "M"},
                  {"name", "thread_name"},
                  {"pid", 1},
                  {"tid", it->second},
                  {"args", {{"name", e.target}}}});
        }
        char address[32];
        std::snprintf(address, sizeof address, "0x%08llx",
                      static_cast<unsigned long long>(e.address));
        double begin_us = e.begin.to_seconds() * 1e6;
        double end_us = e.end.to_seconds() * 1e6;
        emit({{"ph", "X"},
              {"name", std::string(command_letter(e.command)) + " " + address},
              {"cat", e.initiator},
              {"pid", 1},
              {"tid", it->second},
              {"ts", begin_us},
              {"dur", end_us - begin_us},
              {"args",
               {{"initiator", e.initiator},
                {"address", address},
                {"length", e.length},
                {"ok", e.response == tlm::TLM_OK_RESPONSE}}}});
    }
    out << "]}\n";
}

} // namespace rv
