// SPDX-License-Identifier: MIT
// The bus alone: two test initiators, recording targets for the units. Decode from the map, base
// stripped, transfer latency added, ADDRESS_ERROR for holes and bursts off a range's end, debug
// transport without time or trace, tracing and counts. (tests/e2e/platform_test.cpp checks the
// platform's own address map.)
#include <map>

#include <gtest/gtest.h>

#include "bus/system_bus.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;

TEST(SystemBus, TransferTimeFollowsWidthAndClock)
{
    rv::bus_config c; // 32-bit, 33 MHz, 1 address cycle
    EXPECT_EQ(c.period_ps(), 30303u);
    EXPECT_EQ(c.transfer_time(4), sc_core::sc_time(2 * 30303.0, sc_core::SC_PS));
    EXPECT_EQ(c.transfer_time(4096), sc_core::sc_time(1025 * 30303.0, sc_core::SC_PS));
    EXPECT_EQ(c.transfer_time(5), sc_core::sc_time(3 * 30303.0, sc_core::SC_PS));
}

TEST(SystemBus, OverlappingRangesAreRejected)
{
    // A bus of its own in a fresh kernel, checked before any simulation runs (an exception
    // after SystemC's coroutines have run confuses AddressSanitizer's stack bookkeeping).
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
    rv::system_bus bus("bus", rv::bus_config{});
    bus.map(0, 0x1000, 0x100, "a");
    EXPECT_THROW(bus.map(1, 0x10F0, 0x10, "overlaps a"), std::invalid_argument);
    EXPECT_THROW(bus.map(1, 0x0F80, 0x100, "runs into a"), std::invalid_argument);
    EXPECT_THROW(bus.map(1, 0x2000, 0, "empty"), std::invalid_argument);
    EXPECT_NO_THROW(bus.map(1, 0x1100, 0x100, "b"));
    EXPECT_EQ(bus.describe_map(), "0x00001000-0x000010ff a\n0x00001100-0x000011ff b\n");
}

// 32-bit, 10 MHz: 100 ns a cycle, so n bytes take (1 + ceil(n / 4)) x 100 ns.
const rv::bus_config k_bus{4, 10.0e6, 1, 4096};

class SystemBusBench : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        bus = &make<rv::system_bus>("bus", k_bus);
        scu = &make<test_initiator>("scu");
        dbg = &make<test_initiator>("dbg");
        a = &make<recording_target>("a");
        b = &make<recording_target>("b");
        scu->socket.bind(bus->in);
        dbg->socket.bind(bus->in);
        bus->name_initiator(0, "scu");
        bus->name_initiator(1, "debug");
        bus->out.bind(a->socket);
        bus->out.bind(b->socket);
        bus->map(0, 0x1000, 0x100, "a");
        bus->map(1, 0x2000, 0x1000, "b");
        bus->map(0, 0x8000, 0x10, "a_mem"); // a second range of target a
        elaborate();
    }
    rv::system_bus* bus = nullptr;
    test_initiator* scu = nullptr;
    test_initiator* dbg = nullptr;
    recording_target* a = nullptr;
    recording_target* b = nullptr;
};

