// SPDX-License-Identifier: MIT
// Numerical hard cases (docs/results.md, "Hard cases"): tiny and thin volumes, opacities of
// exactly 0 and 1, rays grazing faces, edges and corners, the eye on a slice plane, diagonal
// rays and a principal-axis switch inside a wide perspective view, each against a closed form
// or the reference with a stated bound.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/reference_renderer.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

// A block of value 200; LUT 190..210 = white at opacity `a`.
scene block(uint32_t nx, uint32_t ny, uint32_t nz, float a)
{
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(nx) * ny * nz, 200);
    s.lut.assign(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 190; i <= 210; ++i) s.lut[i] = rv_lut_entry{1, 0.5f, 0.25f, a, 1};
    s.view.background[2] = 1.0f;
    return s;
}

void look(scene& s, const float eye[3], const float center[3], const float up[3], bool perspective,
          float size, uint32_t w, uint32_t h)
{
    s.view.projection = perspective ? RV_PERSPECTIVE : RV_PARALLEL;
    aim(s.view, eye, center, up);
    s.view.fov_deg = perspective ? size : 30;
    s.view.view_height = perspective ? 1 : size;
    s.view.width = w;
    s.view.height = h;
}

TEST(HardCases, OneVoxelVolume)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        scene s = block(1, 1, 1, 0.3f);
        s.mode.model = model;
        const float eye[3] = {0.5f, 0.5f, -4}, c[3] = {0.5f, 0.5f, 0.5f}, up[3] = {0, 1, 0};
        look(s, eye, c, up, false, 0.5f, 3, 3); // every pixel centre inside the voxel's face
        vp_device d;
        rv_frame_info info{};
        const std::vector<float> f = render_vp(d, s, &info);
        EXPECT_EQ(info.samples, 9u);
        for (size_t p = 0; p < 9; ++p) {
            EXPECT_NEAR(f[4 * p + 3], 0.3f, 1e-7);
            EXPECT_NEAR(f[4 * p + 0], 0.3f, 1e-7);
            EXPECT_NEAR(f[4 * p + 2], 0.25f * 0.3f + 0.7f, 1e-7) << "background behind it";
        }
    }
}

TEST(HardCases, ThinSlabOneByFiveTwelveByFiveTwelve)
{
    scene s = block(1, 512, 512, 0.2f);
    // Through the thin side: one sample a ray.
    const float eye[3] = {-3, 256, 256}, c[3] = {0.5f, 256, 256}, up[3] = {0, 0, 1};
    look(s, eye, c, up, false, 500, 8, 8);
    vp_device d;
    rv_frame_info info{};
    const std::vector<float> f = render_vp(d, s, &info);
    EXPECT_EQ(info.samples, 64u);
    for (size_t p = 0; p < 64; ++p) EXPECT_NEAR(f[4 * p + 3], 0.2f, 1e-7);
    // Along the slab (rays in its plane, on x = 0.5): 512 samples, a 512-leaf tree.
    const float eye2[3] = {0.5f, 256, -10}, c2[3] = {0.5f, 256, 256}, up2[3] = {0, 1, 0};
    look(s, eye2, c2, up2, false, 1.0f, 1, 1);
    vp_device d2;
    const std::vector<float> g = render_vp(d2, s, &info);
    EXPECT_EQ(info.samples, 512u);
    EXPECT_NEAR(g[3], 1 - std::pow(0.8, 512), 1e-6);
}

TEST(HardCases, OpacitiesOfExactlyZeroAndOneInEveryPrecision)
{
    for (rv_precision p :
         {RV_PRECISION_FLOAT, RV_PRECISION_FIXED16, RV_PRECISION_FIXED12, RV_PRECISION_FIXED8}) {
        const double step = p == RV_PRECISION_FLOAT ? 0 : 0.5 / ((1u << (4 + 4 * p)) - 1);
        for (float a : {0.0f, 1.0f}) {
            scene s = block(16, 16, 16, a);
            s.mode.precision = p;
            const float eye[3] = {8, 8, -5}, c[3] = {8, 8, 8}, up[3] = {0, 1, 0};
            look(s, eye, c, up, false, 12, 4, 4);
            vp_device d;
            const std::vector<float> f = render_vp(d, s);
            for (size_t px = 0; px < 16; ++px) {
                // Opacity 1: the first sample's colour, exactly (to one rounding step), nothing
                // behind it; opacity 0: the background exactly.
                EXPECT_NEAR(f[4 * px + 0], a, step + 1e-7) << p;
                EXPECT_NEAR(f[4 * px + 1], 0.5f * a, step + 1e-7) << p;
                EXPECT_NEAR(f[4 * px + 2], a == 1 ? 0.25f : 1.0f, step + 1e-7) << p;
                EXPECT_NEAR(f[4 * px + 3], a, step + 1e-7) << p;
            }
        }
    }
}

