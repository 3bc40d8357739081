// SPDX-License-Identifier: MIT
// Compositing in the VCP tree (s.4.3, Fig. 7): the (K, alpha) pairs, eq. (4) pairwise level by
// level (with the depth channel of depth-gradient shading), and the fixed-point datapath
// (docs/design.md, "Datapath precision"). SystemC-free.
#ifndef RV_MODEL_COMMON_COMPOSITING_H
#define RV_MODEL_COMMON_COMPOSITING_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/camera.h"
#include "common/sampling.h"

namespace rv::eq {

// One (K, alpha) pair: K is colour already weighted by opacity (K_i = c_i (1 - alpha_i)), alpha
// is transparency (1 = clear).
struct ka {
    float r, g, b, alpha;
};

constexpr ka clear_leaf{0.0f, 0.0f, 0.0f, 1.0f};

// eq. (4), s.4.3: a tree node joins the nearer segment `front` and the farther `back`.
inline ka combine(const ka& front, const ka& back)
{
    return ka{front.r + front.alpha * back.r, front.g + front.alpha * back.g,
              front.b + front.alpha * back.b, front.alpha * back.alpha};
}

// ---------------------------------------------------------------------------------------------
// VCP tree (s.4.3): eq. (4) pairwise, level by level. With depth-gradient shading each node also
// carries the opacity-weighted depth D, which eq. (4) joins exactly as it joins colour:
// D = D_front + alpha_front D_back, with the leaf D_i = t_i (1 - alpha_i).
// ---------------------------------------------------------------------------------------------
struct kad {
    ka c;
    float d;
};
inline kad combine(const kad& front, const kad& back)
{
    return kad{combine(front.c, back.c), front.d + front.c.alpha * back.d};
}
constexpr kad clear_depth_leaf{clear_leaf, 0.0f};

// The depth-channel leaf of sample j: its ray parameter weighted by its opacity.
inline kad depth_leaf(const ka& leaf, const ray_geometry& ray, const slice_range& s, int j)
{
    const double t = sample_t(ray, s, j);
    return kad{leaf, static_cast<float>(t) * (1.0f - leaf.alpha)};
}

// Leaves of the tree for a principal axis with n slices: the next power of two >= n.
inline size_t tree_leaves(int n)
{
    size_t leaves = 1;
    while (leaves < static_cast<size_t>(n)) leaves *= 2;
    return leaves;
}

// The tree over `level` (a power of two of leaves), in place: pairs (2l, 2l+1) join, nearer first.
template <class Leaf>
inline Leaf tree_reduce(std::vector<Leaf>& level)
{
    for (size_t width = level.size(); width > 1; width /= 2) {
        for (size_t l = 0; l < width / 2; ++l) {
            level[l] = combine(level[2 * l], level[2 * l + 1]);
        }
    }
    return level[0];
}

// Leaf position of a ray's first sample among all n slices in depth order.
inline int first_leaf(const slice_range& s, int n)
{
    return s.step > 0 ? s.first : n - 1 - s.first;
}

// The tree's leaf count for a ray: the slices of its principal axis (the volume's side `n`);
// equal-step samples fill the leaves from 0.
inline int tree_span(const slice_range& s, int n)
{
    return s.equal_step ? std::max(s.count, 1) : n;
}

// One ray through the tree: its `count` samples at leaves first_leaf.., the rest clear.
template <class Leaf>
inline Leaf tree_composite(const Leaf* samples, const slice_range& s, int n, const Leaf& clear,
                           std::vector<Leaf>& scratch)
{
    if (s.count == 0) return clear;
    scratch.assign(tree_leaves(n), clear);
    const int first = first_leaf(s, n);
    for (int j = 0; j < s.count; ++j) scratch[static_cast<size_t>(first + j)] = samples[j];
    return tree_reduce(scratch);
}

// The same tree over only the leaves that are not exactly clear (docs/design.md, "Simulation
// speed"): `pos` holds their leaf positions (ascending, distinct), `val` their values; both are
// overwritten. When every value is finite and >= +0, a clear leaf is the identity of eq. (4) bit
// for bit (x + alpha 0 = x, 1 x = x), so a node with one present child equals that child, and
// passing it up unchanged computes exactly what tree_composite computes, in the same order.
template <class Leaf, class Join>
inline Leaf tree_reduce_sparse(uint32_t* pos, Leaf* val, size_t n, const Leaf& clear,
                               const Join& join)
{
    if (n == 0) return clear;
    while (n > 1) {
        size_t m = 0;
        for (size_t i = 0; i < n; ++m) {
            const uint32_t parent = pos[i] >> 1;
            if (i + 1 < n && (pos[i + 1] >> 1) == parent) {
                val[m] = join(val[i], val[i + 1]);
                i += 2;
            } else {
                val[m] = val[i];
                i += 1;
            }
            pos[m] = parent;
        }
        n = m;
    }
    return val[0];
}

// ---------------------------------------------------------------------------------------------
// Fixed-point datapath (docs/design.md, "Datapath precision"): the LUT's outputs and the tree's
// arithmetic in unsigned fractions of `bits` bits, `one` = 2^bits - 1 standing for 1.0. A value
// is rounded to the nearest step and saturated to [0, 1]; a node rounds each product to the
// nearest step (ties up) and saturates K at 1. Nothing can wrap.
// ---------------------------------------------------------------------------------------------
struct ka_fixed {
    uint32_t r, g, b, alpha;
};

inline uint32_t to_fixed(float x, uint32_t one)
{
    const double v = std::clamp(static_cast<double>(x), 0.0, 1.0) * one;
    // Round half away from zero, as std::lround, without its call: v >= 0 is a float times a
    // 16-bit integer, exact in a double's 53 bits, and so is v + 0.5; truncating it is lround.
    return static_cast<uint32_t>(v + 0.5);
}

inline uint32_t mul_fixed(uint32_t a, uint32_t b, uint32_t one)
{
    return static_cast<uint32_t>((static_cast<uint64_t>(a) * b + one / 2) / one);
}

inline ka_fixed combine_fixed(const ka_fixed& f, const ka_fixed& b, uint32_t one)
{
    auto add_sat = [one](uint32_t x, uint32_t y) { return std::min<uint32_t>(one, x + y); };
    return ka_fixed{add_sat(f.r, mul_fixed(f.alpha, b.r, one)),
                    add_sat(f.g, mul_fixed(f.alpha, b.g, one)),
                    add_sat(f.b, mul_fixed(f.alpha, b.b, one)), mul_fixed(f.alpha, b.alpha, one)};
}

// The same node with `one` known at compile time (the divisions become multiplications).
template <uint32_t One>
inline ka_fixed combine_fixed(const ka_fixed& f, const ka_fixed& b)
{
    // For One < 2^16 the product and its rounding fit 32 bits (65535^2 + 32767 < 2^32), so the
    // division by the constant is a 32-bit multiply-shift.
    static_assert(One <= 65535u, "the 32-bit product needs One < 2^16");
    auto mul = [](uint32_t x, uint32_t y) { return (x * y + One / 2) / One; };
    auto add_sat = [](uint32_t x, uint32_t y) { return std::min<uint32_t>(One, x + y); };
    return ka_fixed{add_sat(f.r, mul(f.alpha, b.r)), add_sat(f.g, mul(f.alpha, b.g)),
                    add_sat(f.b, mul(f.alpha, b.b)), mul(f.alpha, b.alpha)};
}

// A leaf in the fixed-point datapath, and back.
inline ka_fixed fixed_leaf(const ka& k, uint32_t one)
{
    return ka_fixed{to_fixed(k.r, one), to_fixed(k.g, one), to_fixed(k.b, one),
                    to_fixed(k.alpha, one)};
}
inline ka from_fixed(const ka_fixed& r, uint32_t one)
{
    const float scale = 1.0f / static_cast<float>(one);
    return ka{r.r * scale, r.g * scale, r.b * scale, r.alpha * scale};
}

// One ray through a fixed-point tree of `bits` bits: leaves quantised, eq. (4) pairwise.
inline ka tree_composite_fixed(const ka* samples, const slice_range& s, int n, unsigned bits,
                               std::vector<ka_fixed>& scratch)
{
    if (s.count == 0) return clear_leaf;
    const uint32_t one = (1u << bits) - 1;
    scratch.assign(tree_leaves(n), ka_fixed{0, 0, 0, one});
    const int first = first_leaf(s, n);
    for (int j = 0; j < s.count; ++j) {
        const ka& k = samples[j];
        scratch[static_cast<size_t>(first + j)] = ka_fixed{
            to_fixed(k.r, one), to_fixed(k.g, one), to_fixed(k.b, one), to_fixed(k.alpha, one)};
    }
    for (size_t width = scratch.size(); width > 1; width /= 2) {
        for (size_t l = 0; l < width / 2; ++l) {
            scratch[l] = combine_fixed(scratch[2 * l], scratch[2 * l + 1], one);
        }
    }
    const float scale = 1.0f / static_cast<float>(one);
    const ka_fixed& r = scratch[0];
    return ka{r.r * scale, r.g * scale, r.b * scale, r.alpha * scale};
}

} // namespace rv::eq

#endif
