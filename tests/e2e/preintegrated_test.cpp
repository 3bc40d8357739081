// SPDX-License-Identifier: MIT
// Pre-integrated classification end to end (docs/design.md, "Pre-integrated classification"):
// the platform and the plain renderer give the same bits; the hard cases against the reference
// (which renders the transfer function itself) or a closed form, each with its bound: a thin
// band on a ramp at 0, 30 and 45 degrees, a step edge seen edge-on, a nearly clear volume 512
// voxels deep, a nearly opaque one; a 16-bit volume is refused.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

#include "reference/reference_renderer.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

std::vector<rv_lut_entry> pair_table(const std::vector<rv_lut_entry>& tf)
{
    std::vector<rv_lut_entry> t(RV_LUT_ENTRIES_16BIT);
    check(rv_preintegrate_lut(tf.data(), tf.size(), t.data()), "pre-integrate");
    return t;
}

// The scene as the paper's datapath renders it (the transfer function, per sample, corrected)
// and pre-integrated; the reference of the transfer function at `step`.
struct renders {
    std::vector<float> per_sample, pre_integrated, reference;
};

renders render_all(scene s, double step)
{
    renders r;
    s.mode.opacity_correction = 1;
    vp_device a;
    r.per_sample = render_vp(a, s);
    const rv::reference::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
    r.reference =
        rv::reference::render(v, s.lut, rv::reference::settings_from(s.view, s.mode, step)).rgba;
    s.lut = pair_table(s.lut);
    s.mode.lut_index = RV_INDEX_PREINTEGRATED;
    vp_device b;
    r.pre_integrated = render_vp(b, s);
    const rv::plain::frame plain = render_plain(s);
    EXPECT_EQ(std::memcmp(plain.rgba.data(), r.pre_integrated.data(),
                          r.pre_integrated.size() * sizeof(float)),
              0)
        << "the platform and the plain renderer: the same bits";
    return r;
}

// Largest |a - b| over the channels of the pixels `keep` accepts.
template <class Keep>
double max_error(const std::vector<float>& a, const std::vector<float>& b, uint32_t width,
                 const Keep& keep)
{
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const uint32_t px = static_cast<uint32_t>(i / 4);
        if (keep(px % width, px / width)) worst = std::max(worst, std::fabs(double(a[i]) - b[i]));
    }
    return worst;
}

void parallel_view(scene& s, const double dir[3], const float up[3], float height, uint32_t side)
{
    s.view.projection = RV_PARALLEL;
    for (int i = 0; i < 3; ++i) {
        s.view.center[i] = 0.5f * (i == 0 ? s.desc.nx : i == 1 ? s.desc.ny : s.desc.nz);
        s.view.eye[i] = s.view.center[i] + static_cast<float>(2000 * dir[i]); // outside
        s.view.up[i] = up[i];
    }
    s.view.view_height = height;
    s.view.width = s.view.height = side;
}

// A ramp along x (4 values a voxel: round(255 (x + 0.5) / 64)) on a non-cubic volume, a band
// opaque over 127 and 128 (linear to clear at 126 and 129, narrower than a voxel), parallel
// views in the x-y plane at theta from the x axis. The paper's datapath samples once per slice
// and misses or hits the band by where its samples fall. Pre-integrated: along the principal
// axis x (theta < 45) the samples are on the slice centres, where the trilinear value is linear
// between them, so the segment's value is exactly linear and only the table's quadrature (8
// midpoints a unit of value) and the step rule (the table is for segments of one voxel; a ray at
// theta has 1 / cos theta) remain: at 0 degrees the step is 1 and the bound is 0.01; at 30 the
// rule moves the colour the band emits within its own range (up to 0.4): bound 0.1. At 45 the
// axis is a tie and the samples fall between the ramp's voxel centres, where the value has a
// kink inside a segment: bound 0.1 (the target). Pixels whose ray meets the band within
// 3 voxels of a face of the volume are left out: there the volume's edge, not the
// classification, decides (HardCases.RaysGrazingFacesEdgesAndCorners covers it).
TEST(PreIntegrated, ThinBandOnARampAtZeroThirtyAndFortyFiveDegrees)
{
    scene s;
    s.desc = rv_volume_desc{64, 48, 40, RV_VOXEL_U8};
    s.voxels = volume_of(64, 48, 40, 1, [](uint32_t x, uint32_t, uint32_t) {
        return std::round(255.0 * (x + 0.5) / 64) / 255.0;
    });
    s.lut.assign(256, rv_lut_entry{1, 1, 1, 0, 1});
    s.lut[127] = s.lut[128] = rv_lut_entry{1, 0.8f, 0.6f, 1, 1};
    s.mode.model = RV_CONTINUOUS;
    const uint32_t side = 64;
    for (const double theta : {0.0, 30.0, 45.0}) {
        const double t = theta * M_PI / 180;
        const double dir[3] = {std::cos(t), std::sin(t), 0};
        const float up[3] = {0, 0, 1};
        parallel_view(s, dir, up, 60, side);
        const renders r = render_all(s, 1.0 / 64);
        // The ray of pixel (c, w) meets the band (x = 32) at y = 24 + u / cos(theta), z = 20 + v
        // (u, v its offsets on the image plane; the image spans 60 world units).
        auto inside = [&](uint32_t c, uint32_t w) {
            const double u = ((c + 0.5) / side - 0.5) * 60, v = (0.5 - (w + 0.5) / side) * 60;
            const double y = 24 - u / std::cos(t), z = 20 + v;
            return y > 3 && y < 45 && z > 3 && z < 37;
        };
        const double pre = max_error(r.pre_integrated, r.reference, side, inside);
        const double per = max_error(r.per_sample, r.reference, side, inside);
        std::printf("thin band at %2.0f degrees: max error per sample %.3f, pre-integrated %.4f\n",
                    theta, per, pre);
        EXPECT_LT(pre, theta == 0 ? 0.01 : 0.1) << theta << " degrees";
        EXPECT_GT(per, 0.3) << "the paper's datapath misses the band (the case is hard)";
    }
}

