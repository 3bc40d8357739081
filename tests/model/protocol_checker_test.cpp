// SPDX-License-Identifier: MIT
// The base-protocol checker alone (model/common/protocol_checker.h): a test initiator, the
// checker, and a target that is correct unless a test breaks it. Every rule is broken once, on
// its own, and caught as that rule and no other; correct traffic passes unchanged and unflagged;
// in the platform's policy a broken rule stops the process with the binding named.
#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/protocol_checker.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;
using rv::protocol_checker;
using rv::protocol_log;
using rv::protocol_rule;

// A 64-byte memory that answers correctly (10 ns a transaction) unless a hook says otherwise.
class memory_target : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<memory_target> socket;
    std::vector<unsigned char> memory = std::vector<unsigned char>(64, 0);
    // Runs after the correct answer is in place: a test breaks the protocol here.
    std::function<void(tlm::tlm_generic_payload&, sc_time&)> after_transport;
    std::function<unsigned(tlm::tlm_generic_payload&, unsigned)> after_debug;
    std::function<bool(tlm::tlm_generic_payload&, tlm::tlm_dmi&)> dmi;

    explicit memory_target(sc_core::sc_module_name name) : sc_module(name), socket("socket")
    {
        socket.register_b_transport(this, &memory_target::b_transport);
        socket.register_transport_dbg(this, &memory_target::transport_dbg);
        socket.register_get_direct_mem_ptr(this, &memory_target::get_direct_mem_ptr);
    }

private:
    tlm::tlm_response_status serve(tlm::tlm_generic_payload& gp)
    {
        const uint64_t a = gp.get_address();
        const unsigned n = gp.get_data_length();
        if (gp.get_command() == tlm::TLM_IGNORE_COMMAND || n == 0) return tlm::TLM_OK_RESPONSE;
        if (a > memory.size() || n > memory.size() - a) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
        if (gp.is_read()) {
            std::memcpy(gp.get_data_ptr(), memory.data() + a, n);
        } else {
            std::memcpy(memory.data() + a, gp.get_data_ptr(), n);
        }
        return tlm::TLM_OK_RESPONSE;
    }
    void b_transport(tlm::tlm_generic_payload& gp, sc_time& delay)
    {
        gp.set_response_status(serve(gp));
        delay += ns(10);
        if (after_transport) after_transport(gp, delay);
    }
    unsigned transport_dbg(tlm::tlm_generic_payload& gp)
    {
        const unsigned n = serve(gp) == tlm::TLM_OK_RESPONSE ? gp.get_data_length() : 0;
        return after_debug ? after_debug(gp, n) : n;
    }
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& d)
    {
        return dmi ? dmi(gp, d) : false;
    }
};

class ProtocolChecker : public unit_bench {
public:
    struct bench {
        test_initiator& from;
        protocol_checker& checker;
        memory_target& to;
    };
    // A correct payload the test may then break: `len` bytes at `address`.
    static void prepare(tlm::tlm_generic_payload& gp, tlm::tlm_command cmd, uint64_t address,
                        unsigned char* data, unsigned len)
    {
        gp.set_command(cmd);
        gp.set_address(address);
        gp.set_data_ptr(data);
        gp.set_data_length(len);
        gp.set_streaming_width(len);
        gp.set_byte_enable_ptr(nullptr);
        gp.set_byte_enable_length(0);
        gp.set_dmi_allowed(false);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    }

protected:
    protocol_log log;

    bench build(bool compare_debug_reads = false)
    {
        bench b{make<test_initiator>("from"),
                make<protocol_checker>("check", log, rv::protocol_target{64, compare_debug_reads}),
                make<memory_target>("to")};
        b.from.socket.bind(b.checker.in);
        b.checker.out.bind(b.to.socket);
        elaborate();
        return b;
    }
};

