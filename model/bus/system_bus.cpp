// SPDX-License-Identifier: MIT
// The buses: address decoding, transfer time, holes, tracing and counts (system_bus.h).
#include "bus/system_bus.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rv {

void bus_config::validate(const char* who) const
{
    if (width_bytes == 0 || !(clock_hz > 0.0) || clock_hz > 1.0e12 || max_burst_bytes == 0) {
        throw std::invalid_argument(std::string(who) +
                                    ": bus width, clock and burst size must be positive");
    }
}

system_bus::system_bus(sc_core::sc_module_name name, const bus_config& config)
    : sc_module(name), in("in"), out("out"), m_config(config)
{
    m_config.validate(this->name());
    in.register_b_transport(this, &system_bus::b_transport);
    in.register_transport_dbg(this, &system_bus::transport_dbg);
}

void system_bus::map(unsigned target_index, uint64_t base, uint64_t size,
                     const std::string& target_name)
{
    if (size == 0) {
        throw std::invalid_argument(std::string(name()) + ": empty range for " + target_name);
    }
    auto next = m_ranges.lower_bound(base);
    bool overlaps = (next != m_ranges.end() && next->first < base + size) ||
                    (next != m_ranges.begin() &&
                     std::prev(next)->second.base + std::prev(next)->second.size > base);
    if (overlaps) {
        throw std::invalid_argument(std::string(name()) + ": range of " + target_name +
                                    " overlaps another");
    }
    m_ranges.emplace(base, range{base, size, target_index, target_name});
    if (m_served.size() <= target_index) m_served.resize(target_index + 1, 0);
}

void system_bus::name_initiator(unsigned initiator_index, const std::string& name)
{
    if (m_initiators.size() <= initiator_index) {
        m_initiators.resize(initiator_index + 1);
    }
    m_initiators[initiator_index] = name;
}

const std::string& system_bus::initiator_name(int id) const
{
    static const std::string unknown = "?";
    return id >= 0 && static_cast<size_t>(id) < m_initiators.size() ? m_initiators[id] : unknown;
}

std::string system_bus::describe_map() const
{
    std::ostringstream s;
    for (const auto& [base, r] : m_ranges) {
        char line[160];
        std::snprintf(line, sizeof line, "0x%08llx-0x%08llx %s\n",
                      static_cast<unsigned long long>(base),
                      static_cast<unsigned long long>(base + r.size - 1), r.name.c_str());
        s << line;
    }
    return s.str();
}

const system_bus::range* system_bus::decode(uint64_t address, uint64_t length) const
{
    auto it = m_ranges.upper_bound(address);
    if (it == m_ranges.begin()) {
        return nullptr;
    }
    const range& r = std::prev(it)->second;
    if (address - r.base + length > r.size) {
        return nullptr; // a hole, or a burst running off the end of the range
    }
    return &r;
}

void system_bus::b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    const uint64_t address = gp.get_address();
    const sc_core::sc_time begin = sc_core::sc_time_stamp() + delay;
    const range* r = decode(address, gp.get_data_length());
    size_t trace_id = 0;
    if (m_trace != nullptr) {
        trace_id = m_trace->begin(trace_event{initiator_name(id), r ? r->name : "unmapped",
                                              gp.get_command(), address, gp.get_data_length(),
                                              begin, begin, tlm::TLM_INCOMPLETE_RESPONSE});
    }
    if (r == nullptr) {
        ++m_unmapped;
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        delay += m_config.transfer_time(0); // the address phase still happens
    } else {
        ++m_served[r->target];
        delay += m_config.transfer_time(gp.get_data_length());
        gp.set_address(address - r->base);
        out[r->target]->b_transport(gp, delay);
        gp.set_address(address);
    }
    if (m_trace != nullptr) {
        m_trace->end(trace_id, sc_core::sc_time_stamp() + delay, gp.get_response_status());
    }
}

void system_bus::add_counts(std::map<std::string, uint64_t>& counts) const
{
    std::vector<bool> seen(m_served.size(), false); // a target may serve several ranges
    for (const auto& [base, r] : m_ranges) {
        if (!seen[r.target] && m_served[r.target] != 0) counts[r.name] += m_served[r.target];
        seen[r.target] = true;
    }
    if (m_unmapped != 0) counts["unmapped"] += m_unmapped;
}

unsigned system_bus::transport_dbg(int, tlm::tlm_generic_payload& gp)
{
    const uint64_t address = gp.get_address();
    const range* r = decode(address, gp.get_data_length());
    if (r == nullptr) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return 0;
    }
    gp.set_address(address - r->base);
    unsigned n = out[r->target]->transport_dbg(gp);
    gp.set_address(address);
    return n;
}

} // namespace rv
