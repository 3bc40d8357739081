// SPDX-License-Identifier: MIT
// Recorded transactions as Perfetto trace-event JSON (perfetto_writer.h, docs/tracing.md).
#include "common/perfetto_writer.h"

#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace rv {

void write_perfetto_json(std::ostream& out, const std::vector<trace_event>& events)
{
    nlohmann::json trace_events = nlohmann::json::array();
    std::map<std::string, int> tracks;
    auto track_of = [&](const std::string& unit) {
        auto [it, inserted] = tracks.emplace(unit, static_cast<int>(tracks.size()) + 1);
        if (inserted) {
            trace_events.push_back({{"ph", "M"},
                                    {"name", "thread_name"},
                                    {"pid", 1},
                                    {"tid", it->second},
                                    {"args", {{"name", unit}}}});
        }
        return it->second;
    };
    trace_events.push_back(
        {{"ph", "M"}, {"name", "process_name"}, {"pid", 1}, {"args", {{"name", "revolver"}}}});
    for (const trace_event& e : events) {
        char address[32];
        std::snprintf(address, sizeof address, "0x%08llx",
                      static_cast<unsigned long long>(e.address));
        double begin_us = e.begin.to_seconds() * 1e6;
        double end_us = e.end.to_seconds() * 1e6;
        trace_events.push_back({{"ph", "X"},
                                {"name", std::string(command_letter(e.command)) + " " + address},
                                {"cat", e.initiator},
                                {"pid", 1},
                                {"tid", track_of(e.target)},
                                {"ts", begin_us},
                                {"dur", end_us - begin_us},
                                {"args",
                                 {{"initiator", e.initiator},
                                  {"address", address},
                                  {"length", e.length},
                                  {"ok", e.response == tlm::TLM_OK_RESPONSE}}}});
    }
    nlohmann::json doc = {{"traceEvents", trace_events}, {"displayTimeUnit", "ns"}};
    out << doc.dump() << '\n';
}

} // namespace rv
