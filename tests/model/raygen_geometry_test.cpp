// SPDX-License-Identifier: MIT
// The ray generator's geometry in its fast forms, against the one-at-a-time definitions: a row
// of rays at once (eq::index_rays) gives each ray's bits as eq::index_ray(eq::camera_ray(...))
// does (both projections, unit and anisotropic spacing, odd image sizes, cameras in every
// direction, axis-aligned views included); two slices' checks at once (eq::slices_sampled) are
// eq::slice_sampled's (grazing rays, rays along a face, eyes inside and outside, slices
// beyond the volume).
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/camera.h"
#include "common/sampling.h"

namespace {

bool same_bits(const rv::eq::ray_geometry& a, const rv::eq::ray_geometry& b)
{
    const double pa[6] = {a.origin.x,    a.origin.y,    a.origin.z,
                          a.direction.x, a.direction.y, a.direction.z};
    const double pb[6] = {b.origin.x,    b.origin.y,    b.origin.z,
                          b.direction.x, b.direction.y, b.direction.z};
    return std::memcmp(pa, pb, sizeof pa) == 0;
}

} // namespace

TEST(CameraRays, ARowAtOnceGivesEachRaysBits)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-300.0, 600.0), fov(5.0, 120.0), sp(0.3, 3.0);
    std::uniform_int_distribution<uint32_t> size(1, 300);
    const rv::eq::vec3 axis_eyes[] = {{500, 64, 64}, {64, -400, 64}, {64, 64, 900}};
    int compared = 0;
    for (int n = 0; n < 60; ++n) {
        rv::eq::camera cam{};
        cam.perspective = n % 2 == 0;
        cam.eye = n < 6 ? axis_eyes[n % 3] : rv::eq::vec3{pos(rng), pos(rng), pos(rng)};
        cam.center = {64.0, 64.0, 64.0};
        cam.up = n % 3 == 0 ? rv::eq::vec3{0, 0, 1} : rv::eq::vec3{0, 1, 0};
        if (n % 3 == 2) cam.up = {0.3, -0.2, 1.0};
        cam.fov_deg = fov(rng);
        cam.view_height = 150.0;
        cam.width = size(rng);
        cam.height = size(rng);
        const double unit[3] = {1.0, 1.0, 1.0};
        const double aniso[3] = {sp(rng), sp(rng), sp(rng)};
        const double* spacing = n % 4 < 2 ? unit : aniso;
        const rv::eq::camera_basis b = rv::eq::basis_of(cam);
        std::vector<rv::eq::ray_geometry> got(rv::eq::k_ray_block);
        for (uint32_t w = 0; w < cam.height; w += 7) {
            for (uint32_t c0 = 0; c0 < cam.width; c0 += rv::eq::k_ray_block) {
                const uint32_t c1 = std::min(cam.width, c0 + rv::eq::k_ray_block);
                rv::eq::index_rays(cam, b, spacing, c0, c1, w, got.data());
                for (uint32_t c = c0; c < c1; ++c) {
                    const rv::eq::ray_geometry want =
                        rv::eq::index_ray(rv::eq::camera_ray(cam, b, c, w), spacing);
                    ASSERT_TRUE(same_bits(got[c - c0], want))
                        << "camera " << n << " pixel " << c << ", " << w;
                    ++compared;
                }
            }
        }
    }
    EXPECT_GT(compared, 10000);
}

TEST(SliceChecks, TwoAtOnceAreEachOnesCheck)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(-40.0, 80.0), dir(-1.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 9);
    const uint32_t dims[3] = {37, 20, 45};
    int compared = 0, inside = 0;
    for (int n = 0; n < 20000; ++n) {
        rv::eq::ray_geometry ray{{pos(rng), pos(rng), pos(rng)}, {dir(rng), dir(rng), dir(rng)}};
        // Hard cases: a component zero (a ray parallel to a face), an origin on a face, an
        // axis tie.
        const int hard = pick(rng);
        if (hard == 0) ray.direction.y = 0.0;
        if (hard == 1) ray.origin.x = 0.0;
        if (hard == 2) ray.origin.z = dims[2];
        if (hard == 3) ray.direction.z = ray.direction.x;
        if (hard == 4) ray.direction.x = -0.0;
        rv::eq::slice_range s{};
        s.axis = rv::eq::principal_axis(ray.direction);
        s.u = rv::eq::slice_u(s.axis);
        s.v = rv::eq::slice_v(s.axis);
        for (int k = -2; k <= static_cast<int>(dims[s.axis]) + 1; ++k) {
            bool a, b;
            rv::eq::slices_sampled(ray, s, k, k - 1, dims, a, b);
            ASSERT_EQ(a, rv::eq::slice_sampled(ray, s, k, dims)) << n << " k " << k;
            ASSERT_EQ(b, rv::eq::slice_sampled(ray, s, k - 1, dims)) << n << " k " << k - 1;
            compared += 2;
            inside += a ? 1 : 0;
        }
    }
    EXPECT_GT(inside, 10000) << "the rays cross the volume too";
    EXPECT_GT(compared, 1000000);
}
