// SPDX-License-Identifier: MIT
// The whole platform's wiring: the address maps as platform.cpp binds them, and upload timing
// through the host bridge, the host bus, the SCU and the internal bus together. (The bus and the
// SCU alone: tests/model/system_bus_test.cpp and scu_test.cpp.)
#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

TEST(PlatformBus, HolesAnswerAddressErrorAndAreTraced)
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

TEST(PlatformBus, EveryUnitAnswersAtItsBaseWithItsId)
{
    vp_device d;
    const uint64_t bases[] = {RV_RAYGEN_BASE,       RV_LUT_BASE, RV_VCP_BASE,
                              RV_SHADE_BASE,        RV_FB_BASE,  RV_VMU_NODE_BASE(0),
                              RV_VMU_NODE_BASE(511)};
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

double upload_ps(double host_mhz, uint32_t internal_width, double internal_mhz)
{
    rv_vp_config c;
    rv_vp_config_default(&c);
    c.host_bus_mhz = host_mhz;
    c.internal_bus_width = internal_width;
    c.internal_bus_mhz = internal_mhz;
    vp_device d(&c);
    const rv_volume_desc desc{64, 64, 64, RV_VOXEL_U8};
    std::vector<uint8_t> v(64 * 64 * 64, 3);
    const uint64_t t0 = rv_vp_time_ps(d.vp());
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    return static_cast<double>(rv_vp_time_ps(d.vp()) - t0);
}

TEST(PlatformScu, UploadTimeFollowsTheHostBusParameter)
{
    // Default: 32-bit, 33 MHz host bus. Stream: 262144 bytes / 4 a cycle plus one address
    // cycle per 4 KiB burst; the fan-out hides behind it but for the last plane.
    const double at33 = upload_ps(33.0, 8, 66.0);
    const double stream33 = (262144.0 / 4 + 64) * 30303.0;
    EXPECT_GT(at33, stream33);
    EXPECT_LT(at33, stream33 * 1.05);
    // Half the host clock: twice the time.
    EXPECT_NEAR(upload_ps(16.5, 8, 66.0) / at33, 2.0, 0.05);
}

TEST(PlatformScu, ASlowInternalBusStallsTheHost)
{
    // An 8-bit, 10 MHz internal bus cannot keep up with three copies of the stream.
    const double fast = upload_ps(33.0, 8, 66.0);
    const double slow = upload_ps(33.0, 1, 10.0);
    // Three copies of 262144 bytes at one byte per 100 ns is at least 78.6 ms.
    EXPECT_GT(slow, 3 * 262144.0 * 100000.0);
    EXPECT_GT(slow / fast, 5.0);
}

} // namespace
