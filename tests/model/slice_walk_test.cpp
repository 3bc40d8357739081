// SPDX-License-Identifier: MIT
// The beam's inner loop (kernels/slice_walk.h) against the per-sample read it replaces
// (eq::slice_point, eq::slice_sample): the same bits for every sample of rays that stress it:
// grazing rays, principal-axis ties, both directions along each axis, an eye inside the
// volume, coordinates on cell faces, a non-cubic volume, 8- and 16-bit voxels.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kernels/slice_walk.h"
#include "kernels/vmu_kernel.h"

namespace {

// A non-cubic volume of random voxels in host order, read as the plain renderer reads it.
struct random_banks {
    uint32_t n[3] = {37, 29, 23};
    unsigned bytes;
    std::vector<uint8_t> data;
    explicit random_banks(unsigned voxel_bytes, uint32_t nx = 37, uint32_t ny = 29,
                          uint32_t nz = 23)
        : n{nx, ny, nz}, bytes(voxel_bytes)
    {
        std::mt19937 gen(7);
        data.resize(static_cast<size_t>(n[0]) * n[1] * n[2] * bytes);
        for (uint8_t& b : data) b = static_cast<uint8_t>(gen());
    }
    uint32_t dim(unsigned a) const { return n[a]; }
    rv::kernel::detail::slice_ref slice(unsigned a, unsigned k) const
    {
        const size_t stride[3] = {bytes, bytes * n[0], bytes * static_cast<size_t>(n[0]) * n[1]};
        return {data.data() + k * stride[a], stride[rv::eq::slice_u(a)], stride[rv::eq::slice_v(a)],
                bytes};
    }
};

std::vector<rv::eq::ray_geometry> hard_rays()
{
    using rv::eq::vec3;
    std::vector<rv::eq::ray_geometry> rays;
    const vec3 centre(18.5, 14.5, 11.5);
    // Along and against each axis, through cell faces and grid points.
    for (int a = 0; a < 3; ++a) {
        for (double sign : {1.0, -1.0}) {
            vec3 d(0.0);
            d[a] = sign;
            vec3 o(10.0, 10.0, 10.0); // on a face of every axis
            o[a] = sign > 0 ? -5.0 : 60.0;
            rays.push_back({o, d});
            o[(a + 1) % 3] = 10.5; // on a grid value's line
            rays.push_back({o, d});
        }
    }
    // On the far faces (u or v = n: the clamped edge), and with -0.0 direction components.
    rays.push_back({vec3(-5.0, 29.0, 23.0), vec3(1.0, -0.0, -0.0)});
    rays.push_back({vec3(37.0, -4.0, 0.0), vec3(-0.0, 1.0, 0.0)});
    rays.push_back({vec3(0.0, 29.0, 40.0), vec3(0.0, -0.0, -1.0)});
    // Ties between two and three axes, and grazing rays nearly in a slice's plane.
    for (const vec3& d : {vec3(1, 1, 0.2), vec3(-1, 1, 1), vec3(1, -1, -1), vec3(1, 1e-9, 0.3),
                          vec3(0.3, 1, 1e-12), vec3(1, 0.999999, 0.5)}) {
        rays.push_back({centre - 80.0 * glm::normalize(d), glm::normalize(d)});
    }
    // Random rays from outside and from inside (the eye in the volume).
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 300; ++i) {
        vec3 d(unit(gen), unit(gen), unit(gen));
        if (glm::length(d) < 1e-3) continue;
        d = glm::normalize(d);
        const vec3 inside(18.5 + 15 * unit(gen), 14.5 + 12 * unit(gen), 11.5 + 9 * unit(gen));
        rays.push_back({i % 2 ? inside : inside - 90.0 * d, d});
    }
    return rays;
}

// A ray of the batch at value slot 0, with its slices on the banks' volume.
rv::ray_record ray_on(const random_banks& banks, const rv::eq::ray_geometry& g)
{
    rv::ray_record ray;
    ray.geom = g;
    ray.first_value = 0;
    ray.slices = rv::eq::sample_slices(ray.geom, banks.n);
    return ray;
}

void expect_same_bits(const random_banks& banks, bool continuous)
{
    size_t samples = 0;
    for (const rv::eq::ray_geometry& g : hard_rays()) {
        const rv::ray_record ray = ray_on(banks, g);
        const int count = ray.slices.count;
        if (count == 0) continue;
        std::vector<float> walked(static_cast<size_t>(count), -1.0f);
        // Two runs, split in the middle, as the skipping reads them.
        const int mid = count / 2;
        rv::kernel::detail::walk_slices(banks, continuous, ray, 0, mid, walked.data());
        rv::kernel::detail::walk_slices(banks, continuous, ray, mid, count, walked.data());
        for (int j = 0; j < count; ++j) {
            const float one = rv::kernel::detail::slice_read(
                banks, ray, ray.slices.first + j * ray.slices.step, continuous);
            ASSERT_EQ(std::memcmp(&one, &walked[static_cast<size_t>(j)], sizeof one), 0)
                << "sample " << j << " of a ray along (" << g.direction.x << ", " << g.direction.y
                << ", " << g.direction.z << "): " << one << " against " << walked[j];
            ++samples;
        }
    }
    EXPECT_GT(samples, 3000u); // the rays reach the volume
}

