// SPDX-License-Identifier: MIT
// The simulator's acceleration at the kernel level (docs/design.md, "Simulation speed"): the
// sparse tree gives the full tree's bits whatever leaves are clear; the clear-entry ranges and
// the visible slabs are conservative; the executor splits work without changing results.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/equations.h"
#include "kernels/executor.h"
#include "kernels/occupancy.h"

namespace {

using rv::eq::ka;
using rv::eq::kad;

// n leaves of which a `clear_share` are exactly clear; the others with transparencies in
// [alpha_lo, alpha_hi] (near 0: nearly opaque, near 1: nearly clear) and colours in [0, 1].
std::vector<ka> leaves_with_holes(size_t n, double clear_share, double alpha_lo, double alpha_hi,
                                  uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), alpha(alpha_lo, alpha_hi);
    std::vector<ka> out(n);
    for (ka& k : out) {
        if (u(rng) < clear_share) {
            k = rv::eq::clear_leaf;
            continue;
        }
        const float a = static_cast<float>(alpha(rng));
        k = ka{static_cast<float>(u(rng)) * (1 - a), static_cast<float>(u(rng)) * (1 - a),
               static_cast<float>(u(rng)) * (1 - a), a};
    }
    return out;
}

bool same_bits(const void* a, const void* b, size_t n)
{
    return std::memcmp(a, b, n) == 0;
}

// The tree over the samples of a ray `count` long starting at `first` (of `span` leaves),
// dense as the hardware computes it and sparse as the simulator does.
struct ray_case {
    int span, first, count;
};

TEST(SparseTree, GivesTheFullTreesBitsForFloatDepthAndFixedPoint)
{
    const ray_case cases[] = {{512, 0, 512}, {512, 37, 300}, {256, 255, 1},
                              {100, 3, 90},  {8, 0, 8},      {512, 500, 12}};
    const double shares[] = {0.0, 0.3, 0.9, 0.995, 1.0};
    const double alphas[][2] = {{0.0, 1e-3}, {0.999, 1.0}, {0.0, 1.0}};
    uint32_t seed = 1;
    for (const ray_case& rc : cases) {
        for (double share : shares) {
            for (const auto& range : alphas) {
                const std::vector<ka> leaves = leaves_with_holes(static_cast<size_t>(rc.count),
                                                                 share, range[0], range[1], seed++);
                rv::eq::slice_range s{};
                s.first = rc.first;
                s.step = 1;
                s.count = rc.count;
                std::vector<uint32_t> pos;
                std::vector<ka> kept;
                std::vector<kad> kept_depth, dense_depth;
                for (int j = 0; j < rc.count; ++j) {
                    const kad d{leaves[j], 0.25f * j * (1.0f - leaves[j].alpha)};
                    dense_depth.push_back(d);
                    if (same_bits(&leaves[j], &rv::eq::clear_leaf, sizeof(ka))) continue;
                    pos.push_back(static_cast<uint32_t>(rc.first + j));
                    kept.push_back(leaves[j]);
                    kept_depth.push_back(d);
                }
                auto join = [](const auto& f, const auto& b) { return rv::eq::combine(f, b); };
                std::vector<ka> scratch;
                const ka dense =
                    rv::eq::tree_composite(leaves.data(), s, rc.span, rv::eq::clear_leaf, scratch);
                std::vector<uint32_t> p = pos;
                std::vector<ka> k = kept;
                const ka sparse = rv::eq::tree_reduce_sparse(p.data(), k.data(), k.size(),
                                                             rv::eq::clear_leaf, join);
                EXPECT_TRUE(same_bits(&dense, &sparse, sizeof(ka)))
                    << "float, span " << rc.span << " first " << rc.first << " clear " << share;
                std::vector<kad> dscratch;
                const kad dd = rv::eq::tree_composite(dense_depth.data(), s, rc.span,
                                                      rv::eq::clear_depth_leaf, dscratch);
                p = pos;
                std::vector<kad> kd = kept_depth;
                const kad sd = rv::eq::tree_reduce_sparse(p.data(), kd.data(), kd.size(),
                                                          rv::eq::clear_depth_leaf, join);
                EXPECT_TRUE(same_bits(&dd, &sd, sizeof(kad))) << "depth, clear share " << share;
                for (unsigned bits : {8u, 12u, 16u}) {
                    const uint32_t one = (1u << bits) - 1;
                    std::vector<rv::eq::ka_fixed> fscratch;
                    const ka fd =
                        rv::eq::tree_composite_fixed(leaves.data(), s, rc.span, bits, fscratch);
                    p = pos;
                    std::vector<rv::eq::ka_fixed> kf;
                    for (const ka& x : kept) kf.push_back(rv::eq::fixed_leaf(x, one));
                    auto join_fixed = [one](const rv::eq::ka_fixed& f, const rv::eq::ka_fixed& b) {
                        return rv::eq::combine_fixed(f, b, one);
                    };
                    const ka fs = rv::eq::from_fixed(
                        rv::eq::tree_reduce_sparse(p.data(), kf.data(), kf.size(),
                                                   rv::eq::ka_fixed{0, 0, 0, one}, join_fixed),
                        one);
                    EXPECT_TRUE(same_bits(&fd, &fs, sizeof(ka))) << bits << " bits";
                }
            }
        }
    }
}

