// SPDX-License-Identifier: MIT
// A TLM-2.0 base-protocol checker (IEEE 1666-2011 ch. 14, the generic payload; 11.1, b_transport
// and its timing annotation; 11.2, DMI; 11.3, debug transport) spliced into a socket binding:
// it passes every call on unchanged and checks, around each one, the obligations of the
// initiator (and interconnect) before it and of the target after it. The platform splices one
// into every binding when asked (platform_config::check_protocol; REVOLVER_PROTOCOL_CHECK=1 in
// the environment, as SystemC's own SC_SIGNAL_WRITE_CHECK is). docs/reliability.md lists the
// rules; what breaks one is reported to a protocol_log.
#ifndef RV_MODEL_COMMON_PROTOCOL_CHECKER_H
#define RV_MODEL_COMMON_PROTOCOL_CHECKER_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace rv {

// The rules, each checked where it applies (docs/reliability.md, "Protocol checking").
enum class protocol_rule : unsigned {
    response_preset,  // the initiator sends TLM_INCOMPLETE_RESPONSE (14.17)
    command,          // READ, WRITE or IGNORE (14.10)
    data_pointer,     // a READ or WRITE has a data pointer (14.13)
    data_length,      // greater than 0 (14.14)
    streaming_width,  // greater than 0 (14.15)
    byte_enables,     // a byte-enable pointer comes with a length > 0 (14.16)
    address_range,    // [address, address + length) inside the target's range
    attributes_kept,  // the target leaves command, address, pointers, lengths as sent (14.7)
    write_data_kept,  // a target does not change the data of a write (14.13)
    response_set,     // the target sets the response status (14.17)
    time_forward,     // the annotated delay only increases; time never runs back (11.1.3)
    dmi_hint,         // DMI allowed (14.9) means get_direct_mem_ptr grants the address
    dmi_region,       // a DMI grant holds the address asked for, start <= end (11.2.5)
    debug_length,     // transport_dbg transfers at most the data length (11.3.4)
    debug_consistent, // a debug read sees what a b_transport read at that time sees
    count
};
constexpr unsigned k_protocol_rules = static_cast<unsigned>(protocol_rule::count);

// The rule's name, as messages and docs print it.
const char* rule_name(protocol_rule rule);

struct protocol_violation {
    protocol_rule rule;
    std::string socket; // the checker's name: which binding
    std::string detail; // the transaction and what was wrong
};

// Where the checkers of one platform (or one test bench) report.
class protocol_log {
public:
    enum class policy {
        record, // keep the violations (the checker's own tests)
        abort   // print the first one to stderr and abort: nothing unwinds SystemC's stacks
    };
    explicit protocol_log(policy p = policy::record) : m_policy(p) {}

    void report(protocol_rule rule, const std::string& socket, const std::string& detail);
    const std::vector<protocol_violation>& violations() const { return m_violations; }
    uint64_t count(protocol_rule rule) const { return m_counts[static_cast<unsigned>(rule)]; }
    void clear();

private:
    policy m_policy;
    std::vector<protocol_violation> m_violations; // the first k_kept of them
    std::array<uint64_t, k_protocol_rules> m_counts{};
    static constexpr size_t k_kept = 1000;
};

// What the checker knows of the target behind it.
struct protocol_target {
    uint64_t range_size = UINT64_MAX; // the addresses it serves, from 0
    // Compare every b_transport read with a debug read of the same bytes just before it. Only
    // where reading has no side effect the debug path leaves out (memories, not FIFOs).
    bool compare_debug_reads = false;
};

class protocol_checker : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<protocol_checker> in;     // the initiator's side
    tlm_utils::simple_initiator_socket<protocol_checker> out; // the target's side

    protocol_checker(sc_core::sc_module_name name, protocol_log& log,
                     const protocol_target& target = {});

    uint64_t transactions() const { return m_transactions; } // b_transport and debug calls

private:
    // The attributes a target must leave as they came (14.7).
    struct attributes {
        tlm::tlm_command command;
        uint64_t address;
        unsigned char* data;
        unsigned length;
        unsigned char* byte_enables;
        unsigned byte_enable_length;
        unsigned streaming_width;
        bool operator==(const attributes& o) const;
    };
    static attributes attributes_of(const tlm::tlm_generic_payload& gp);

    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);

    // The initiator's obligations; false if the call should not reach the target at all
    // (a null data pointer would crash it).
    bool check_request(const tlm::tlm_generic_payload& gp, bool debug);
    void check_dmi_hint(tlm::tlm_generic_payload& gp);
    void violation(protocol_rule rule, const tlm::tlm_generic_payload& gp, const std::string& what);

    protocol_log& m_log;
    const protocol_target m_target;
    uint64_t m_transactions = 0;
};

// REVOLVER_PROTOCOL_CHECK is set in the environment to anything but "" or "0".
bool protocol_check_requested();

} // namespace rv

#endif
