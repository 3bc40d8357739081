// SPDX-License-Identifier: MIT
// The simulator's acceleration end to end (docs/design.md, "Simulation speed"): on a sparse,
// non-cubic volume every mode gives the same bits through the virtual platform and the plain
// renderer, exhaustive or not, on 1 and 2 threads, while computing fewer samples; the acceleration
// follows a new volume and a new table; early termination moves no channel by more than its
// threshold; invalid simulator options are refused.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

// Three soft balls in an otherwise empty non-cubic volume (about 4 % of the voxels non-zero).
std::vector<uint8_t> sparse_volume(uint32_t nx, uint32_t ny, uint32_t nz, unsigned bytes)
{
    struct ball {
        double x, y, z, r, peak;
    };
    const ball balls[] = {
        {0.3, 0.35, 0.4, 0.14, 0.9}, {0.7, 0.6, 0.55, 0.11, 0.6}, {0.45, 0.75, 0.2, 0.09, 1.0}};
    return volume_of(nx, ny, nz, bytes, [&](uint32_t x, uint32_t y, uint32_t z) {
        double f = 0;
        for (const ball& b : balls) {
            const double dx = (x + 0.5) / nx - b.x, dy = (y + 0.5) / ny - b.y,
                         dz = (z + 0.5) / nz - b.z;
            const double d = std::sqrt(dx * dx + dy * dy + dz * dz) / b.r;
            if (d < 1) f = std::max(f, b.peak * (1 - d * d));
        }
        return f;
    });
}

// What a configuration adds to the scene beyond view and mode.
struct extras {
    std::vector<rv_plane> cuts;
    rv_section section{};
    bool raytrace = false;
    rv_raytrace rt{40.0f, 2, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_PARALLEL_RAYS, 1};
};

struct config {
    std::string name;
    scene s;
    extras x;
    bool skips;             // value-indexed volume rendering: empty bricks are left out
    double max_share = 0.5; // then at most this share of the samples is computed
};

scene base_scene(unsigned bytes = 1)
{
    scene s;
    const uint32_t nx = 80, ny = 96, nz = 112;
    s.desc = rv_volume_desc{nx, ny, nz, bytes == 2 ? RV_VOXEL_U16 : RV_VOXEL_U8};
    s.voxels = sparse_volume(nx, ny, nz, bytes);
    s.lut = ramp_lut(bytes == 2 ? RV_LUT_ENTRIES_16BIT : RV_LUT_ENTRIES_8BIT, 0.5f);
    s.view.projection = RV_PERSPECTIVE;
    const float c[3] = {nx / 2.0f, ny / 2.0f, nz / 2.0f};
    const float eye[3] = {c[0] + 90.0f, c[1] - 70.0f, c[2] + 56.0f};
    for (int i = 0; i < 3; ++i) {
        s.view.eye[i] = eye[i];
        s.view.center[i] = c[i];
    }
    s.view.up[2] = 1.0f;
    s.view.fov_deg = 45.0f;
    s.view.view_height = 160.0f;
    s.view.width = 41;
    s.view.height = 37;
    s.view.background[2] = 0.2f;
    s.mode.model = RV_CONTINUOUS;
    s.mode.shading_ambient = 0.3f;
    s.mode.shading_diffuse = 0.7f;
    return s;
}

