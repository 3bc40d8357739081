// SPDX-License-Identifier: MIT
// rv_preintegrate_lut, the host's half of pre-integrated classification (docs/design.md,
// "Pre-integrated classification"): the table's diagonal is the transfer function itself, a
// segment's opacity is the closed form of the medium it passes, a segment between two clear
// values that passes an opaque band is opaque, clear segments are exactly clear (what exact
// skipping needs); bad input is refused with `out` untouched. Also rv_lut_entries_for and the
// mode check's exclusion of ray tracing.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"

namespace {

std::vector<rv_lut_entry> pre_integrated(const std::vector<rv_lut_entry>& tf)
{
    std::vector<rv_lut_entry> table(RV_LUT_ENTRIES_16BIT);
    EXPECT_EQ(rv_preintegrate_lut(tf.data(), tf.size(), table.data()), RV_OK);
    return table;
}

const rv_lut_entry& at(const std::vector<rv_lut_entry>& t, int front, int back)
{
    return t[static_cast<size_t>(front) * 256 + static_cast<size_t>(back)];
}

// Clear but for a band opaque over the values 127 and 128 (linear to clear at 126 and 129).
std::vector<rv_lut_entry> thin_band()
{
    std::vector<rv_lut_entry> tf(256, rv_lut_entry{1, 1, 1, 0, 1});
    tf[127] = tf[128] = rv_lut_entry{1, 0.8f, 0.6f, 1, 1};
    return tf;
}

TEST(PreIntegrate, TheDiagonalIsTheTransferFunctionItself)
{
    std::vector<rv_lut_entry> tf(256);
    for (int i = 0; i < 256; ++i)
        tf[i] = rv_lut_entry{i / 255.0f, 0.5f, 1 - i / 255.0f, 0.3f * i / 255.0f, 1 + i / 510.0f};
    const auto t = pre_integrated(tf);
    for (int v = 0; v < 256; ++v)
        EXPECT_EQ(std::memcmp(&at(t, v, v), &tf[v], sizeof(rv_lut_entry)), 0) << v;
}

// A linear opacity o(v) = k v with a constant colour: the segment from f to b of one voxel has
// transparency exp(-integral_0^1 tau(f + t (b - f)) dt), tau = -ln(1 - o), here integrated with
// 20000 midpoints in double. The table's 8 midpoints per unit of value err by at most
// (1/8)^2 / 24 of tau'' per unit (tau'' = k^2 / (1 - o)^2 <= 0.4 for k <= 0.6/255): < 1e-4.
TEST(PreIntegrate, ASegmentsOpacityIsTheClosedFormOfTheMediumItPasses)
{
    std::vector<rv_lut_entry> tf(256);
    const double k = 0.6 / 255;
    for (int i = 0; i < 256; ++i)
        tf[i] = rv_lut_entry{0.7f, 0.7f, 0.7f, static_cast<float>(k * i), 1};
    const auto t = pre_integrated(tf);
    const int pairs[][2] = {{0, 255}, {255, 0}, {10, 40}, {200, 120}, {0, 1}, {254, 255}};
    for (const auto& p : pairs) {
        double depth = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) {
            // The value as the LUT reads it: linear between the float32 entries.
            const double v = p[0] + (i + 0.5) / n * (p[1] - p[0]);
            const int lo = std::min(254, static_cast<int>(v));
            const double o = tf[lo].opacity + (v - lo) * (tf[lo + 1].opacity - tf[lo].opacity);
            depth += -std::log(1 - o) / n;
        }
        const rv_lut_entry& e = at(t, p[0], p[1]);
        EXPECT_NEAR(e.opacity, 1 - std::exp(-depth), 1e-4) << p[0] << " -> " << p[1];
        EXPECT_NEAR(e.r, 0.7f, 1e-5) << "a constant colour stays itself";
    }
}

TEST(PreIntegrate, ASegmentBetweenTwoClearValuesThroughABandIsOpaque)
{
    const auto t = pre_integrated(thin_band());
    EXPECT_GT(at(t, 0, 255).opacity, 0.999f) << "the ray passes 127 and 128 on its way";
    EXPECT_GT(at(t, 126, 129).opacity, 0.999f);
    EXPECT_GT(at(t, 129, 126).opacity, 0.999f) << "either way along the ray";
    // A clear segment is exactly clear (its transparency exactly 1 on the device: skippable).
    EXPECT_EQ(at(t, 0, 126).opacity, 0.0f);
    EXPECT_EQ(at(t, 255, 129).opacity, 0.0f);
    EXPECT_EQ(at(t, 40, 20).opacity, 0.0f);
    // Entering the band from below, the ray meets its rising edge (126 .. 127) first: the colour
    // is between the two ends' (white and 1, 0.8, 0.6), nearer the band's.
    const rv_lut_entry& up = at(t, 0, 255);
    EXPECT_GE(up.b, 0.6f);
    EXPECT_LE(up.b, 1.0f);
}

