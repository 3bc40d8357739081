// SPDX-License-Identifier: MIT
// A render on the recording HAL: the view, the mode word, the other parameters, the RENDER
// command, the wait for DONE, the frame's figures and the frame read (docs/driver-api.md).
#include "driver/sequence.h"

namespace {

using namespace rv::test::seq;

// A device that holds a volume and a matching LUT, so that only the render's own accesses remain.
class render : public on_fake {
protected:
    void SetUp() override
    {
        on_fake::SetUp();
        const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
        const unsigned char voxels[8] = {};
        ASSERT_EQ(rv_upload_volume(dev, &desc, voxels, sizeof voxels), RV_OK);
        std::vector<rv_lut_entry> lut(256, rv_lut_entry{1, 1, 1, 0.5f, 1});
        ASSERT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_OK);
        take();
    }

    static rv_view view()
    {
        rv_view v{};
        v.projection = RV_PERSPECTIVE;
        v.eye[0] = 1.0f, v.eye[1] = -9.5f, v.eye[2] = 2.25f;
        v.center[0] = 1.0f, v.center[1] = 1.0f, v.center[2] = 1.5f;
        v.up[2] = 1.0f;
        v.fov_deg = 30.0f;
        v.view_height = 3.0f;
        v.width = 8;
        v.height = 6;
        v.background[0] = 0.125f, v.background[1] = 0.25f, v.background[2] = 0.5f;
        return v;
    }
};

// Each camera component as its float bits, the image size, then RENDER_MODE, whose bit 1 is the
// projection: with the mode still the default (all fields 0) the word is the projection alone.
TEST_F(render, ViewWritesTheCameraThenTheModeWord)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    const lines expected = {W(RV_SCU_EYE_X, bits(1.0f)),
                            W(RV_SCU_EYE_Y, bits(-9.5f)),
                            W(RV_SCU_EYE_Z, bits(2.25f)),
                            W(RV_SCU_CENTER_X, bits(1.0f)),
                            W(RV_SCU_CENTER_Y, bits(1.0f)),
                            W(RV_SCU_CENTER_Z, bits(1.5f)),
                            W(RV_SCU_UP_X, bits(0.0f)),
                            W(RV_SCU_UP_Y, bits(0.0f)),
                            W(RV_SCU_UP_Z, bits(1.0f)),
                            W(RV_SCU_IMG_WIDTH, 8),
                            W(RV_SCU_IMG_HEIGHT, 6),
                            W(RV_SCU_FOV_DEG, bits(30.0f)),
                            W(RV_SCU_VIEW_HEIGHT, bits(3.0f)),
                            W(RV_SCU_BG_R, bits(0.125f)),
                            W(RV_SCU_BG_G, bits(0.25f)),
                            W(RV_SCU_BG_B, bits(0.5f)),
                            W(RV_SCU_RENDER_MODE, RV_MODE_PROJ_PERSPECTIVE << RV_MODE_PROJ_SHIFT)};
    EXPECT_EQ(take(), expected);
    rv_view bad = v;
    bad.width = 0;
    EXPECT_EQ(rv_set_view(dev, &bad), RV_ERR_BAD_VIEW);
    EXPECT_EQ(take(), lines{}) << "a refused view touches no register";
}

// The shading terms only when shading is on, then the whole word: each field at its shift.
TEST_F(render, ModeWritesTheShadingTermsThenTheModeWord)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    take();
    rv_mode m{};
    m.model = RV_CONTINUOUS;
    m.lut_index = RV_INDEX_DIFFERENCE;
    m.depth_gradient_shading = 1;
    m.shading_ambient = 0.25f;
    m.shading_diffuse = 0.75f;
    m.opacity_correction = 1;
    m.precision = RV_PRECISION_FIXED12;
    ASSERT_EQ(rv_set_mode(dev, &m), RV_OK);
    const uint32_t word = RV_MODE_MODEL_CONTINUOUS << RV_MODE_MODEL_SHIFT |
                          RV_MODE_PROJ_PERSPECTIVE << RV_MODE_PROJ_SHIFT |
                          RV_MODE_INDEX_DIFFERENCE << RV_MODE_INDEX_SHIFT | RV_MODE_SHADING_MASK |
                          RV_MODE_OPACITY_CORRECT_MASK |
                          RV_MODE_PRECISION_FIXED12 << RV_MODE_PRECISION_SHIFT;
    EXPECT_EQ(take(), (lines{W(RV_SCU_SHADE_AMBIENT, bits(0.25f)),
                             W(RV_SCU_SHADE_DIFFUSE, bits(0.75f)), W(RV_SCU_RENDER_MODE, word)}));
    // The what-ifs, without shading: no terms, the sampling, memory and account bits.
    rv_mode w{};
    w.sampling = RV_SAMPLING_EQUAL_STEP;
    w.memory = RV_MEMORY_SLICES;
    w.count_bank_loads = 1;
    ASSERT_EQ(rv_set_mode(dev, &w), RV_OK);
    EXPECT_EQ(take(),
              lines{W(RV_SCU_RENDER_MODE,
                      RV_MODE_PROJ_PERSPECTIVE << RV_MODE_PROJ_SHIFT |
                          RV_MODE_SAMPLING_EQUAL_STEP << RV_MODE_SAMPLING_SHIFT |
                          RV_MODE_MEMORY_SLICES << RV_MODE_MEMORY_SHIFT | RV_MODE_ACCOUNT_MASK)});
}

