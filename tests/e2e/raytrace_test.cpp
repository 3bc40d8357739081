// SPDX-License-Identifier: MIT
// Volume ray tracing (s.5): the virtual platform against the plain renderer, and the children's
// trips round the pipeline. The hard cases: raytrace_hard_cases_test.cpp; the driver's refusals:
// raytrace_driver_test.cpp; the pure functions and the normals: tests/model/raytrace_*_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "phantom.h"
#include "support/raytrace_scenes.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

// Ray-traced scenes through the VP and the plain renderer (which reads every sample of all 5
// rays, where the VMU model stops early): the same bits and the same ray count.
TEST(RaytraceVpAgainstPlain, SameBitsAndRays)
{
    struct variant {
        const char* name;
        uint32_t nx, ny, nz;
        bool perspective, cut, anisotropic, opacity_correction, u16, difference_index;
        rv_raytrace rt;
        bool diagonal = false; // parallel rays with |dx| = |dy|: a tie of the principal axis
    };
    const variant variants[] = {
        {"glass ball, perspective, Fresnel", 64, 64, 64, true, false, false, false, false, false,
         fresnel(100)},
        {"glass ball, parallel, fixed shares", 64, 64, 64, false, false, false, false, false, false,
         rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.6f, RV_NORMALS_PARALLEL_RAYS, 1}},
        {"non-cubic, cut plane, anisotropic", 48, 40, 56, true, true, true, false, false, false,
         fresnel(100, 2)},
        {"opacity correction, 5 bounces, skip 0", 64, 48, 64, true, false, false, true, false,
         false, rv_raytrace{100, 5, 0, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_PARALLEL_RAYS, 1}},
        {"16-bit volume, difference index", 40, 40, 40, true, false, false, false, true, true,
         fresnel(100 * 257)},
        {"no bounces: eq. (1) only", 64, 64, 64, true, false, false, false, false, false,
         fresnel(100, 0)},
        {"principal-axis ties, parallel", 64, 64, 64, false, false, false, false, false, false,
         fresnel(100), true},
        // The what-ifs (docs/design.md, "Ray-tracing what-ifs").
        {"gradient normals, perspective", 64, 64, 64, true, false, false, false, false, false,
         rv_raytrace{100, 3, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_GRADIENT, 1}},
        {"gradient normals, 2 x 2 rays a pixel, non-cubic, cut, anisotropic", 48, 40, 56, true,
         true, true, false, false, false,
         rv_raytrace{100, 2, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_GRADIENT, 2}},
        {"3 x 3 rays a pixel, parallel", 64, 64, 64, false, false, false, false, false, false,
         rv_raytrace{100, 3, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_PARALLEL_RAYS, 3}},
    };
    for (const variant& v : variants) {
        SCOPED_TRACE(v.name);
        scene s;
        s.desc = rv_volume_desc{v.nx, v.ny, v.nz, v.u16 ? RV_VOXEL_U16 : RV_VOXEL_U8};
        const std::vector<uint8_t> g = rv::host::glass_ball(v.nx, v.ny, v.nz);
        if (v.u16) {
            for (uint8_t b : g) {
                const uint32_t q = b * 257u;
                s.voxels.push_back(static_cast<uint8_t>(q));
                s.voxels.push_back(static_cast<uint8_t>(q >> 8));
            }
            const auto small = cloud_and_glass_lut();
            s.lut.resize(65536);
            for (size_t i = 0; i < s.lut.size(); ++i) s.lut[i] = small[i / 257];
        } else {
            s.voxels = g;
            s.lut = cloud_and_glass_lut();
        }
        s.mode.raytrace = 1;
        s.mode.opacity_correction = v.opacity_correction ? 1 : 0;
        s.mode.lut_index = v.difference_index ? RV_INDEX_DIFFERENCE : RV_INDEX_VALUE;
        const float c[3] = {v.nx / 2.0f, v.ny / 2.0f, v.nz / 2.0f};
        const float eye[3] = {v.diagonal ? c[0] - 2.2f * v.nx : c[0] + 15, c[1] - 2.2f * v.ny,
                              v.diagonal ? c[2] : c[2] + 20};
        s.view =
            v.perspective ? perspective_view(eye, c, 48, 40) : parallel_view(v.nx, eye, 48, 60);
        if (!v.perspective)
            for (int i = 0; i < 3; ++i) s.view.center[i] = c[i];
        std::vector<rv_plane> cuts;
        if (v.cut) cuts.push_back(rv_plane{{c[0], c[1], c[2]}, {0.3f, 0.2f, 1.0f}});
        const float spacing[3] = {1.0f, 1.25f, 0.8f};
        const traced t = render_both(s, v.rt, cuts, v.anisotropic ? spacing : nullptr);
        ASSERT_EQ(t.vp.size(), t.plain.rgba.size());
        size_t differ = 0;
        for (size_t i = 0; i < t.vp.size(); ++i) differ += t.vp[i] != t.plain.rgba[i];
        EXPECT_EQ(differ, 0u);
        EXPECT_EQ(t.info.rays, t.plain.rays);
        // Gradient normals: the hits' extra reads are the frame's stalls, alike in both.
        EXPECT_EQ(t.info.stall_cycles, t.plain.stall_cycles);
        if (v.rt.normals == RV_NORMALS_GRADIENT && v.rt.max_bounces > 0)
            EXPECT_GT(t.info.stall_cycles, 0u);
        else
            EXPECT_EQ(t.info.stall_cycles, 0u);
        const uint64_t k = v.rt.supersample > 1 ? v.rt.supersample : 1;
        const uint64_t pixels = 48u * 48u * k * k;
        if (v.rt.max_bounces == 0)
            EXPECT_EQ(t.info.rays, pixels);
        else
            EXPECT_GT(t.info.rays, pixels) << "some rays hit the glass";
        EXPECT_LE(t.info.rays, pixels * ((2u << v.rt.max_bounces) - 1));
        EXPECT_EQ(t.info.machine_cycle_ps, 640000u) << "3 x 160 + 2 x 80 ns (s.5.3)";
        for (float x : t.vp) ASSERT_TRUE(std::isfinite(x));
        // Deterministic: the same scene again gives the same bits.
        EXPECT_EQ(render_both(s, v.rt, cuts, v.anisotropic ? spacing : nullptr).vp, t.vp);
    }
}

// The higher-order rays come back to the ray generator in the batch the link returns, and each
// generation of a row goes round the pipeline once more.
TEST(RaytraceTrace, ChildrenGoRoundThePipelineAgain)
{
    scene s = slab_scene(20, 1.5f);
    rv::test::vp_device d;
    const rv_raytrace rt = fresnel(100);
    rv::test::check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    rv_frame_info info{};
    rv::test::render_vp(d, s, &info);
    const uint64_t rows = s.view.height;
    const uint64_t children = rows; // one generation of children per row: the slab's face
    EXPECT_EQ(d.machine().link_rays.transactions(), rows + children);
    EXPECT_EQ(d.machine().link_pixels.transactions(), rows + children);
    EXPECT_EQ(d.machine().link_frame.transactions(), rows) << "each row written once";
    EXPECT_EQ(info.rays, 3u * 16 * 16);
}

} // namespace