std::vector<config> configs()
{
    std::vector<config> out;
    auto add = [&](const std::string& name, scene s, extras x = {}, bool skips = true,
                   double max_share = 0.5) {
        out.push_back(config{name, std::move(s), std::move(x), skips, max_share});
    };
    scene s = base_scene();
    s.mode.model = RV_DISCRETE;
    add("Discrete", s);
    add("Continuous", base_scene());
    s = base_scene();
    s.view.projection = RV_PARALLEL;
    s.mode.opacity_correction = 1;
    add("ParallelCorrected", s);
    for (rv_precision p : {RV_PRECISION_FIXED8, RV_PRECISION_FIXED12, RV_PRECISION_FIXED16}) {
        s = base_scene();
        s.mode.opacity_correction = 1;
        s.mode.precision = p;
        add("Fixed" + std::to_string(rv_precision_bits(static_cast<uint32_t>(p))), s);
    }
    s = base_scene();
    s.mode.depth_gradient_shading = 1;
    add("Shaded", s);
    s.mode.precision = RV_PRECISION_FIXED12;
    add("ShadedFixed12", s);
    s = base_scene();
    s.mode.lut_index = RV_INDEX_DIFFERENCE;
    add("DifferenceIndex", s, {}, false);
    s = base_scene();
    s.mode.sampling = RV_SAMPLING_EQUAL_STEP;
    add("EqualStep", s, {}, false);
    s = base_scene();
    s.view.eye[0] = 30.0f;
    s.view.eye[1] = 40.0f;
    s.view.eye[2] = 60.0f;
    s.view.fov_deg = 100.0f;
    add("EyeInside", s, {}, true, 0.85); // the eye is near a ball: most rays start in it
    extras cut;
    cut.cuts.push_back(rv_plane{{40, 48, 56}, {1, 0.3f, 0}});
    add("CutPlane", base_scene(), cut);
    extras section;
    section.section = rv_section{1, 1, rv_plane{{40, 48, 56}, {0.2f, 1, 0.1f}}};
    add("SectionOver", base_scene(), section);
    section.section.over_volume = 0;
    add("SectionAlone", base_scene(), section, false);
    extras rt;
    rt.raytrace = true;
    s = base_scene();
    s.mode.model = RV_DISCRETE; // the machine traces the discrete model
    s.mode.raytrace = 1;
    add("RayTracing", s, rt, false);
    add("SixteenBit", base_scene(2));
    s = base_scene(2);
    s.mode.model = RV_DISCRETE;
    add("SixteenBitDiscrete", s);
    // Blocks of 0 and 200 on the bricks' grid, a table clear but for a band between them: only
    // the continuous reads across a block's face (mixing both) are visible.
    s = base_scene();
    for (uint32_t z = 0; z < s.desc.nz; ++z)
        for (uint32_t y = 0; y < s.desc.ny; ++y)
            for (uint32_t x = 0; x < s.desc.nx; ++x)
                s.voxels[x + s.desc.nx * (y + static_cast<size_t>(s.desc.ny) * z)] =
                    ((x / 8 + y / 8 + z / 8) % 2 != 0 && x < 48) ? 200 : 0;
    for (size_t i = 0; i < s.lut.size(); ++i)
        s.lut[i].opacity = (i >= 90 && i <= 110) ? 0.3f : 0.0f;
    add("BandTableAcrossBrickFaces", s, {}, false);
    // Pre-integrated classification: a segment between two clear values can be opaque (here
    // every segment from a 0 block into a 200 block, even in the discrete model), so skipping
    // must take the pairs across bricks into account; the sparse balls must still skip.
    auto preintegrated = [](scene p) {
        std::vector<rv_lut_entry> table(RV_LUT_ENTRIES_16BIT);
        EXPECT_EQ(rv_preintegrate_lut(p.lut.data(), p.lut.size(), table.data()), RV_OK);
        p.lut = table;
        p.mode.lut_index = RV_INDEX_PREINTEGRATED;
        return p;
    };
    add("PreIntegratedBandAcrossBrickFaces", preintegrated(s), {}, false);
    s.mode.model = RV_DISCRETE;
    add("PreIntegratedDiscreteBandAcrossBrickFaces", preintegrated(s), {}, false);
    s = base_scene();
    s.mode.opacity_correction = 1;
    add("PreIntegrated", preintegrated(s));
    s.mode.model = RV_DISCRETE;
    s.mode.precision = RV_PRECISION_FIXED12;
    add("PreIntegratedDiscreteFixed12", preintegrated(s));
    section.section.over_volume = 1;
    add("PreIntegratedSectionOver", preintegrated(base_scene()), section);
    return out;
}

struct result {
    std::vector<float> rgba;
    uint64_t samples = 0, computed = 0;
};