// The RENDER command; the wait: the interrupt, DONE cleared, then the frame's figures (the
// device holds them until the next frame); one block read of 16 bytes a pixel.
TEST_F(render, StartWaitFiguresAndFrame)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    take();
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(take(), command(RV_SCU_CMD_RENDER));

    const uint32_t figures[][2] = {
        {RV_SCU_FRAME_NS_LO, 0x89ABCDEF}, {RV_SCU_FRAME_NS_HI, 0x1},
        {RV_SCU_FRAME_RAYS, 48},          {RV_SCU_FRAME_SAMPLES_LO, 96},
        {RV_SCU_FRAME_SAMPLES_HI, 2},     {RV_SCU_FRAME_CYCLE_PS, 160000},
        {RV_SCU_FRAME_PARAM_NS, 1234},    {RV_SCU_FRAME_FILL_NS, 1920},
        {RV_SCU_FRAME_CONFLICTS_LO, 5},   {RV_SCU_FRAME_CONFLICTS_HI, 3},
        {RV_SCU_FRAME_STALLS_LO, 7},      {RV_SCU_FRAME_STALLS_HI, 4}};
    for (const auto& r : figures) f.regs[r[0]] = r[1];
    ASSERT_EQ(rv_wait(dev, 1000), RV_OK);
    EXPECT_EQ(
        take(),
        cat({done(),
             {R(RV_SCU_FRAME_NS_LO), R(RV_SCU_FRAME_CONFLICTS_LO), R(RV_SCU_FRAME_CONFLICTS_HI),
              R(RV_SCU_FRAME_STALLS_LO), R(RV_SCU_FRAME_STALLS_HI), R(RV_SCU_FRAME_CYCLE_PS),
              R(RV_SCU_FRAME_PARAM_NS), R(RV_SCU_FRAME_FILL_NS), R(RV_SCU_FRAME_NS_HI),
              R(RV_SCU_FRAME_RAYS), R(RV_SCU_FRAME_SAMPLES_LO), R(RV_SCU_FRAME_SAMPLES_HI)}}));
    rv_frame_info info{};
    ASSERT_EQ(rv_frame_info_get(dev, &info), RV_OK);
    EXPECT_EQ(info.simulated_ns, 0x189ABCDEFull) << "high word above the low";
    EXPECT_EQ(info.rays, 48u);
    EXPECT_EQ(info.samples, (2ull << 32) + 96);
    EXPECT_EQ(info.machine_cycle_ps, 160000u);
    EXPECT_EQ(info.parameter_load_ns, 1234u);
    EXPECT_EQ(info.pipeline_fill_ns, 1920u);
    EXPECT_EQ(info.bank_conflicts, (3ull << 32) + 5);
    EXPECT_EQ(info.stall_cycles, (4ull << 32) + 7);
    EXPECT_EQ(take(), lines{}) << "the figures were read once, by rv_wait";

    std::vector<float> rgba(4 * 8 * 6);
    EXPECT_EQ(rv_read_frame(dev, rgba.data(), rgba.size() - 4), RV_ERR_BAD_SIZE);
    ASSERT_EQ(rv_read_frame(dev, rgba.data(), rgba.size()), RV_OK);
    EXPECT_EQ(take(), lines{frame_read(8 * 6 * RV_FB_PIXEL_BYTES)});
}

// A wait that times out reads nothing more; the render may be waited again.
TEST_F(render, ATimedOutWaitReadsNoFigures)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    take();
    f.wait_result = RV_HAL_TIMEOUT;
    f.regs[RV_SCU_IRQ_STATUS] = 0; // still running: no cause pending
    EXPECT_EQ(rv_wait(dev, 10), RV_ERR_TIMEOUT);
    EXPECT_EQ(take(), (lines{wait_irq, R(RV_SCU_IRQ_STATUS)}))
        << "a timeout looks for a lost interrupt, and finds none";
    EXPECT_EQ(rv_set_view(dev, &v), RV_ERR_BUSY);
    EXPECT_EQ(take(), lines{}) << "busy: nothing written while the frame runs";
    f.wait_result = RV_HAL_OK;
    f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_DONE;
    EXPECT_EQ(rv_wait(dev, 10), RV_OK);
}

