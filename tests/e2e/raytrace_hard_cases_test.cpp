// SPDX-License-Identifier: MIT
// Volume ray tracing's hard cases (s.5), the virtual platform against the plain renderer: a
// secondary ray at its own surface, rays that leave the volume, total internal reflection, grazing
// rays and silhouettes, index ratio 1 (volume rendering), the nested shells' 15 rays a pixel and,
// on the same scene at full size, the paper's ray-tracing frame time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "phantom.h"
#include "support/raytrace_scenes.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

// A higher-order ray must not find the surface it starts on: at the slab's face the reflected
// ray leaves the volume and the refracted one crosses the slab to the volume's far side, where no
// value changes, so every pixel issues exactly 3 rays, at normal and at oblique incidence.
TEST(RaytraceHardCases, SecondaryRayDoesNotRedetectItsSurface)
{
    for (float tilt : {0.0f, 20.0f, 35.0f}) {
        SCOPED_TRACE(tilt);
        const traced t = render_both(slab_scene(tilt, 1.5f), fresnel(100));
        EXPECT_EQ(t.info.rays, 3u * 16 * 16);
        EXPECT_EQ(t.plain.rays, 3u * 16 * 16);
    }
    // A partial-volume face (the voxels at x = 32 half full, 100 of 200): the level halfway
    // between the media (100) is reached on that voxel's sample, so both children start there,
    // each next to a difference of 100 = delta. Skipping it (skip 1) gives 3 rays a pixel again;
    // without the skip both children find the face again.
    scene s = slab_scene(0, 1.5f);
    for (size_t i = 32; i < s.voxels.size(); i += 64) s.voxels[i] = 100;
    EXPECT_EQ(render_both(s, fresnel(100)).info.rays, 3u * 16 * 16);
    rv_raytrace no_skip = fresnel(100);
    no_skip.skip = 0;
    EXPECT_GT(render_both(s, no_skip).info.rays, 3u * 16 * 16) << "the case needs the skip";
}

// A mirror (fixed shares: reflect 1) in clear space: every pixel is the background exactly, as
// the reflected ray leaves the volume; with transmit 1 the refracted ray (index ratio 1 goes
// straight on) sees the clear slab and then the background.
TEST(RaytraceHardCases, RaysThatLeaveTheVolumeSeeTheBackground)
{
    for (int reflect : {1, 0}) {
        const rv_raytrace rt{100,
                             3,
                             1,
                             RV_WEIGHT_FIXED,
                             reflect ? 1.0f : 0.0f,
                             reflect ? 0.0f : 1.0f,
                             RV_NORMALS_PARALLEL_RAYS,
                             1};
        const traced t = render_both(slab_scene(25, 1.0f), rt);
        for (size_t p = 0; p < 16 * 16; ++p) {
            EXPECT_EQ(t.vp[4 * p + 0], 0.1f);
            EXPECT_EQ(t.vp[4 * p + 1], 0.2f);
            EXPECT_EQ(t.vp[4 * p + 2], 0.3f);
            EXPECT_EQ(t.vp[4 * p + 3], 0.0f) << "all of the pixel is background";
        }
        EXPECT_EQ(t.info.rays, 2u * 16 * 16) << "one child each: the other share is 0";
    }
}

// Inside glass (index 1.5) the rays meet the glass-air face at 60 degrees, beyond the critical
// angle: each pixel issues the primary ray and one reflected ray, which leaves the volume. Below
// it (30 degrees) the refracted ray into the air is issued too.
TEST(RaytraceHardCases, TotalInternalReflectionIssuesOnlyTheReflection)
{
    for (float tilt : {60.0f, 30.0f}) {
        SCOPED_TRACE(tilt);
        scene s = slab_scene(tilt, 1.0f);
        // Swap: glass (200) for x < 32, air beyond; the eye inside the glass.
        for (uint8_t& v : s.voxels) v = v == 200 ? 0 : 200;
        s.lut = glass_lut(100, 1.5f);
        const double a = tilt * 3.14159265358979323846 / 180;
        const float eye[3] = {static_cast<float>(32 - 20 * std::cos(a)),
                              static_cast<float>(32 - 20 * std::sin(a)), 32};
        s.view = parallel_view(64, eye, 8, 4);
        for (int i = 0; i < 3; ++i) s.view.center[i] = 32;
        const traced t = render_both(s, fresnel(100));
        EXPECT_EQ(t.info.rays, (tilt > 45 ? 2u : 3u) * 8 * 8);
        EXPECT_EQ(t.vp, t.plain.rgba);
    }
}

// Rays grazing a surface, and the silhouette of a ball: finite pixels, at most 15 rays a pixel,
// the same bits in both renderers.
TEST(RaytraceHardCases, GrazingRaysAndSilhouettes)
{
    scene s = slab_scene(89.5f, 1.5f);
    s.view.view_height = 64;
    s.view.width = s.view.height = 32;
    traced t = render_both(s, fresnel(100));
    EXPECT_EQ(t.vp, t.plain.rgba);
    EXPECT_LE(t.info.rays, 15u * 32 * 32);
    for (float x : t.vp) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f && x <= 1.0f) << x;
    scene b;
    b.desc = rv_volume_desc{64, 64, 64, RV_VOXEL_U8};
    b.voxels = ball(64, 32, 32, 32, 20, 200, false);
    b.lut = glass_lut(100, 1.5f);
    const float eye[3] = {32 + 100, 32 - 70, 32 + 40};
    b.view = parallel_view(64, eye, 48, 44); // the ball fills the middle, its rim grazes
    b.mode.raytrace = 1;
    t = render_both(b, fresnel(100));
    EXPECT_EQ(t.vp, t.plain.rgba);
    EXPECT_LE(t.info.rays, 15u * 48 * 48);
    for (float x : t.vp) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f && x <= 1.0f) << x;
}