TEST(SparseTree, TheCompileTimeFixedNodeIsTheRuntimeOne)
{
    std::mt19937 rng(7);
    for (unsigned bits : {8u, 12u, 16u}) {
        const uint32_t one = (1u << bits) - 1;
        std::uniform_int_distribution<uint32_t> d(0, one);
        for (int i = 0; i < 20000; ++i) {
            const rv::eq::ka_fixed f{d(rng), d(rng), d(rng), d(rng)},
                b{d(rng), d(rng), d(rng), d(rng)};
            const rv::eq::ka_fixed r = rv::eq::combine_fixed(f, b, one);
            const rv::eq::ka_fixed c = bits == 8    ? rv::eq::combine_fixed<255u>(f, b)
                                       : bits == 12 ? rv::eq::combine_fixed<4095u>(f, b)
                                                    : rv::eq::combine_fixed<65535u>(f, b);
            ASSERT_TRUE(same_bits(&r, &c, sizeof r)) << bits << " bits";
        }
    }
}

TEST(FixedPoint, QuantisingWithoutLroundGivesLroundsSteps)
{
    // Every float in [0, 1] whose step is near a rounding tie, and a spread of the others.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> any(0.0f, 1.0f);
    for (unsigned bits : {8u, 12u, 16u}) {
        const uint32_t one = (1u << bits) - 1;
        for (uint32_t q = 0; q <= one; ++q) {
            const float tie = (static_cast<float>(q) + 0.5f) / static_cast<float>(one);
            float x = tie;
            for (int i = 0; i < 8; ++i) x = std::nextafter(x, 0.0f);
            for (int i = 0; i < 16; ++i, x = std::nextafter(x, 2.0f)) {
                const long want = std::lround(std::clamp(static_cast<double>(x), 0.0, 1.0) * one);
                ASSERT_EQ(rv::eq::to_fixed(x, one), static_cast<uint32_t>(want)) << x;
            }
        }
        for (int i = 0; i < 100000; ++i) {
            const float x = any(rng);
            ASSERT_EQ(rv::eq::to_fixed(x, one),
                      static_cast<uint32_t>(std::lround(static_cast<double>(x) * one)));
        }
        EXPECT_EQ(rv::eq::to_fixed(-0.5f, one), 0u);
        EXPECT_EQ(rv::eq::to_fixed(3.0f, one), one);
    }
}

std::vector<rv::eq::lut_entry> table_clear_except(size_t n, std::vector<size_t> visible)
{
    std::vector<rv::eq::lut_entry> t(n, rv::eq::lut_entry{0.5f, 0.5f, 0.5f, 1.0f, 1.0f});
    for (size_t i : visible) t[i].alpha = 0.5f;
    return t;
}

