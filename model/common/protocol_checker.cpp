// SPDX-License-Identifier: MIT
// The base-protocol rules around each call a binding carries (protocol_checker.h).
#include "common/protocol_checker.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rv {

const char* rule_name(protocol_rule rule)
{
    switch (rule) {
    case protocol_rule::response_preset: return "response_preset";
    case protocol_rule::command: return "command";
    case protocol_rule::data_pointer: return "data_pointer";
    case protocol_rule::data_length: return "data_length";
    case protocol_rule::streaming_width: return "streaming_width";
    case protocol_rule::byte_enables: return "byte_enables";
    case protocol_rule::address_range: return "address_range";
    case protocol_rule::attributes_kept: return "attributes_kept";
    case protocol_rule::write_data_kept: return "write_data_kept";
    case protocol_rule::response_set: return "response_set";
    case protocol_rule::time_forward: return "time_forward";
    case protocol_rule::dmi_hint: return "dmi_hint";
    case protocol_rule::dmi_region: return "dmi_region";
    case protocol_rule::debug_length: return "debug_length";
    case protocol_rule::debug_consistent: return "debug_consistent";
    case protocol_rule::count: break;
    }
    return "?";
}

void protocol_log::report(protocol_rule rule, const std::string& socket, const std::string& detail)
{
    ++m_counts[static_cast<unsigned>(rule)];
    if (m_policy == policy::abort) {
        // Inside a SystemC process an exception would unwind its coroutine stack: stop here,
        // with the binding and the transaction named (and, in a sanitizer build, a stack).
        std::fprintf(stderr, "revolver: TLM-2.0 base protocol broken at %s: %s: %s\n",
                     socket.c_str(), rule_name(rule), detail.c_str());
        std::abort();
    }
    if (m_violations.size() < k_kept) m_violations.push_back({rule, socket, detail});
}

void protocol_log::clear()
{
    m_violations.clear();
    m_counts.fill(0);
}

bool protocol_check_requested()
{
    const char* v = std::getenv("REVOLVER_PROTOCOL_CHECK");
    return v != nullptr && v[0] != '\0' && std::strcmp(v, "0") != 0;
}

bool protocol_checker::attributes::operator==(const attributes& o) const
{
    return command == o.command && address == o.address && data == o.data && length == o.length &&
           byte_enables == o.byte_enables && byte_enable_length == o.byte_enable_length &&
           streaming_width == o.streaming_width;
}

protocol_checker::attributes protocol_checker::attributes_of(const tlm::tlm_generic_payload& gp)
{
    return {gp.get_command(),        gp.get_address(),         gp.get_data_ptr(),
            gp.get_data_length(),    gp.get_byte_enable_ptr(), gp.get_byte_enable_length(),
            gp.get_streaming_width()};
}

protocol_checker::protocol_checker(sc_core::sc_module_name name, protocol_log& log,
                                   const protocol_target& target)
    : sc_module(name), in("in"), out("out"), m_log(log), m_target(target)
{
    in.register_b_transport(this, &protocol_checker::b_transport);
    in.register_transport_dbg(this, &protocol_checker::transport_dbg);
    in.register_get_direct_mem_ptr(this, &protocol_checker::get_direct_mem_ptr);
    out.register_invalidate_direct_mem_ptr(this, &protocol_checker::invalidate_direct_mem_ptr);
}

void protocol_checker::violation(protocol_rule rule, const tlm::tlm_generic_payload& gp,
                                 const std::string& what)
{
    const char* cmd = gp.is_read() ? "read" : gp.is_write() ? "write" : "ignore";
    char head[160];
    std::snprintf(head, sizeof head, "%s 0x%" PRIx64 " length %u at %s: ", cmd,
                  static_cast<uint64_t>(gp.get_address()), gp.get_data_length(),
                  sc_core::sc_time_stamp().to_string().c_str());
    m_log.report(rule, name(), head + what);
}

bool protocol_checker::check_request(const tlm::tlm_generic_payload& gp, bool debug)
{
    // Named in a violation's message only: nothing is built for a call that keeps the rules.
    const char* in_call = debug ? " (transport_dbg)" : " (b_transport)";
    const tlm::tlm_command cmd = gp.get_command();
    if (!debug && gp.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE) {
        violation(protocol_rule::response_preset, gp,
                  "sent with response " + gp.get_response_string() + in_call);
    }
    if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND &&
        cmd != tlm::TLM_IGNORE_COMMAND) {
        violation(protocol_rule::command, gp, "command " + std::to_string(cmd) + in_call);
        return false;
    }
    const unsigned len = gp.get_data_length();
    // Debug transport may ask for 0 bytes (11.3.4); b_transport may not.
    if (!debug && len == 0)
        violation(protocol_rule::data_length, gp, std::string("data length 0") + in_call);
    if (!debug && gp.get_streaming_width() == 0) {
        violation(protocol_rule::streaming_width, gp, std::string("streaming width 0") + in_call);
    }
    if (!debug && gp.get_byte_enable_ptr() != nullptr && gp.get_byte_enable_length() == 0) {
        violation(protocol_rule::byte_enables, gp,
                  std::string("byte enables of length 0") + in_call);
    }
    // A streaming transfer touches [address, address + width) only.
    const uint64_t span = gp.get_streaming_width() != 0 && gp.get_streaming_width() < len
                              ? gp.get_streaming_width()
                              : len;
    if (gp.get_address() > m_target.range_size || span > m_target.range_size - gp.get_address()) {
        violation(protocol_rule::address_range, gp,
                  "past the target's " + std::to_string(m_target.range_size) + " bytes" + in_call);
    }
    if (cmd != tlm::TLM_IGNORE_COMMAND && len != 0 && gp.get_data_ptr() == nullptr) {
        violation(protocol_rule::data_pointer, gp, std::string("null data pointer") + in_call);
        return false; // the target would dereference it
    }
    return true;
}