result on_vp(const config& c, uint32_t threads, bool exhaustive, float early = 0.0f)
{
    rv_vp_config vc;
    rv_vp_config_default(&vc);
    vc.threads = threads;
    vc.exhaustive = exhaustive ? 1 : 0;
    vc.early_termination = early;
    vc.parallel_samples = 0; // every row spread over the threads, however small
    vp_device d(&vc);
    if (!c.x.cuts.empty())
        check(rv_set_cut_planes(d.dev(), c.x.cuts.data(), static_cast<uint32_t>(c.x.cuts.size())),
              "cuts");
    if (c.x.section.enabled) check(rv_set_section(d.dev(), &c.x.section), "section");
    if (c.x.raytrace) check(rv_set_raytrace(d.dev(), &c.x.rt), "raytrace");
    result r;
    rv_frame_info info{};
    r.rgba = render_vp(d, c.s, &info);
    rv_vp_stats stats{};
    EXPECT_EQ(rv_vp_stats_get(d.vp(), &stats), 0);
    EXPECT_EQ(stats.threads, threads);
    r.samples = info.samples;
    r.computed = stats.computed_samples;
    return r;
}

result on_plain(const config& c, unsigned threads, bool exhaustive)
{
    const rv::plain::volume_view v{{c.s.desc.nx, c.s.desc.ny, c.s.desc.nz},
                                   c.s.desc.format == RV_VOXEL_U16 ? 2u : 1u,
                                   c.s.voxels.data()};
    auto settings = rv::plain::settings_from(c.s.view, c.s.mode);
    settings.cut_planes = rv::plain::planes_from(c.x.cuts.data(), c.x.cuts.size());
    rv::plain::set_section(settings, c.x.section);
    if (c.x.raytrace) rv::plain::set_raytrace(settings, c.x.rt);
    rv::simulation sim(rv::simulation_config{threads, exhaustive, 0.0f, 0});
    settings.sim = &sim;
    const rv::plain::frame f =
        rv::plain::render(v, rv::plain::hardware_table(c.s.lut.data(), c.s.lut.size()), settings);
    return result{f.rgba, f.samples, f.computed_samples};
}

void expect_same_bits(const std::vector<float>& want, const std::vector<float>& got,
                      const std::string& what)
{
    ASSERT_EQ(want.size(), got.size()) << what;
    size_t differing = 0;
    for (size_t i = 0; i < want.size(); ++i)
        differing += std::memcmp(&want[i], &got[i], sizeof(float)) != 0;
    EXPECT_EQ(differing, 0u) << what << ": channels differing";
}

class Acceleration : public testing::TestWithParam<config> {};

TEST_P(Acceleration, TheSameBitsFastOrExhaustiveOnOneOrTwoThreads)
{
    const config& c = GetParam();
    const result exact = on_vp(c, 1, true);
    EXPECT_EQ(exact.computed, exact.samples) << "exhaustive: every sample";
    const result fast = on_vp(c, 2, false);
    expect_same_bits(exact.rgba, fast.rgba, "vp, 2 threads, fast");
    expect_same_bits(exact.rgba, on_plain(c, 1, false).rgba, "plain, 1 thread, fast");
    expect_same_bits(exact.rgba, on_plain(c, 2, true).rgba, "plain, 2 threads, exhaustive");
    if (c.skips) {
        // The balls fill a few percent of the volume: most samples lie in empty bricks.
        EXPECT_LT(static_cast<double>(fast.computed), c.max_share * fast.samples)
            << "computed samples follow the occupied ones";
    }
    // Not a trivial frame: some pixels differ from the background.
    size_t lit = 0;
    for (size_t p = 0; p < exact.rgba.size() / 4; ++p) lit += exact.rgba[4 * p + 3] > 0.01f;
    EXPECT_GT(lit, exact.rgba.size() / 4 / 40);
    std::printf("%s: %llu of %llu samples computed, %zu of %zu pixels lit\n", c.name.c_str(),
                static_cast<unsigned long long>(fast.computed),
                static_cast<unsigned long long>(fast.samples), lit, exact.rgba.size() / 4);
}

INSTANTIATE_TEST_SUITE_P(EveryMode, Acceleration, testing::ValuesIn(configs()),
                         [](const testing::TestParamInfo<config>& i) { return i.param.name; });