TEST(TableSummary, ARangeIsClearOnlyWithAMarginOfOneEntry)
{
    const auto t = table_clear_except(256, {100});
    rv::kernel::table_summary s;
    s.build(t.data(), t.size());
    EXPECT_TRUE(s.clean());
    EXPECT_TRUE(s.range_clear(0, 98));
    EXPECT_FALSE(s.range_clear(0, 99)) << "99 + a rounding error interpolates toward 100";
    EXPECT_FALSE(s.range_clear(101, 200)) << "101 - a rounding error reads 100";
    EXPECT_TRUE(s.range_clear(102, 1000)) << "past the table: its last entry";
    EXPECT_FALSE(s.range_clear(5, 4));
    const auto low = table_clear_except(256, {1});
    s.build(low.data(), low.size());
    EXPECT_TRUE(s.range_clear(0, 0)) << "zeros interpolate to exactly 0: no margin";
    EXPECT_FALSE(s.range_clear(0, 1));
    EXPECT_FALSE(s.range_clear(2, 9)) << "2 - a rounding error reads 1";
    s.build(t.data(), t.size());
    EXPECT_EQ(s.alpha(100.0f), 0.5f);
    EXPECT_EQ(s.alpha(99.5f), 0.75f) << "interpolated as eq::lut_lookup does";
    auto unclean = t;
    unclean[3].g = -0.0f;
    s.build(unclean.data(), unclean.size());
    EXPECT_FALSE(s.clean()) << "a sign bit makes dropping clear leaves inexact";
    unclean = t;
    unclean[7].alpha = 1.5f;
    s.build(unclean.data(), unclean.size());
    EXPECT_FALSE(s.clean());
}

// A 40 x 24 x 17 volume, zero but for one voxel: only its bricks are visible, on every
// principal axis.
struct one_voxel_banks {
    static constexpr uint32_t n[3] = {40, 24, 17};
    std::vector<uint8_t> data;
    one_voxel_banks(uint32_t x, uint32_t y, uint32_t z, uint8_t value = 200)
        : data(static_cast<size_t>(n[0]) * n[1] * n[2], 0)
    {
        data[x + n[0] * (y + static_cast<size_t>(n[1]) * z)] = value;
    }
    // Every voxel with y >= y0 holds `value` (a step along y).
    one_voxel_banks& step_in_y(uint32_t y0, uint8_t value)
    {
        for (uint32_t z = 0; z < n[2]; ++z)
            for (uint32_t y = y0; y < n[1]; ++y)
                for (uint32_t x = 0; x < n[0]; ++x)
                    data[x + n[0] * (y + static_cast<size_t>(n[1]) * z)] = value;
        return *this;
    }
    uint32_t dim(unsigned a) const { return n[a]; }
    // Slice k of axis a in host order (the plain renderer's strides).
    struct slice_view {
        const uint8_t* base;
        size_t su, sv;
        unsigned bytes;
    };
    slice_view slice(unsigned a, unsigned k) const
    {
        const size_t stride[3] = {1, n[0], static_cast<size_t>(n[0]) * n[1]};
        return {data.data() + k * stride[a], stride[rv::eq::slice_u(a)], stride[rv::eq::slice_v(a)],
                1};
    }
};

TEST(Visibility, OnlyTheBricksNearAVisibleVoxelAreVisible)
{
    const auto t = table_clear_except(256, {200});
    rv::kernel::occupancy occ;
    occ.set_table(t.data(), t.size(), 1, rv::eq::lut_indexing::value);
    const rv::kernel::executor exec(2);
    const rv::kernel::visibility* vis = occ.prepare(one_voxel_banks(21, 20, 13), 1, exec);
    ASSERT_NE(vis, nullptr);
    // x axis: the voxel's slab is 21 / 8 = 2, its brick y 16..23, z 8..15.
    EXPECT_TRUE(vis->any(0, 2, 20.5, 20.5, 13.5, 13.5));
    EXPECT_TRUE(vis->any(0, 2, 16.0, 16.0, 8.0, 8.0)) << "the brick's corner";
    EXPECT_FALSE(vis->any(0, 2, 14.0, 14.4, 13.5, 13.5)) << "the brick before in y";
    EXPECT_FALSE(vis->any(0, 1, 0, 40, 0, 40)) << "a sample reads only its own slice";
    EXPECT_FALSE(vis->any(0, 3, 0, 40, 0, 40));
    EXPECT_TRUE(vis->any(0, 2, 0, 40, 0, 40));
    EXPECT_FALSE(vis->any(0, 2, 0.0, 15.0, 0.0, 40.0)) << "the bricks before in y";
    EXPECT_TRUE(vis->any(2, 1, 21.0, 21.0, 20.0, 20.0)) << "z axis: slab 13 / 8";
    EXPECT_FALSE(vis->any(2, 1, 0.0, 15.0, 20.0, 20.0)) << "z axis: the bricks before in x";
    EXPECT_TRUE(vis->any_in_group(1, 0, 0, 40, 0, 40));
    // Indexed by differences, or with a table that is not clean, nothing may be skipped.
    occ.set_table(t.data(), t.size(), 1, rv::eq::lut_indexing::difference);
    EXPECT_EQ(occ.prepare(one_voxel_banks(21, 20, 13), 1, exec), nullptr);
    auto unclean = t;
    unclean[0].r = -0.0f;
    occ.set_table(unclean.data(), unclean.size(), 2, rv::eq::lut_indexing::value);
    EXPECT_EQ(occ.prepare(one_voxel_banks(21, 20, 13), 1, exec), nullptr);
}