// A step from 0 to 200 at x = 16, seen edge-on (rays along y, in the step's plane), a linear
// transfer function (opacity 0.05 v / 200). Every ray's value is constant: on the rays of whole
// values (x off the step) the pair is (v, v), the table's diagonal, which is the transfer
// function's entry itself: the same bits as per sample. On the step's rays the value is
// fractional and the pair reads the table between (f, f), (f, f + 1), (f + 1, f), (f + 1, f + 1);
// the segments of one unit hold the opacity of their mean value to second order in tau'' (for
// the linear opacity, tau'' <= (0.05 / 200)^2 / 0.95^2): over the 32 voxels of the ray,
// |A - closed form| <= 1e-4, with A = 1 - (1 - o(v))^32 the closed form.
TEST(PreIntegrated, StepEdgeSeenEdgeOn)
{
    scene s;
    s.desc = rv_volume_desc{32, 32, 32, RV_VOXEL_U8};
    s.voxels = volume_of(
        32, 32, 32, 1, [](uint32_t x, uint32_t, uint32_t) { return x >= 16 ? 200.0 / 255 : 0.0; });
    s.lut.resize(256);
    for (int i = 0; i < 256; ++i)
        s.lut[i] = rv_lut_entry{0.9f, 0.6f, 0.3f, std::min(1.0f, 0.05f * i / 200.0f), 1};
    s.mode.model = RV_CONTINUOUS;
    const double dir[3] = {0, 1, 0};
    const float up[3] = {0, 0, 1};
    parallel_view(s, dir, up, 32, 64); // two pixels a voxel: x = (c + 0.5) / 2
    const renders r = render_all(s, 1.0 / 8);
    double worst = 0;
    for (uint32_t w = 4; w < 60; ++w) {
        for (uint32_t c = 0; c < 64; ++c) {
            const size_t px = c + 64 * static_cast<size_t>(w);
            // The image's x runs against the volume's x seen from +y: x = 32 - (c + 0.5) / 2.
            const double x = 32 - (c + 0.5) / 2;
            const double v = x <= 15.5 ? 0 : x >= 16.5 ? 200 : 200 * (x - 15.5);
            const double a = 1 - std::pow(1 - 0.05 * v / 200, 32);
            worst = std::max(worst, std::fabs(r.pre_integrated[4 * px + 3] - a));
            if (x < 15.5 || x > 16.5) {
                EXPECT_EQ(std::memcmp(&r.pre_integrated[4 * px], &r.per_sample[4 * px],
                                      4 * sizeof(float)),
                          0)
                    << "whole values: the table's diagonal, pixel " << c << ", " << w;
            }
        }
    }
    std::printf("step edge-on: max |A - closed form| %.2e\n", worst);
    EXPECT_LT(worst, 1e-4);
}

