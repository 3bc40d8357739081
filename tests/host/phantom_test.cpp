// SPDX-License-Identifier: MIT
// The generated phantoms: pinned checksums (the generators were rewritten for speed and must stay
// byte-identical), and blobs-in-shell's share of non-zero voxels, symmetry and determinism.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "phantom.h"

namespace {

using rv::host::blobs_in_shell;
using rv::host::empty_volume;
using rv::host::glass_ball;
using rv::host::nested_shells;
using rv::host::radial_ball;
using rv::host::shepp_logan;

// FNV-1a, 64 bits: any changed voxel changes it.
uint64_t fnv1a(const std::vector<uint8_t>& v)
{
    uint64_t h = 14695981039346656037ull;
    for (uint8_t b : v) {
        h ^= b;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex(uint64_t h)
{
    char s[24];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
    return s;
}

using generator = std::vector<uint8_t> (*)(uint32_t, uint32_t, uint32_t);

// Checksums of the volumes the original per-voxel generators made (before they were rewritten
// to hoist the trigonometry and bound each ellipsoid per row), at odd, unequal sides so that no
// symmetry hides an off-by-one. Computed by that code, not by the code under test.
TEST(Phantom, GeneratorsStayByteIdenticalToTheOriginalCode)
{
    struct pinned {
        const char* name;
        generator make;
        uint32_t nx, ny, nz;
        const char* checksum;
    };
    const pinned cases[] = {
        {"shepp-logan", shepp_logan, 37, 41, 29, "a09a9438fe8cc1ed"},
        {"shepp-logan", shepp_logan, 100, 64, 130, "5f72779851720487"},
        {"radial-ball", radial_ball, 37, 41, 29, "b5b4532f4144a676"},
        {"radial-ball", radial_ball, 100, 64, 130, "7545b867384eb715"},
        {"nested-shells", nested_shells, 37, 41, 29, "982292f818fbbd6f"},
        {"nested-shells", nested_shells, 100, 64, 130, "6a1b8975858d6525"},
        {"glass-ball", glass_ball, 37, 41, 29, "53a54fb9c305fec8"},
        {"glass-ball", glass_ball, 100, 64, 130, "318437d2650b6455"},
    };
    for (const pinned& c : cases) {
        const std::vector<uint8_t> v = c.make(c.nx, c.ny, c.nz);
        ASSERT_EQ(v.size(), size_t{c.nx} * c.ny * c.nz);
        EXPECT_EQ(hex(fnv1a(v)), c.checksum) << c.name << " " << c.nx << "x" << c.ny << "x" << c.nz;
    }
}

// Pinned when the phantom was made: the benchmark scenes and their figures depend on it.
TEST(Phantom, BlobsInShellStaysAsPinned)
{
    EXPECT_EQ(hex(fnv1a(blobs_in_shell(37, 41, 29))), "63b0a4ed0f60db2b");
    EXPECT_EQ(hex(fnv1a(blobs_in_shell(100, 64, 130))), "af43d1c5ee0d7854");
}

TEST(Phantom, BlobsInShellIsATenthNonZeroSymmetricAndDeterministic)
{
    const uint32_t n = 128;
    const std::vector<uint8_t> v = blobs_in_shell(n, n, n);
    EXPECT_EQ(v, blobs_in_shell(n, n, n));
    auto at = [&](uint32_t i, uint32_t j, uint32_t k) { return v[i + n * (j + size_t{n} * k)]; };
    size_t non_zero = 0;
    uint8_t largest = 0;
    for (uint8_t x : v) {
        non_zero += x != 0;
        largest = std::max(largest, x);
    }
    const double share = static_cast<double>(non_zero) / v.size();
    EXPECT_GT(share, 0.08);
    EXPECT_LT(share, 0.13);
    EXPECT_EQ(largest, 200) << "the brightest blob's core";
    EXPECT_EQ(at(0, 0, 0), 0) << "empty outside the shell";
    // The shell alone beyond 0.40 n from the centre (no blob reaches past 0.39 n): mirror
    // symmetric about the three centre planes, and 140 on its mid radius along each axis.
    for (uint32_t k = 0; k < n; ++k) {
        for (uint32_t j = 0; j < n; ++j) {
            for (uint32_t i = 0; i < n; ++i) {
                const double dx = i + 0.5 - n / 2.0, dy = j + 0.5 - n / 2.0, dz = k + 0.5 - n / 2.0;
                if (std::sqrt(dx * dx + dy * dy + dz * dz) <= 0.40 * n) continue;
                const uint8_t x = at(i, j, k);
                ASSERT_EQ(x, at(n - 1 - i, j, k)) << i << " " << j << " " << k;
                ASSERT_EQ(x, at(i, n - 1 - j, k)) << i << " " << j << " " << k;
                ASSERT_EQ(x, at(i, j, n - 1 - k)) << i << " " << j << " " << k;
                ASSERT_TRUE(x == 0 || (x <= 140)) << "only the shell out here";
            }
        }
    }
    const uint32_t mid = static_cast<uint32_t>(n / 2 + 0.42 * n); // the voxel on the mid radius
    EXPECT_EQ(at(mid, n / 2, n / 2), 140);
    EXPECT_EQ(at(n / 2, mid, n / 2), 140);
    EXPECT_EQ(at(n / 2, n / 2, mid), 140);
}

TEST(Phantom, EmptyIsAllZero)
{
    const std::vector<uint8_t> v = empty_volume(7, 5, 3);
    EXPECT_EQ(v, std::vector<uint8_t>(7 * 5 * 3, 0));
}

} // namespace
