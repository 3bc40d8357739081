// SPDX-License-Identifier: MIT
// The frame buffer alone: its registers and pixel memory on the internal-bus socket (as the SCU
// and the host's frame window reach them) and the shading unit's row writes on its pixel link.
// Pixels are RGBA float32, RV_FB_PIXEL_BYTES each, row-major from 0 (docs/register-map.md).
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "frame/frame_buffer.h"
#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;

// The pixel memory as the internal bus addresses it, relative to the unit's base.
constexpr uint64_t k_mem = RV_FB_MEM_BASE - RV_FB_BASE;

class FrameBuffer : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        fb = &make<rv::frame_buffer>("frame");
        bus = &make<test_initiator>("bus");
        shading = &make<test_initiator>("shading");
        bus->socket.bind(fb->in);
        shading->socket.bind(fb->pixels_in);
        elaborate();
    }
    void configure(uint32_t w, uint32_t h)
    {
        ASSERT_EQ(bus->write32s(RV_FB_WIDTH, {w, h, RV_FB_CTRL_CONFIGURE}), tlm::TLM_OK_RESPONSE);
    }
    std::vector<float> read_pixels(uint64_t first_pixel, unsigned count)
    {
        std::vector<float> out(4 * count, -1.0f);
        EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_mem + first_pixel * RV_FB_PIXEL_BYTES,
                              out.data(), 4 * count * sizeof(float)),
                  tlm::TLM_OK_RESPONSE);
        return out;
    }
    rv::frame_buffer* fb = nullptr;
    test_initiator* bus = nullptr;
    test_initiator* shading = nullptr;
};

TEST_F(FrameBuffer, RegisterAccessRules)
{
    EXPECT_EQ(bus->read32(RV_FB_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->write32(RV_FB_ID, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(bus->write32(RV_FB_WIDTH, 640), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(bus->read32(RV_FB_WIDTH), 640u);
    uint32_t v = 0;
    EXPECT_EQ(bus->read32(RV_FB_CTRL, v), tlm::TLM_COMMAND_ERROR_RESPONSE) << "CTRL is write-only";
    EXPECT_EQ(bus->read32(0x010, v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "after CTRL: a hole";
    EXPECT_EQ(bus->read32(0x2000, v), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "between the registers and the pixels";
    EXPECT_EQ(fb->width(), 0u) << "WIDTH alone allocates nothing: CONFIGURE does";
}

TEST_F(FrameBuffer, ConfigureAllocatesClearedPixels)
{
    float px[4] = {1, 1, 1, 1};
    EXPECT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 0, px, sizeof px),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "no pixels before CONFIGURE";
    configure(3, 2);
    EXPECT_EQ(fb->width(), 3u);
    EXPECT_EQ(fb->height(), 2u);
    for (float f : read_pixels(0, 6)) EXPECT_EQ(f, 0.0f);
    // Writing CTRL without CONFIGURE changes nothing.
    EXPECT_EQ(bus->write32(RV_FB_WIDTH, 5), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(bus->write32(RV_FB_CTRL, 0), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(fb->width(), 3u);
}

TEST_F(FrameBuffer, ARowWrittenOnThePixelLinkIsReadBackOnTheBus)
{
    configure(3, 2);
    // Row 1, pixels 3..5: the link addresses the pixel memory from 0.
    std::vector<float> row = {0.1f, 0.2f, 0.3f, 1.0f, 0.4f, 0.5f,
                              0.6f, 0.5f, 0.7f, 0.8f, 0.9f, 0.25f};
    sc_time delay = ns(12);
    EXPECT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 3 * RV_FB_PIXEL_BYTES, row.data(),
                              static_cast<unsigned>(row.size() * sizeof(float)), delay),
              tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(delay, ns(12)) << "a row write takes no time of its own";
    EXPECT_EQ(read_pixels(3, 3), row);
    for (float f : read_pixels(0, 3)) EXPECT_EQ(f, 0.0f) << "row 0 untouched";
    // Debug reads see the same memory.
    float last[4] = {};
    EXPECT_EQ(bus->debug(tlm::TLM_READ_COMMAND, k_mem + 5 * RV_FB_PIXEL_BYTES, last, 16), 16u);
    EXPECT_EQ(last[3], 0.25f);
}

TEST_F(FrameBuffer, AccessesBeyondTheFrameAreAddressErrors)
{
    configure(2, 2); // 4 pixels, 64 bytes
    float two[8] = {};
    EXPECT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 2 * RV_FB_PIXEL_BYTES, two, sizeof two),
              tlm::TLM_OK_RESPONSE)
        << "the last two pixels";
    EXPECT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 3 * RV_FB_PIXEL_BYTES, two, sizeof two),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "one pixel past the end";
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_mem + 64, two, 4),
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(bus->debug(tlm::TLM_READ_COMMAND, k_mem + 60, two, 8), 0u);
}

TEST_F(FrameBuffer, AnOversizedFrameAllocatesNothing)
{
    configure(RV_MAX_IMAGE_SIDE + 1, 1);
    EXPECT_EQ(fb->width(), 0u);
    EXPECT_EQ(fb->height(), 0u);
    float px[4] = {};
    EXPECT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 0, px, sizeof px),
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

TEST_F(FrameBuffer, ReconfiguringClearsThePreviousFrame)
{
    configure(2, 1);
    float px[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ASSERT_EQ(shading->access(tlm::TLM_WRITE_COMMAND, 0, px, sizeof px), tlm::TLM_OK_RESPONSE);
    configure(1, 2);
    EXPECT_EQ(fb->width(), 1u);
    for (float f : read_pixels(0, 2)) EXPECT_EQ(f, 0.0f);
}

} // namespace
