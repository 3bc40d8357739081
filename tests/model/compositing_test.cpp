// SPDX-License-Identifier: MIT
// The VCP tree's eq. (4), pairwise in float as the hardware does, against sequential eq. (1) in
// double, on 512-sample rays with transparencies near 0 (nearly opaque) and near 1 (nearly clear).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/equations.h"

namespace {

using rv::eq::ka;

struct sequential {
    double r, g, b, alpha;
};

// eq. (1): P = sum_i K_i prod_{j<i} alpha_j, front to back, in double.
sequential composite_sequential(const std::vector<ka>& leaves)
{
    sequential out{0, 0, 0, 1};
    for (const ka& k : leaves) {
        out.r += out.alpha * k.r;
        out.g += out.alpha * k.g;
        out.b += out.alpha * k.b;
        out.alpha *= k.alpha;
    }
    return out;
}

std::vector<ka> random_leaves(size_t n, double alpha_lo, double alpha_hi, uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> alpha(alpha_lo, alpha_hi), colour(0.0, 1.0);
    std::vector<ka> leaves(n);
    for (ka& k : leaves) {
        const float a = static_cast<float>(alpha(rng));
        const float opacity = 1.0f - a;
        k = ka{static_cast<float>(colour(rng)) * opacity, static_cast<float>(colour(rng)) * opacity,
               static_cast<float>(colour(rng)) * opacity, a};
    }
    return leaves;
}

// Bound (first order, u = 2^-24, the leaves exact in both): the ray's transparency is a product
// of n factors, and every one of the tree's n - 1 multiplications rounds the final product, so
// |A_tree - A| <= (n - 1) u A whatever the tree's shape. A colour term K_i prod_{j<i} alpha_j
// carries its prefix product's error (< n - 1 roundings) plus one product and one sum per level,
// and all terms are non-negative, so |P_tree - P| <= (n - 1 + 2 log2 n) u P. Below FLT_MIN the
// float product underflows; that adds at most n FLT_MIN absolute. The test allows 1.01 times
// the bound. (Observed errors are far smaller, ~1e-6 relative: see docs/results.md.)
double g_worst_k = 0, g_worst_a = 0;

void expect_within_bound(const std::vector<ka>& leaves, const char* what)
{
    std::vector<ka> level = leaves;
    const ka tree = rv::eq::tree_reduce(level);
    const sequential exact = composite_sequential(leaves);
    const double n = static_cast<double>(leaves.size());
    const double u = std::ldexp(1.0, -24);
    const double k_bound = 1.01 * (n - 1 + 2 * std::log2(n)) * u, a_bound = 1.01 * (n - 1) * u;
    const double floor = n * std::numeric_limits<float>::min();
    EXPECT_LE(std::fabs(tree.r - exact.r), k_bound * exact.r + floor) << what;
    EXPECT_LE(std::fabs(tree.g - exact.g), k_bound * exact.g + floor) << what;
    EXPECT_LE(std::fabs(tree.b - exact.b), k_bound * exact.b + floor) << what;
    EXPECT_LE(std::fabs(tree.alpha - exact.alpha), a_bound * exact.alpha + floor) << what;
    if (exact.alpha > 1e-30)
        g_worst_a = std::max(g_worst_a, std::fabs(tree.alpha - exact.alpha) / exact.alpha);
    if (exact.r > 1e-30) g_worst_k = std::max(g_worst_k, std::fabs(tree.r - exact.r) / exact.r);
}

TEST(VcpTree, MatchesSequentialCompositingOn512SampleRays)
{
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        expect_within_bound(random_leaves(512, 0.999, 1.0, seed), "nearly clear");
        expect_within_bound(random_leaves(512, 0.0, 0.001, seed), "nearly opaque");
        expect_within_bound(random_leaves(512, 0.0, 1.0, seed), "mixed");
        expect_within_bound(random_leaves(512, 0.99999, 1.0, seed), "very nearly clear");
    }
    // Nearly clear everywhere: the sum runs over all 512 terms and the product stays near 1.
    std::vector<ka> clear = random_leaves(512, 0.9995, 0.9995, 7);
    expect_within_bound(clear, "constant 0.9995");
    std::printf("worst relative error: colour %.3g, transparency %.3g (bounds %.3g, %.3g)\n",
                g_worst_k, g_worst_a, (511 + 18) * std::ldexp(1.0, -24),
                511 * std::ldexp(1.0, -24));
}

TEST(VcpTree, PaddedLeavesChangeNothing)
{
    // A 300-sample ray in a 512-leaf tree, at leaf 100: the clear leaves around it are neutral.
    const std::vector<ka> samples = random_leaves(300, 0.9, 1.0, 3);
    rv::eq::slice_range s{};
    s.count = 300;
    s.first = 100;
    s.step = 1;
    std::vector<ka> scratch;
    const ka padded = rv::eq::tree_composite(samples.data(), s, 512, rv::eq::clear_leaf, scratch);
    const sequential exact = composite_sequential(samples);
    EXPECT_NEAR(padded.r, exact.r, 1e-5);
    EXPECT_NEAR(padded.alpha, exact.alpha, 1e-5);
    // Reversed direction: the first sample sits at leaf n - 1 - first.
    s.step = -1;
    s.first = 411;
    EXPECT_EQ(rv::eq::first_leaf(s, 512), 100);
}

TEST(VcpTree, TreeOrderIsFrontToBack)
{
    // An opaque red leaf in front of an opaque green one shows red, whatever the tree shape.
    for (size_t n : {2u, 4u, 8u, 512u}) {
        std::vector<ka> level(n, rv::eq::clear_leaf);
        level[n / 2 - 1] = ka{1, 0, 0, 0};
        level[n / 2] = ka{0, 1, 0, 0};
        const ka out = rv::eq::tree_reduce(level);
        EXPECT_EQ(out.r, 1.0f) << n;
        EXPECT_EQ(out.g, 0.0f) << n;
        EXPECT_EQ(out.alpha, 0.0f) << n;
    }
}

} // namespace