// A continuous read at a brick's edge mixes the neighbour's voxels: a value between two bricks'
// ranges can be visible though neither brick's own range is (a table clear but for a band).
TEST(Visibility, ABrickIncludesTheVoxelsAcrossItsEdge)
{
    const auto t = table_clear_except(256, {100});
    rv::kernel::occupancy occ;
    occ.set_table(t.data(), t.size(), 1, rv::eq::lut_indexing::value);
    const rv::kernel::executor exec(1);
    // 200 from y = 16 on (brick 2 in y), 0 before: a read at y = 16.0 blends 15 and 16, 100.
    one_voxel_banks step(0, 0, 0, 0);
    step.step_in_y(16, 200);
    const rv::kernel::visibility* vis = occ.prepare(step, 1, exec);
    ASSERT_NE(vis, nullptr);
    EXPECT_FALSE(vis->none(0));
    EXPECT_TRUE(vis->any(0, 2, 15.6, 15.6, 13.0, 13.0)) << "brick 1 in y reads voxel 16";
    EXPECT_TRUE(vis->any(2, 1, 21.0, 21.0, 15.6, 15.6)) << "z axis: the same in v";
    // Every value of the volume (0 and 200) is clear: only the mixtures are not.
    EXPECT_FALSE(vis->any(0, 2, 0.0, 6.0, 0.0, 40.0)) << "bricks away from the step";
}

TEST(Executor, EveryItemOnceInAnyThreadCount)
{
    for (unsigned threads : {1u, 2u, 3u}) {
        const rv::kernel::executor exec(threads);
        EXPECT_EQ(exec.threads(), threads);
        std::vector<int> seen(1000, 0);
        exec.for_each(seen.size(), 7, [&](size_t a, size_t b) {
            for (size_t i = a; i < b; ++i) ++seen[i];
        });
        for (int s : seen) ASSERT_EQ(s, 1);
    }
    EXPECT_GE(rv::kernel::executor(0).threads(), 1u) << "0: every core";
}

TEST(Executor, LittleWorkRunsInOneCallAndMuchWorkOverEveryItem)
{
    const rv::kernel::executor exec(2);
    std::vector<std::pair<size_t, size_t>> calls;
    exec.for_each(1000, 7, exec.parallel_samples() - 1,
                  [&](size_t a, size_t b) { calls.emplace_back(a, b); });
    ASSERT_EQ(calls.size(), 1u) << "below the threshold: serial, one chunk";
    EXPECT_EQ(calls[0], std::make_pair(size_t{0}, size_t{1000}));
    std::vector<std::atomic<int>> seen(1000);
    std::atomic<int> chunks{0};
    exec.for_each(seen.size(), 7, exec.parallel_samples(), [&](size_t a, size_t b) {
        ++chunks;
        for (size_t i = a; i < b; ++i) ++seen[i];
    });
    for (const std::atomic<int>& s : seen) ASSERT_EQ(s.load(), 1);
    EXPECT_GT(chunks.load(), 1) << "at the threshold: split";
    const rv::kernel::executor always(2, 0);
    chunks = 0;
    always.for_each(1000, 7, 0, [&](size_t, size_t) { ++chunks; });
    EXPECT_GT(chunks.load(), 1) << "threshold 0: split whatever the work";
}

} // namespace