// One device renders every mode one after the other (its units, its acceleration and the row
// batch its simulation keeps from frame to frame): each frame is the bits a fresh device
// renders, whatever came before (a cross-section, cut planes, ray tracing, depth, fixed point).
TEST(AccelerationState, EveryModeAfterTheOthersOnOneDeviceIsAFreshDevicesFrame)
{
    rv_vp_config vc;
    rv_vp_config_default(&vc);
    vc.threads = 2;
    vc.parallel_samples = 0;
    vp_device d(&vc);
    const std::vector<config> all = configs();
    ASSERT_GT(all.size(), 10u);
    for (const config& c : all) {
        check(rv_set_cut_planes(d.dev(), c.x.cuts.empty() ? nullptr : c.x.cuts.data(),
                                static_cast<uint32_t>(c.x.cuts.size())),
              "cuts");
        check(rv_set_section(d.dev(), &c.x.section), "section");
        if (c.x.raytrace) check(rv_set_raytrace(d.dev(), &c.x.rt), "raytrace");
        const std::vector<float> after = render_vp(d, c.s);
        expect_same_bits(on_vp(c, 2, false).rgba, after, c.name + ", after the modes before it");
    }
}

TEST(AccelerationState, FollowsANewVolumeAndANewTable)
{
    const config c{"", base_scene(), {}, true};
    // Another volume (the balls moved: bricks that were empty are not) and then another table
    // (the empty space no longer clear).
    config moved = c;
    for (size_t i = 0; i + 997 < moved.s.voxels.size(); ++i)
        moved.s.voxels[i] = c.s.voxels[i + 997];
    config retabled = moved;
    retabled.s.lut = ramp_lut(RV_LUT_ENTRIES_8BIT, 0.9f);
    retabled.s.lut[0].opacity = 0.01f;
    // The exhaustive frames first: one platform at a time in a process (SystemC's context).
    const result want_moved = on_vp(moved, 1, true), want_retabled = on_vp(retabled, 1, true);
    rv_vp_config vc;
    rv_vp_config_default(&vc);
    vp_device d(&vc);
    render_vp(d, c.s); // builds the acceleration for the first volume and table
    expect_same_bits(want_moved.rgba, render_vp(d, moved.s), "after a new volume");
    expect_same_bits(want_retabled.rgba, render_vp(d, retabled.s), "after a new table");
}

TEST(AccelerationState, ATableWithASignBitIsRenderedExactlyWithoutSkipping)
{
    config c{"", base_scene(), {}, true};
    c.s.lut[5].g = -0.0f; // accepted by the driver (not below 0), but not "clean"
    const result exact = on_vp(c, 1, true), fast = on_vp(c, 2, false);
    expect_same_bits(exact.rgba, fast.rgba, "unclean table");
    EXPECT_EQ(fast.computed, fast.samples);
}

// Early termination (an opt-in approximation): no channel moves by more than the threshold
// (the colours are at most 1), plus float rounding; fewer samples are computed.
TEST(EarlyTermination, NoChannelMovesByMoreThanTheThreshold)
{
    config c{"", base_scene(), {}, true};
    c.s.lut = ramp_lut(RV_LUT_ENTRIES_8BIT, 1.0f); // nearly opaque inside the balls
    c.s.mode.opacity_correction = 1;
    const result exact = on_vp(c, 2, false);
    uint64_t previous = exact.computed;
    for (float t : {0.001f, 0.01f, 0.1f, 0.5f}) {
        const result approx = on_vp(c, 2, false, t);
        double worst = 0;
        for (size_t i = 0; i < exact.rgba.size(); ++i)
            worst = std::max(worst, std::fabs(double(exact.rgba[i]) - approx.rgba[i]));
        EXPECT_LE(worst, t + 1e-6) << "threshold " << t;
        EXPECT_LE(approx.computed, previous) << "threshold " << t;
        previous = approx.computed;
    }
    EXPECT_LT(previous, exact.computed) << "a threshold of 0.5 stops some rays early";
}

TEST(SimulatorOptions, InvalidValuesAreRefusedWithAMessage)
{
    rv_vp_config vc;
    char error[256] = "";
    for (float t : {-0.1f, 1.0f, 1.5f, NAN}) {
        rv_vp_config_default(&vc);
        vc.early_termination = t;
        EXPECT_EQ(rv_vp_create(&vc, error, sizeof error), nullptr) << t;
        EXPECT_NE(std::string(error).find("early termination"), std::string::npos) << error;
    }
    rv_vp_config_default(&vc);
    vc.threads = 5000;
    EXPECT_EQ(rv_vp_create(&vc, error, sizeof error), nullptr);
    EXPECT_NE(std::string(error).find("threads"), std::string::npos) << error;
}

} // namespace
