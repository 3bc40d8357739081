// SPDX-License-Identifier: MIT
// The simulator's acceleration structure (docs/design.md, "Simulation speed"): what the
// functional model may leave uncomputed because it cannot change the image. Not a part of the
// machine: every node still reads every cycle in the timing, the counts and the trace.
// - brick_grid: the volume's smallest and largest value in each brick of 8^3 voxels, from the
//   banks of one axis (each principal axis reads its own banks, so each gets its own grid:
//   nothing assumes the three copies agree). A sample on slice k reads only slice k, the voxels
//   within half a voxel of its point in u and v (the 4 of a bilinear read), so the bricks of
//   its slab within that margin bound everything it reads;
// - table_summary: which c/alpha-LUT entries are clear (transparency exactly 1: their leaf is
//   exactly (0, 0, 0, 1), the identity of eq. (4)), and whether the table is "clean" (every
//   component finite and without a sign bit), which makes dropping clear leaves exact;
// - visibility: per principal axis, per slab of 8 slices, a summed-area table of the bricks
//   that hold a value whose entry is not clear. A pre-integrated table's entry belongs to a
//   pair of samples on neighbouring slices, which may lie in neighbouring bricks, and a segment
//   between two clear values can be opaque (it passes the values between them): there a brick
//   counts as visible unless every pair of values within it and its 26 neighbours is clear.
// SystemC-free: the VMU beam and the plain renderer use it.
#ifndef RV_MODEL_KERNELS_OCCUPANCY_H
#define RV_MODEL_KERNELS_OCCUPANCY_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "common/lut.h"
#include "common/sampling.h"
#include "common/volume_view.h"
#include "kernels/executor.h"