TEST_F(ProtocolChecker, PassesCorrectTrafficOnUnchangedAndFlagsNothing)
{
    bench b = build(true);
    sc_time delay = ns(5);
    unsigned char w[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    EXPECT_EQ(b.from.access(tlm::TLM_WRITE_COMMAND, 8, w, 8, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(delay, ns(15)) << "the target's delay, nothing of the checker's";
    unsigned char r[8] = {};
    EXPECT_EQ(b.from.access(tlm::TLM_READ_COMMAND, 8, r, 8, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(0, std::memcmp(r, w, 8));
    b.to.after_transport = [](tlm::tlm_generic_payload& gp, sc_time&) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    };
    EXPECT_EQ(b.from.access(tlm::TLM_READ_COMMAND, 60, r, 4, delay),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "an error response is the target's to give: the checker passes it on";
    b.to.after_transport = nullptr;
    unsigned char d[4] = {};
    EXPECT_EQ(b.from.debug(tlm::TLM_READ_COMMAND, 12, d, 4), 4u);
    EXPECT_EQ(d[0], 5);
    EXPECT_EQ(b.from.debug(tlm::TLM_READ_COMMAND, 0, nullptr, 0), 0u) << "0 bytes: allowed";
    tlm::tlm_generic_payload ignore;
    prepare(ignore, tlm::TLM_IGNORE_COMMAND, 0, nullptr, 4);
    b.from.socket->b_transport(ignore, delay);
    EXPECT_EQ(ignore.get_response_status(), tlm::TLM_OK_RESPONSE);
    // A correct DMI grant, and a target that waits nowhere but adds its latency.
    b.to.dmi = [&](tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
        dmi.set_dmi_ptr(b.to.memory.data());
        dmi.set_start_address(0);
        dmi.set_end_address(63);
        dmi.allow_read_write();
        return true;
    };
    b.to.after_transport = [](tlm::tlm_generic_payload& gp, sc_time&) { gp.set_dmi_allowed(true); };
    EXPECT_EQ(b.from.access(tlm::TLM_READ_COMMAND, 0, r, 4, delay), tlm::TLM_OK_RESPONSE);
    tlm::tlm_generic_payload q;
    prepare(q, tlm::TLM_READ_COMMAND, 40, nullptr, 0);
    tlm::tlm_dmi dmi;
    EXPECT_TRUE(b.from.socket->get_direct_mem_ptr(q, dmi));
    for (const auto& v : log.violations()) ADD_FAILURE() << rule_name(v.rule) << ": " << v.detail;
    EXPECT_EQ(b.checker.transactions(), 7u);
}

// One way of breaking each rule: `run` sends through the bench (the target broken first where
// the rule is a target's).
struct broken_case {
    protocol_rule rule;
    bool compare_debug_reads;
    std::function<void(ProtocolChecker::bench&)> run;
};

std::vector<broken_case> broken_cases()
{
    using gp_t = tlm::tlm_generic_payload;
    // Sends `gp`, made by prepare() and then `change`d, with a 10 ns delay.
    auto send = [](ProtocolChecker::bench& b, tlm::tlm_command cmd, uint64_t address, unsigned len,
                   const std::function<void(gp_t&)>& change) {
        static unsigned char data[64];
        gp_t gp;
        ProtocolChecker::prepare(gp, cmd, address, data, len);
        if (change) change(gp);
        sc_time delay = ns(10);
        b.from.socket->b_transport(gp, delay);
    };
    const auto R = tlm::TLM_READ_COMMAND, W = tlm::TLM_WRITE_COMMAND;
    static unsigned char be[4] = {0xff, 0xff, 0xff, 0xff};
    return {
        {protocol_rule::response_preset, false,
         [=](auto& b) {
             send(b, W, 0, 4, [](gp_t& gp) { gp.set_response_status(tlm::TLM_OK_RESPONSE); });
         }},
        {protocol_rule::command, false,
         [=](auto& b) {
             send(b, W, 0, 4, [](gp_t& gp) { gp.set_command(static_cast<tlm::tlm_command>(3)); });
         }},
        {protocol_rule::data_pointer, false,
         [=](auto& b) { send(b, R, 0, 4, [](gp_t& gp) { gp.set_data_ptr(nullptr); }); }},
        {protocol_rule::data_length, false,
         [=](auto& b) { send(b, W, 0, 0, [](gp_t& gp) { gp.set_streaming_width(4); }); }},
        {protocol_rule::streaming_width, false,
         [=](auto& b) { send(b, W, 0, 4, [](gp_t& gp) { gp.set_streaming_width(0); }); }},
        {protocol_rule::byte_enables, false,
         [=](auto& b) { send(b, W, 0, 4, [](gp_t& gp) { gp.set_byte_enable_ptr(be); }); }},
        {protocol_rule::address_range, false, [=](auto& b) { send(b, R, 62, 4, nullptr); }},
        {protocol_rule::attributes_kept, false,
         [=](auto& b) {
             b.to.after_transport = [](gp_t& gp, sc_time&) {
                 gp.set_address(gp.get_address() + 4);
             };
             send(b, W, 0, 4, nullptr);
         }},
        {protocol_rule::write_data_kept, false,
         [=](auto& b) {
             b.to.after_transport = [](gp_t& gp, sc_time&) { gp.get_data_ptr()[1] ^= 1; };
             send(b, W, 0, 4, nullptr);
         }},
        {protocol_rule::response_set, false,
         [=](auto& b) {
             b.to.after_transport = [](gp_t& gp, sc_time&) {
                 gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
             };
             send(b, W, 0, 4, nullptr);
         }},
        {protocol_rule::time_forward, false,
         [=](auto& b) {
             b.to.after_transport = [](gp_t&, sc_time& delay) { delay = ns(3); };
             send(b, W, 0, 4, nullptr);
         }},
        {protocol_rule::dmi_hint, false,
         [=](auto& b) {
             b.to.after_transport = [](gp_t& gp, sc_time&) { gp.set_dmi_allowed(true); };
             send(b, R, 0, 4, nullptr); // and get_direct_mem_ptr refuses
         }},
        {protocol_rule::dmi_region, false,
         [](auto& b) {
             b.to.dmi = [](gp_t&, tlm::tlm_dmi& dmi) {
                 dmi.set_start_address(16);
                 dmi.set_end_address(31);
                 dmi.allow_read();
                 return true;
             };
             gp_t q;
             q.set_command(tlm::TLM_READ_COMMAND);
             q.set_address(8);
             tlm::tlm_dmi dmi;
             b.from.socket->get_direct_mem_ptr(q, dmi);
         }},
        {protocol_rule::debug_length, false,
         [](auto& b) {
             b.to.after_debug = [](gp_t&, unsigned n) { return n + 4; };
             unsigned char d[4];
             b.from.debug(tlm::TLM_READ_COMMAND, 0, d, 4);
         }},
        {protocol_rule::debug_consistent, true,
         [=](auto& b) {
             b.to.after_transport = [](gp_t& gp, sc_time&) { gp.get_data_ptr()[0] ^= 0x80; };
             send(b, R, 0, 4, nullptr); // a read that answers other data than a debug read
         }},
    };
}

TEST_F(ProtocolChecker, CatchesEachBrokenRuleAsThatRuleAlone)
{
    std::set<protocol_rule> covered;
    for (const broken_case& c : broken_cases()) {
        SCOPED_TRACE(rv::rule_name(c.rule));
        fresh_kernel();
        log.clear();
        bench b = build(c.compare_debug_reads);
        c.run(b);
        EXPECT_EQ(log.count(c.rule), 1u);
        ASSERT_EQ(log.violations().size(), 1u) << "one rule broken, one reported";
        EXPECT_EQ(log.violations()[0].rule, c.rule) << log.violations()[0].detail;
        EXPECT_EQ(log.violations()[0].socket, b.checker.name());
        covered.insert(c.rule);
    }
    EXPECT_EQ(covered.size(), rv::k_protocol_rules) << "a broken target for every rule";
}

TEST_F(ProtocolChecker, ANullDataPointerNeverReachesTheTarget)
{
    bench b = build();
    bool reached = false;
    b.to.after_transport = [&](tlm::tlm_generic_payload&, sc_time&) { reached = true; };
    tlm::tlm_generic_payload gp;
    prepare(gp, tlm::TLM_WRITE_COMMAND, 0, nullptr, 4);
    sc_time delay = SC_ZERO_TIME;
    b.from.socket->b_transport(gp, delay);
    EXPECT_FALSE(reached);
    EXPECT_EQ(gp.get_response_status(), tlm::TLM_GENERIC_ERROR_RESPONSE);
    EXPECT_EQ(log.count(protocol_rule::data_pointer), 1u);
}

TEST_F(ProtocolChecker, ATargetThatWaitsMayLowerTheDelayByTheTimeItWaited)
{
    // 11.1.3: a target may synchronise (wait, then annotate less); only the local time
    // (kernel time + delay) must not run back. Driven from a thread, as waits need one.
    struct driver : sc_core::sc_module {
        SC_HAS_PROCESS(driver);
        driver(sc_core::sc_module_name n, test_initiator& i) : sc_module(n), from(i)
        {
            SC_THREAD(run);
        }
        void run()
        {
            unsigned char w[4] = {1, 2, 3, 4};
            sc_time delay = ns(5);
            status = from.access(tlm::TLM_WRITE_COMMAND, 0, w, 4, delay);
            local = sc_core::sc_time_stamp() + delay;
        }
        test_initiator& from;
        tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
        sc_time local;
    };
    auto& from = make<test_initiator>("from");
    auto& check = make<protocol_checker>("check", log, rv::protocol_target{64, false});
    auto& to = make<memory_target>("to");
    to.after_transport = [](tlm::tlm_generic_payload&, sc_time& delay) {
        sc_core::wait(delay);
        delay = SC_ZERO_TIME;
    };
    from.socket.bind(check.in);
    check.out.bind(to.socket);
    auto& d = make<driver>("driver", from);
    run(ns(100));
    EXPECT_EQ(d.status, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(d.local, ns(15));
    EXPECT_TRUE(log.violations().empty());
}

TEST_F(ProtocolChecker, ThePlatformsPolicyStopsAtTheFirstBrokenRuleNamingTheBinding)
{
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            fresh_kernel();
            protocol_log fatal(protocol_log::policy::abort);
            auto& from = make<test_initiator>("from");
            auto& check =
                make<protocol_checker>("check_lut", fatal, rv::protocol_target{64, false});
            auto& to = make<memory_target>("to");
            from.socket.bind(check.in);
            check.out.bind(to.socket);
            to.after_transport = [](tlm::tlm_generic_payload& gp, sc_time&) {
                gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
            };
            elaborate();
            uint32_t v = 0;
            from.read32(0, v);
        },
        "TLM-2.0 base protocol broken at check_lut: response_set: read 0x0 length 4");
}

TEST(ProtocolCheckRequest, TheEnvironmentSwitchesItOnUnlessEmptyOrZero)
{
    const char* saved = std::getenv("REVOLVER_PROTOCOL_CHECK");
    const std::string keep = saved ? saved : "";
    setenv("REVOLVER_PROTOCOL_CHECK", "1", 1);
    EXPECT_TRUE(rv::protocol_check_requested());
    setenv("REVOLVER_PROTOCOL_CHECK", "0", 1);
    EXPECT_FALSE(rv::protocol_check_requested());
    setenv("REVOLVER_PROTOCOL_CHECK", "", 1);
    EXPECT_FALSE(rv::protocol_check_requested());
    unsetenv("REVOLVER_PROTOCOL_CHECK");
    EXPECT_FALSE(rv::protocol_check_requested());
    if (saved != nullptr) setenv("REVOLVER_PROTOCOL_CHECK", keep.c_str(), 1);
}

} // namespace
