// SPDX-License-Identifier: MIT
// Images with known answers: closed forms, symmetries and invariances of the sampling.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

// A block of constant value 200 with LUT entries 190..210 = colour c, opacity 0.1 (so that an
// interpolated value a rounding away from 200 reads the same entry).
scene block_scene(uint32_t nx, uint32_t ny, uint32_t nz, rv_model model)
{
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(nx) * ny * nz, 200);
    s.lut.assign(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 190; i <= 210; ++i) s.lut[i] = rv_lut_entry{1.0f, 0.5f, 0.25f, 0.1f, 1.0f};
    s.mode.model = model;
    return s;
}

// Parallel view along +/- axis `a`, one pixel per voxel of the face: every pixel centre lies
// strictly inside the face, so every ray crosses all n_a slices.
void axis_view(scene& s, unsigned a, int sign)
{
    const uint32_t d[3] = {s.desc.nx, s.desc.ny, s.desc.nz};
    const unsigned u = (a + 1) % 3, v = (a + 2) % 3; // right = u, up = v
    rv_view& view = s.view;
    view = rv_view{};
    view.projection = RV_PARALLEL;
    for (unsigned i = 0; i < 3; ++i) view.center[i] = view.eye[i] = d[i] / 2.0f;
    view.eye[a] = sign > 0 ? -7.0f : d[a] + 7.0f;
    view.up[v] = 1.0f;
    // right = f x up; with f = sign e_a and up = e_v, right = sign e_u, so the image is mirrored
    // for sign < 0; pixel counts are what matter here.
    view.width = d[u];
    view.height = d[v];
    view.view_height = static_cast<float>(d[v]);
    view.background[0] = 0.25f;
}

TEST(Analytic, HomogeneousBlockGivesTheClosedFormAlongEveryAxis)
{
    // 100 x 60 x 37: non-cubic, no side a power of two (trees of 128, 64 and 64 leaves).
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (unsigned a = 0; a < 3; ++a) {
            for (int sign : {+1, -1}) {
                scene s = block_scene(100, 60, 37, model);
                axis_view(s, a, sign);
                vp_device d;
                rv_frame_info info{};
                const std::vector<float> f = render_vp(d, s, &info);
                const uint32_t dims[3] = {100, 60, 37};
                const int L = static_cast<int>(dims[a]);
                const double coverage = 1.0 - std::pow(0.9, L);
                // Float compositing: each of the log2(128) = 7 tree levels rounds twice, so the
                // relative error is below 14 x 2^-24 = 8.3e-7; 1e-6 absolute covers it.
                const double bound = 1e-6;
                const size_t pixels = f.size() / 4;
                size_t wrong = 0;
                for (size_t p = 0; p < pixels; ++p) {
                    wrong +=
                        std::fabs(f[4 * p + 0] - (1.0 * coverage + 0.25 * (1 - coverage))) > bound;
                    wrong += std::fabs(f[4 * p + 1] - 0.5 * coverage) > bound;
                    wrong += std::fabs(f[4 * p + 2] - 0.25 * coverage) > bound;
                    wrong += std::fabs(f[4 * p + 3] - coverage) > bound;
                }
                EXPECT_EQ(wrong, 0u) << "axis " << a << " sign " << sign << " model " << model
                                     << ": pixel 0 = " << f[0] << " " << f[3];
                EXPECT_EQ(info.samples, static_cast<uint64_t>(pixels) * L);
            }
        }
    }
}

TEST(Analytic, EmptyVolumeGivesTheBackgroundExactly)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (rv_projection proj : {RV_PARALLEL, RV_PERSPECTIVE}) {
            scene s;
            s.desc = rv_volume_desc{30, 20, 10, RV_VOXEL_U8};
            s.voxels.assign(30 * 20 * 10, 0);
            s.lut = ramp_lut(256, 0.5f);
            s.lut[0].opacity = 0.0f; // value 0 is clear; its colour must not leak
            s.lut[0].r = 1.0f;
            s.view.projection = proj;
            s.view.eye[0] = 15;
            s.view.eye[1] = -30;
            s.view.eye[2] = 12;
            s.view.center[0] = 15;
            s.view.center[1] = 10;
            s.view.center[2] = 5;
            s.view.up[2] = 1;
            s.view.fov_deg = 60;
            s.view.view_height = 40;
            s.view.width = 31;
            s.view.height = 23;
            s.view.background[0] = 0.3f;
            s.view.background[1] = 0.6f;
            s.view.background[2] = 0.9f;
            s.mode.model = model;
            s.mode.depth_gradient_shading = 1;
            s.mode.shading_ambient = 0.2f;
            s.mode.shading_diffuse = 0.5f;
            vp_device d;
            const std::vector<float> f = render_vp(d, s);
            for (size_t p = 0; p < f.size() / 4; ++p) {
                ASSERT_EQ(f[4 * p + 0], 0.3f) << p;
                ASSERT_EQ(f[4 * p + 1], 0.6f) << p;
                ASSERT_EQ(f[4 * p + 2], 0.9f) << p;
                ASSERT_EQ(f[4 * p + 3], 0.0f) << p;
            }
        }
    }
}

