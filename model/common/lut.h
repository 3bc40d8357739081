// SPDX-License-Identifier: MIT
// The c/alpha-LUT (s.4.2.3, Fig. 6): table entries, the index of a sample (value or adjacent
// difference), the interpolated lookup, the tree's leaf of eq. (1) and the opt-in opacity
// correction (docs/design.md, "Opacity correction"). SystemC-free.
#ifndef RV_MODEL_COMMON_LUT_H
#define RV_MODEL_COMMON_LUT_H

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "common/camera.h"
#include "common/compositing.h"
#include "common/sampling.h"
#include "common/vec3.h"

namespace rv::eq {

// ---------------------------------------------------------------------------------------------
// c/alpha-LUT (s.4.2.3)
// ---------------------------------------------------------------------------------------------
// One table entry as the hardware holds it (alpha is transparency, 1 = clear).
struct lut_entry {
    float r, g, b, alpha, refractive_index;
};

// How the table is indexed: LUT_MODE's INDEX field (RV_MODE_INDEX_*). `value` and
// `difference` are the paper's (s.4.2.3); `pair` is pre-integrated classification, a what-if
// (docs/design.md, "Pre-integrated classification").
enum class lut_indexing : unsigned { value = 0, difference = 1, pair = 2 };

// The table index of sample j: its value, or |v_j - v_(j-1)| along the ray (0 for the first).
inline float lut_index(bool by_difference, const float* values, int j)
{
    if (!by_difference) return values[j];
    return j == 0 ? 0.0f : std::fabs(values[j] - values[j - 1]);
}
// The same for the 1-D modes (`pair` has two indices: pair_of).
inline float lut_index(lut_indexing indexing, const float* values, int j)
{
    return lut_index(indexing == lut_indexing::difference, values, j);
}

// A pre-integrated table has k_pair_side^2 entries: entry f k_pair_side + b is the segment of
// the ray from a sample of value f (its front, nearer the eye) to one of value b (its back).
constexpr size_t k_pair_side = 256;
constexpr size_t k_pair_entries = k_pair_side * k_pair_side;

// The (front, back) pair of sample j: the sample before it along the ray and itself (the
// difference index mode's path already brings each node the previous slice's sample). The
// ray's first sample pairs with itself: a segment of constant value, as a 1-D table has it.
struct value_pair {
    float front, back;
};
inline value_pair pair_of(const float* values, int j)
{
    return value_pair{j == 0 ? values[0] : values[j - 1], values[j]};
}

// Where a fractional index falls in a table of `entries`: the two neighbours and the weight of
// the second, the index clamped to the table.
struct lut_position {
    size_t i0, i1;
    float f;
};
inline lut_position lut_position_of(size_t entries, float index)
{
    const float top = static_cast<float>(entries - 1);
    const float x = std::clamp(index, 0.0f, top);
    const size_t i0 = static_cast<size_t>(std::floor(x));
    return lut_position{i0, std::min(i0 + 1, entries - 1), x - static_cast<float>(i0)};
}
// One component between the two neighbours.
inline float lut_mix(float p, float q, float f)
{
    return p + f * (q - p);
}

// Every component between two entries (a itself at f = 0).
inline lut_entry lut_mix(const lut_entry& a, const lut_entry& b, float f)
{
    if (f == 0.0f) return a;
    return lut_entry{lut_mix(a.r, b.r, f), lut_mix(a.g, b.g, f), lut_mix(a.b, b.b, f),
                     lut_mix(a.alpha, b.alpha, f),
                     lut_mix(a.refractive_index, b.refractive_index, f)};
}

// The entry at a fractional index: linear between the two neighbours, clamped to the table.
inline lut_entry lut_lookup(const lut_entry* table, size_t entries, float index)
{
    const lut_position at = lut_position_of(entries, index);
    return lut_mix(table[at.i0], table[at.i1], at.f);
}

// The entry of a (front, back) pair in a pre-integrated table (k_pair_entries entries):
// bilinear between the four around it (one where both values are whole, as in the discrete
// model), each index clamped to [0, 255]. Along `back` first, then `front`.
inline lut_entry pair_lookup(const lut_entry* table, value_pair p)
{
    const lut_position f = lut_position_of(k_pair_side, p.front);
    const lut_position b = lut_position_of(k_pair_side, p.back);
    const lut_entry* row0 = table + f.i0 * k_pair_side;
    const lut_entry near = lut_mix(row0[b.i0], row0[b.i1], b.f);
    if (f.f == 0.0f) return near;
    const lut_entry* row1 = table + f.i1 * k_pair_side;
    return lut_mix(near, lut_mix(row1[b.i0], row1[b.i1], b.f), f.f);
}

// Only the transparency of pair_lookup, computed the same way (the same bits).
inline float pair_alpha(const lut_entry* table, value_pair p)
{
    const lut_position f = lut_position_of(k_pair_side, p.front);
    const lut_position b = lut_position_of(k_pair_side, p.back);
    const lut_entry* row0 = table + f.i0 * k_pair_side;
    const float near =
        b.f == 0.0f ? row0[b.i0].alpha : lut_mix(row0[b.i0].alpha, row0[b.i1].alpha, b.f);
    if (f.f == 0.0f) return near;
    const lut_entry* row1 = table + f.i1 * k_pair_side;
    const float far =
        b.f == 0.0f ? row1[b.i0].alpha : lut_mix(row1[b.i0].alpha, row1[b.i1].alpha, b.f);
    return lut_mix(near, far, f.f);
}

// Sample j's entry under `indexing` (a pair table must have k_pair_entries entries).
inline lut_entry sample_entry(const lut_entry* table, size_t entries, lut_indexing indexing,
                              const float* values, int j)
{
    if (indexing == lut_indexing::pair) return pair_lookup(table, pair_of(values, j));
    return lut_lookup(table, entries, lut_index(indexing, values, j));
}

// The leaf of eq. (1): K_i = c_i (1 - alpha_i), alpha_i.
inline ka leaf_of(const lut_entry& e)
{
    const float opacity = 1.0f - e.alpha;
    return ka{e.r * opacity, e.g * opacity, e.b * opacity, e.alpha};
}

// The section sample's leaf: alone, the LUT's colour, opaque (a slice image); over the volume,
// the LUT's colour and opacity, in front of what lies behind.
inline ka section_leaf(const lut_entry& e, bool over_volume)
{
    return over_volume ? leaf_of(e) : ka{e.r, e.g, e.b, 0.0f};
}

// The step length a sample of this ray stands for, in voxels: 1 / |d_major| for principal-axis
// sampling (1 .. sqrt 3), 1 for equal steps.
inline double sample_step(const ray_geometry& ray, const slice_range& s)
{
    // In voxel-index units (anisotropic voxels count as one each), as the LUT's opacity is.
    const double len = glm::length(ray.direction);
    return s.equal_step ? len : len / std::fabs(ray.direction[s.axis]);
}

// The opt-in opacity correction (docs/design.md, "Opacity correction"): the LUT's transparency
// is per voxel of distance, so a sample standing for `step` voxels gets alpha^step.
inline ka leaf_of(const lut_entry& e, double step)
{
    lut_entry c = e;
    c.alpha = static_cast<float>(std::pow(static_cast<double>(e.alpha), step));
    return leaf_of(c);
}

} // namespace rv::eq

#endif