namespace rv::kernel {

constexpr unsigned k_brick_side = 8;
// Slabs are also tested in groups (a coarser level): a ray skips a group's 32 slices at once.
constexpr unsigned k_slab_group = 4;

class brick_grid {
public:
    // From the banks of `axis` (banks.slice(axis, k): a kernel::detail::slice_ref-like view of
    // slice k, the layout of vmu_kernel.h). Each brick's bounds include a one-voxel apron in u
    // and v: a bilinear read near a brick's edge mixes the neighbour's voxels.
    template <class Banks>
    void build(const Banks& banks, unsigned axis, const executor& exec);
    bool built() const { return !m_lo.empty(); }
    uint32_t bricks(unsigned a) const { return m_bricks[a]; }
    // Bounds of brick (bx, by, bz).
    uint32_t lo(size_t brick) const { return m_lo[brick]; }
    uint32_t hi(size_t brick) const { return m_hi[brick]; }
    size_t index(uint32_t bx, uint32_t by, uint32_t bz) const
    {
        return bx + static_cast<size_t>(m_bricks[0]) * (by + static_cast<size_t>(m_bricks[1]) * bz);
    }

private:
    // A row of n stored voxels `stride` bytes apart into its bricks (first_brick, +
    // brick_step, ...), each also taking the voxel on either side of it (the apron).
    void add_row(const uint8_t* row, uint32_t n, size_t stride, unsigned bytes, size_t first_brick,
                 size_t brick_step);
    uint32_t m_bricks[3] = {0, 0, 0};
    std::vector<uint32_t> m_lo, m_hi;
};

class table_summary {
public:
    // `pair`: the table is pre-integrated (eq::k_pair_entries entries, else it is not clean).
    void build(const eq::lut_entry* entries, size_t count, bool pair = false);
    size_t entries() const { return m_alpha.size(); }
    bool clean() const { return m_clean; }
    bool pair() const { return m_pair; }
    // Every entry a value in [lo, hi] can interpolate from (one more on each side, against the
    // reads' rounding, except at 0, which a read of zeros gives exactly) is clear; for a pair
    // table, every entry of two such values.
    bool range_clear(uint32_t lo, uint32_t hi) const;
    // The transparency at a fractional index, exactly as eq::lut_lookup interpolates it.
    float alpha(float index) const
    {
        const eq::lut_position at = eq::lut_position_of(m_alpha.size(), index);
        if (at.f == 0.0f) return m_alpha[at.i0];
        return eq::lut_mix(m_alpha[at.i0], m_alpha[at.i1], at.f);
    }
    // Sample j's transparency, exactly as eq::sample_entry gives it.
    float alpha(eq::lut_indexing indexing, const float* values, int j) const
    {
        if (indexing == eq::lut_indexing::pair)
            return eq::pair_alpha(m_entries, eq::pair_of(values, j));
        return alpha(eq::lut_index(indexing, values, j));
    }

private:
    bool m_clean = false, m_pair = false;
    const eq::lut_entry* m_entries = nullptr; // the unit's table (pair_alpha reads it)
    std::vector<float> m_alpha;
    std::vector<uint32_t> m_not_clear_before; // 1-D: entries not clear in [0, i)
    // Pair: the summed-area table of entries not clear, (side + 1)^2, [f][b] over [0, f) x [0, b).
    std::vector<uint32_t> m_not_clear_sat;
};

class visibility {
public:
    // Axis a's slabs from grid[a].
    void build(const brick_grid (&grid)[3], const table_summary& table, const executor& exec);
    // Whether a brick of slab `slab` along `axis`, with u in [u0, u1] and v in [v0, v1] (voxel
    // coordinates, clamped to the volume), can hold a sample whose leaf is not clear.
    bool any(unsigned axis, uint32_t slab, double u0, double u1, double v0, double v1) const
    {
        return query(m_sat[axis], axis, slab, u0, u1, v0, v1);
    }
    // The same for the group of k_slab_group slabs `group`.
    bool any_in_group(unsigned axis, uint32_t group, double u0, double u1, double v0,
                      double v1) const
    {
        return query(m_group_sat[axis], axis, group, u0, u1, v0, v1);
    }
    // No brick of `axis`'s grid is visible: no sample of a ray of that principal axis can give
    // a leaf that is not clear.
    bool none(unsigned axis) const { return m_none[axis]; }

private:
    uint32_t m_bricks[3] = {0, 0, 0};
    // Per axis a: for each slab, the summed-area table over (bu, bv) (u, v the other two axes,
    // lower first) of visible bricks, (nu + 1) x (nv + 1) entries.
    std::vector<uint32_t> m_sat[3];
    std::vector<uint32_t> m_group_sat[3]; // the same, per group of slabs
    bool m_none[3] = {false, false, false};
    bool query(const std::vector<uint32_t>& sat, unsigned axis, uint32_t layer, double u0,
               double u1, double v0, double v1) const;
};

// The three above, kept up to date with the volume and the table they were made for: the VMU
// beam asks it which slabs to read, the LUT whether it may drop clear leaves. `volume` and
// `table` are versions (any change of the data must change them).
class occupancy {
public:
    // The LUT's table as its unit holds it now (not copied; valid until the next call).
    void set_table(const eq::lut_entry* entries, size_t count, uint64_t version,
                   eq::lut_indexing indexing)
    {
        const bool pair_changed =
            (indexing == eq::lut_indexing::pair) != (m_indexing == eq::lut_indexing::pair);
        m_entries = entries;
        m_count = count;
        m_indexing = indexing;
        if (version != m_table_version || !m_table_built || pair_changed) {
            m_table_version = version;
            m_table_built = false;
        }
    }
    eq::lut_indexing indexing() const { return m_indexing; }
    // Forget the table's summary (its contents may have changed under the same version).
    void invalidate_table() { m_table_built = false; }
    // The table's summary (rebuilt if the table changed).
    const table_summary& table()
    {
        if (!m_table_built) {
            m_table.build(m_entries, m_count, m_indexing == eq::lut_indexing::pair);
            m_table_built = true;
            m_vis_stale = true;
        }
        return m_table;
    }
    // The visible slabs for the volume `banks` hold, or null where skipping is not exact (a
    // table that is not clean, or indexed by differences: a difference is of no brick).
    template <class Banks>
    const visibility* prepare(const Banks& banks, uint64_t volume, const executor& exec)
    {
        const table_summary& t = table();
        if (!t.clean() || m_indexing == eq::lut_indexing::difference) return nullptr;
        if (!m_grid[0].built() || volume != m_volume_version) {
            for (unsigned a = 0; a < 3; ++a) m_grid[a].build(banks, a, exec);
            m_volume_version = volume;
            m_vis_stale = true;
        }
        if (m_vis_stale) {
            m_vis.build(m_grid, t, exec);
            m_vis_stale = false;
        }
        return &m_vis;
    }

private:
    const eq::lut_entry* m_entries = nullptr;
    size_t m_count = 0;
    eq::lut_indexing m_indexing = eq::lut_indexing::value;
    uint64_t m_table_version = 0, m_volume_version = 0;
    bool m_table_built = false, m_vis_stale = true;
    table_summary m_table;
    brick_grid m_grid[3]; // from each axis's banks
    visibility m_vis;
};

inline bool visibility::query(const std::vector<uint32_t>& sat, unsigned axis, uint32_t layer,
                              double u0, double u1, double v0, double v1) const
{
    const unsigned u = eq::slice_u(axis), v = eq::slice_v(axis);
    const uint32_t nu = m_bricks[u], nv = m_bricks[v], w = nu + 1;
    auto brick = [](double p, uint32_t n) {
        const double b = std::floor(p * (1.0 / k_brick_side));
        return !(b >= 0) ? 0u : b >= n ? n - 1 : static_cast<uint32_t>(b);
    };
    const uint32_t i0 = brick(u0, nu), i1 = brick(u1, nu) + 1;
    const uint32_t j0 = brick(v0, nv), j1 = brick(v1, nv) + 1;
    const uint32_t* s = sat.data() + static_cast<size_t>(layer) * w * (nv + 1);
    return s[i1 + w * j1] - s[i0 + w * j1] - s[i1 + w * j0] + s[i0 + w * j0] != 0;
}

template <class Banks>
void brick_grid::build(const Banks& banks, unsigned axis, const executor& exec)
{
    const uint32_t n[3] = {banks.dim(0), banks.dim(1), banks.dim(2)};
    for (unsigned a = 0; a < 3; ++a) m_bricks[a] = (n[a] + k_brick_side - 1) / k_brick_side;
    const size_t count = static_cast<size_t>(m_bricks[0]) * m_bricks[1] * m_bricks[2];
    m_lo.assign(count, UINT32_MAX);
    m_hi.assign(count, 0);
    const unsigned u = eq::slice_u(axis), v = eq::slice_v(axis);
    uint32_t unit[3] = {0, 0, 0};
    unit[u] = 1;
    const size_t step = index(unit[0], unit[1], unit[2]); // between neighbouring bricks in u
    // One layer of bricks along the axis per task: its bricks are written by that task alone
    // (the apron is in u and v only: a sample reads only its own slice).
    exec.for_each(m_bricks[axis], 1, [&](size_t b0, size_t b1) {
        for (size_t layer = b0; layer < b1; ++layer) {
            const uint32_t k_end = std::min<uint32_t>(n[axis], (layer + 1) * k_brick_side);
            for (uint32_t k = static_cast<uint32_t>(layer) * k_brick_side; k < k_end; ++k) {
                const auto slice = banks.slice(axis, k);
                for (uint32_t iv = 0; iv < n[v]; ++iv) {
                    // Row iv belongs to its brick in v and, on a brick's edge, to the apron of
                    // the neighbour across it.
                    const uint32_t bv = iv / k_brick_side;
                    uint32_t rows[3] = {bv, bv, bv};
                    if (iv % k_brick_side == 0 && bv > 0) rows[1] = bv - 1;
                    if ((iv + 1) % k_brick_side == 0 && bv + 1 < m_bricks[v]) rows[2] = bv + 1;
                    const uint8_t* row = slice.base + static_cast<size_t>(iv) * slice.sv;
                    for (int r = 0; r < 3; ++r) {
                        if (r > 0 && rows[r] == bv) continue;
                        uint32_t at[3];
                        at[axis] = static_cast<uint32_t>(layer);
                        at[u] = 0;
                        at[v] = rows[r];
                        add_row(row, n[u], slice.su, slice.bytes, index(at[0], at[1], at[2]), step);
                    }
                }
            }
        }
    });
}

} // namespace rv::kernel

#endif
