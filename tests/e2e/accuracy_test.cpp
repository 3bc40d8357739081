// SPDX-License-Identifier: MIT
// The machine against the reference: the opacity correction, the datapath's precision.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/reference_renderer.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

rv::reference::frame reference_of(const scene& s, double step = 0.125)
{
    const rv::reference::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
    rv_mode mode = s.mode;
    mode.opacity_correction = 0;
    mode.precision = RV_PRECISION_FLOAT;
    return rv::reference::render(v, s.lut, rv::reference::settings_from(s.view, mode, step));
}

// A homogeneous block seen obliquely: the reference gives 1 - (1 - a)^length. The machine's
// L samples stand for 1/|d_major| voxels each; uncorrected they give 1 - (1 - a)^L, corrected
// 1 - (1 - a)^(L/|d_major|), and L/|d_major| is within one step s of the length, so corrected
// |A - A_ref| <= (1 - a)^(length - s) (1 - (1 - a)^s) per pixel.
TEST(Accuracy, OpacityCorrectionBringsObliqueViewsToTheReference)
{
    scene s;
    s.desc = rv_volume_desc{40, 40, 40, RV_VOXEL_U8};
    s.voxels.assign(40 * 40 * 40, 200);
    s.lut.assign(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 190; i <= 210; ++i) s.lut[i] = rv_lut_entry{1, 1, 1, 0.05f, 1};
    s.view.projection = RV_PARALLEL;
    // Direction (-cos 35 cos 25, -sin 35 cos 25, -sin 25): |d_major| = 0.742, step 1.35.
    const double y = 35 * M_PI / 180, p = 25 * M_PI / 180;
    const double d[3] = {std::cos(y) * std::cos(p), std::sin(y) * std::cos(p), std::sin(p)};
    for (int i = 0; i < 3; ++i) {
        s.view.center[i] = 20;
        s.view.eye[i] = static_cast<float>(20 + 100 * d[i]);
    }
    s.view.up[2] = 1;
    s.view.view_height = 30;
    s.view.width = s.view.height = 32;
    s.mode.model = RV_DISCRETE;
    const rv::reference::frame ref = reference_of(s);
    double err_plain = 0, err_corrected = 0;
    for (int correct : {0, 1}) {
        s.mode.opacity_correction = correct;
        vp_device dev;
        const std::vector<float> f = render_vp(dev, s);
        double sum = 0;
        for (uint32_t w = 0; w < 32; ++w) {
            for (uint32_t c = 0; c < 32; ++c) {
                const size_t px = c + 32 * w;
                const double diff = std::fabs(f[4 * px + 3] - ref.rgba[4 * px + 3]);
                sum += diff * diff;
                if (!correct) continue;
                const rv::eq::camera cam = rv::plain::settings_from(s.view, s.mode).camera;
                const rv::eq::ray_geometry ray = rv::eq::camera_ray(cam, c, w);
                double t_in, t_out;
                const uint32_t dims[3] = {40, 40, 40};
                if (!rv::eq::box_interval(ray, dims, t_in, t_out)) continue;
                const double step =
                    1 / std::fabs(ray.direction[rv::eq::principal_axis(ray.direction)]);
                const double bound = std::pow(0.95, std::max(0.0, t_out - t_in - step)) *
                                         (1 - std::pow(0.95, step)) +
                                     1e-6;
                EXPECT_LE(diff, bound) << "pixel " << c << "," << w;
            }
        }
        (correct ? err_corrected : err_plain) = std::sqrt(sum / 1024);
    }
    // Uncorrected, every sample stands for 1.35 voxels but counts as 1: far more transparent.
    EXPECT_GT(err_plain, 4 * err_corrected) << err_plain << " vs " << err_corrected;
    std::printf("alpha RMSE against the reference: uncorrected %.4f, corrected %.4f\n", err_plain,
                err_corrected);
}