// Rotating a point by +90 degrees about axis a (b, c the next axes in cyclic order) inside the
// volume: p'_b = n_c - p_c, p'_c = p_b. Voxel (j_b, j_c) moves to (n_c - 1 - j_c, j_b).
scene rotated(const scene& s, unsigned a)
{
    const unsigned b = (a + 1) % 3, c = (a + 2) % 3;
    const uint32_t n[3] = {s.desc.nx, s.desc.ny, s.desc.nz};
    uint32_t m[3];
    m[a] = n[a];
    m[b] = n[c];
    m[c] = n[b];
    scene r = s;
    r.desc.nx = m[0];
    r.desc.ny = m[1];
    r.desc.nz = m[2];
    for (uint32_t z = 0; z < n[2]; ++z)
        for (uint32_t y = 0; y < n[1]; ++y)
            for (uint32_t x = 0; x < n[0]; ++x) {
                const uint32_t j[3] = {x, y, z};
                uint32_t k[3];
                k[a] = j[a];
                k[b] = n[c] - 1 - j[c];
                k[c] = j[b];
                r.voxels[k[0] + m[0] * (k[1] + static_cast<size_t>(m[1]) * k[2])] =
                    s.voxels[x + n[0] * (y + static_cast<size_t>(n[1]) * z)];
            }
    auto point = [&](const float p[3], float q[3]) {
        q[a] = p[a];
        q[b] = static_cast<float>(n[c]) - p[c];
        q[c] = p[b];
    };
    point(s.view.eye, r.view.eye);
    point(s.view.center, r.view.center);
    r.view.up[a] = s.view.up[a];
    r.view.up[b] = -s.view.up[c];
    r.view.up[c] = s.view.up[b];
    return r;
}

TEST(Analytic, RotatingVolumeAndCameraTogetherBy90DegreesGivesTheSameImage)
{
    for (unsigned a = 0; a < 3; ++a) {
        for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
            for (rv_projection proj : {RV_PARALLEL, RV_PERSPECTIVE}) {
                scene s;
                s.desc = rv_volume_desc{20, 28, 16, RV_VOXEL_U8};
                s.voxels = smooth_volume(20, 28, 16, 1);
                s.lut = ramp_lut(256, 0.4f);
                s.view.projection = proj;
                // Coordinates that are exact in float, a view with no principal-axis ties.
                s.view.eye[0] = 47.25f;
                s.view.eye[1] = -33.5f;
                s.view.eye[2] = 29.75f;
                s.view.center[0] = 10.5f;
                s.view.center[1] = 14.25f;
                s.view.center[2] = 7.5f;
                s.view.up[2] = 1.0f;
                s.view.up[0] = 0.125f;
                s.view.fov_deg = 45;
                s.view.view_height = 36;
                s.view.width = 40;
                s.view.height = 34;
                s.mode.model = model;
                const scene r = rotated(s, a);
                vp_device d1;
                const std::vector<float> f1 = render_vp(d1, s);
                vp_device d2;
                const std::vector<float> f2 = render_vp(d2, r);
                // The rotated frame computes the same sample points by other float operations
                // (n - p instead of p), so the float bilinear weights differ by a few ulp and a
                // continuous sample value (<= 255) by <= 1e-4; the ramp LUT moves <= 1/255 per
                // value unit, so a leaf moves <= 4e-7, and the composited pixel (weights summing
                // to <= 1) by that plus the tree's own rounding (< 1e-6). Discrete samples read
                // the same voxels (the view puts no sample exactly on a cell face): exact.
                const double bound = model == RV_DISCRETE ? 0.0 : 2e-6;
                double worst = 0;
                for (size_t i = 0; i < f1.size(); ++i)
                    worst = std::max(worst, double(std::fabs(f1[i] - f2[i])));
                EXPECT_LE(worst, bound) << "axis " << a << " model " << model << " proj " << proj;
                double lit = 0;
                for (size_t p = 0; p < f1.size() / 4; ++p) lit += f1[4 * p + 3];
                EXPECT_GT(lit, 0.1 * f1.size() / 4) << "the volume is in view";
            }
        }
    }
}