TEST(PreIntegrate, OpacityDoesNotDependOnTheDirectionColourDoes)
{
    std::vector<rv_lut_entry> tf(256);
    for (int i = 0; i < 256; ++i) tf[i] = rv_lut_entry{i / 255.0f, 0, 0, 0.9f * i / 255.0f, 1};
    const auto t = pre_integrated(tf);
    for (int f = 0; f < 256; f += 17) {
        for (int b = 0; b < 256; b += 13) {
            EXPECT_NEAR(at(t, f, b).opacity, at(t, b, f).opacity, 1e-6) << f << ", " << b;
        }
    }
    // Front to back from 0 to 255 the ray sees the red, opaque end last, behind the clear one:
    // more red than from 255 to 0, where it is in front.
    EXPECT_LT(at(t, 0, 255).r, at(t, 255, 0).r);
}

TEST(PreIntegrate, BadInputIsRefusedAndTheOutputIsLeftAlone)
{
    std::vector<rv_lut_entry> tf(256, rv_lut_entry{0.5f, 0.5f, 0.5f, 0.5f, 1});
    std::vector<rv_lut_entry> out(RV_LUT_ENTRIES_16BIT, rv_lut_entry{9, 9, 9, 9, 9});
    EXPECT_EQ(rv_preintegrate_lut(nullptr, 256, out.data()), RV_ERR_NULL);
    EXPECT_EQ(rv_preintegrate_lut(tf.data(), 256, nullptr), RV_ERR_NULL);
    EXPECT_EQ(rv_preintegrate_lut(tf.data(), 255, out.data()), RV_ERR_LUT_SIZE);
    std::vector<rv_lut_entry> wide(RV_LUT_ENTRIES_16BIT, tf[0]);
    EXPECT_EQ(rv_preintegrate_lut(wide.data(), wide.size(), out.data()), RV_ERR_LUT_SIZE)
        << "a 16-bit transfer function has no 65536-entry pair table";
    tf[77].opacity = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(rv_preintegrate_lut(tf.data(), 256, out.data()), RV_ERR_BAD_VALUE);
    tf[77].opacity = 1.5f;
    EXPECT_EQ(rv_preintegrate_lut(tf.data(), 256, out.data()), RV_ERR_BAD_VALUE);
    for (const rv_lut_entry& e : out) ASSERT_EQ(e.r, 9.0f) << "nothing written";
}

TEST(PreIntegrate, TheTableSizeFollowsFormatAndIndexMode)
{
    EXPECT_EQ(rv_lut_entries_for(RV_VOXEL_U8, RV_INDEX_VALUE), 256u);
    EXPECT_EQ(rv_lut_entries_for(RV_VOXEL_U8, RV_INDEX_DIFFERENCE), 256u);
    EXPECT_EQ(rv_lut_entries_for(RV_VOXEL_U16, RV_INDEX_VALUE), 65536u);
    EXPECT_EQ(rv_lut_entries_for(RV_VOXEL_U8, RV_INDEX_PREINTEGRATED), 65536u);
    EXPECT_EQ(rv_lut_entries_for(RV_VOXEL_U16, RV_INDEX_PREINTEGRATED), 0u)
        << "16-bit pairs: no table (window the volume to 8 bits)";
    EXPECT_EQ(rv_lut_entries_for(static_cast<rv_voxel_format>(7), RV_INDEX_VALUE), 0u);
}

TEST(PreIntegrate, TheModeCheckAcceptsItButNotWithRayTracing)
{
    rv_mode m = RV_MODE_INIT;
    m.lut_index = RV_INDEX_PREINTEGRATED;
    const char *field = nullptr, *reason = nullptr;
    EXPECT_EQ(rv_check_mode(&m, nullptr, &field, &reason), RV_OK);
    m.model = RV_CONTINUOUS;
    m.gradient_shading = 1;
    EXPECT_EQ(rv_check_mode(&m, nullptr, &field, &reason), RV_OK);
    m = RV_MODE_INIT;
    m.lut_index = RV_INDEX_PREINTEGRATED;
    m.raytrace = 1;
    EXPECT_EQ(rv_check_mode(&m, nullptr, &field, &reason), RV_ERR_UNSUPPORTED);
    EXPECT_STREQ(field, "lut_index");
    m.lut_index = static_cast<rv_lut_index>(3);
    m.raytrace = 0;
    EXPECT_EQ(rv_check_mode(&m, nullptr, &field, &reason), RV_ERR_BAD_VALUE);
    EXPECT_STREQ(field, "lut_index");
}

} // namespace
