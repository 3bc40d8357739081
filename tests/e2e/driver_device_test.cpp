// SPDX-License-Identifier: MIT
// The driver's device-level tests (open, upload, LUT, render, misuse), parameterised by HAL:
// each runs on the platform in this process and on the standalone runner in its own process
// through the socket HAL (issue 14: `revolver vp --listen` serves the driver). The expected
// figures are the machine's, so both ports must give them exactly.
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "revolver/revolver_regs.h"
#include "support/device_port.h"
#include "support/scene.h"
#include "support/vp_device.h"

namespace {

using rv::test::device_port;
using rv::test::port_kind;

class DriverDevice : public testing::TestWithParam<port_kind> {
protected:
    void SetUp() override
    {
        port = std::make_unique<device_port>(GetParam());
        ASSERT_EQ(rv_open(&dev, port->hal()), RV_OK);
    }
    void TearDown() override
    {
        rv_close(dev);
        port.reset();
    }

    // An n^3 block of value 200 and a LUT whose entry 200 is (1, 0.5, 0.25) at opacity 0.1.
    void load_block(uint32_t n)
    {
        std::vector<uint8_t> v(static_cast<size_t>(n) * n * n, 200);
        const rv_volume_desc desc{n, n, n, RV_VOXEL_U8};
        ASSERT_EQ(rv_upload_volume(dev, &desc, v.data(), v.size()), RV_OK);
        std::vector<rv_lut_entry> lut(256, rv_lut_entry{0, 0, 0, 0, 1});
        lut[200] = rv_lut_entry{1.0f, 0.5f, 0.25f, 0.1f, 1.0f};
        ASSERT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_OK);
    }

    std::unique_ptr<device_port> port;
    rv_device* dev = nullptr;
};

rv_view axis_view(uint32_t n, uint32_t pixels)
{
    rv_view v = RV_VIEW_INIT;
    v.projection = RV_PARALLEL;
    v.eye[0] = v.eye[1] = v.center[0] = v.center[1] = v.center[2] = n / 2.0f;
    v.eye[2] = -10.0f;
    v.up[1] = 1.0f;
    v.view_height = static_cast<float>(n);
    v.width = v.height = pixels;
    v.background[2] = 0.5f;
    return v;
}

TEST_P(DriverDevice, OpenIsExclusiveAndTheDeviceReopens)
{
    rv_device* second = nullptr;
    EXPECT_EQ(rv_open(&second, port->hal()), RV_ERR_BUSY);
    EXPECT_EQ(second, nullptr);
    rv_close(dev);
    EXPECT_EQ(rv_upload_volume(dev, nullptr, nullptr, 0), RV_ERR_BAD_HANDLE);
    ASSERT_EQ(rv_open(&dev, port->hal()), RV_OK);
    const rv_hal* hal = port->hal();
    uint32_t id = 0;
    ASSERT_EQ(hal->read32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, &id), RV_HAL_OK);
    EXPECT_EQ(id, RV_ID_VALUE);
    uint32_t nodes = 0;
    ASSERT_EQ(hal->read32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_NODES, &nodes), RV_HAL_OK);
    EXPECT_EQ(nodes, RV_MAX_NODES);
    // A hole in the host bus's map is a bus error through either port.
    EXPECT_EQ(hal->read32(hal->ctx, 0x00002000u, &id), RV_HAL_BUS_ERROR);
}