void protocol_checker::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ++m_transactions;
    if (!check_request(gp, false)) {
        gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return;
    }
    const attributes sent = attributes_of(gp);
    const sc_core::sc_time local_before = sc_core::sc_time_stamp() + delay;
    const unsigned len = gp.get_data_length();
    const bool has_data = gp.get_data_ptr() != nullptr && len != 0;
    // Local copies: a target that waits may let another process through this checker.
    std::vector<unsigned char> write_copy, debug_copy;
    if (gp.is_write() && has_data) write_copy.assign(gp.get_data_ptr(), gp.get_data_ptr() + len);
    unsigned debug_bytes = 0;
    // A plain read only: byte enables leave bytes untouched, streaming reads one place again.
    const bool plain = gp.get_byte_enable_ptr() == nullptr && gp.get_streaming_width() >= len;
    if (m_target.compare_debug_reads && gp.is_read() && has_data && plain) {
        debug_copy.assign(len, 0);
        tlm::tlm_generic_payload d;
        d.set_command(tlm::TLM_READ_COMMAND);
        d.set_address(gp.get_address());
        d.set_data_ptr(debug_copy.data());
        d.set_data_length(len);
        d.set_streaming_width(len);
        d.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        debug_bytes = out->transport_dbg(d);
    }

    out->b_transport(gp, delay);

    if (!(attributes_of(gp) == sent)) {
        violation(protocol_rule::attributes_kept, gp,
                  "the target returned other command, address, data pointer, length, byte "
                  "enables or streaming width than it was sent");
        return; // the checks below would read what the target left
    }
    if (gp.is_write() && has_data && std::memcmp(gp.get_data_ptr(), write_copy.data(), len) != 0) {
        violation(protocol_rule::write_data_kept, gp, "the target changed the data of a write");
    }
    if (gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) {
        violation(protocol_rule::response_set, gp, "the target left TLM_INCOMPLETE_RESPONSE");
    }
    const sc_core::sc_time local_after = sc_core::sc_time_stamp() + delay;
    if (local_after < local_before) {
        violation(protocol_rule::time_forward, gp,
                  "the local time ran back from " + local_before.to_string() + " to " +
                      local_after.to_string());
    }
    if (!debug_copy.empty() && debug_bytes == len && gp.is_response_ok() &&
        std::memcmp(gp.get_data_ptr(), debug_copy.data(), len) != 0) {
        violation(protocol_rule::debug_consistent, gp,
                  "a debug read of the same bytes just before saw other data");
    }
    if (gp.is_dmi_allowed()) check_dmi_hint(gp);
}

void protocol_checker::check_dmi_hint(tlm::tlm_generic_payload& gp)
{
    tlm::tlm_generic_payload q;
    q.set_command(gp.get_command());
    q.set_address(gp.get_address());
    tlm::tlm_dmi dmi;
    const bool granted = out->get_direct_mem_ptr(q, dmi);
    const bool access = gp.is_read()    ? dmi.is_read_allowed()
                        : gp.is_write() ? dmi.is_write_allowed()
                                        : dmi.is_read_allowed() || dmi.is_write_allowed();
    if (!granted || !access || dmi.get_start_address() > gp.get_address() ||
        dmi.get_end_address() < gp.get_address()) {
        violation(protocol_rule::dmi_hint, gp,
                  "DMI allowed in the response, but get_direct_mem_ptr does not grant it");
    }
}

unsigned protocol_checker::transport_dbg(tlm::tlm_generic_payload& gp)
{
    ++m_transactions;
    if (!check_request(gp, true)) return 0;
    const attributes sent = attributes_of(gp);
    const unsigned n = out->transport_dbg(gp);
    if (!(attributes_of(gp) == sent)) {
        violation(protocol_rule::attributes_kept, gp,
                  "transport_dbg returned other command, address, data pointer or length");
    }
    if (n > sent.length) {
        violation(protocol_rule::debug_length, gp,
                  "transport_dbg says it moved " + std::to_string(n) + " bytes");
    }
    return n;
}

bool protocol_checker::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi)
{
    const uint64_t address = gp.get_address();
    const bool granted = out->get_direct_mem_ptr(gp, dmi);
    if (granted && (dmi.get_start_address() > dmi.get_end_address() ||
                    dmi.get_start_address() > address || dmi.get_end_address() < address)) {
        violation(protocol_rule::dmi_region, gp,
                  "the DMI region granted does not hold the address asked for");
    }
    return granted;
}

void protocol_checker::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end)
{
    in->invalidate_direct_mem_ptr(start, end);
}

} // namespace rv