// With the index 1 on both sides and Fresnel shares nothing reflects and the refracted ray goes
// straight on from the hit, so the ray-traced pixel is eq. (1) over the whole ray split at each
// surface: the volume-rendered pixel, up to the rounding of the regrouped sums. Bound: each of the
// (at most 4) pieces is a tree of n = 64 leaves, relative error (n - 1 + 2 log2 n) u each
// (docs/results.md), so 4 x 75 x 2^-24 = 1.8e-5.
TEST(RaytraceHardCases, IndexRatioOneIsVolumeRendering)
{
    scene s;
    s.desc = rv_volume_desc{64, 64, 64, RV_VOXEL_U8};
    s.voxels = rv::host::glass_ball(64, 64, 64);
    s.lut = cloud_and_glass_lut();
    for (auto& e : s.lut) e.refractive_index = 1.0f;
    const float c[3] = {32, 32, 32};
    const float eye[3] = {40, -110, 50};
    s.view = perspective_view(eye, c, 48, 40);
    s.mode.raytrace = 1;
    const traced t = render_both(s, fresnel(100));
    scene v = s;
    v.mode.raytrace = 0;
    rv::test::vp_device d;
    const std::vector<float> volume = rv::test::render_vp(d, v);
    double worst = 0;
    for (size_t i = 0; i < volume.size(); ++i)
        worst = std::max(worst, std::fabs(double(volume[i]) - t.vp[i]));
    std::printf("index ratio 1: ray-traced vs volume-rendered, worst %.3g\n", worst);
    EXPECT_LE(worst, 4 * 75 * std::ldexp(1.0, -24));
    EXPECT_GT(t.info.rays, 48u * 48u) << "the glass was hit";
}

// The nested shells of side n seen from their centre towards `at`, `pixels` square, fov 60:
// shells of index 1, opacity `opacity`.
scene shells_from_inside(uint32_t n, uint32_t pixels, float opacity, const float at[3])
{
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = rv::host::nested_shells(n, n, n);
    s.lut = glass_lut(100, 1.0f, opacity);
    const float c = n / 2.0f;
    const float eye[3] = {c, c, c};
    s.view = perspective_view(eye, at, pixels, 60);
    s.mode.raytrace = 1;
    return s;
}

// The nested shells seen from their centre: every ray of the first 3 generations hits a surface
// (the shells are closed about the eye), so each pixel issues 1 + 2 + 4 + 8 = 15 rays (s.5.3).
// Fixed shares and one refractive index: no total internal reflection cuts a ray tree short.
TEST(RaytraceHardCases, NestedShellsGiveFifteenRaysAPixel)
{
    const float at[3] = {32.3f, 64, 35};
    const scene s = shells_from_inside(64, 24, 0.05f, at);
    const traced t = render_both(
        s, rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f, RV_NORMALS_PARALLEL_RAYS, 1});
    EXPECT_EQ(t.info.rays, 15u * 24 * 24);
    EXPECT_EQ(t.plain.rays, 15u * 24 * 24);
    EXPECT_EQ(t.vp, t.plain.rgba);
}

// The paper's ray-tracing row (s.5.3): 512^3 on all 512 nodes, a 512^2 screen, 160 / 80 ns
// DRAM, 3 intersections per pixel: 512^2 x 15 rays of 640 ns = 2516.58 ms (printed: 2520 ms).
// Under the sanitizers (ten times slower: 220-300 s at full size, against the tests' 300 s
// limit) the same scene at 128^3 and 128^2, whose frame time is the same formula of its rays;
// the release pass checks the paper's own size.
#if defined(__SANITIZE_ADDRESS__)
#define RV_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RV_TEST_SANITIZED 1
#endif
#endif
TEST(PaperTable, RayTracingFrameTimeWithinOnePercent)
{
#ifdef RV_TEST_SANITIZED
    constexpr uint32_t n = 128;
    const float at[3] = {64.3f, 128, 67};
#else
    constexpr uint32_t n = 512;
    const float at[3] = {256.3f, 512, 270};
#endif
    const scene s = shells_from_inside(n, n, 0.02f, at);
    rv::test::vp_device d;
    const rv_raytrace rt{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f, RV_NORMALS_PARALLEL_RAYS, 1};
    rv::test::check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    rv_frame_info info{};
    rv::test::render_vp(d, s, &info);
    const double expected_ns = double(n) * n * 15 * 640;
    EXPECT_EQ(info.rays, 15u * n * n);
    EXPECT_EQ(info.machine_cycle_ps, 640000u);
    EXPECT_NEAR(static_cast<double>(info.simulated_ns), expected_ns, 0.01 * expected_ns)
        << "paper: 2520 ms";
    std::printf("ray tracing %u^3, %u^2: %u rays, %.2f ms simulated\n", n, n, info.rays,
                info.simulated_ns / 1e6);
}

} // namespace