TEST_P(DriverDevice, UploadsVolumesAndRefusesBadOnes)
{
    const rv_volume_desc small{16, 12, 8, RV_VOXEL_U8};
    const auto v8 = rv::test::random_voxels(16 * 12 * 8, 1, 7);
    EXPECT_EQ(rv_upload_volume(dev, &small, v8.data(), v8.size()), RV_OK);
    const rv_volume_desc wide{64, 64, 40, RV_VOXEL_U16}; // 320 KiB: several stream blocks
    const auto v16 = rv::test::random_voxels(64 * 64 * 40, 2, 8);
    EXPECT_EQ(rv_upload_volume(dev, &wide, v16.data(), v16.size()), RV_OK);
    EXPECT_EQ(rv_upload_volume(dev, &small, v8.data(), v8.size() - 1), RV_ERR_BAD_SIZE);
    const rv_volume_desc zero{0, 12, 8, RV_VOXEL_U8};
    EXPECT_EQ(rv_upload_volume(dev, &zero, v8.data(), v8.size()), RV_ERR_BAD_DIMS);
    const rv_volume_desc odd{16, 12, 8, static_cast<rv_voxel_format>(5)};
    EXPECT_EQ(rv_upload_volume(dev, &odd, v8.data(), v8.size()), RV_ERR_BAD_FORMAT);
    // The refusals left the 16-bit volume in place: it renders with a 16-bit LUT.
    const auto lut16 = rv::test::grey_lut(65536);
    ASSERT_EQ(rv_load_lut(dev, lut16.data(), lut16.size()), RV_OK);
    const rv_view view = axis_view(64, 8);
    ASSERT_EQ(rv_set_view(dev, &view), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(rv_wait(dev, 1000000), RV_OK);
}

TEST_P(DriverDevice, LoadsLutsAndRefusesBadOnes)
{
    load_block(4);
    const rv_view view = axis_view(4, 4);
    ASSERT_EQ(rv_set_view(dev, &view), RV_OK);
    auto lut = rv::test::grey_lut(256);
    EXPECT_EQ(rv_load_lut(dev, lut.data(), 100), RV_ERR_LUT_SIZE);
    const auto lut16 = rv::test::grey_lut(65536);
    ASSERT_EQ(rv_load_lut(dev, lut16.data(), lut16.size()), RV_OK);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_LUT_MISMATCH) << "a 16-bit LUT for 8-bit voxels";
    lut[17].opacity = NAN;
    EXPECT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_ERR_BAD_VALUE);
    lut[17].opacity = 0.5f;
    ASSERT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(rv_wait(dev, 1000000), RV_OK);
}

TEST_P(DriverDevice, RendersTheClosedFormWithTheMachinesFigures)
{
    const uint32_t n = 8;
    load_block(n);
    const rv_view view = axis_view(n, n);
    ASSERT_EQ(rv_set_view(dev, &view), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    ASSERT_EQ(rv_wait(dev, 1000000), RV_OK);
    std::vector<float> frame(4 * n * n);
    ASSERT_EQ(rv_read_frame(dev, frame.data(), frame.size()), RV_OK);
    const double coverage = 1.0 - std::pow(0.9, 8); // 8 samples of transparency 0.9
    for (uint32_t p = 0; p < n * n; ++p) {
        EXPECT_NEAR(frame[4 * p + 0], coverage, 1e-6) << "pixel " << p;
        EXPECT_NEAR(frame[4 * p + 3], coverage, 1e-6) << "pixel " << p;
    }
    rv_frame_info info{};
    ASSERT_EQ(rv_frame_info_get(dev, &info), RV_OK);
    EXPECT_EQ(info.width, n);
    EXPECT_EQ(info.samples, uint64_t{n} * n * n);
    EXPECT_EQ(info.simulated_ns, n * n * 160u + 12u * 160u) << "a ray per 160 ns, then 12 cycles";
}

TEST_P(DriverDevice, MisuseIsRefusedAndTheDeviceStaysUsable)
{
    std::vector<float> frame(4 * 64 * 64);
    rv_frame_info info{};
    EXPECT_EQ(rv_render_start(dev), RV_ERR_NO_VOLUME);
    EXPECT_EQ(rv_wait(dev, 1000), RV_ERR_NOT_STARTED);
    EXPECT_EQ(rv_read_frame(dev, frame.data(), frame.size()), RV_ERR_NO_FRAME);
    load_block(8);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_NO_VIEW);
    const rv_view view = axis_view(8, 64);
    ASSERT_EQ(rv_set_view(dev, &view), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_BUSY);
    EXPECT_EQ(rv_frame_info_get(dev, &info), RV_ERR_BUSY);
    EXPECT_EQ(rv_wait(dev, 100), RV_ERR_TIMEOUT) << "4096 rays take 655 us";
    EXPECT_EQ(rv_wait(dev, 1000000), RV_OK);
    EXPECT_EQ(rv_read_frame(dev, frame.data(), 16), RV_ERR_BAD_SIZE);
    ASSERT_EQ(rv_read_frame(dev, frame.data(), frame.size()), RV_OK);
    EXPECT_GT(frame[3], 0.5f);
    // Past the driver, straight into the register: the device itself refuses the timing.
    const rv_hal* hal = port->hal();
    ASSERT_EQ(hal->write32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_DRAM_PAGE_PS, 0), RV_HAL_OK);
    rv_status st = rv_render_start(dev);
    if (st == RV_OK) st = rv_wait(dev, 1000000);
    EXPECT_EQ(st, RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(dev), RV_SCU_ERR_BAD_TIMING);
    const rv_timing good{160000, 80000, RV_LAYOUT_PAGE_PAIRS};
    ASSERT_EQ(rv_set_timing(dev, &good), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(rv_wait(dev, 1000000), RV_OK);
}

