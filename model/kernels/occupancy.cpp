// SPDX-License-Identifier: MIT
// The simulator's acceleration structure: brick bounds, clear LUT entries, visible bricks per
// slab (occupancy.h).
#include "kernels/occupancy.h"

#include <cmath>

#include "common/sampling.h"

namespace rv::kernel {

namespace {

bool no_sign_and_finite(float x)
{
    return std::isfinite(x) && !std::signbit(x);
}

} // namespace

void table_summary::build(const eq::lut_entry* entries, size_t count, bool pair)
{
    m_entries = entries;
    m_pair = pair;
    m_alpha.resize(count);
    m_not_clear_before.assign(count + 1, 0);
    m_clean = count != 0 && (!pair || count == eq::k_pair_entries);
    for (size_t i = 0; i < count; ++i) {
        const eq::lut_entry& e = entries[i];
        m_alpha[i] = e.alpha;
        // Clean: K = c (1 - alpha) and every node of eq. (4) stay >= +0, so joining an exact
        // (+0, +0, +0, 1) leaf gives the other operand bit for bit.
        m_clean = m_clean && no_sign_and_finite(e.r) && no_sign_and_finite(e.g) &&
                  no_sign_and_finite(e.b) && no_sign_and_finite(e.alpha) && e.alpha <= 1.0f;
        m_not_clear_before[i + 1] = m_not_clear_before[i] + (e.alpha == 1.0f ? 0 : 1);
    }
    m_not_clear_sat.clear();
    if (!pair || !m_clean) return;
    constexpr size_t n = eq::k_pair_side, w = n + 1;
    m_not_clear_sat.assign(w * w, 0);
    for (size_t f = 0; f < n; ++f) {
        for (size_t b = 0; b < n; ++b) {
            const uint32_t here = m_alpha[f * n + b] == 1.0f ? 0 : 1;
            m_not_clear_sat[(f + 1) * w + b + 1] = here + m_not_clear_sat[f * w + b + 1] +
                                                   m_not_clear_sat[(f + 1) * w + b] -
                                                   m_not_clear_sat[f * w + b];
        }
    }
}

bool table_summary::range_clear(uint32_t lo, uint32_t hi) const
{
    if (m_alpha.empty() || lo > hi) return false;
    const uint32_t top = static_cast<uint32_t>((m_pair ? eq::k_pair_side : m_alpha.size()) - 1);
    // Indices past the table clamp to its last entry. A bilinear read of values in [lo, hi] can
    // round an ulp past either end, into the neighbouring entry; but a read of zeros is exactly
    // 0 (so empty space needs no margin).
    lo = std::min(lo, top);
    hi = std::min(hi, top);
    const uint32_t a = lo > 0 ? lo - 1 : 0;
    const uint32_t b = hi > 0 ? std::min(hi + 1, top) : 0;
    if (!m_pair) return m_not_clear_before[b + 1] == m_not_clear_before[a];
    if (m_not_clear_sat.empty()) return false; // not clean: nothing is skipped
    // Entries [a, b] x [a, b]: every (front, back) of two values in the range.
    constexpr size_t w = eq::k_pair_side + 1;
    const auto& s = m_not_clear_sat;
    return s[(b + 1) * w + b + 1] - s[a * w + b + 1] - s[(b + 1) * w + a] + s[a * w + a] == 0;
}

namespace {

// A pair table's bounds of each brick: the union over it and its 26 neighbours (a sample and
// the one before it, on the neighbouring slice and at most a voxel and a half away in u and v,
// lie in the same or neighbouring bricks).
void neighbourhood_bounds(const brick_grid& g, std::vector<uint32_t>& lo, std::vector<uint32_t>& hi)
{
    const uint32_t n[3] = {g.bricks(0), g.bricks(1), g.bricks(2)};
    const size_t count = static_cast<size_t>(n[0]) * n[1] * n[2];
    lo.assign(count, UINT32_MAX);
    hi.assign(count, 0);
    for (uint32_t z = 0; z < n[2]; ++z)
        for (uint32_t y = 0; y < n[1]; ++y)
            for (uint32_t x = 0; x < n[0]; ++x) {
                const size_t at = g.index(x, y, z);
                for (uint32_t c = z > 0 ? z - 1 : 0; c <= std::min(z + 1, n[2] - 1); ++c)
                    for (uint32_t b = y > 0 ? y - 1 : 0; b <= std::min(y + 1, n[1] - 1); ++b)
                        for (uint32_t a = x > 0 ? x - 1 : 0; a <= std::min(x + 1, n[0] - 1); ++a) {
                            const size_t o = g.index(a, b, c);
                            lo[at] = std::min(lo[at], g.lo(o));
                            hi[at] = std::max(hi[at], g.hi(o));
                        }
            }
}

} // namespace

void visibility::build(const brick_grid (&grid)[3], const table_summary& table,
                       const executor& exec)
{
    for (unsigned a = 0; a < 3; ++a) m_bricks[a] = grid[0].bricks(a);
    exec.for_each(3, 1, [&](size_t a0, size_t a1) {
        for (size_t a = a0; a < a1; ++a) {
            const brick_grid& g = grid[a];
            const unsigned u = eq::slice_u(static_cast<unsigned>(a));
            const unsigned v = eq::slice_v(static_cast<unsigned>(a));
            const uint32_t nu = m_bricks[u], nv = m_bricks[v];
            std::vector<uint32_t> pair_lo, pair_hi;
            if (table.pair()) neighbourhood_bounds(g, pair_lo, pair_hi);
            auto clear = [&](size_t b) {
                return table.pair() ? table.range_clear(pair_lo[b], pair_hi[b])
                                    : table.range_clear(g.lo(b), g.hi(b));
            };
            const uint32_t words = (nu + 63) / 64;
            m_words[a] = words;
            const size_t plane = static_cast<size_t>(nv) * words;
            std::vector<uint64_t>& bits = m_bits[a];
            bits.assign(static_cast<size_t>(m_bricks[a]) * plane, 0);
            const uint32_t groups = (m_bricks[a] + k_slab_group - 1) / k_slab_group;
            std::vector<uint64_t>& group_bits = m_group_bits[a];
            group_bits.assign(groups * plane, 0);
            uint32_t visible = 0;
            for (uint32_t c = 0; c < m_bricks[a]; ++c) {
                uint64_t* slab = bits.data() + c * plane;
                uint64_t* group = group_bits.data() + (c / k_slab_group) * plane;
                for (uint32_t j = 0; j < nv; ++j) {
                    for (uint32_t i = 0; i < nu; ++i) {
                        uint32_t at[3];
                        at[a] = c;
                        at[u] = i;
                        at[v] = j;
                        if (clear(g.index(at[0], at[1], at[2]))) continue;
                        const uint64_t bit = uint64_t{1} << (i % 64);
                        slab[j * words + i / 64] |= bit;
                        group[j * words + i / 64] |= bit;
                        ++visible;
                    }
                }
            }
            m_none[a] = visible == 0;
        }
    });
}

} // namespace rv::kernel