TEST(SliceWalk, GivesTheSingleReadsBitsDiscrete)
{
    expect_same_bits(random_banks(1), false);
}
TEST(SliceWalk, GivesTheSingleReadsBitsContinuous)
{
    expect_same_bits(random_banks(1), true);
}
TEST(SliceWalk, GivesTheSingleReadsBitsSixteenBit)
{
    expect_same_bits(random_banks(2), false);
    expect_same_bits(random_banks(2), true);
}

// Rays longer than the loop's chunks (k_walk_chunk samples), with odd lengths: a long x side.
TEST(SliceWalk, GivesTheSingleReadsBitsAcrossChunks)
{
    ASSERT_GT(157, rv::kernel::detail::k_walk_chunk * 2);
    expect_same_bits(random_banks(1, 157, 29, 23), false);
    expect_same_bits(random_banks(1, 157, 29, 23), true);
}

// Crossings far outside the volume (beyond 2^30, where the vectorised floor's 32-bit integers
// would not hold them) take the loop's wide form and still give the single reads' bits: the
// edge voxels. No ray of sample_slices has them; a run given by hand does.
TEST(SliceWalk, CrossingsFarOutsideGiveTheSingleReadsBits)
{
    const random_banks banks(1);
    for (bool continuous : {false, true}) {
        for (const rv::eq::vec3& o :
             {rv::eq::vec3(-3.0, 1.5e9, -1.2e9), rv::eq::vec3(-3.0, 7.0, 2.0e9),
              rv::eq::vec3(-3.0, -2e9, 5.5)}) {
            rv::ray_record ray;
            ray.geom = {o, rv::eq::vec3(1.0, 1e-3, -2e-3)};
            ray.slices = rv::eq::sample_slices(ray.geom, banks.n); // the axis and its sides
            ray.slices.first = 0;
            ray.slices.step = 1;
            ray.slices.count = static_cast<int>(banks.n[0]);
            std::vector<float> walked(banks.n[0], -1.0f);
            rv::kernel::detail::walk_slices(banks, continuous, ray, 0, ray.slices.count,
                                            walked.data());
            for (int j = 0; j < ray.slices.count; ++j) {
                const float one = rv::kernel::detail::slice_read(banks, ray, j, continuous);
                ASSERT_EQ(std::memcmp(&one, &walked[static_cast<size_t>(j)], sizeof one), 0)
                    << "sample " << j << ": " << one << " against " << walked[j];
            }
        }
    }
}

// Early termination through the loop in chunks stops where the rule says, sample by sample:
// at the first sample whose product of transparencies is below the threshold (the values
// read one at a time, with eq::slice_sample), with those values.
TEST(SliceWalk, EarlyTerminationStopsAtTheSameSampleInChunks)
{
    const random_banks banks(1);
    std::vector<rv::eq::lut_entry> lut(256);
    for (size_t i = 0; i < lut.size(); ++i)
        lut[i] = {0.5f, 0.5f, 0.5f, i < 40 ? 1.0f : 0.97f - 0.0005f * static_cast<float>(i), 1.0f};
    rv::kernel::table_summary table;
    table.build(lut.data(), lut.size());
    ASSERT_TRUE(table.clean());
    rv::kernel::vmu_config c;
    c.continuous = true;
    c.fast = true;
    c.table = &table;
    c.early_termination = 0.3f;
    size_t stopped_inside = 0;
    for (const rv::eq::ray_geometry& g : hard_rays()) {
        rv::ray_record ray = ray_on(banks, g);
        const int count = ray.slices.count;
        if (count == 0) continue;
        // The rule, one read at a time.
        std::vector<float> single(static_cast<size_t>(count));
        uint32_t stop = 0;
        float transparency = 1.0f;
        while (stop < static_cast<uint32_t>(count)) {
            single[stop] = rv::kernel::detail::slice_read(
                banks, ray, ray.slices.first + static_cast<int>(stop) * ray.slices.step, true);
            transparency *= table.alpha(single[stop]);
            ++stop;
            if (transparency < c.early_termination) break;
        }
        rv::ray_batch batch;
        batch.values.assign(static_cast<size_t>(count), -1.0f);
        batch.spans.resize(batch.values.size());
        rv::kernel::detail::read_spans(c, banks, batch, ray);
        ASSERT_EQ(ray.span_count, 1u) << "no skipping: one span";
        ASSERT_EQ(batch.spans[0].first, 0u);
        ASSERT_EQ(batch.spans[0].count, stop) << "the same stopping sample";
        for (uint32_t j = 0; j < stop; ++j)
            ASSERT_EQ(std::memcmp(&batch.values[j], &single[j], sizeof(float)), 0) << j;
        if (stop % 16 != 0 && stop < static_cast<uint32_t>(count)) ++stopped_inside;
        EXPECT_GE(ray.computed, stop) << "a chunk's reads past the stop count";
        EXPECT_LT(ray.computed, stop + 16);
    }
    EXPECT_GT(stopped_inside, 20u) << "rays that stop inside a chunk";
}

} // namespace
