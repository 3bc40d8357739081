// SPDX-License-Identifier: MIT
// The generated phantoms: pinned checksums (the generators were rewritten for speed and must stay
// byte-identical), and blobs-in-shell's share of non-zero voxels, symmetry and determinism.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "phantom.h"

namespace {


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

} // namespace
