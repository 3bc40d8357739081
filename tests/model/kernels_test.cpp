// SPDX-License-Identifier: MIT
// The SystemC-free stage kernels (model/kernels/) on their own, for the cases the unit benches do
// not reach: equal-step sampling and its bank conflicts (Fig. 3), ray tracing's limited reads,
// the difference index's refractive index, fixed point with the depth channel, the line
// buffer's order, and the ray generator's next generation.
#include <vector>

#include <gtest/gtest.h>

#include "kernels/lut_kernel.h"
#include "kernels/raygen_kernel.h"
#include "kernels/shading_kernel.h"
#include "kernels/vcp_kernel.h"
#include "kernels/vmu_kernel.h"
#include "support/ray_builders.h"

namespace {

using rv::ray_batch;
using rv::ray_record;
using rv::eq::ka;

// Banks whose voxel is 100 k + u + 1000 v on slice k of every axis, for a dims[0..2] volume.
struct fake_banks {
    uint32_t dims[3];
    uint32_t voxel(unsigned, unsigned k, uint32_t u, uint32_t v) const
    {
        return 100 * k + u + 1000 * v;
    }
    uint32_t dim(unsigned a) const { return dims[a]; }
};

ray_record traced_ray(int count)
{
    ray_record r = rv::test::ray_along_z(count);
    r.spawns = true;
    r.candidates_from = 1;
    return r;
}

rv::kernel::raygen_config parallel_along_z(uint32_t nx, uint32_t ny, uint32_t nz)
{
    rv::kernel::raygen_config c;
    c.camera = rv::eq::camera{false, {1, 1, -4}, {1, 1, 1}, {0, 1, 0}, 0.0, 2.0, 1, 1};
    c.dims[0] = nx;
    c.dims[1] = ny;
    c.dims[2] = nz;
    return c;
}

TEST(RaygenKernel, EqualStepsFillTheTreeFromLeafZero)
{
    // 1 x 1 pixel: the ray along +z from (1, 1, -4) enters the 2 x 2 x 4 box at t = 4 and leaves
    // at t = 8: equal steps at t = 4.5 .. 7.5, 4 samples. A cut plane keeping z <= 1 leaves the
    // first only, and the tree's span follows the samples (eq::tree_span), not the volume's side.
    rv::kernel::raygen_config c = parallel_along_z(2, 2, 4);
    c.equal_step = true;
    ray_batch b;
    rv::kernel::generate_row(c, 0, b);
    ASSERT_EQ(b.rays.size(), 1u);
    EXPECT_TRUE(b.rays[0].slices.equal_step);
    EXPECT_DOUBLE_EQ(b.rays[0].slices.t0, 4.5);
    EXPECT_EQ(b.rays[0].slices.count, 4);
    EXPECT_EQ(b.rays[0].tree_span, 4);
    EXPECT_TRUE(b.last) << "the only row";
    c.cuts[0] = rv::eq::plane{{0, 0, 1}, {0, 0, 1}};
    c.cut_count = 1;
    rv::kernel::generate_row(c, 0, b);
    EXPECT_EQ(b.rays[0].slices.count, 1);
    EXPECT_EQ(b.rays[0].tree_span, 1);
    c.equal_step = false;
    rv::kernel::generate_row(c, 0, b);
    EXPECT_EQ(b.rays[0].slices.count, 1);
    EXPECT_EQ(b.rays[0].tree_span, 4) << "principal axis: all 4 slices of z are leaves";
}

TEST(RaygenKernel, TheNextGenerationPlacesEveryChild)
{
    rv::kernel::raygen_config c = parallel_along_z(2, 2, 3);
    c.raytrace = true;
    c.max_bounces = 2;
    c.skip = 3;
    ray_batch b;
    EXPECT_FALSE(rv::kernel::next_generation(c, b)) << "no children: the row is done";
    ray_record a, z;
    a.geom = {{0.5, 0.5, -1}, {0, 0, 1}}; // 3 slices of z
    a.generation = 1;
    z.geom = {{0.5, 0.5, 1.0}, {0, 0, 1}}; // starts inside, after slice 0: slices 1, 2
    z.generation = 2;
    b.children = {a, z};
    ASSERT_TRUE(rv::kernel::next_generation(c, b));
    ASSERT_EQ(b.rays.size(), 2u);
    EXPECT_TRUE(b.children.empty());
    EXPECT_EQ(b.rays[0].slices.count, 3);
    EXPECT_EQ(b.rays[1].slices.first, 1);
    EXPECT_EQ(b.rays[1].slices.count, 2);
    EXPECT_EQ(b.rays[1].first_value, 3u) << "after the first child's 3 samples";
    EXPECT_EQ(b.values, std::vector<float>(5, 0.0f));
    EXPECT_TRUE(b.rays[0].spawns) << "generation 1 < 2 bounces";
    EXPECT_FALSE(b.rays[1].spawns) << "generation 2: the last intersection";
    EXPECT_EQ(b.rays[0].candidates_from, 1 + 3) << "1 + skip";
}

TEST(VmuKernel, EqualStepsPutTwoSamplesInOneSliceEvenWithTripleStorage)
{
    // Fig. 3: direction (0.6, 0.8, 0), principal axis y, one voxel of distance a step, so y
    // advances 0.8 a sample. From (1, 0.1, 0.5) in an 8 x 4 x 1 volume: t_in = 0, t_out = 4.875,
    // samples at t = 0.5 .. 4.5, y = 0.5, 1.3, 2.1, 2.9, 3.7: slices 0, 1, 2, 2, 3. Slice 2 is
    // node 2's bank, read twice in one ray: 1 conflict, 1 stall cycle (a bank serves 1 read a
    // cycle, discrete). x = 1.3, 1.9, 2.5, 3.1, 3.7.
    const fake_banks banks{{8, 4, 1}};
    ray_record r;
    r.geom = {{1.0, 0.1, 0.5}, {0.6, 0.8, 0.0}};
    r.slices = rv::eq::equal_step_samples(r.geom, banks.dims);
    ASSERT_EQ(r.slices.axis, 1u);
    ASSERT_EQ(r.slices.count, 5);
    r.first_value = 0;
    ray_batch b;
    b.rays = {r};
    b.values.assign(5, 0.0f);
    rv::bank_load load(8);
    rv::kernel::vmu_config c; // triple storage, discrete
    rv::kernel::vmu_read(c, banks, load, 8, b);
    EXPECT_EQ(b.values, (std::vector<float>{1, 101, 202, 203, 303})) << "100 slice + x";
    EXPECT_EQ(b.conflicts, 1u);
    EXPECT_EQ(b.stall_cycles, 1u);
    // The same ray sampled on the principal axis: slices 0..3, one each, no conflict.
    b.rays[0].slices = rv::eq::sample_slices(r.geom, banks.dims);
    b.values.assign(static_cast<size_t>(b.rays[0].slices.count), 0.0f);
    c.account = true;
    rv::kernel::vmu_read(c, banks, load, 8, b);
    EXPECT_EQ(b.rays[0].slices.count, 4);
    EXPECT_EQ(b.conflicts, 0u);
    EXPECT_EQ(b.stall_cycles, 0u);
}

TEST(VmuKernel, ABanksLoadCostsItsBusiestBanksCycles)
{
    rv::bank_load load(4);
    uint64_t conflicts = 0;
    EXPECT_EQ(load.finish(1, conflicts), 1u) << "a ray takes a cycle even with no read";
    for (int i = 0; i < 5; ++i) load.add(2);
    load.add(3);
    EXPECT_EQ(load.finish(4, conflicts), 2u) << "5 reads, 4 a cycle";
    EXPECT_EQ(conflicts, 1u);
    load.add(2);
    EXPECT_EQ(load.finish(1, conflicts), 1u) << "finish() cleared the previous ray's load";
}

TEST(VmuKernel, RayTracingReadsUpToTheFirstCandidateAndTheNeighboursAroundIt)
{
    // 12 slices along z; every voxel of slices 0..2 is 10, of slices 3.. 400; threshold 250.
    struct step_banks {
        uint32_t voxel(unsigned, unsigned k, uint32_t, uint32_t) const { return k < 3 ? 10 : 400; }
        uint32_t dim(unsigned) const { return 12; }
    } banks;
    rv::kernel::vmu_config c;
    c.raytrace = true;
    c.rt_delta = 250.0f;
    ray_batch b;
    b.rays = {traced_ray(12)};
    b.values.assign(12, -1.0f);
    rv::bank_load load(12);
    rv::kernel::vmu_read(c, banks, load, 12, b);
    // Candidate at sample 3 (|400 - 10| >= 250): read through it and one more, sample 4.
    EXPECT_EQ(b.rays[0].read_main, 5u);
    EXPECT_EQ(b.values[4], 400.0f);
    EXPECT_EQ(b.values[5], -1.0f) << "not read";
    // The parallel rays: up to k_neighbour_slices + 1 past the hit, samples 0 .. 3 + 4 + 1.
    EXPECT_EQ(b.rays[0].read_parallel, 9u);
    EXPECT_EQ(b.parallel_values.size(), 4u * 9);
    // A ray that spawns nothing needs no normal; read_everything reads all 5 rays in full.
    b.rays[0].spawns = false;
    rv::kernel::vmu_read(c, banks, load, 12, b);
    EXPECT_EQ(b.rays[0].read_parallel, 0u);
    b.rays[0].spawns = true;
    c.read_everything = true;
    rv::kernel::vmu_read(c, banks, load, 12, b);
    EXPECT_EQ(b.rays[0].read_main, 12u);
    EXPECT_EQ(b.rays[0].read_parallel, 12u);
}

TEST(LutKernel, RayTracingByDifferenceTakesTheRefractiveIndexOfTheValue)
{
    // Entries 0..3: refractive index 1 + i / 10. Values 3, 1: the difference indexes entry 2 for
    // the colour, but the medium is the sample's own value's: entries 3 and 1.
    std::vector<rv::eq::lut_entry> table(4);
    for (int i = 0; i < 4; ++i) table[i] = {0, 0, 0, 1, 1.0f + i / 10.0f};
    ray_batch b;
    b.rays = {traced_ray(2)};
    b.rays[0].read_main = 2;
    b.values = {3.0f, 1.0f};
    rv::kernel::lut_config c;
    c.indexing = rv::eq::lut_indexing::difference;
    c.raytrace = true;
    c.rt_delta = 1.5f;
    rv::kernel::lut_classify(c, rv::kernel::lut_table{table.data(), table.size()}, b);
    ASSERT_EQ(b.refraction.size(), 2u);
    EXPECT_FLOAT_EQ(b.refraction[0], 1.3f);
    EXPECT_FLOAT_EQ(b.refraction[1], 1.1f);
    EXPECT_EQ(b.candidates, (std::vector<uint8_t>{0, 1}));
}

TEST(VcpKernel, FixedPointColourWithAFloatDepthChannel)
{
    // One sample of (0.5, 0, 0; 0.5) at t = 1.5 in a 1-leaf tree: 8 bits round 0.5 to 128 / 255;
    // the depth channel stays float: D = 1.5 x (1 - 0.5).
    ray_batch b;
    b.rays = {traced_ray(1)};
    b.rays[0].tree_span = 1;
    b.leaves = {ka{0.5f, 0.0f, 0.0f, 0.5f}};
    rv::kernel::vcp_config c;
    c.fixed_bits = 8;
    c.depth = true;
    rv::kernel::vcp_composite(c, b);
    EXPECT_FLOAT_EQ(b.composited[0].r, 128.0f / 255.0f);
    EXPECT_FLOAT_EQ(b.composited[0].alpha, 128.0f / 255.0f);
    EXPECT_FLOAT_EQ(b.depth[0], 0.75f);
}

TEST(ShadingKernel, TheLineBufferEmitsEachRowWithItsNeighbours)
{
    auto row_batch = [](uint32_t first, bool last) {
        ray_batch b;
        ray_record r;
        r.pixel = first;
        r.geom = {{0, 0, 0}, {0, 0, 1}};
        b.rays = {r};
        b.composited = {rv::eq::clear_leaf};
        b.depth = {0.0f};
        b.last = last;
        return b;
    };
    struct emitted {
        int up, cur, down;
    };
    auto pixel = [](const rv::kernel::shaded_row* r) {
        return r ? static_cast<int>(r->first_pixel) : -1;
    };
    for (bool gradient : {false, true}) {
        rv::kernel::shading_config c;
        c.depth_gradient = gradient;
        rv::kernel::line_buffer lines;
        std::vector<emitted> out;
        auto emit = [&](const rv::kernel::shaded_row* u, const rv::kernel::shaded_row& cur,
                        const rv::kernel::shaded_row* d) {
            out.push_back({pixel(u), pixel(&cur), pixel(d)});
        };
        lines.push(c, row_batch(0, false), emit);
        lines.push(c, row_batch(1, false), emit);
        lines.push(c, row_batch(2, true), emit);
        ASSERT_EQ(out.size(), 3u) << gradient;
        const std::vector<std::vector<int>> want =
            gradient ? std::vector<std::vector<int>>{{-1, 0, 1}, {0, 1, 2}, {1, 2, -1}}
                     : std::vector<std::vector<int>>{{-1, 0, -1}, {-1, 1, -1}, {-1, 2, -1}};
        for (size_t i = 0; i < 3; ++i) {
            EXPECT_EQ((std::vector<int>{out[i].up, out[i].cur, out[i].down}), want[i])
                << gradient << i;
        }
        // The buffer is empty after the frame: the next frame's first row has no upper row.
        out.clear();
        lines.push(c, row_batch(0, false), emit);
        lines.push(c, row_batch(1, true), emit);
        ASSERT_EQ(out.size(), 2u);
        EXPECT_EQ(out[0].up, -1);
    }
}

TEST(ShadingKernel, APixelWithoutDepthIsLeftUnshaded)
{
    // Opacity below 1/256 has no depth: factor 1 even in a shaded row (K + A background).
    rv::kernel::shading_config c;
    c.depth_gradient = true;
    c.ambient = 0.1f;
    c.diffuse = 0.2f;
    c.background[0] = 0.5f;
    rv::kernel::shaded_row row;
    row.composited = {ka{0.001f, 0.0f, 0.0f, 0.999f}};
    row.points = {rv::eq::surface_point{false, {0, 0, 0}, {0, 0, 1}}};
    std::vector<float> rgba;
    rv::kernel::shade_row(c, nullptr, row, nullptr, rgba);
    EXPECT_FLOAT_EQ(rgba[0], 0.001f + 0.999f * 0.5f);
    EXPECT_FLOAT_EQ(rgba[3], 1.0f - 0.999f);
}

} // namespace
