// SPDX-License-Identifier: MIT
// Volume ray tracing's pure functions (s.5, model/common/raytrace.h) on hand-made inputs: the
// normal from the four parallel rays and its fallbacks, the hit on a partial-volume edge, the
// reflected and refracted rays with Fresnel shares and total internal reflection. No platform,
// no renderer. (The normals on whole balls: raytrace_normals_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "common/raytrace.h"

namespace {

// The normal's fallbacks (docs/design.md, "Ray tracing"): a parallel ray that missed, or hit
// another surface more than 4 slices away, is not used; with no product left the gradient of the
// 5-voxel reads is; with that zero too the normal faces the ray. Never NaN, never zero-length.
TEST(RaytraceNormals, FallbacksAreFiniteUnitVectors)
{
    using rv::rt::hit_record;
    const uint32_t dims[3] = {16, 16, 16};
    const double spacing[3] = {1, 1, 1};
    const rv::eq::ray_geometry ray{{8.3, 7.6, -4}, {0, 0, 1}};
    const rv::eq::slice_range s = rv::eq::sample_slices(ray, dims);
    ASSERT_EQ(s.axis, 2u);
    hit_record h;
    h.main = 5;
    h.v_main[0] = 0;
    h.v_main[1] = 200;
    for (auto& v : h.v_par) {
        v[0] = 0;
        v[1] = 200;
    }
    // All four at the same slice: the plane z = 5 exactly, facing the ray.
    for (int& p : h.par) p = 5;
    auto sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::parallel_rays);
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
    // W met a surface 7 slices further (another surface), E missed: S and N remain, opposite each
    // other, so no product: the gradient, along z here.
    h.par[rv::rt::west] = 12;
    h.par[rv::rt::east] = -1;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::gradient);
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
    // Three neighbours (W missing): two products.
    h.par[rv::rt::east] = 6;
    h.par[rv::rt::west] = -1;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::partial);
    EXPECT_NEAR(glm::length(sf.normal), 1.0, 1e-12);
    EXPECT_LT(sf.normal.z, 0.0);
    EXPECT_GT(sf.normal.x, 0.0)
        << "the surface recedes towards +x, so the normal facing the ray leans to +x";
    // Nothing usable and flat values: the normal faces the ray.
    for (int& p : h.par) p = -1;
    h.v_main[0] = h.v_main[1] = 100;
    for (auto& v : h.v_par) v[0] = v[1] = 100;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::facing);
    EXPECT_EQ(sf.normal.z, -1.0);
    // A parallel ray outside the volume's side does not count either.
    const rv::eq::ray_geometry edge{{0.2, 7.6, -4}, {0, 0, 1}};
    for (int& p : h.par) p = 5;
    h.v_main[1] = 200;
    sf = rv::rt::surface_at(edge, rv::eq::sample_slices(edge, dims), dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::partial) << "W lies at x = -0.8";
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
}

// A partial-volume edge: the candidate pair holds a voxel half inside; the hit lies where the
// values cross the level halfway between the media, and the indices are the media's own, not the
// mixed voxel's.
TEST(RaytraceNormals, PartialVolumeEdgeUsesTheMediaOnEitherSide)
{
    const float values[6] = {0, 0, 125, 250, 250, 250};
    const float index[6] = {1.0f, 1.0f, 1.25f, 1.5f, 1.5f, 1.5f};
    uint8_t flags[6] = {0, 0, 1, 1, 0, 0}; // |125 - 0| and |250 - 125| >= delta 100
    const float par[24] = {};
    const rv::rt::hit_record h = rv::rt::select_hits(flags, 6, 0, values, index, par);
    EXPECT_EQ(h.main, 2);
    EXPECT_EQ(h.n_before, 1.0f);
    EXPECT_EQ(h.n_after, 1.5f);
    EXPECT_EQ(h.at_main, 1.0f) << "level 125 is reached at sample 2";
    const float step[4] = {0, 0, 250, 250};
    EXPECT_EQ(rv::rt::crossing(step, 2, 4), 0.5f) << "a step edge: the pair's midpoint";
    const float ramp[4] = {0, 50, 250, 250};
    EXPECT_FLOAT_EQ(rv::rt::crossing(ramp, 2, 4), 75.0f / 200.0f);
}

TEST(RaytraceHardCases, ScatterAtGrazingUnitRatioAndTotalInternalReflection)
{
    using rv::eq::vec3;
    const vec3 n{0, 0, 1};
    // Index ratio 1: the refracted ray goes straight on (bit for bit), nothing reflects.
    for (double deg : {0.0, 30.0, 60.0, 89.0}) {
        const double a = deg * 3.14159265358979323846 / 180;
        const vec3 d{std::sin(a), 0, -std::cos(a)};
        const auto sc = rv::rt::scatter_at(d, n, 1.33f, 1.33f);
        EXPECT_FALSE(sc.total_internal_reflection);
        EXPECT_EQ(sc.refracted.x, d.x);
        EXPECT_EQ(sc.refracted.y, d.y);
        EXPECT_EQ(sc.refracted.z, d.z);
        EXPECT_EQ(sc.reflectance, 0.0f);
        EXPECT_NEAR(sc.reflected.z, -d.z, 1e-15) << "mirror image";
    }
    // Grazing: cos i = 0; everything reflects and nothing is NaN.
    const auto g = rv::rt::scatter_at({1, 0, 0}, n, 1.0f, 1.5f);
    EXPECT_EQ(g.reflectance, 1.0f);
    EXPECT_TRUE(std::isfinite(g.refracted.x) && std::isfinite(g.reflected.x));
    // With the same index on both sides there is no interface: nothing reflects, even grazing.
    const auto g1 = rv::rt::scatter_at({1, 0, 0}, n, 1.0f, 1.0f);
    EXPECT_EQ(g1.reflectance, 0.0f);
    EXPECT_EQ(g1.refracted.x, 1.0);
    // Glass to air beyond the critical angle asin(1 / 1.5) = 41.8 degrees: reflection only.
    for (double deg : {41.0, 42.5, 70.0}) {
        const double a = deg * 3.14159265358979323846 / 180;
        const auto sc = rv::rt::scatter_at({std::sin(a), 0, -std::cos(a)}, n, 1.5f, 1.0f);
        EXPECT_EQ(sc.total_internal_reflection, deg > 41.81) << deg;
        float kr, kt;
        rv::rt::shares(sc, rv::rt::params{}, kr, kt);
        if (deg > 41.81) {
            EXPECT_EQ(kr, 1.0f);
            EXPECT_EQ(kt, 0.0f);
        } else {
            EXPECT_GT(kt, 0.0f);
            EXPECT_NEAR(kr + kt, 1.0f, 1e-7);
        }
    }
    // Fresnel at normal incidence, air to glass: ((1.5 - 1) / 2.5)^2 = 0.04.
    EXPECT_NEAR(rv::rt::scatter_at({0, 0, -1}, n, 1.0f, 1.5f).reflectance, 0.04, 1e-7);
}

} // namespace
