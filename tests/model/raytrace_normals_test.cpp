// SPDX-License-Identifier: MIT
// Volume ray tracing's normals (s.5.2) on voxelised balls, through the plain renderer (the units'
// kernels without SystemC; its frame::surfaces keeps each pixel's primary hit): within the
// quantisation bound along an axis, the figures docs/design.md quotes for oblique views. No
// platform. (The functions on hand-made inputs: raytrace_equations_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "common/raytrace.h"
#include "kernels/vmu_traced_read.h"
#include "plain/plain_renderer.h"
#include "support/raytrace_scenes.h"

namespace {

using namespace rv::test;

double angle_deg(const rv::eq::vec3& a, const rv::eq::vec3& b)
{
    const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

// The n^3 scene ray traced by the plain renderer (Fresnel, delta 100), keeping each pixel's
// primary surface.
rv::plain::frame primary_surfaces(scene& s, uint32_t n, const rv_raytrace& rt = fresnel(100))
{
    s.mode.raytrace = 1;
    auto settings = rv::plain::settings_from(s.view, s.mode);
    rv::plain::set_raytrace(settings, rt);
    settings.record_surfaces = true;
    const rv::plain::volume_view vol{{n, n, n}, 1, s.voxels.data()};
    return rv::plain::render(vol, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
}

// The oblique views' scene: a ball of radius 40 in 128^3 (binary or partial-volume), glass of
// index 1.5 above value 100, seen in parallel from `k_oblique_eye`.
constexpr float k_oblique_eye[3] = {64 + 200, 64 - 150, 64 + 90};

scene oblique_ball(bool partial_volume)
{
    const uint32_t n = 128;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = ball(n, 64, 64, 64, 40, 200, partial_volume);
    s.lut = glass_lut(100, 1.5f);
    s.view = parallel_view(n, k_oblique_eye, 128, 100);
    return s;
}

// s.5.2 normals on a ball of radius 40 seen along the z axis, rays through the voxel centres.
// Each hit lies within half a slice of where the ray crosses the voxelised surface; the normal
// is (E - W) x (N - S), the sum of the paper's four products, so each slope is a central
// difference over 2 voxels, off by at most (0.5 + 0.5) / 2 = 0.5 plus the sphere's truncation
// error f''' h^2 / 6 (< 0.01 within 60 degrees of facing, R = 40). A slope error vector of length
// at most e = 0.51 sqrt 2 turns the normal by at most 2 atan(e / 2) = 39.7 degrees.
TEST(RaytraceNormals, BallAlongAnAxisWithinTheQuantisationBound)
{
    const uint32_t n = 128;
    const double c = 64, radius = 40;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = ball(n, c, c, c, radius, 200, false);
    s.lut = glass_lut(100, 1.5f);
    const float eye[3] = {64, 64, 64 + 200};
    s.view = parallel_view(n, eye, n, static_cast<float>(n));
    s.view.up[2] = 0;
    s.view.up[1] = 1;
    const rv::plain::frame f = primary_surfaces(s, n);
    const double bound = 2 * std::atan(0.51 * std::sqrt(2.0) / 2) * 180 / 3.14159265358979323846;
    double worst = 0, sum = 0;
    unsigned count = 0;
    for (const auto& p : f.surfaces) {
        if (!p.hit) continue;
        const rv::eq::vec3 analytic = p.surface.point - rv::eq::vec3{c, c, c};
        if (angle_deg(analytic, {0, 0, 1}) > 60) continue;
        const double e = angle_deg(p.surface.normal, analytic);
        worst = std::max(worst, e);
        sum += e;
        ++count;
    }
    std::printf(
        "ball along z: %u hits within 60 deg of facing, mean %.2f, worst %.2f deg (bound %.2f)\n",
        count, sum / count, worst, bound);
    EXPECT_GT(count, 3000u);
    EXPECT_LE(worst, bound);
    // Facing the ray at the centre pixel, the neighbours' hits are level: exact.
    const auto& centre = f.surfaces[n / 2 + n * (n / 2)];
    ASSERT_TRUE(centre.hit);
    EXPECT_LT(angle_deg(centre.surface.normal, {0, 0, 1}), 1e-9);
}

// Oblique views: the figures docs/design.md quotes (median and 90th percentile of the error), for
// a binary ball and a partial-volume one. Every normal is a finite unit vector facing the ray.
TEST(RaytraceNormals, ObliqueViewFiguresAndUnitNormals)
{
    const uint32_t n = 128;
    const double c = 64;
    for (bool partial_volume : {false, true}) {
        scene s = oblique_ball(partial_volume);
        const float* eye = k_oblique_eye;
        const rv::plain::frame f = primary_surfaces(s, n);
        const rv::eq::vec3 d =
            rv::eq::normalize(rv::eq::vec3{c, c, c} - rv::eq::vec3{eye[0], eye[1], eye[2]});
        std::vector<double> errs;
        unsigned fallback = 0;
        for (const auto& p : f.surfaces) {
            if (!p.hit) continue;
            const rv::eq::vec3& nn = p.surface.normal;
            ASSERT_TRUE(std::isfinite(nn.x) && std::isfinite(nn.y) && std::isfinite(nn.z));
            EXPECT_NEAR(glm::length(nn), 1.0, 1e-12);
            EXPECT_LE(glm::dot(nn, d), 0.0) << "faces the incoming ray";
            fallback += p.surface.source != rv::rt::normal_source::parallel_rays;
            const rv::eq::vec3 analytic = p.surface.point - rv::eq::vec3{c, c, c};
            if (angle_deg(analytic, d * -1.0) <= 60) errs.push_back(angle_deg(nn, analytic));
        }
        std::sort(errs.begin(), errs.end());
        ASSERT_GT(errs.size(), 3000u);
        std::printf("%s ball, oblique view: %zu hits, median %.1f, 90th percentile %.1f deg; %u "
                    "normals from the fallbacks\n",
                    partial_volume ? "partial-volume" : "binary", errs.size(),
                    errs[errs.size() / 2], errs[errs.size() * 9 / 10], fallback);
        // The silhouette's rays have neighbours that miss: the fallbacks are exercised.
        EXPECT_GT(fallback, 0u);
    }
}

// The gradient what-if (docs/design.md, "Ray-tracing what-ifs"): the errors of both estimators
// on the oblique balls of the test above, each hit's own analytic normal the reference. The
// target (issue 19): a median below 3 degrees on the partial-volume ball, where the paper's
// method gives 9.5. Why it can be met: the ball's partial-volume values are the covered share of
// each voxel, a ramp one voxel wide across the surface, and the what-if's difference spans two
// voxels smoothed over half a voxel across (read_hit_gradient), so the ramp's direction is seen
// whole; the sphere's curvature adds a truncation error of about h^2 / (6 R^2) (1e-4 rad for
// R = 40), and the hit point's own error (the discrete samples place it within half a voxel of
// the surface) moves the stencil along a ramp it still spans. Measured: 1.81 degrees median
// (the unsmoothed difference: 3.75, saturating where a normal component is above 1/2). The
// binary ball has no ramp, its values are steps, so its error stays larger: 6.39 median; the
// test asks at least half the paper's error there too (16.9), both measured in the same run.
TEST(RaytraceNormals, GradientNormalsOnAnObliqueBall)
{
    const uint32_t n = 128;
    const double c = 64;
    rv_raytrace gradient = fresnel(100);
    gradient.normals = RV_NORMALS_GRADIENT;
    for (bool partial_volume : {false, true}) {
        double median[2] = {0, 0};
        for (int use_gradient : {0, 1}) {
            scene s = oblique_ball(partial_volume);
            const float* eye = k_oblique_eye;
            const rv::plain::frame f =
                primary_surfaces(s, n, use_gradient ? gradient : fresnel(100));
            const rv::eq::vec3 d =
                rv::eq::normalize(rv::eq::vec3{c, c, c} - rv::eq::vec3{eye[0], eye[1], eye[2]});
            std::vector<double> errs;
            unsigned from_gradient = 0, hits = 0;
            for (const auto& p : f.surfaces) {
                if (!p.hit) continue;
                ++hits;
                const rv::eq::vec3& nn = p.surface.normal;
                ASSERT_TRUE(std::isfinite(nn.x) && std::isfinite(nn.y) && std::isfinite(nn.z));
                EXPECT_NEAR(glm::length(nn), 1.0, 1e-12);
                EXPECT_LE(glm::dot(nn, d), 0.0) << "faces the incoming ray";
                from_gradient += p.surface.source == rv::rt::normal_source::hit_gradient;
                const rv::eq::vec3 analytic = p.surface.point - rv::eq::vec3{c, c, c};
                if (angle_deg(analytic, d * -1.0) <= 60) errs.push_back(angle_deg(nn, analytic));
            }
            std::sort(errs.begin(), errs.end());
            ASSERT_GT(errs.size(), 3000u);
            median[use_gradient] = errs[errs.size() / 2];
            std::printf("%s ball, oblique view, %s normals: median %.2f, 90th percentile %.2f, "
                        "worst %.2f deg\n",
                        partial_volume ? "partial-volume" : "binary",
                        use_gradient ? "gradient" : "parallel-ray", median[use_gradient],
                        errs[errs.size() * 9 / 10], errs.back());
            if (use_gradient) {
                EXPECT_EQ(from_gradient, hits) << "every hit's gradient is read and non-zero";
            } else {
                EXPECT_EQ(from_gradient, 0u);
            }
        }
        if (partial_volume) {
            EXPECT_LT(median[1], 3.0) << "the issue's target";
        }
        EXPECT_LT(median[1], median[0] / 2) << "at least twice as good as the paper's";
    }
}

// The gradient's reads cost cycles (vmu_traced_read.h, read_hit_gradient): the 24 points'
// trilinear reads cover 4 voxels along the difference's axis and 3 along each offset's, 54 around
// the hit in all (CountsEachVoxelOnce below), at most 15 on one slice of the principal axis. At
// the 5 reads of a ray-tracing cycle the busiest nodes need ceil(15 / 5) = 3 cycles: 3 a hit
// (fewer where the volume's side clamps the block: none here). With one bounce only the primary
// rays issue children, so only their hits read a gradient; a frame without bounces needs no
// normal and is the same bits as without the what-if.
TEST(RaytraceNormals, GradientReadsCostThreeCyclesAHit)
{
    const uint32_t n = 96;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = ball(n, 48, 48, 48, 30, 200, true);
    s.lut = glass_lut(100, 1.5f, 0.05f); // the refracted rays' paths show in the picture
    const float eye[3] = {48 + 150, 48 - 100, 48 + 60};
    s.view = parallel_view(n, eye, 64, 80);
    rv_raytrace rt = fresnel(100, 1);
    rt.normals = RV_NORMALS_GRADIENT;
    const rv::plain::frame f = primary_surfaces(s, n, rt);
    uint64_t hits = 0;
    for (const auto& p : f.surfaces) hits += p.hit;
    ASSERT_GT(hits, 1000u);
    EXPECT_EQ(f.stall_cycles, 3 * hits);
    const rv::plain::frame paper = primary_surfaces(s, n, fresnel(100, 1));
    EXPECT_EQ(paper.stall_cycles, 0u);
    EXPECT_NE(paper.rgba, f.rgba) << "the normals move the refracted rays";
    rv_raytrace flat = fresnel(100, 0);
    flat.normals = RV_NORMALS_GRADIENT;
    const rv::plain::frame none = primary_surfaces(s, n, flat);
    EXPECT_EQ(none.stall_cycles, 0u);
    EXPECT_EQ(none.rgba, primary_surfaces(s, n, fresnel(100, 0)).rgba);
}

// Supersampling: k x k rays a pixel, each a k^2-th of it. One ray a pixel (1, and 0 as the
// driver reads it) is the same bits as before the what-if; 2 x 2 issues 4 times the primary
// rays, and on a scene without a surface (delta above every difference) each pixel is the mean
// of the 4 pixels of an image twice as wide and high, within 2.5e-7 (4 products of a quarter
// rounded and summed: 4 ulp of values below 1).
TEST(RaytraceNormals, SupersamplingAveragesItsSubPixels)
{
    const uint32_t n = 64;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = ball(n, 32, 32, 32, 20, 200, true);
    s.lut = glass_lut(100, 1.5f, 0.03f); // a translucent ball: the pixels vary
    const float eye[3] = {32 + 120, 32 - 80, 32 + 40};
    s.view = parallel_view(n, eye, 24, 70);
    rv_raytrace rt = fresnel(1000); // no surface
    const rv::plain::frame one = primary_surfaces(s, n, rt);
    rt.supersample = 2;
    const rv::plain::frame two = primary_surfaces(s, n, rt);
    EXPECT_EQ(two.rays, 4 * one.rays);
    scene wide = s;
    wide.view.width = wide.view.height = 48;
    rt.supersample = 1;
    const rv::plain::frame fine = primary_surfaces(wide, n, rt);
    double worst = 0, spread = 0;
    for (uint32_t y = 0; y < 24; ++y) {
        for (uint32_t x = 0; x < 24; ++x) {
            for (int ch = 0; ch < 4; ++ch) {
                double mean = 0;
                for (uint32_t sub = 0; sub < 4; ++sub) {
                    const size_t at = (2 * x + sub % 2) + 48 * (2 * y + sub / 2);
                    mean += fine.rgba[4 * at + ch] / 4.0;
                }
                worst = std::max(worst, std::fabs(two.rgba[4 * (x + 24 * y) + ch] - mean));
                spread = std::max(spread, std::fabs(one.rgba[4 * (x + 24 * y) + ch] - mean));
            }
        }
    }
    EXPECT_LT(worst, 2.5e-7);
    EXPECT_GT(spread, 1e-3) << "the centre ray alone differs from the mean: the test can fail";
    rt.supersample = 0;
    EXPECT_EQ(primary_surfaces(s, n, rt).rgba, one.rgba);
}

// The reads themselves, counted on banks that log every voxel they serve: an interior hit of an
// oblique ray reads 54 distinct voxels, at most 15 from one node (slice of the principal axis),
// every one once in the bank accounting (3 cycles); a hit against the volume's first slices
// reads fewer (the clamped block).
TEST(RaytraceNormals, GradientReadsCountEachVoxelOnce)
{
    struct counting_banks {
        uint32_t n;
        mutable std::map<std::array<uint32_t, 4>, int> served;
        uint32_t voxel(unsigned axis, unsigned node, uint32_t u, uint32_t v) const
        {
            ++served[{axis, node, u, v}];
            return (node * 7 + u * 3 + v) % 200;
        }
        uint32_t dim(unsigned) const { return n; }
    };
    for (bool interior : {true, false}) {
        SCOPED_TRACE(interior);
        const double start = interior ? 30.0 : -5.0; // the second enters at the first slice
        counting_banks banks{64, {}};
        rv::ray_record ray{};
        ray.geom = rv::eq::ray_geometry{{start, 20.3, 17.6}, rv::eq::normalize({1.0, 0.37, 0.21})};
        const uint32_t dims[3] = {64, 64, 64};
        ray.slices = rv::eq::sample_slices(ray.geom, dims);
        ASSERT_EQ(ray.slices.axis, 0u);
        std::vector<float> main(static_cast<size_t>(ray.slices.count), 0.0f);
        const int hit = interior ? 3 : 1; // between samples hit - 1 and hit
        main[static_cast<size_t>(hit)] = 200;
        rv::bank_load load(64);
        const uint32_t cycles =
            rv::kernel::read_hit_gradient(banks, load, 64, ray, main.data(), 5, hit);
        std::map<unsigned, int> per_node;
        for (const auto& [key, times] : banks.served) per_node[key[1]] += 1;
        int busiest = 0;
        for (const auto& [node, count] : per_node) busiest = std::max(busiest, count);
        EXPECT_EQ(ray.gradient.at_sample, hit);
        if (interior) {
            EXPECT_EQ(banks.served.size(), 54u);
            EXPECT_EQ(busiest, 15);
            EXPECT_EQ(per_node.size(), 4u);
            EXPECT_EQ(cycles, 3u);
        } else {
            EXPECT_LT(banks.served.size(), 54u) << "clamped at the volume's first slice";
            EXPECT_LE(cycles, 3u);
        }
    }
}

} // namespace