// Rays exactly on the volume's faces, edges and corners belong to it (the extent is closed):
// they sample every slice, reading the edge voxels, and a hair outside they miss.
TEST(HardCases, RaysGrazingFacesEdgesAndCorners)
{
    const uint32_t n = 8;
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        // Parallel rays along +z through the 3 x 3 grid of points {0, 4, 8}^2 (pixel centres).
        scene s = block(n, n, n, 0.1f);
        s.mode.model = model;
        const float eye[3] = {4, 4, -3}, c[3] = {4, 4, 4}, up[3] = {0, 1, 0};
        look(s, eye, c, up, false, 12, 3, 3);
        vp_device d;
        rv_frame_info info{};
        const std::vector<float> f = render_vp(d, s, &info);
        EXPECT_EQ(info.samples, 9u * n) << "corners, edges, faces and the centre all sample";
        for (size_t p = 0; p < 9; ++p) EXPECT_NEAR(f[4 * p + 3], 1 - std::pow(0.9, n), 1e-6) << p;
        // A hair outside every face: 1e-3 beyond [0, 8] on x and y (pixel grid 0 - 1e-3 .. 8 + 1e-3).
        look(s, eye, c, up, false, 12.003f, 3, 3);
        vp_device d2;
        const std::vector<float> g = render_vp(d2, s, &info);
        EXPECT_EQ(info.samples, 1u * n) << "only the centre ray is inside";
        EXPECT_EQ(g[3], 0.0f);
        EXPECT_EQ(g[2], 1.0f) << "background";
    }
}

// 512-sample rays, nearly clear (opacity 1/255) and with an opaque first sample, through the
// machine in every precision against the reference (which is exact here: a constant value along
// an axis): float within the tree's bound (n - 1 + 2 log2 n) u, fixed point within n / one
// (half a step per leaf and per node, compounded along the ray).
TEST(HardCases, LongRaysNearlyClearAndOpaqueInEveryPrecision)
{
    for (float a : {1.0f / 255, 1.0f}) {
        scene s = block(4, 4, 512, a);
        if (a == 1.0f) {
            // Opaque first slice (z = 0), nearly clear behind it.
            for (uint32_t i = 0; i < 16; ++i) s.voxels[i] = 100;
            s.lut[100] = rv_lut_entry{0.2f, 0.4f, 0.6f, 1.0f, 1};
            for (int i = 190; i <= 210; ++i) s.lut[i].opacity = 1.0f / 255;
        }
        const float eye[3] = {2, 2, -3}, c[3] = {2, 2, 10}, up[3] = {0, 1, 0};
        look(s, eye, c, up, false, 2, 2, 2);
        const rv::reference::volume_view v{{4, 4, 512}, 1, s.voxels.data()};
        const rv::reference::frame ref =
            rv::reference::render(v, s.lut, rv::reference::settings_from(s.view, s.mode, 0.125));
        for (rv_precision p : {RV_PRECISION_FLOAT, RV_PRECISION_FIXED16, RV_PRECISION_FIXED12,
                               RV_PRECISION_FIXED8}) {
            s.mode.precision = p;
            vp_device d;
            rv_frame_info info{};
            const std::vector<float> f = render_vp(d, s, &info);
            EXPECT_EQ(info.samples, 4u * 512);
            const double bound = p == RV_PRECISION_FLOAT ? (511 + 18) * std::ldexp(1.0, -24) + 1e-6
                                                         : 512.0 / ((1u << (4 + 4 * p)) - 1);
            for (size_t px = 0; px < 4; ++px) {
                for (int ch = 0; ch < 4; ++ch) {
                    EXPECT_NEAR(f[4 * px + ch], ref.rgba[4 * px + ch], bound)
                        << "opacity " << a << " precision " << p << " channel " << ch;
                }
            }
        }
    }
}