// The eye inside a homogeneous block: only the slices in front of it are sampled (t >= 0).
TEST(Analytic, EyeInsideTheVolumeSamplesOnlyWhatIsInFront)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (int sign : {+1, -1}) {
            scene s = block_scene(16, 16, 16, model);
            s.view.projection = RV_PERSPECTIVE;
            s.view.eye[0] = 8.25f;
            s.view.eye[1] = 7.75f;
            s.view.eye[2] = 5.2f;
            s.view.center[0] = 8.25f;
            s.view.center[1] = 7.75f;
            s.view.center[2] = 5.2f + sign;
            s.view.up[1] = 1;
            s.view.fov_deg = 30;
            s.view.width = s.view.height = 9; // the centre pixel's ray is the view direction
            vp_device d;
            const std::vector<float> f = render_vp(d, s);
            // +z: slices k + 0.5 >= 5.2, k = 5..15; -z: k + 0.5 <= 5.2, k = 0..4.
            const int L = sign > 0 ? 11 : 5;
            const size_t centre = 4 + 9 * 4;
            EXPECT_NEAR(f[4 * centre + 3], 1 - std::pow(0.9, L), 1e-6) << "sign " << sign;
            EXPECT_NEAR(f[4 * centre + 0], 1 - std::pow(0.9, L), 1e-6) << "sign " << sign;
        }
    }
}

// A volume symmetric under x <-> y, seen from the diagonal plane x = y: the view direction is at
// exactly 45 degrees between x and y, so the principal axis switches from x to y at the centre
// column (whose rays tie and take x). Mirror-image columns sample mirror-image points along
// different axes; the image must be mirror-symmetric and show no step at the switch.
TEST(Analytic, FortyFiveDegreeViewShowsNoSeam)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        const uint32_t n = 33;
        scene s;
        s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
        s.voxels.resize(n * n * n);
        for (uint32_t z = 0; z < n; ++z)
            for (uint32_t y = 0; y < n; ++y)
                for (uint32_t x = 0; x < n; ++x) {
                    // A smooth blob, clear near the faces: the cube's edges (which project onto
                    // the centre column too) change nothing, only the axis switch could.
                    const double r2 = (x + 0.5 - n / 2.0) * (x + 0.5 - n / 2.0) +
                                      (y + 0.5 - n / 2.0) * (y + 0.5 - n / 2.0) +
                                      (z + 0.5 - n / 2.0) * (z + 0.5 - n / 2.0);
                    const double f = std::exp(-r2 / (2 * 6.0 * 6.0));
                    s.voxels[x + n * (y + n * z)] = static_cast<uint8_t>(std::lround(255 * f));
                }
        s.lut = ramp_lut(256, 0.15f);
        s.view.projection = RV_PERSPECTIVE;
        const float c = n / 2.0f;
        s.view.eye[0] = c + 50;
        s.view.eye[1] = c + 50;
        s.view.eye[2] = c + 12;
        s.view.center[0] = s.view.center[1] = s.view.center[2] = c;
        s.view.up[2] = 1;
        s.view.fov_deg = 24;
        s.view.width = 61; // odd: the centre column is the tie
        s.view.height = 41;
        s.mode.model = model;
        vp_device d;
        const std::vector<float> f = render_vp(d, s);
        const uint32_t w = s.view.width, h = s.view.height, mid = w / 2;
        auto at = [&](uint32_t col, uint32_t row, int ch) { return f[4 * (col + w * row) + ch]; };
        double asym = 0, seam = 0, elsewhere = 0;
        for (uint32_t row = 0; row < h; ++row) {
            for (uint32_t col = 0; col < w; ++col)
                for (int ch = 0; ch < 4; ++ch)
                    asym = std::max(asym,
                                    double(std::fabs(at(col, row, ch) - at(w - 1 - col, row, ch))));
            for (uint32_t col = 1; col + 1 < w; ++col) {
                if (at(col - 1, row, 3) < 0.2f || at(col + 1, row, 3) < 0.2f) continue;
                // The step between neighbouring columns, beyond what the local slope predicts.
                double step = 0;
                for (int ch = 0; ch < 4; ++ch)
                    step = std::max(step,
                                    double(std::fabs(at(col + 1, row, ch) - 2 * at(col, row, ch) +
                                                     at(col - 1, row, ch))));
                (col == mid ? seam : elsewhere) = std::max(col == mid ? seam : elsewhere, step);
            }
        }
        // Mirror columns run the same float operations on swapped components: exact.
        EXPECT_EQ(asym, 0.0) << "model " << model;
        // A seam would be a step (a spike of the second difference) at the switch; it must not
        // stand out from the image's own column-to-column roughness.
        EXPECT_GT(elsewhere, 0.0);
        EXPECT_LE(seam, elsewhere) << "model " << model;
    }
}

} // namespace