// The frame finished (DONE pending) but no interrupt came: a lost interrupt, acknowledged so that
// the line falls; the frame's figures are not taken and the device takes the next command.
TEST_F(render, ATimeoutWithDonePendingIsALostInterrupt)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    take();
    f.wait_result = RV_HAL_TIMEOUT;
    f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_DONE;
    EXPECT_EQ(rv_wait(dev, 10), RV_ERR_LOST_IRQ);
    // The interrupt is looked for once more (a late one is not lost), then the cause cleared.
    EXPECT_EQ(take(), (lines{wait_irq, R(RV_SCU_IRQ_STATUS), wait_irq,
                             W(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE)}));
    rv_frame_info info{};
    EXPECT_EQ(rv_frame_info_get(dev, &info), RV_ERR_NO_FRAME);
    EXPECT_EQ(rv_set_view(dev, &v), RV_OK) << "the frame is over: not busy";
    EXPECT_STRNE(rv_status_str(RV_ERR_LOST_IRQ), "unknown status");
}

// A lost interrupt of a command that failed: its error code is read, as for any failure.
TEST_F(render, ALostInterruptWithAnErrorPendingReadsTheErrorCode)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    take();
    f.wait_result = RV_HAL_TIMEOUT;
    f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_ERROR;
    f.regs[RV_SCU_ERROR] = RV_SCU_ERR_STRAY_DATA;
    EXPECT_EQ(rv_wait(dev, 10), RV_ERR_LOST_IRQ);
    EXPECT_EQ(take(), (lines{wait_irq, R(RV_SCU_IRQ_STATUS), wait_irq, R(RV_SCU_ERROR),
                             W(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_ERROR)}));
    EXPECT_EQ(rv_device_error(dev), RV_SCU_ERR_STRAY_DATA);
}

// A clear of DONE the bus refuses: the frame counts as running (its figures are not taken),
// the next wait finds the cause again and finishes it; a clear refused after a failed command
// is made again before the next command, so that the next wait is not answered by the old cause.
TEST_F(render, AClearTheBusRefusesIsMadeAgainAndNoStaleCauseIsTaken)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    ASSERT_EQ(rv_render_start(dev), RV_OK);
    take();
    f.fail_access = f.accesses + 1; // the clear after the IRQ_STATUS read
    EXPECT_EQ(rv_wait(dev, 10), RV_ERR_BUS);
    EXPECT_EQ(take(), done());
    EXPECT_EQ(rv_set_view(dev, &v), RV_ERR_BUSY) << "not known to be over: still running";
    EXPECT_EQ(rv_wait(dev, 10), RV_OK);
    rv_frame_info info{};
    EXPECT_EQ(rv_frame_info_get(dev, &info), RV_OK);
    take();
    // A refused command whose clear fails, then the next command: the clear comes first.
    f.regs[RV_SCU_STATUS] = RV_SCU_STATUS_ERROR;
    f.fail_access = f.accesses + 4; // R CMD_FREE, W CMD, R STATUS, R ERROR, then the clear
    EXPECT_EQ(rv_render_start(dev), RV_ERR_BUS);
    EXPECT_EQ(take(), cat({command(RV_SCU_CMD_RENDER), device_error()}));
    f.regs[RV_SCU_STATUS] = 0;
    EXPECT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(take(), cat({{W(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR)},
                           command(RV_SCU_CMD_RENDER)}));
}