TEST(HardCases, EyeOnASlicePlane)
{
    // The eye at z = 5.5, exactly on slice 5's plane, looking +z: slice 5 is at t = 0, which
    // counts (t >= 0): slices 5..15, 11 samples. Looking -z: slices 5..0, 6 samples.
    for (int sign : {+1, -1}) {
        scene s = block(16, 16, 16, 0.1f);
        const float eye[3] = {8.25f, 7.75f, 5.5f}, c[3] = {8.25f, 7.75f, 5.5f + sign},
                    up[3] = {0, 1, 0};
        look(s, eye, c, up, true, 20, 1, 1);
        vp_device d;
        rv_frame_info info{};
        const std::vector<float> f = render_vp(d, s, &info);
        const int L = sign > 0 ? 11 : 6;
        EXPECT_EQ(info.samples, static_cast<uint64_t>(L));
        EXPECT_NEAR(f[3], 1 - std::pow(0.9, L), 1e-6);
    }
}

// With the opacity correction the machine's L samples of 1/|d_major| voxels each stand for
// L/|d_major| voxels, within one step s of the ray's length inside the block, so per pixel
// |A - A_ref| <= (1 - a)^(length - s) (1 - (1 - a)^s). Checked for exactly diagonal rays
// (|dx| = |dy| = |dz|, a triple tie) and for a wide perspective view in which the principal
// axis changes between pixels: the bound holds on both sides of the switch, so no seam.
void expect_within_correction_bound(const scene& s, const char* what)
{
    vp_device d;
    const std::vector<float> f = render_vp(d, s);
    const rv::reference::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
    rv_mode mode = s.mode;
    mode.opacity_correction = 0;
    const rv::reference::frame ref =
        rv::reference::render(v, s.lut, rv::reference::settings_from(s.view, mode, 0.125));
    const rv::eq::camera cam = rv::plain::settings_from(s.view, s.mode).camera;
    const uint32_t dims[3] = {s.desc.nx, s.desc.ny, s.desc.nz};
    const double a = s.lut[200].opacity;
    unsigned axes_seen = 0;
    size_t checked = 0;
    for (uint32_t w = 0; w < s.view.height; ++w) {
        for (uint32_t c = 0; c < s.view.width; ++c) {
            const rv::eq::ray_geometry ray = rv::eq::camera_ray(cam, c, w);
            double t_in, t_out;
            if (!rv::eq::box_interval(ray, dims, t_in, t_out)) continue;
            const unsigned axis = rv::eq::principal_axis(ray.direction);
            axes_seen |= 1u << axis;
            const double step = 1 / std::fabs(ray.direction[axis]);
            const double bound =
                std::pow(1 - a, std::max(0.0, t_out - t_in - step)) * (1 - std::pow(1 - a, step)) +
                1e-6;
            const size_t px = c + s.view.width * static_cast<size_t>(w);
            EXPECT_LE(std::fabs(f[4 * px + 3] - ref.rgba[4 * px + 3]), bound)
                << what << " pixel " << c << "," << w;
            ++checked;
        }
    }
    EXPECT_GT(checked, 0u) << what;
    if (std::string(what) == "wide") {
        EXPECT_EQ(axes_seen, 7u) << "x, y and z principal in one image";
    }
}

TEST(HardCases, DiagonalRaysAndAPrincipalAxisSwitchStayWithinTheBound)
{
    scene s = block(32, 32, 32, 0.08f);
    s.mode.opacity_correction = 1;
    const float eye[3] = {16 - 60, 16 - 60, 16 - 60}, c[3] = {16, 16, 16}, up[3] = {0, 0, 1};
    look(s, eye, c, up, false, 40, 24, 24); // direction (1, 1, 1) / sqrt 3 exactly
    expect_within_correction_bound(s, "diagonal");
    scene wide = block(32, 32, 32, 0.08f);
    wide.mode.opacity_correction = 1;
    const float eye2[3] = {16, 16, 16}, c2[3] = {40, 40, 30}, up2[3] = {0, 0, 1};
    look(wide, eye2, c2, up2, true, 120, 40, 40); // the eye inside, a 120-degree view
    expect_within_correction_bound(wide, "wide");
}

} // namespace
