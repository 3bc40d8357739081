// SPDX-License-Identifier: MIT
// The acceleration's brick bounds (kernels/occupancy.h, docs/design.md "Simulation speed"): each
// brick's smallest and largest value over its voxels and a one-voxel apron in u and v, whatever
// the banks' layout (the nodes' slices contiguous along u, the host's order, strided rows),
// against the definition computed voxel by voxel; visibility rows of several words.
#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/sampling.h"
#include "kernels/executor.h"
#include "kernels/occupancy.h"

namespace {

// A volume of n[0] x n[1] x n[2] voxels of `bytes` bytes (little-endian), random values.
struct test_volume {
    uint32_t n[3];
    unsigned bytes;
    std::vector<uint32_t> value; // x fastest
    test_volume(uint32_t nx, uint32_t ny, uint32_t nz, unsigned b, uint32_t seed)
        : n{nx, ny, nz}, bytes(b), value(static_cast<size_t>(nx) * ny * nz)
    {
        std::mt19937 rng(seed);
        // Mostly one value, so that a brick's bounds come from few voxels (an apron voxel or a
        // corner can decide them).
        std::uniform_int_distribution<uint32_t> any(0, b == 2 ? 65535 : 255), pick(0, 99);
        for (uint32_t& v : value) v = pick(rng) < 90 ? 7 : any(rng);
    }
    uint32_t at(uint32_t x, uint32_t y, uint32_t z) const
    {
        return value[x + n[0] * (y + static_cast<size_t>(n[1]) * z)];
    }
};

struct slice_view {
    const uint8_t* base;
    size_t su, sv;
    unsigned bytes;
};

// The volume stored for axis a's slices: `layout` host (one block in x-fastest order), nodes
// (each slice its own block, contiguous along u) or padded (each slice its own block, its
// voxels `pad` bytes apart along u: rows that are not contiguous).
enum class layout { host, nodes, padded };

struct test_banks {
    const test_volume& vol;
    layout kind;
    size_t pad = 3;
    std::vector<uint8_t> host;
    std::vector<std::vector<uint8_t>> slices[3];

    test_banks(const test_volume& v, layout l) : vol(v), kind(l)
    {
        const unsigned b = v.bytes;
        if (l == layout::host) {
            host.resize(v.value.size() * b);
            for (size_t i = 0; i < v.value.size(); ++i) put(host.data() + i * b, v.value[i]);
            return;
        }
        const size_t su = l == layout::nodes ? b : pad * b;
        for (unsigned a = 0; a < 3; ++a) {
            const unsigned u = rv::eq::slice_u(a), w = rv::eq::slice_v(a);
            slices[a].resize(v.n[a]);
            for (uint32_t k = 0; k < v.n[a]; ++k) {
                std::vector<uint8_t>& s = slices[a][k];
                s.assign(su * v.n[u] * v.n[w], 0xAB);
                for (uint32_t iv = 0; iv < v.n[w]; ++iv)
                    for (uint32_t iu = 0; iu < v.n[u]; ++iu) {
                        uint32_t p[3];
                        p[a] = k;
                        p[u] = iu;
                        p[w] = iv;
                        put(s.data() + iu * su + iv * su * v.n[u], v.at(p[0], p[1], p[2]));
                    }
            }
        }
    }
    void put(uint8_t* p, uint32_t value) const
    {
        p[0] = static_cast<uint8_t>(value);
        if (vol.bytes == 2) p[1] = static_cast<uint8_t>(value >> 8);
    }
    uint32_t dim(unsigned a) const { return vol.n[a]; }
    slice_view slice(unsigned a, unsigned k) const
    {
        const unsigned b = vol.bytes;
        if (kind == layout::host) {
            const size_t stride[3] = {b, b * vol.n[0],
                                      b * static_cast<size_t>(vol.n[0]) * vol.n[1]};
            return {host.data() + k * stride[a], stride[rv::eq::slice_u(a)],
                    stride[rv::eq::slice_v(a)], b};
        }
        const size_t su = kind == layout::nodes ? b : pad * b;
        return {slices[a][k].data(), su, su * vol.n[rv::eq::slice_u(a)], b};
    }
};

// Brick (b[0], b[1], b[2])'s bounds for `axis` by definition: voxels of the brick, and one more
// on each side along u and v.
void expected_bounds(const test_volume& v, unsigned axis, const uint32_t b[3], uint32_t& lo,
                     uint32_t& hi)
{
    uint32_t first[3], end[3];
    for (unsigned d = 0; d < 3; ++d) {
        const uint32_t side = rv::kernel::k_brick_side;
        const bool apron = d != axis;
        first[d] = b[d] * side;
        end[d] = std::min(v.n[d], first[d] + side);
        if (apron && first[d] > 0) --first[d];
        if (apron && end[d] < v.n[d]) ++end[d];
    }
    lo = UINT32_MAX;
    hi = 0;
    for (uint32_t z = first[2]; z < end[2]; ++z)
        for (uint32_t y = first[1]; y < end[1]; ++y)
            for (uint32_t x = first[0]; x < end[0]; ++x) {
                lo = std::min(lo, v.at(x, y, z));
                hi = std::max(hi, v.at(x, y, z));
            }
}

} // namespace

