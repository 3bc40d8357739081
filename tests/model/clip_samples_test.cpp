// SPDX-License-Identifier: MIT
// Cut planes' clipping without testing every sample (eq::clip_samples) against the definition,
// every sample tested in order (eq::clip_samples_by_scan): the same run for rays through planes
// at every angle (nearly parallel to the ray included), planes through a sample's point exactly,
// up to four planes at once (their kept sets disjoint or empty too), both samplings, unit and
// anisotropic spacing, eyes inside and outside the volume.
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "common/clipping.h"
#include "common/sampling.h"

namespace {

bool same_run(const rv::eq::slice_range& a, const rv::eq::slice_range& b)
{
    if (a.count != b.count) return false;
    if (a.count == 0) return true;
    return a.first == b.first && a.t0 == b.t0;
}

} // namespace

TEST(ClipSamples, TheSameRunAsTestingEverySample)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0), pos(-100.0, 200.0), dir(-1.0, 1.0);
    const uint32_t dims[3] = {96, 80, 110};
    int clipped = 0, emptied = 0, rays = 0;
    for (int n = 0; n < 150000; ++n) {
        const bool inside = n % 5 == 0;
        rv::eq::ray_geometry ray{{inside ? u(rng) * 96 : pos(rng), inside ? u(rng) * 80 : pos(rng),
                                  inside ? u(rng) * 110 : pos(rng)},
                                 {dir(rng), dir(rng), dir(rng)}};
        ray.direction = rv::eq::normalize(ray.direction);
        const double spacing[3] = {n % 3 == 0 ? 1.0 : 0.5 + u(rng), n % 3 == 0 ? 1.0 : 0.8,
                                   n % 3 == 0 ? 1.0 : 1.7};
        rv::eq::slice_range s =
            n % 7 == 0 ? rv::eq::equal_step_samples(ray, dims) : rv::eq::sample_slices(ray, dims);
        if (s.count == 0) continue;
        ++rays;
        rv::eq::plane planes[4];
        const unsigned count = 1 + static_cast<unsigned>(n % 4);
        for (unsigned i = 0; i < count; ++i) {
            // A point of the ray (a sample's exactly, now and then) or anywhere in the volume.
            const int j = static_cast<int>(u(rng) * s.count);
            const double t = rv::eq::sample_t(ray, s, std::min(j, s.count - 1));
            const rv::eq::vec3 on_ray = ray.origin + ray.direction * t;
            const rv::eq::vec3 world{on_ray.x * spacing[0], on_ray.y * spacing[1],
                                     on_ray.z * spacing[2]};
            planes[i].point =
                u(rng) < 0.6 ? world : rv::eq::vec3{u(rng) * 96, u(rng) * 80, u(rng) * 110};
            planes[i].normal = {dir(rng), dir(rng), dir(rng)};
            if (u(rng) < 0.2) { // nearly parallel to the ray: a normal almost across it
                const rv::eq::vec3 d = ray.direction;
                rv::eq::vec3 across = glm::cross(d, rv::eq::vec3{0.3, 1.0, -0.2});
                planes[i].normal = across + d * (u(rng) < 0.5 ? 1e-9 : 1e-15);
            }
            if (u(rng) < 0.1) planes[i].normal = -ray.direction; // facing the eye
        }
        rv::eq::slice_range fast = s, scan = s;
        rv::eq::clip_samples(fast, ray, spacing, planes, count);
        rv::eq::clip_samples_by_scan(scan, ray, spacing, planes, count);
        ASSERT_TRUE(same_run(fast, scan))
            << "case " << n << ": " << fast.first << "+" << fast.count << " against " << scan.first
            << "+" << scan.count << " of " << s.first << "+" << s.count;
        clipped += scan.count != s.count ? 1 : 0;
        emptied += scan.count == 0 ? 1 : 0;
    }
    EXPECT_GT(rays, 30000) << "rays that meet the volume";
    EXPECT_GT(clipped, rays / 4) << "the planes cut the rays";
    EXPECT_GT(emptied, 1000) << "and remove some whole";
}