// A ramp along z over 512 voxels (half a value a voxel), the rays along z through every slice,
// the low values first. Pre-integrated, the ray is half a voxel at its first sample's value,
// 511 segments of one voxel between the slice centres, the value linear along each, and half a
// voxel at its last sample's value: the volume's extent, with the value constant beyond the
// first and last slice centres (as the reference clamps it). The closed form of that, the
// emission-absorption integral in double with 64 steps a voxel (T = exp(-integral tau), C =
// integral c tau T), is what it must give. The
// table's own quadrature (errors of order (1/8)^2 tau'' a unit of value) and float32 leaves
// (2^-24 each, 512 of them, through the tree) remain: bound 1e-4 on every channel. `peak` sets
// the opacity at 255: nearly clear (0.004 a voxel: the ray's total opacity about 0.4) or nearly
// opaque (0.999: opaque well before the back).
void deep_ramp(float peak, const char* what)
{
    scene s;
    s.desc = rv_volume_desc{4, 4, 512, RV_VOXEL_U8};
    s.voxels = volume_of(4, 4, 512, 1, [](uint32_t, uint32_t, uint32_t z) {
        return std::round(255.0 * z / 511) / 255.0;
    });
    s.lut.resize(256);
    for (int i = 0; i < 256; ++i)
        s.lut[i] = rv_lut_entry{i / 255.0f, 1 - i / 255.0f, 0.5f, peak * i / 255.0f, 1};
    s.mode.model = RV_CONTINUOUS;
    const double dir[3] = {0, 0, -1}; // from -z: the low values first
    const float up[3] = {0, 1, 0};
    parallel_view(s, dir, up, 4, 4);
    const renders r = render_all(s, 1.0 / 8);
    // The closed form along z from 0 to 512.
    double transparency = 1, colour[3] = {0, 0, 0};
    const int per_voxel = 64;
    for (int i = 0; i < 512 * per_voxel; ++i) {
        const double z = (i + 0.5) / per_voxel;
        // Between voxels floor(k) and floor(k) + 1; clamped to the first and last centre.
        const double k = std::clamp(z - 0.5, 0.0, 511.0 - 1e-12);
        const int k0 = static_cast<int>(k);
        auto value = [&](int q) { return std::round(255.0 * q / 511); };
        const double v = value(k0) + (k - k0) * (value(k0 + 1) - value(k0));
        const int lo = std::min(254, static_cast<int>(v));
        const double f = v - lo;
        auto mix = [&](float rv_lut_entry::*m) {
            return s.lut[lo].*m + f * (s.lut[lo + 1].*m - s.lut[lo].*m);
        };
        const double through = std::pow(1 - mix(&rv_lut_entry::opacity), 1.0 / per_voxel);
        const double added = transparency * (1 - through);
        colour[0] += added * mix(&rv_lut_entry::r);
        colour[1] += added * mix(&rv_lut_entry::g);
        colour[2] += added * mix(&rv_lut_entry::b);
        transparency *= through;
    }
    const double want[4] = {colour[0], colour[1], colour[2], 1 - transparency};
    double worst_pre = 0, worst_per = 0;
    const size_t px = 1 + 4 * 1; // a pixel off the volume's faces
    for (int ch = 0; ch < 4; ++ch) {
        worst_pre = std::max(worst_pre, std::fabs(r.pre_integrated[4 * px + ch] - want[ch]));
        worst_per = std::max(worst_per, std::fabs(r.per_sample[4 * px + ch] - want[ch]));
    }
    std::printf("%s, 512 deep: max error against the closed form per sample %.2e, "
                "pre-integrated %.2e (A = %.4f)\n",
                what, worst_per, worst_pre, want[3]);
    EXPECT_LT(worst_pre, 1e-4) << what;
}

TEST(PreIntegrated, NearlyClearVolume512Deep)
{
    deep_ramp(0.004f, "nearly clear");
}

TEST(PreIntegrated, NearlyOpaqueVolume512Deep)
{
    deep_ramp(0.999f, "nearly opaque");
}

// 16-bit values have no pair table: the driver refuses the frame (the SCU makes the same check:
// RV_SCU_ERR_LUT_MISMATCH), the plain renderer throws.
TEST(PreIntegrated, SixteenBitVolumesAreRefused)
{
    scene s;
    s.desc = rv_volume_desc{8, 8, 8, RV_VOXEL_U16};
    s.voxels.assign(8 * 8 * 8 * 2, 0);
    s.lut.assign(RV_LUT_ENTRIES_16BIT, rv_lut_entry{1, 1, 1, 0.5f, 1});
    s.mode.lut_index = RV_INDEX_PREINTEGRATED;
    const double dir[3] = {0, 0, 1};
    const float up[3] = {0, 1, 0};
    parallel_view(s, dir, up, 8, 8);
    vp_device d;
    load_scene(d.dev(), s);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_LUT_MISMATCH);
    EXPECT_THROW(render_plain(s), std::invalid_argument);
}

} // namespace