INSTANTIATE_TEST_SUITE_P(Ports, DriverDevice,
                         testing::Values(port_kind::in_process, port_kind::runner),
                         [](const testing::TestParamInfo<port_kind>& p) {
                             return p.param == port_kind::in_process ? "InProcess" : "Runner";
                         });

// The same perspective frame of a random volume through both ports: the same bits, the same
// figures, and the same simulated time once the frame has been read back (the socket carries
// the frame in messages of at most 16 MiB: a 1024^2 frame is 16 MiB, and a column more spills
// into a second message, which the bus must carry as it carries one block).
TEST(DriverDevicePorts, TheRunnerGivesTheInProcessBitsAndFigures)
{
    std::vector<float> frames[2];
    rv_frame_info infos[2]{};
    uint64_t read_back_ps[2] = {0, 0};
    for (const port_kind kind : {port_kind::in_process, port_kind::runner}) {
        device_port port(kind, 64);
        rv_device* dev = nullptr;
        ASSERT_EQ(rv_open(&dev, port.hal()), RV_OK);
        const rv_volume_desc desc{40, 48, 64, RV_VOXEL_U8};
        const auto v = rv::test::random_voxels(40 * 48 * 64, 1, 3);
        ASSERT_EQ(rv_upload_volume(dev, &desc, v.data(), v.size()), RV_OK);
        const auto lut = rv::test::grey_lut(256);
        ASSERT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_OK);
        rv_view view = RV_VIEW_INIT;
        view.projection = RV_PERSPECTIVE;
        const float eye[3] = {90, -40, 70}, center[3] = {20, 24, 32}, up[3] = {0, 0, 1};
        rv::test::aim(view, eye, center, up);
        view.fov_deg = 30;
        view.width = 1025;
        view.height = 1024;
        rv_mode mode = RV_MODE_INIT;
        mode.model = RV_CONTINUOUS;
        ASSERT_EQ(rv_set_view(dev, &view), RV_OK);
        ASSERT_EQ(rv_set_mode(dev, &mode), RV_OK);
        ASSERT_EQ(rv_render_start(dev), RV_OK);
        ASSERT_EQ(rv_wait(dev, 100000000), RV_OK);
        auto& frame = frames[kind == port_kind::runner];
        frame.resize(4u * 1025 * 1024);
        ASSERT_EQ(rv_read_frame(dev, frame.data(), frame.size()), RV_OK);
        ASSERT_EQ(rv_frame_info_get(dev, &infos[kind == port_kind::runner]), RV_OK);
        rv_close(dev);
        if (kind == port_kind::in_process) {
            read_back_ps[0] = rv_vp_time_ps(port.vp());
        } else {
            rv_socket_hal_close(port.socket());
            ASSERT_EQ(port.runner()->stop(SIGTERM), 0);
            std::ifstream in(port.runner()->folder() / "report.json");
            ASSERT_TRUE(in) << "the runner's report";
            read_back_ps[1] = nlohmann::json::parse(in)["simulated_ps"].get<uint64_t>();
        }
    }
    EXPECT_GT(read_back_ps[0], infos[0].simulated_ns * 1000);
    EXPECT_EQ(read_back_ps[0], read_back_ps[1]) << "the frame's read-back took the same time";
    ASSERT_EQ(frames[0].size(), frames[1].size());
    EXPECT_EQ(std::memcmp(frames[0].data(), frames[1].data(), frames[0].size() * sizeof(float)), 0);
    EXPECT_GT(infos[0].samples, 0u);
    EXPECT_EQ(infos[0].simulated_ns, infos[1].simulated_ns);
    EXPECT_EQ(infos[0].samples, infos[1].samples);
    EXPECT_EQ(infos[0].rays, infos[1].rays);
}

// The socket port's own rules: closing it before or after the driver handle is safe, and a
// runner that dies leaves calls failing with a bus error, not hanging or crashing.
TEST(DriverDevicePorts, APortClosedOrARunnerGoneIsABusError)
{
    device_port port(port_kind::runner);
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, port.hal()), RV_OK);
    port.runner()->stop(SIGKILL);
    const rv_volume_desc desc{8, 8, 8, RV_VOXEL_U8};
    const std::vector<uint8_t> v(512, 1);
    EXPECT_EQ(rv_upload_volume(dev, &desc, v.data(), v.size()), RV_ERR_BUS);
    rv_socket_hal_close(port.socket());
    EXPECT_EQ(rv_upload_volume(dev, &desc, v.data(), v.size()), RV_ERR_BUS);
    rv_close(dev);
    rv_socket_hal_close(port.socket()); // twice: nothing
}

} // namespace