TEST_F(SystemBusBench, DecodesStripsTheBaseAndAddsTheTransferTime)
{
    uint32_t words[2] = {1, 2};
    sc_time delay = ns(50);
    EXPECT_EQ(scu->access(tlm::TLM_WRITE_COMMAND, 0x2010, words, 8, delay), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(b->seen.size(), 1u);
    EXPECT_EQ(b->seen[0].address, 0x10u) << "the base is stripped";
    EXPECT_EQ(b->seen[0].word(1), 2u);
    EXPECT_EQ(b->seen[0].delay, ns(50 + 300)) << "address cycle + 2 data cycles before the target";
    EXPECT_EQ(delay, ns(350));
    EXPECT_TRUE(a->seen.empty());
    // The second range of a reaches a; the target's own latency and answer come back.
    a->latency = ns(20);
    a->answer = tlm::TLM_COMMAND_ERROR_RESPONSE;
    delay = SC_ZERO_TIME;
    EXPECT_EQ(scu->access(tlm::TLM_READ_COMMAND, 0x800C, words, 4, delay),
              tlm::TLM_COMMAND_ERROR_RESPONSE);
    ASSERT_EQ(a->seen.size(), 1u);
    EXPECT_EQ(a->seen[0].address, 0xCu);
    EXPECT_EQ(delay, ns(200 + 20));
}

TEST_F(SystemBusBench, HolesAndBurstsOffARangeAreAddressErrors)
{
    uint32_t w[4] = {};
    sc_time delay = SC_ZERO_TIME;
    EXPECT_EQ(scu->access(tlm::TLM_READ_COMMAND, 0x1800, w, 4, delay),
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(delay, ns(100)) << "the address phase still happens";
    EXPECT_EQ(scu->access(tlm::TLM_READ_COMMAND, 0x10F8, w, 16), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "runs off the end of a";
    EXPECT_EQ(scu->access(tlm::TLM_READ_COMMAND, 0x0, w, 4), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "below every range";
    EXPECT_EQ(scu->access(tlm::TLM_READ_COMMAND, 0x10FC, w, 4), tlm::TLM_OK_RESPONSE)
        << "last word";
    EXPECT_EQ(a->seen.size(), 1u) << "no target saw the refused ones";
    std::map<std::string, uint64_t> counts;
    bus->add_counts(counts);
    EXPECT_EQ(counts, (std::map<std::string, uint64_t>{{"a", 1}, {"unmapped", 3}}));
}

TEST_F(SystemBusBench, DebugTransportIsDecodedButTakesNoTimeAndIsNotTracedOrCounted)
{
    rv::trace_recorder rec;
    bus->set_trace(&rec);
    uint32_t w = 0;
    EXPECT_EQ(dbg->debug(tlm::TLM_READ_COMMAND, 0x2FFC, &w, 4), 4u);
    ASSERT_EQ(b->seen.size(), 1u);
    EXPECT_TRUE(b->seen[0].debug);
    EXPECT_EQ(b->seen[0].address, 0xFFCu);
    EXPECT_EQ(dbg->debug(tlm::TLM_READ_COMMAND, 0x3000, &w, 4), 0u) << "a hole";
    b->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    EXPECT_EQ(dbg->debug(tlm::TLM_READ_COMMAND, 0x2000, &w, 4), 0u) << "the target's refusal";
    EXPECT_TRUE(rec.events().empty());
    std::map<std::string, uint64_t> counts;
    bus->add_counts(counts);
    EXPECT_TRUE(counts.empty());
}

TEST_F(SystemBusBench, TracesEveryTransactionWithItsInitiatorTargetAndTimes)
{
    rv::trace_recorder rec;
    bus->set_trace(&rec);
    b->latency = ns(40);
    run(ns(1000));
    uint32_t w[2] = {};
    sc_time delay = ns(10);
    scu->access(tlm::TLM_WRITE_COMMAND, 0x2000, w, 8, delay);
    dbg->access(tlm::TLM_READ_COMMAND, 0x8000, w, 4);
    scu->access(tlm::TLM_READ_COMMAND, 0x9000, w, 4);
    bus->set_trace(nullptr);
    scu->access(tlm::TLM_READ_COMMAND, 0x1000, w, 4);
    ASSERT_EQ(rec.events().size(), 3u);
    // Begin at kernel time + annotated delay; end after the transfer and the target's latency.
    EXPECT_EQ(rv::format_event(rec.events()[0]), "1010.000 1350.000 scu -> b W 0x00002000 8");
    EXPECT_EQ(rv::format_event(rec.events()[1]), "1000.000 1200.000 debug -> a_mem R 0x00008000 4")
        << "a range's own name";
    EXPECT_EQ(rv::format_event(rec.events()[2]),
              "1000.000 1100.000 scu -> unmapped R 0x00009000 4 ERROR");
    std::map<std::string, uint64_t> counts;
    bus->add_counts(counts);
    EXPECT_EQ(counts, (std::map<std::string, uint64_t>{{"a", 2}, {"b", 1}, {"unmapped", 1}}))
        << "counted whether traced or not; a's two ranges count as one unit, by its first name";
    EXPECT_EQ(bus->describe_map(),
              "0x00001000-0x000010ff a\n0x00002000-0x00002fff b\n0x00008000-0x0000800f a_mem\n");
}

} // namespace