// Plane i's six words at RV_SCU_CUT_PX(i) .. RV_SCU_CUT_NZ(i), point then normal, then the count;
// the section's control word, then its plane; spacing and DRAM timing in register order.
TEST_F(render, CutPlanesSectionSpacingAndTiming)
{
    const rv_plane planes[2] = {{{1, 2, 3}, {0, 0, 1}}, {{4, 5, 6}, {-1, 0.5f, 0}}};
    ASSERT_EQ(rv_set_cut_planes(dev, planes, 2), RV_OK);
    lines expected;
    for (uint32_t i = 0; i < 2; ++i) {
        const float* p = planes[i].point;
        const float* n = planes[i].normal;
        expected.push_back(W(RV_SCU_CUT_PX(i), bits(p[0])));
        expected.push_back(W(RV_SCU_CUT_PY(i), bits(p[1])));
        expected.push_back(W(RV_SCU_CUT_PZ(i), bits(p[2])));
        expected.push_back(W(RV_SCU_CUT_NX(i), bits(n[0])));
        expected.push_back(W(RV_SCU_CUT_NY(i), bits(n[1])));
        expected.push_back(W(RV_SCU_CUT_NZ(i), bits(n[2])));
    }
    expected.push_back(W(RV_SCU_CUT_COUNT, 2));
    EXPECT_EQ(take(), expected);
    EXPECT_EQ(expected[6], W(RV_SCU_CUT1_PX, bits(4))) << "plane 1 one stride on";

    const rv_section s{1, 1, {{0.5f, 1, 1.5f}, {1, 0, 0}}};
    ASSERT_EQ(rv_set_section(dev, &s), RV_OK);
    EXPECT_EQ(take(), (lines{W(RV_SCU_SECTION_CTRL, RV_SECTION_ON | RV_SECTION_OVER_VOLUME),
                             W(RV_SCU_SECTION_PX, bits(0.5f)), W(RV_SCU_SECTION_PY, bits(1)),
                             W(RV_SCU_SECTION_PZ, bits(1.5f)), W(RV_SCU_SECTION_NX, bits(1)),
                             W(RV_SCU_SECTION_NY, bits(0)), W(RV_SCU_SECTION_NZ, bits(0))}));

    const float spacing[3] = {0.5f, 1, 2};
    ASSERT_EQ(rv_set_spacing(dev, spacing), RV_OK);
    const rv_timing t{100000, 30000, RV_LAYOUT_RANDOM};
    ASSERT_EQ(rv_set_timing(dev, &t), RV_OK);
    EXPECT_EQ(take(),
              (lines{W(RV_SCU_SPACING_X, bits(0.5f)), W(RV_SCU_SPACING_Y, bits(1)),
                     W(RV_SCU_SPACING_Z, bits(2)), W(RV_SCU_DRAM_ACCESS_PS, 100000),
                     W(RV_SCU_DRAM_PAGE_PS, 30000), W(RV_SCU_DRAM_LAYOUT, RV_DRAM_LAYOUT_RANDOM)}));
}

// Ray tracing: its seven parameters in register order (the what-ifs' RT_OPTIONS last: one ray a
// pixel, the paper's normals), the RAYTRACE bit; with a cross-section the
// driver refuses the render before the device is asked (rv_check_mode), without it renders.
TEST_F(render, RayTracingParametersAndTheSectionRefusal)
{
    const rv_view v = view();
    ASSERT_EQ(rv_set_view(dev, &v), RV_OK);
    const rv_raytrace rt{40.0f, 3, 1, RV_WEIGHT_FIXED, 0.25f, 0.5f, RV_NORMALS_PARALLEL_RAYS, 1};
    ASSERT_EQ(rv_set_raytrace(dev, &rt), RV_OK);
    rv_mode m{};
    m.raytrace = 1;
    ASSERT_EQ(rv_set_mode(dev, &m), RV_OK);
    const rv_section s{1, 0, {{1, 1, 1}, {0, 1, 0}}};
    ASSERT_EQ(rv_set_section(dev, &s), RV_OK);
    const lines log = take();
    const lines params = {W(RV_SCU_RT_DELTA, bits(40.0f)),
                          W(RV_SCU_RT_BOUNCES, 3),
                          W(RV_SCU_RT_SKIP, 1),
                          W(RV_SCU_RT_WEIGHTING, RV_RT_WEIGHT_FIXED),
                          W(RV_SCU_RT_REFLECT, bits(0.25f)),
                          W(RV_SCU_RT_TRANSMIT, bits(0.5f)),
                          W(RV_SCU_RT_OPTIONS, 1u << RV_RT_SUPERSAMPLE_SHIFT)};
    ASSERT_GE(log.size(), 17 + 7 + 1u);
    EXPECT_EQ(lines(log.begin() + 17, log.begin() + 24), params) << "after the view's 17 writes";
    EXPECT_EQ(log[24], W(RV_SCU_RENDER_MODE,
                         RV_MODE_RAYTRACE_MASK | RV_MODE_PROJ_PERSPECTIVE << RV_MODE_PROJ_SHIFT));
    EXPECT_EQ(rv_render_start(dev), RV_ERR_UNSUPPORTED);
    EXPECT_EQ(take(), lines{}) << "refused by the driver's mode check";
    rv_section off = s;
    off.enabled = 0;
    ASSERT_EQ(rv_set_section(dev, &off), RV_OK);
    take();
    EXPECT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(take(), command(RV_SCU_CMD_RENDER));
}

} // namespace
