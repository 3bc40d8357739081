// SPDX-License-Identifier: MIT
// Bus decode, holes, latency and tracing.
#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

TEST(SystemBus, TransferTimeFollowsWidthAndClock)
{
    rv::bus_config c; // 32-bit, 33 MHz, 1 address cycle
    EXPECT_EQ(c.period_ps(), 30303u);
    EXPECT_EQ(c.transfer_time(4), sc_core::sc_time(2 * 30303.0, sc_core::SC_PS));
    EXPECT_EQ(c.transfer_time(4096), sc_core::sc_time(1025 * 30303.0, sc_core::SC_PS));
    EXPECT_EQ(c.transfer_time(5), sc_core::sc_time(3 * 30303.0, sc_core::SC_PS));
}

TEST(SystemBus, HolesAnswerAddressErrorAndAreTraced)
{
    vp_device d;
    rv_vp_trace_start(d.vp());
    uint32_t v = 0;
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND, 0x06000000, &v, 4), 0u);
    EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND, RV_LUT_BASE + RV_LUT_ID, &v, 4), 4u);
    EXPECT_EQ(v, RV_ID_VALUE);
    EXPECT_FALSE(d.machine().host.read32(0x0FFFFFF0, v)) << "inside the SCU's range, a hole";
    EXPECT_FALSE(d.machine().host.read32(0x60000000, v)) << "outside every range";
    const auto& events = d.recorder().events();
    ASSERT_EQ(events.size(), 2u) << "debug accesses are not traced; the host reads are";
    EXPECT_EQ(events[0].target, "scu");
    EXPECT_EQ(events[0].response, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(events[1].target, "unmapped");
    EXPECT_EQ(events[1].response, tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

TEST(SystemBus, EveryUnitAnswersAtItsBaseWithItsId)
{
    vp_device d;
    const uint64_t bases[] = {RV_RAYGEN_BASE, RV_LUT_BASE, RV_VCP_BASE, RV_SHADE_BASE,
                              RV_FB_BASE, RV_VMU_NODE_BASE(0), RV_VMU_NODE_BASE(511)};
    for (uint64_t base : bases) {
        uint32_t v = 0;
        EXPECT_EQ(d.machine().debug_access(tlm::TLM_READ_COMMAND, base, &v, 4), 4u) << base;
        EXPECT_EQ(v, RV_ID_VALUE) << std::hex << base;
    }
    uint32_t index = 0;
    d.machine().debug_access(tlm::TLM_READ_COMMAND, RV_VMU_NODE_BASE(300) + RV_VMU_INDEX, &index,
                             4);
    EXPECT_EQ(index, 300u);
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

} // namespace
