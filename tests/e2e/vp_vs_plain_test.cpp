// SPDX-License-Identifier: MIT
// The virtual platform against the plain renderer (the same algorithm with no SystemC): every
// model x projection x LUT index mode, with and without depth-gradient shading, must give the
// same bits. Both run the same float operations in the same order, so the bound is zero.
#include <cstring>
#include <tuple>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

struct combo {
    rv_model model;
    rv_projection projection;
    rv_lut_index index;
    bool shading;
};

std::string combo_name(const testing::TestParamInfo<combo>& info)
{
    const combo& c = info.param;
    return std::string(c.model == RV_CONTINUOUS ? "Continuous" : "Discrete") +
           (c.projection == RV_PERSPECTIVE ? "Perspective" : "Parallel") +
           (c.index == RV_INDEX_DIFFERENCE ? "Difference" : "Value") + (c.shading ? "Shaded" : "");
}

// A non-cubic, non-power-of-two volume seen obliquely, so that rays of all three principal axes,
// both directions along them, and rays that miss all occur in one frame.
scene oblique_scene(const combo& c, uint32_t nx, uint32_t ny, uint32_t nz, unsigned bytes)
{
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, bytes == 2 ? RV_VOXEL_U16 : RV_VOXEL_U8};
    s.voxels = smooth_volume(nx, ny, nz, bytes);
    s.lut = ramp_lut(bytes == 2 ? RV_LUT_ENTRIES_16BIT : RV_LUT_ENTRIES_8BIT, 0.3f);
    s.view.projection = c.projection;
    const float cx = nx / 2.0f, cy = ny / 2.0f, cz = nz / 2.0f;
    s.view.eye[0] = cx + 40.0f;
    s.view.eye[1] = cy - 52.0f;
    s.view.eye[2] = cz + 31.0f;
    s.view.center[0] = cx;
    s.view.center[1] = cy;
    s.view.center[2] = cz;
    s.view.up[2] = 1.0f;
    s.view.fov_deg = 50.0f;
    s.view.view_height = 60.0f;
    s.view.width = 45;
    s.view.height = 38;
    s.view.background[0] = 0.1f;
    s.view.background[1] = 0.2f;
    s.view.background[2] = 0.3f;
    s.mode.model = c.model;
    s.mode.lut_index = c.index;
    s.mode.depth_gradient_shading = c.shading ? 1 : 0;
    s.mode.shading_ambient = 0.3f;
    s.mode.shading_diffuse = 0.7f;
    return s;
}

void expect_same_frame(const std::vector<float>& vp, const rv::plain::frame& plain)
{
    ASSERT_EQ(vp.size(), plain.rgba.size());
    size_t differing = 0, first = vp.size();
    for (size_t i = 0; i < vp.size(); ++i) {
        if (std::memcmp(&vp[i], &plain.rgba[i], sizeof(float)) != 0) {
            if (differing++ == 0) first = i;
        }
    }
    EXPECT_EQ(differing, 0u) << "first difference at channel " << first << ": vp "
                             << (first < vp.size() ? vp[first] : 0) << " plain "
                             << (first < vp.size() ? plain.rgba[first] : 0);
}

class VpAgainstPlain : public testing::TestWithParam<combo> {};

TEST_P(VpAgainstPlain, SameBits)
{
    const scene s = oblique_scene(GetParam(), 37, 29, 23, 1);
    vp_device d;
    rv_frame_info info{};
    const std::vector<float> vp = render_vp(d, s, &info);
    const rv::plain::frame plain = render_plain(s);
    expect_same_frame(vp, plain);
    EXPECT_EQ(info.rays, plain.rays);
    EXPECT_EQ(info.samples, plain.samples);
    // Not a trivial frame: some pixels hit, some miss.
    size_t hit = 0;
    for (size_t p = 0; p < plain.rgba.size() / 4; ++p) hit += plain.rgba[4 * p + 3] > 0.0f;
    EXPECT_GT(hit, plain.rgba.size() / 4 / 5);
    EXPECT_LT(hit, plain.rgba.size() / 4);
}