// Fixed-point trees on 512-sample rays: nearly clear (1 - 1/255) and opaque first samples.
// Each leaf is rounded by <= 1/2 step (u = 1 / (2 (2^bits - 1))), each node's product by
// <= 1/2 step, and each of the n - 1 transparency products compounds, so |A - A_exact| <= n u
// and |P - P_exact| <= 2 n u. Saturation keeps both within [0, 1].
TEST(Accuracy, FixedPointTreesStayWithinTheirBoundsOnLongRays)
{
    const int n = 512;
    rv::eq::slice_range s{};
    s.count = n;
    s.first = 0;
    s.step = 1;
    for (unsigned bits : {8u, 12u, 16u}) {
        const double u = 0.5 / ((1u << bits) - 1);
        for (int kind = 0; kind < 3; ++kind) {
            std::vector<rv::eq::ka> leaves(n);
            for (int j = 0; j < n; ++j) {
                const float alpha =
                    kind == 0 ? 1 - 1 / 255.0f : (kind == 1 ? (j == 0 ? 0.0f : 0.5f) : 0.97f);
                const float c = 0.25f + 0.5f * ((j * 37) % 100) / 100.0f;
                leaves[j] = rv::eq::ka{c * (1 - alpha), c * (1 - alpha), 1.0f * (1 - alpha), alpha};
            }
            double exact_p = 0, exact_b = 0, exact_a = 1;
            for (const auto& k : leaves) {
                exact_p += exact_a * k.r;
                exact_b += exact_a * k.b;
                exact_a *= k.alpha;
            }
            std::vector<rv::eq::ka_fixed> scratch;
            const rv::eq::ka out = rv::eq::tree_composite_fixed(leaves.data(), s, n, bits, scratch);
            EXPECT_LE(std::fabs(out.alpha - exact_a), n * u) << bits << " bits, kind " << kind;
            EXPECT_LE(std::fabs(out.r - exact_p), 2 * n * u) << bits << " bits, kind " << kind;
            EXPECT_LE(std::fabs(out.b - exact_b), 2 * n * u) << bits << " bits, kind " << kind;
            EXPECT_LE(out.b, 1.0f);
            EXPECT_GE(out.alpha, 0.0f);
            if (kind == 1) {
                EXPECT_EQ(out.alpha, 0.0f) << "an opaque first sample stays opaque";
            }
        }
    }
}

TEST(Accuracy, FixedPointSaturatesInsteadOfWrapping)
{
    // 512 opaque-ish white leaves whose rounded products would sum past 1.
    const int n = 512;
    rv::eq::slice_range s{};
    s.count = n;
    s.step = 1;
    std::vector<rv::eq::ka> leaves(n, rv::eq::ka{1.0f, 1.0f, 1.0f, 0.0f});
    std::vector<rv::eq::ka_fixed> scratch;
    for (unsigned bits : {8u, 12u, 16u}) {
        const rv::eq::ka out = rv::eq::tree_composite_fixed(leaves.data(), s, n, bits, scratch);
        EXPECT_EQ(out.r, 1.0f) << bits;
        EXPECT_EQ(out.alpha, 0.0f) << bits;
        // K = 1, alpha = 1 is not physical (colour > opacity) but must saturate, not wrap.
        std::vector<rv::eq::ka> bright(n, rv::eq::ka{1.0f, 1.0f, 1.0f, 1.0f});
        const rv::eq::ka sat = rv::eq::tree_composite_fixed(bright.data(), s, n, bits, scratch);
        EXPECT_EQ(sat.r, 1.0f) << bits;
        EXPECT_EQ(sat.alpha, 1.0f) << bits;
    }
    // Values outside [0, 1] are clamped on the way in.
    EXPECT_EQ(rv::eq::to_fixed(-0.5f, 255), 0u);
    EXPECT_EQ(rv::eq::to_fixed(7.0f, 255), 255u);
}

} // namespace