TEST(BrickGrid, BoundsAreTheBricksAndTheirApronInEveryLayout)
{
    struct shape {
        uint32_t x, y, z;
    };
    const shape shapes[] = {{17, 9, 23}, {8, 8, 8}, {1, 5, 12}, {33, 16, 2}, {40, 1, 1}};
    uint32_t seed = 1;
    for (const shape& sh : shapes) {
        for (unsigned bytes : {1u, 2u}) {
            const test_volume vol(sh.x, sh.y, sh.z, bytes, seed++);
            for (layout l : {layout::host, layout::nodes, layout::padded}) {
                const test_banks banks(vol, l);
                for (unsigned threads : {1u, 2u}) {
                    const rv::kernel::executor exec(threads);
                    for (unsigned axis = 0; axis < 3; ++axis) {
                        rv::kernel::brick_grid g;
                        g.build(banks, axis, exec);
                        ASSERT_TRUE(g.built());
                        uint32_t b[3];
                        for (b[2] = 0; b[2] < g.bricks(2); ++b[2])
                            for (b[1] = 0; b[1] < g.bricks(1); ++b[1])
                                for (b[0] = 0; b[0] < g.bricks(0); ++b[0]) {
                                    uint32_t lo, hi;
                                    expected_bounds(vol, axis, b, lo, hi);
                                    const size_t i = g.index(b[0], b[1], b[2]);
                                    ASSERT_EQ(g.lo(i), lo)
                                        << sh.x << "x" << sh.y << "x" << sh.z << " bytes " << bytes
                                        << " layout " << static_cast<int>(l) << " axis " << axis
                                        << " brick " << b[0] << "," << b[1] << "," << b[2];
                                    ASSERT_EQ(g.hi(i), hi);
                                }
                    }
                }
            }
        }
    }
}

// More than 64 bricks along u: visibility's rows span several 64-bit words (a volume more than
// 512 voxels wide), and a test may cross words or cover one whole between its ends.
TEST(Visibility, RowsOfSeveralWordsAnswerAcrossTheirWords)
{
    std::vector<rv::eq::lut_entry> table(256, rv::eq::lut_entry{0.5f, 0.5f, 0.5f, 1.0f, 1.0f});
    table[200].alpha = 0.5f; // only value 200 is visible
    auto volume_with = [](std::initializer_list<uint32_t> xs) {
        test_volume v(1100, 16, 16, 1, 3); // 138 bricks along x: 3 words a row
        std::fill(v.value.begin(), v.value.end(), 0u);
        for (uint32_t x : xs) v.value[x + 1100 * (5 + 16 * 5)] = 200; // (x, 5, 5)
        return v;
    };
    const rv::kernel::executor exec(1);
    {
        const test_volume v = volume_with({700, 1030}); // bricks 87 (word 1) and 128 (word 2)
        const test_banks banks(v, layout::host);
        rv::kernel::occupancy occ;
        occ.set_table(table.data(), table.size(), 1, rv::eq::lut_indexing::value);
        const rv::kernel::visibility* vis = occ.prepare(banks, 1, exec);
        ASSERT_NE(vis, nullptr);
        for (unsigned axis : {1u, 2u}) { // u is x for both
            EXPECT_TRUE(vis->any(axis, 0, 690.0, 710.0, 0.0, 15.0)) << axis;
            EXPECT_TRUE(vis->any(axis, 0, 1028.0, 1028.0, 4.0, 6.0)) << axis << ": word 2";
            EXPECT_FALSE(vis->any(axis, 0, 0.0, 680.0, 0.0, 15.0)) << axis << ": words 0 and 1";
            EXPECT_FALSE(vis->any(axis, 0, 720.0, 1015.0, 0.0, 15.0)) << axis;
            EXPECT_FALSE(vis->any(axis, 0, 690.0, 710.0, 12.0, 15.0)) << axis << ": another v";
            EXPECT_FALSE(vis->any(axis, 1, 690.0, 710.0, 0.0, 15.0)) << axis << ": another slab";
            EXPECT_TRUE(vis->any_in_group(axis, 0, 0.0, 1099.0, 0.0, 15.0)) << axis;
        }
    }
    for (bool with_voxel : {true, false}) {
        // Only word 1 holds a visible brick: a test from word 0 to word 2 finds it in between.
        const test_volume v = with_voxel ? volume_with({700}) : volume_with({});
        const test_banks banks(v, layout::host);
        rv::kernel::occupancy occ;
        occ.set_table(table.data(), table.size(), 1, rv::eq::lut_indexing::value);
        const rv::kernel::visibility* vis = occ.prepare(banks, 1, exec);
        ASSERT_NE(vis, nullptr);
        EXPECT_EQ(vis->any(2, 0, 100.0, 1099.0, 0.0, 15.0), with_voxel);
        EXPECT_EQ(vis->any(1, 0, 100.0, 1099.0, 0.0, 15.0), with_voxel);
        EXPECT_EQ(vis->none(2), !with_voxel);
    }
}