std::vector<combo> all_combos()
{
    std::vector<combo> out;
    for (rv_model m : {RV_DISCRETE, RV_CONTINUOUS})
        for (rv_projection p : {RV_PARALLEL, RV_PERSPECTIVE})
            for (rv_lut_index i : {RV_INDEX_VALUE, RV_INDEX_DIFFERENCE})
                for (bool shaded : {false, true}) out.push_back(combo{m, p, i, shaded});
    return out;
}

INSTANTIATE_TEST_SUITE_P(AllModes, VpAgainstPlain, testing::ValuesIn(all_combos()), combo_name);

TEST(VpAgainstPlainWide, SixteenBitVolumeWithTheFullTable)
{
    const combo c{RV_CONTINUOUS, RV_PERSPECTIVE, RV_INDEX_VALUE, true};
    const scene s = oblique_scene(c, 20, 33, 17, 2);
    vp_device d;
    expect_same_frame(render_vp(d, s), render_plain(s));
}

TEST(VpAgainstPlainWide, OpacityCorrectionAndEveryPrecision)
{
    for (rv_precision p :
         {RV_PRECISION_FLOAT, RV_PRECISION_FIXED8, RV_PRECISION_FIXED12, RV_PRECISION_FIXED16}) {
        for (int correct : {0, 1}) {
            scene s = oblique_scene(
                combo{RV_CONTINUOUS, RV_PERSPECTIVE, RV_INDEX_VALUE, p == RV_PRECISION_FIXED12}, 37,
                29, 23, 1);
            s.mode.precision = p;
            s.mode.opacity_correction = correct;
            vp_device d;
            expect_same_frame(render_vp(d, s), render_plain(s));
        }
    }
}

TEST(Determinism, TheSameSceneGivesTheSameBitsOnFreshPlatforms)
{
    const scene s = oblique_scene(combo{RV_CONTINUOUS, RV_PERSPECTIVE, RV_INDEX_DIFFERENCE, true},
                                  37, 29, 23, 1);
    vp_device d1;
    rv_frame_info i1{}, i2{};
    const std::vector<float> f1 = render_vp(d1, s, &i1);
    vp_device d2;
    const std::vector<float> f2 = render_vp(d2, s, &i2);
    ASSERT_EQ(f1.size(), f2.size());
    EXPECT_EQ(std::memcmp(f1.data(), f2.data(), f1.size() * sizeof(float)), 0);
    EXPECT_EQ(i1.simulated_ns, i2.simulated_ns);
    // And a second frame on the same platform.
    check(rv_render_start(d2.dev()), "start");
    check(rv_wait(d2.dev(), 0xFFFFFFFFu), "wait");
    std::vector<float> f3(f1.size());
    check(rv_read_frame(d2.dev(), f3.data(), f3.size()), "read");
    EXPECT_EQ(std::memcmp(f1.data(), f3.data(), f1.size() * sizeof(float)), 0);
}

TEST(VpAgainstPlainWide, EyeInsideTheVolume)
{
    for (rv_model m : {RV_DISCRETE, RV_CONTINUOUS}) {
        combo c{m, RV_PERSPECTIVE, RV_INDEX_VALUE, false};
        scene s = oblique_scene(c, 37, 29, 23, 1);
        s.view.eye[0] = 20.0f;
        s.view.eye[1] = 10.0f;
        s.view.eye[2] = 12.0f;
        s.view.fov_deg = 100.0f;
        vp_device d;
        rv_frame_info info{};
        const std::vector<float> vp = render_vp(d, s, &info);
        const rv::plain::frame plain = render_plain(s);
        expect_same_frame(vp, plain);
        // Every ray starts inside: it has samples, but only those in front of the eye.
        EXPECT_GT(info.samples, 0u);
        EXPECT_LT(info.samples, static_cast<uint64_t>(info.rays) * 23);
        for (size_t p = 0; p < plain.rgba.size() / 4; ++p) {
            EXPECT_GT(plain.rgba[4 * p + 3], 0.0f) << "pixel " << p << " has no sample";
        }
    }
}

} // namespace
