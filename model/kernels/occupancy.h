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
#include <cstddef>
#include <cstdint>
#include <cstring>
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
        return query(m_bits[axis], axis, slab, u0, u1, v0, v1);
    }
    // The same for the group of k_slab_group slabs `group`.
    bool any_in_group(unsigned axis, uint32_t group, double u0, double u1, double v0,
                      double v1) const
    {
        return query(m_group_bits[axis], axis, group, u0, u1, v0, v1);
    }
    // No brick of `axis`'s grid is visible: no sample of a ray of that principal axis can give
    // a leaf that is not clear.
    bool none(unsigned axis) const { return m_none[axis]; }

private:
    uint32_t m_bricks[3] = {0, 0, 0};
    // Per axis a: for each slab, for each row of bricks along v, one bit per brick along u
    // (bit i % 64 of word i / 64 of the row): whether it is visible. A ray's test reads one
    // word or a few of the rows it crosses (a table of a few tens of KiB per axis, which stays
    // in the cache, where a summed-area table's four corners missed it).
    std::vector<uint64_t> m_bits[3];
    std::vector<uint64_t> m_group_bits[3]; // the same per group of slabs: their union
    uint32_t m_words[3] = {0, 0, 0};       // words per row, per axis
    bool m_none[3] = {false, false, false};
    bool query(const std::vector<uint64_t>& bits, unsigned axis, uint32_t layer, double u0,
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

inline bool visibility::query(const std::vector<uint64_t>& bits, unsigned axis, uint32_t layer,
                              double u0, double u1, double v0, double v1) const
{
    const unsigned u = eq::slice_u(axis), v = eq::slice_v(axis);
    const uint32_t nu = m_bricks[u], nv = m_bricks[v], words = m_words[axis];
    // floor(p / side) clamped to the bricks: for p >= 0 the conversion truncates as floor does,
    // and below 0 (or NaN) it is brick 0 either way.
    auto brick = [](double p, uint32_t n) {
        const double b = p * (1.0 / k_brick_side);
        return !(b >= 0) ? 0u : b >= n ? n - 1 : static_cast<uint32_t>(b);
    };
    const uint32_t i0 = brick(u0, nu), i1 = brick(u1, nu);
    const uint32_t j0 = brick(v0, nv), j1 = brick(v1, nv);
    const uint64_t* rows = bits.data() + (static_cast<size_t>(layer) * nv) * words;
    const uint32_t w0 = i0 / 64, w1 = i1 / 64;
    const uint64_t first = ~uint64_t{0} << (i0 % 64), last = ~uint64_t{0} >> (63 - i1 % 64);
    for (uint32_t j = j0; j <= j1; ++j) {
        const uint64_t* row = rows + static_cast<size_t>(j) * words;
        if (w0 == w1) {
            if ((row[w0] & first & last) != 0) return true;
            continue;
        }
        if ((row[w0] & first) != 0 || (row[w1] & last) != 0) return true;
        for (uint32_t w = w0 + 1; w < w1; ++w)
            if (row[w] != 0) return true;
    }
    return false;
}

namespace detail {

// One voxel of type T (little-endian, as decode_voxel reads it) at p.
template <class T>
inline T stored_voxel(const uint8_t* p)
{
    if constexpr (sizeof(T) == 1) {
        return p[0];
    } else {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        T v;
        std::memcpy(&v, p, sizeof v);
        return v;
#else
        return static_cast<T>(p[0] | (p[1] << 8));
#endif
    }
}

// lo[i] = min(lo[i], row[i]), hi[i] = max(hi[i], row[i]) over a row of n voxels `stride` bytes
// apart: contiguous rows (the common case) in a loop the compiler vectorises.
template <class T>
void fold_row(const uint8_t* row, uint32_t n, size_t stride, T* lo, T* hi)
{
    if (stride == sizeof(T)) {
        for (uint32_t i = 0; i < n; ++i) {
            const T v = stored_voxel<T>(row + static_cast<size_t>(i) * sizeof(T));
            lo[i] = v < lo[i] ? v : lo[i];
            hi[i] = v > hi[i] ? v : hi[i];
        }
        return;
    }
    for (uint32_t i = 0; i < n; ++i) {
        const T v = stored_voxel<T>(row + static_cast<size_t>(i) * stride);
        lo[i] = v < lo[i] ? v : lo[i];
        hi[i] = v > hi[i] ? v : hi[i];
    }
}

// Voxels [first, end) of brick b along a dimension of n voxels: the brick's 8 and, with an
// apron, one on each side.
inline void brick_extent(uint32_t b, uint32_t n, bool apron, uint32_t& first, uint32_t& end)
{
    first = b * k_brick_side;
    end = std::min(n, first + k_brick_side);
    if (apron) {
        if (first > 0) --first;
        if (end < n) ++end;
    }
}

// The bounds of every brick of layer bq, over three dimensions: c along the rows (row(ip, iq)
// points at voxel 0 of row (ip, iq), its voxels `stride` bytes apart), then p and q. apron[d]:
// the bricks include one voxel across their faces along d. store(bc, bp, lo, hi) takes each.
// Each row is folded into a row-long accumulator (vectorised), then each brick's stretch of it
// is reduced: every voxel is read about once per brick it bounds.
template <class T, class Row, class Store>
void brick_layer_bounds(const Row& row, size_t stride, const uint32_t n[3], const bool apron[3],
                        uint32_t bq, std::vector<T>& lo, std::vector<T>& hi, const Store& store)
{
    const uint32_t bricks_c = (n[0] + k_brick_side - 1) / k_brick_side;
    const uint32_t bricks_p = (n[1] + k_brick_side - 1) / k_brick_side;
    uint32_t q0, q1;
    brick_extent(bq, n[2], apron[2], q0, q1);
    lo.resize(n[0]);
    hi.resize(n[0]);
    for (uint32_t bp = 0; bp < bricks_p; ++bp) {
        uint32_t p0, p1;
        brick_extent(bp, n[1], apron[1], p0, p1);
        std::fill(lo.begin(), lo.end(), static_cast<T>(~T{0}));
        std::fill(hi.begin(), hi.end(), T{0});
        for (uint32_t iq = q0; iq < q1; ++iq)
            for (uint32_t ip = p0; ip < p1; ++ip)
                fold_row<T>(row(ip, iq), n[0], stride, lo.data(), hi.data());
        for (uint32_t bc = 0; bc < bricks_c; ++bc) {
            uint32_t c0, c1;
            brick_extent(bc, n[0], apron[0], c0, c1);
            T l = lo[c0], h = hi[c0];
            for (uint32_t i = c0 + 1; i < c1; ++i) {
                l = std::min(l, lo[i]);
                h = std::max(h, hi[i]);
            }
            store(bc, bp, l, h);
        }
    }
}

} // namespace detail

template <class Banks>
void brick_grid::build(const Banks& banks, unsigned axis, const executor& exec)
{
    const uint32_t n[3] = {banks.dim(0), banks.dim(1), banks.dim(2)};
    for (unsigned a = 0; a < 3; ++a) m_bricks[a] = (n[a] + k_brick_side - 1) / k_brick_side;
    const size_t count = static_cast<size_t>(m_bricks[0]) * m_bricks[1] * m_bricks[2];
    m_lo.assign(count, 0);
    m_hi.assign(count, 0);
    const unsigned u = eq::slice_u(axis), v = eq::slice_v(axis);
    const auto first = banks.slice(axis, 0);
    const unsigned bytes = first.bytes;
    // The rows run along the dimension whose voxels lie next to each other: u in the nodes'
    // banks (each slice contiguous along u); along the axis itself in the host's order for the
    // x axis (u = y, v = z there), when the slices are evenly spaced in one block.
    bool along_axis = false;
    ptrdiff_t axis_stride = 0;
    if (first.su != bytes && n[axis] > 1) {
        axis_stride = banks.slice(axis, 1).base - first.base;
        along_axis = axis_stride == static_cast<ptrdiff_t>(bytes);
        for (uint32_t k = 2; along_axis && k < n[axis]; ++k)
            along_axis = banks.slice(axis, k).base == first.base + k * axis_stride;
    }
    // Dimensions c (along the rows), p, q (q: one layer of bricks per task, written by it alone).
    const unsigned dim_of[3] = {along_axis ? axis : u, along_axis ? u : v, along_axis ? v : axis};
    const uint32_t nd[3] = {n[dim_of[0]], n[dim_of[1]], n[dim_of[2]]};
    // A sample reads only its own slice: the apron is in u and v only.
    const bool apron[3] = {dim_of[0] != axis, dim_of[1] != axis, dim_of[2] != axis};
    auto row = [&](uint32_t ip, uint32_t iq) -> const uint8_t* {
        if (along_axis) return first.base + ip * first.su + iq * first.sv;
        const auto slice = banks.slice(axis, iq);
        return slice.base + static_cast<size_t>(ip) * slice.sv;
    };
    const size_t stride = along_axis ? bytes : first.su;
    exec.for_each(m_bricks[dim_of[2]], 1, [&](size_t b0, size_t b1) {
        std::vector<uint16_t> lo16, hi16;
        std::vector<uint8_t> lo8, hi8;
        for (size_t layer = b0; layer < b1; ++layer) {
            const uint32_t bq = static_cast<uint32_t>(layer);
            auto store = [&](uint32_t bc, uint32_t bp, uint32_t l, uint32_t h) {
                uint32_t at[3];
                at[dim_of[0]] = bc;
                at[dim_of[1]] = bp;
                at[dim_of[2]] = bq;
                const size_t b = index(at[0], at[1], at[2]);
                m_lo[b] = l;
                m_hi[b] = h;
            };
            if (bytes == 2)
                detail::brick_layer_bounds<uint16_t>(row, stride, nd, apron, bq, lo16, hi16, store);
            else
                detail::brick_layer_bounds<uint8_t>(row, stride, nd, apron, bq, lo8, hi8, store);
        }
    });
}

} // namespace rv::kernel

#endif
