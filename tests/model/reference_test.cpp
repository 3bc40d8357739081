// SPDX-License-Identifier: MIT
// The reference renderer against closed forms: a homogeneous block at any angle, a linear ramp.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/reference_renderer.h"

namespace {

using rv::reference::frame;
using rv::reference::settings;

struct volume {
    uint32_t dims[3];
    std::vector<uint8_t> voxels;
    rv::reference::volume_view view() const
    {
        return {{dims[0], dims[1], dims[2]}, 1, voxels.data()};
    }
};

// The ray's length inside [0, n]^3 from t >= 0, by the slab method (written out here, not the
// renderer's own).
double inside_length(const rv::eq::ray_geometry& r, const uint32_t dims[3])
{
    double lo = 0, hi = 1e300;
    for (int a = 0; a < 3; ++a) {
        const double o = r.origin[a], d = r.direction[a];
        if (d == 0) {
            if (o < 0 || o > dims[a]) return 0;
            continue;
        }
        const double t0 = (0 - o) / d, t1 = (dims[a] - o) / d;
        lo = std::max(lo, std::min(t0, t1));
        hi = std::min(hi, std::max(t0, t1));
    }
    return hi > lo ? hi - lo : 0;
}

TEST(Reference, HomogeneousBlockAtAnyAngleGivesOneMinusTransparencyToTheLength)
{
    volume v{{40, 30, 20}, std::vector<uint8_t>(40 * 30 * 20, 200)};
    std::vector<rv_lut_entry> lut(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 190; i <= 210; ++i) lut[i] = rv_lut_entry{1.0f, 0.5f, 0.25f, 0.1f, 1.0f};
    for (bool continuous : {false, true}) {
        for (double yaw : {0.0, 17.0, 45.0, 61.0}) {
            settings s;
            s.continuous = continuous;
            const double t = yaw * 3.14159265358979323846 / 180;
            s.camera =
                rv::eq::camera{true,         {20 + 90 * std::cos(t), 15 - 90 * std::sin(t), 35},
                               {20, 15, 10}, {0, 0, 1},
                               30,           1,
                               24,           20};
            const frame f = rv::reference::render(v.view(), lut, s);
            size_t hit = 0;
            for (uint32_t w = 0; w < 20; ++w) {
                for (uint32_t c = 0; c < 24; ++c) {
                    const double len = inside_length(rv::eq::camera_ray(s.camera, c, w), v.dims);
                    const double coverage = 1 - std::pow(0.9, len);
                    const float* p = f.rgba.data() + 4 * (c + 24 * w);
                    // Exact for a constant value at any step (the segments' opacities multiply to
                    // (1 - a)^length); the bound is the float storage of the pixel.
                    EXPECT_NEAR(p[3], coverage, 1e-6) << c << "," << w << " yaw " << yaw;
                    EXPECT_NEAR(p[0], coverage, 1e-6);
                    EXPECT_NEAR(p[1], 0.5 * coverage, 1e-6);
                    hit += len > 0;
                }
            }
            EXPECT_GT(hit, 100u);
        }
    }
}

// A ramp along x, seen along +x: C = integral of c(x) sigma e^(-sigma x) dx with
// sigma = -ln(1 - a), for c linear in pieces (the rim outside the outer voxel centres is
// constant in the continuous model).
double ramp_closed_form(double sigma, double n, double c0, double slope)
{
    // Antiderivative of (alpha + beta x) sigma e^(-sigma x): -(alpha + beta x + beta / sigma) e^(-sigma x).
    auto piece = [sigma](double alpha, double beta, double x0, double x1) {
        auto F = [&](double x) {
            return -(alpha + beta * x + beta / sigma) * std::exp(-sigma * x);
        };
        return F(x1) - F(x0);
    };
    const double c_lo = c0, c_hi = c0 + slope * (n - 1);
    return piece(c_lo, 0, 0, 0.5) + piece(c0 - 0.5 * slope, slope, 0.5, n - 0.5) +
           piece(c_hi, 0, n - 0.5, n);
}

TEST(Reference, LinearRampConvergesToTheIntegral)
{
    const uint32_t n = 100;
    volume v{{n, 4, 4}, std::vector<uint8_t>(n * 16)};
    for (uint32_t i = 0; i < n * 16; ++i) v.voxels[i] = static_cast<uint8_t>(2 * (i % n) + 10);
    std::vector<rv_lut_entry> lut(256);
    for (int i = 0; i < 256; ++i) {
        const float c = i / 255.0f;
        lut[i] = rv_lut_entry{c, c, c, 0.05f, 1.0f};
    }
    const double sigma = -std::log(1 - static_cast<double>(0.05f));
    const double exact = ramp_closed_form(sigma, n, 10 / 255.0, 2 / 255.0);
    double previous_error = 1;
    for (double step : {0.5, 0.125, 1.0 / 32}) {
        settings s;
        s.continuous = true;
        s.step = step;
        s.camera = rv::eq::camera{false, {-5, 2, 2}, {50, 2, 2}, {0, 0, 1}, 30, 1, 1, 1};
        const frame f = rv::reference::render(v.view(), lut, s);
        const double error = std::fabs(f.rgba[0] - exact);
        // Midpoint rule on each segment: error <= length h^2 sigma |c'| / 12 (second order in h):
        // 100 x h^2 x 0.0513 x (2/255) / 12 = 3.4e-3 h^2, plus the float pixel (6e-8).
        EXPECT_LE(error, 3.4e-3 * step * step + 1e-7) << "step " << step;
        EXPECT_LT(error, previous_error) << "converges";
        previous_error = error;
        EXPECT_NEAR(f.rgba[3], 1 - std::pow(1 - 0.05f, 100.0), 1e-6);
    }
}

TEST(Reference, AnOpaqueFirstSampleIsThePixel)
{
    volume v{{8, 8, 8}, std::vector<uint8_t>(512, 7)};
    std::vector<rv_lut_entry> lut(256, rv_lut_entry{0, 0, 0, 0, 1});
    lut[7] = rv_lut_entry{0.3f, 0.6f, 0.9f, 1.0f, 1.0f};
    settings s;
    s.continuous = false;
    s.background[2] = 1.0;
    s.camera = rv::eq::camera{false, {4, 4, -3}, {4, 4, 4}, {0, 1, 0}, 30, 8, 8, 8};
    const frame f = rv::reference::render(v.view(), lut, s);
    for (size_t p = 0; p < 64; ++p) {
        EXPECT_FLOAT_EQ(f.rgba[4 * p + 0], 0.3f);
        EXPECT_FLOAT_EQ(f.rgba[4 * p + 2], 0.9f) << "no background behind an opaque sample";
        EXPECT_EQ(f.rgba[4 * p + 3], 1.0f);
    }
}

TEST(Reference, RefusesWhatItHasNoReferenceFor)
{
    rv_view view{};
    view.width = view.height = 4;
    rv_mode mode{};
    mode.depth_gradient_shading = 1;
    EXPECT_THROW(rv::reference::settings_from(view, mode, 0.125), std::invalid_argument);
    mode.depth_gradient_shading = 0;
    mode.lut_index = RV_INDEX_DIFFERENCE;
    EXPECT_THROW(rv::reference::settings_from(view, mode, 0.125), std::invalid_argument);
    mode.lut_index = RV_INDEX_VALUE;
    EXPECT_THROW(rv::reference::settings_from(view, mode, 0.0), std::invalid_argument);
    EXPECT_NO_THROW(rv::reference::settings_from(view, mode, 0.125));
}

} // namespace
