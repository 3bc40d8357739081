// SPDX-License-Identifier: MIT
// Volume ray tracing's normals (s.5.2) on voxelised balls, through the plain renderer (the units'
// kernels without SystemC; its frame::surfaces keeps each pixel's primary hit): within the
// quantisation bound along an axis, the figures docs/design.md quotes for oblique views. No
// platform. (The functions on hand-made inputs: raytrace_equations_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/raytrace.h"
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
rv::plain::frame primary_surfaces(scene& s, uint32_t n)
{
    s.mode.raytrace = 1;
    auto settings = rv::plain::settings_from(s.view, s.mode);
    rv::plain::set_raytrace(settings, fresnel(100));
    settings.record_surfaces = true;
    const rv::plain::volume_view vol{{n, n, n}, 1, s.voxels.data()};
    return rv::plain::render(vol, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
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
    const double c = 64, radius = 40;
    for (bool partial_volume : {false, true}) {
        scene s;
        s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
        s.voxels = ball(n, c, c, c, radius, 200, partial_volume);
        s.lut = glass_lut(100, 1.5f);
        const float eye[3] = {64 + 200, 64 - 150, 64 + 90};
        s.view = parallel_view(n, eye, 128, 100);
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

} // namespace
