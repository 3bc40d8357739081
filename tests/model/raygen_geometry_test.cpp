// SPDX-License-Identifier: MIT
// The ray generator's geometry in its fast forms, against the one-at-a-time definitions: a row
// of rays at once (eq::index_rays) gives each ray's bits as eq::index_ray(eq::camera_ray(...))
// does (both projections, unit and anisotropic spacing, odd image sizes, cameras in every
// direction, axis-aligned views included); two slices' checks at once (eq::slices_sampled) are
// eq::slice_sampled's (grazing rays, rays along a face, eyes inside and outside, slices
// beyond the volume); a block of rays at once (eq::sample_slices_block) gives each ray
// eq::sample_slices's range.
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/camera.h"
#include "common/sampling.h"
#include "common/slice_ranges.h"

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

namespace {

bool same_range(const rv::eq::slice_range& a, const rv::eq::slice_range& b)
{
    return a.axis == b.axis && a.u == b.u && a.v == b.v && a.first == b.first && a.step == b.step &&
           a.count == b.count && a.equal_step == b.equal_step &&
           std::memcmp(&a.t0, &b.t0, sizeof a.t0) == 0;
}

} // namespace

// eq::sample_slices_block against eq::sample_slices ray by ray: blocks of every size up to 64,
// rays from one eye (a camera's row) and from anywhere, eyes inside and outside, non-cubic and
// odd volumes, and the hard cases: components zero (a ray along a face) or -0, axis ties,
// origins on faces, grazing rays, tiny components, rays pointing away, no direction, an eye
// 10^12 away.
TEST(SliceRanges, ABlockAtOnceGivesEachRaysRange)
{
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> pos(-60.0, 120.0), dir(-1.0, 1.0), unit(0.0, 1.0);
    std::uniform_int_distribution<int> pick(0, 17), side(1, 70);
    uint64_t compared = 0, sampled = 0;
    for (int b = 0; b < 3000; ++b) {
        const uint32_t dims[3] = {static_cast<uint32_t>(side(rng)),
                                  static_cast<uint32_t>(side(rng)),
                                  static_cast<uint32_t>(side(rng))};
        const uint32_t n = 1 + static_cast<uint32_t>(b % rv::eq::k_ray_block);
        const bool one_eye = b % 2 == 0;
        const rv::eq::vec3 eye{pos(rng), pos(rng), pos(rng)};
        std::vector<rv::eq::ray_geometry> rays(n);
        for (rv::eq::ray_geometry& ray : rays) {
            ray.origin = one_eye ? eye : rv::eq::vec3{pos(rng), pos(rng), pos(rng)};
            // Mostly towards the volume, as a camera looks.
            const rv::eq::vec3 target{unit(rng) * dims[0], unit(rng) * dims[1],
                                      unit(rng) * dims[2]};
            ray.direction = b % 5 == 4 ? rv::eq::vec3{dir(rng), dir(rng), dir(rng)}
                                       : glm::normalize(target - ray.origin);
            switch (pick(rng)) {
            case 0: ray.direction.y = 0.0; break;
            case 1: ray.direction.x = -0.0; break;
            case 2: ray.origin.x = 0.0; break;
            case 3: ray.origin.z = dims[2]; break;
            case 4: ray.direction.z = ray.direction.x; break;
            case 5: ray.direction.y = -ray.direction.z; break;
            case 6: // grazing: along the face y = 0
                ray.origin.y = 0.0;
                ray.direction.y = 0.0;
                break;
            case 7: ray.direction.x = 1e-300; break;
            case 8: ray.direction = -ray.direction; break;
            case 9: // inside
                ray.origin = {unit(rng) * dims[0], unit(rng) * dims[1], unit(rng) * dims[2]};
                break;
            case 10: ray.direction = {0.0, 0.0, 0.0}; break; // no direction at all
            case 11: // far away (a huge eye distance), towards the volume
                ray.origin = ray.origin + ray.direction * -1e12;
                break;
            default: break;
            }
        }
        std::vector<rv::eq::slice_range> got(n);
        rv::eq::sample_slices_block(rays.data(), n, dims, got.data());
        for (uint32_t i = 0; i < n; ++i) {
            const rv::eq::slice_range want = rv::eq::sample_slices(rays[i], dims);
            ASSERT_TRUE(same_range(got[i], want))
                << "block " << b << " ray " << i << ": count " << got[i].count << " first "
                << got[i].first << ", want " << want.count << " first " << want.first;
            ++compared;
            sampled += want.count > 0 ? 1 : 0;
        }
    }
    EXPECT_GT(compared, 90000u);
    EXPECT_GT(sampled, compared / 3) << "the rays cross the volumes";
}

// A camera's row through sample_slices_block as the ray generator calls it, rows of every
// position, both projections, eyes outside and inside: each range is sample_slices's, and the
// block computed nearly all of them itself (else it would be no faster).
TEST(SliceRanges, ACamerasRowsAreEachRaysRanges)
{
    const uint32_t dims[3] = {256, 256, 113};
    const double unit[3] = {1.0, 1.0, 1.0};
    for (int n = 0; n < 4; ++n) {
        rv::eq::camera cam{};
        cam.perspective = n % 2 == 0;
        cam.eye = n < 2 ? rv::eq::vec3{435.2, -230.4, 281.6} : rv::eq::vec3{128.0, 100.0, 60.0};
        cam.center = {128.0, 128.0, 56.5};
        cam.up = {0, 0, 1};
        cam.fov_deg = 30;
        cam.view_height = 300.0;
        cam.width = 200;
        cam.height = 150;
        const rv::eq::camera_basis b = rv::eq::basis_of(cam);
        rv::eq::ray_geometry rays[rv::eq::k_ray_block];
        rv::eq::slice_range got[rv::eq::k_ray_block];
        uint64_t rays_made = 0, left = 0;
        for (uint32_t w = 0; w < cam.height; ++w) {
            for (uint32_t c0 = 0; c0 < cam.width; c0 += rv::eq::k_ray_block) {
                const uint32_t c1 = std::min(cam.width, c0 + rv::eq::k_ray_block);
                rv::eq::index_rays(cam, b, unit, c0, c1, w, rays);
                left += rv::eq::sample_slices_block(rays, c1 - c0, dims, got);
                rays_made += c1 - c0;
                for (uint32_t c = c0; c < c1; ++c) {
                    ASSERT_TRUE(same_range(got[c - c0], rv::eq::sample_slices(rays[c - c0], dims)))
                        << "camera " << n << " pixel " << c << ", " << w;
                }
            }
        }
#if defined(__SSE2__)
        EXPECT_LT(left, rays_made / 100) << "camera " << n;
#endif
    }
}
