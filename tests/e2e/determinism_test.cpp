// SPDX-License-Identifier: MIT
// Determinism (issue 18, item 6): the same scene gives the same bits, and the same simulated
// figures, on every run and every thread count: twice on one device, on fresh devices, on 1, 2,
// 3 and 8 simulator threads (more threads than this machine's cores), in every build this suite
// runs in (release, and the sanitizer pass). The kernels split a batch over threads by rays and
// never reorder a sum (docs/design.md, "Simulation speed"); this is what shows it. Across
// processes: tests/host/cli_determinism_test.cpp.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

struct mode_case {
    std::string name;
    scene s;
    bool raytrace = false;
};

// A smooth 40 x 36 x 44 volume seen in perspective from off every axis, at 33 x 29 pixels.
scene base_scene()
{
    scene s;
    s.desc = rv_volume_desc{40, 36, 44, RV_VOXEL_U8};
    s.voxels = smooth_volume(40, 36, 44, 1);
    s.lut = ramp_lut(RV_LUT_ENTRIES_8BIT, 0.3f);
    s.view = RV_VIEW_INIT;
    const float eye[3] = {75, -41, 63}, centre[3] = {20, 18, 22}, up[3] = {0, 0, 1};
    aim(s.view, eye, centre, up);
    s.view.fov_deg = 40.0f;
    s.view.width = 33;
    s.view.height = 29;
    s.view.background[0] = 0.1f;
    s.mode.model = RV_CONTINUOUS;
    s.mode.shading_ambient = 0.4f;
    s.mode.shading_diffuse = 0.6f;
    return s;
}

std::vector<mode_case> cases()
{
    std::vector<mode_case> out;
    scene s = base_scene();
    s.mode.opacity_correction = 1;
    s.mode.depth_gradient_shading = 1;
    out.push_back({"ContinuousCorrectedShaded", s});
    s = base_scene();
    s.mode.precision = RV_PRECISION_FIXED12;
    out.push_back({"Fixed12", s});
    s = base_scene();
    s.mode.model = RV_DISCRETE;
    s.mode.raytrace = 1;
    out.push_back({"RayTracing", s, true});
    return out;
}

struct run_result {
    std::vector<float> rgba;
    rv_frame_info info{};
};

// Renders `c` on a fresh device with `threads` simulator threads, `frames` times in a row; the
// frames after the first must equal it (the acceleration structure built by the first one
// changes no bit of the next).
run_result render_on(const mode_case& c, uint32_t threads, int frames = 1)
{
    rv_vp_config vc;
    rv_vp_config_default(&vc);
    vc.threads = threads;
    vc.parallel_samples = 0; // spread every row, however small
    vp_device d(&vc);
    const rv_raytrace rt{40.0f, 2, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_PARALLEL_RAYS, 1};
    if (c.raytrace) check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    run_result first;
    first.rgba = render_vp(d, c.s, &first.info);
    for (int f = 1; f < frames; ++f) {
        check(rv_render_start(d.dev()), "start");
        check(rv_wait(d.dev(), 0xFFFFFFFFu), "wait");
        std::vector<float> again(first.rgba.size());
        check(rv_read_frame(d.dev(), again.data(), again.size()), "read");
        EXPECT_EQ(0, std::memcmp(again.data(), first.rgba.data(), again.size() * sizeof(float)))
            << c.name << ": frame " << f + 1 << " on one device differs from the first";
    }
    return first;
}

void expect_same(const run_result& want, const run_result& got, const std::string& what)
{
    ASSERT_EQ(want.rgba.size(), got.rgba.size()) << what;
    size_t differing = 0;
    for (size_t i = 0; i < want.rgba.size(); ++i)
        differing += std::memcmp(&want.rgba[i], &got.rgba[i], sizeof(float)) != 0;
    EXPECT_EQ(differing, 0u) << what << ": channels differing in their bits";
    EXPECT_EQ(want.info.simulated_ns, got.info.simulated_ns) << what;
    EXPECT_EQ(want.info.rays, got.info.rays) << what;
    EXPECT_EQ(want.info.samples, got.info.samples) << what;
    EXPECT_EQ(want.info.stall_cycles, got.info.stall_cycles) << what;
}

class Determinism : public testing::TestWithParam<mode_case> {};

TEST_P(Determinism, TheSameBitsOnEveryRunAndEveryThreadCount)
{
    const mode_case& c = GetParam();
    const run_result once = render_on(c, 1, 2);
    expect_same(once, render_on(c, 1), "a second device, 1 thread");
    for (uint32_t threads : {2u, 3u, 8u}) {
        expect_same(once, render_on(c, threads, 2), std::to_string(threads) + " threads");
    }
    // Not a trivial frame: the comparison saw varied pixels.
    size_t lit = 0;
    for (size_t p = 0; p < once.rgba.size() / 4; ++p) lit += once.rgba[4 * p + 3] > 0.05f;
    EXPECT_GT(lit, once.rgba.size() / 4 / 4) << "pixels with some opacity";
}

INSTANTIATE_TEST_SUITE_P(Modes, Determinism, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<mode_case>& i) { return i.param.name; });

} // namespace
