// SPDX-License-Identifier: MIT
// Why triple storage (s.6.1, Fig. 3): with principal-axis sampling the triple banks never
// conflict, at any angle; single-copy memories and equal-step sampling do where the paper says.
#include <cmath>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

constexpr uint64_t k_drain_cycles = 12;

// A 64^3 volume in parallel projection, the eye at `angle` degrees: in the xy plane turning
// from +x to -y ("about z"), or 30 degrees above it turning from +x to +y ("oblique").
scene sweep_scene(double angle_deg, bool oblique, rv_model model)
{
    const uint32_t n = 64;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = smooth_volume(n, n, n, 1);
    s.lut = ramp_lut(256, 0.05f);
    const double t = angle_deg * 3.14159265358979323846 / 180.0, e = 3.14159265358979323846 / 6;
    const double d[3] = {oblique ? std::cos(t) * std::cos(e) : std::cos(t),
                         oblique ? std::sin(t) * std::cos(e) : -std::sin(t),
                         oblique ? std::sin(e) : 0.0};
    s.view.projection = RV_PARALLEL;
    for (int i = 0; i < 3; ++i) {
        s.view.center[i] = n / 2.0f;
        s.view.eye[i] = static_cast<float>(n / 2.0 + 2.0 * n * d[i]);
    }
    s.view.up[2] = 1;
    s.view.view_height = 1.8f * n;
    s.view.width = s.view.height = 48;
    s.mode.model = model;
    s.mode.count_bank_loads = 1;
    return s;
}

uint64_t cycle_ns(rv_model model)
{
    return model == RV_DISCRETE ? 160 : 480;
}

TEST(BankConflicts, TripleBanksWithPrincipalAxisSamplingNeverConflict)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (bool oblique : {false, true}) {
            for (double angle = 0; angle <= 90; angle += 5) { // 45: ties of the principal axis
                const scene s = sweep_scene(angle, oblique, model);
                vp_device d;
                rv_frame_info info{};
                render_vp(d, s, &info);
                EXPECT_GT(info.samples, 10000u);
                EXPECT_EQ(info.bank_conflicts, 0u) << angle << (oblique ? " oblique" : " about z");
                EXPECT_EQ(info.stall_cycles, 0u);
                EXPECT_EQ(info.simulated_ns, (info.rays + k_drain_cycles) * cycle_ns(model));
            }
        }
    }
}

struct measured {
    uint64_t conflicts, stalls, ns, rays;
};

measured run(double angle, bool oblique, rv_memory memory, rv_sampling sampling,
             rv_model model = RV_DISCRETE)
{
    scene s = sweep_scene(angle, oblique, model);
    s.mode.memory = memory;
    s.mode.sampling = sampling;
    vp_device d;
    rv_frame_info info{};
    render_vp(d, s, &info);
    // Every stall holds the whole pipeline for a cycle.
    EXPECT_EQ(info.simulated_ns,
              (info.rays + info.stall_cycles + k_drain_cycles) * cycle_ns(model));
    return measured{info.bank_conflicts, info.stall_cycles, info.simulated_ns, info.rays};
}

TEST(BankConflicts, CubesSkewedCopyIsConflictFreeOnAxisViewsOnly)
{
    for (double axis_view : {0.0, 90.0}) {
        EXPECT_EQ(run(axis_view, false, RV_MEMORY_SKEWED, RV_SAMPLING_PRINCIPAL).conflicts, 0u);
    }
    // At 45 degrees with x falling as y rises, x + y + z is constant along the ray: every sample
    // lands in one bank and the ray takes as many cycles as it has samples.
    const measured m = run(45.0, false, RV_MEMORY_SKEWED, RV_SAMPLING_PRINCIPAL);
    EXPECT_GT(m.conflicts, 20u * m.rays / 2);
    EXPECT_GT(m.ns, 10 * run(45.0, false, RV_MEMORY_TRIPLE, RV_SAMPLING_PRINCIPAL).ns);
    EXPECT_GT(run(20.0, false, RV_MEMORY_SKEWED, RV_SAMPLING_PRINCIPAL).conflicts, 0u);
}

TEST(BankConflicts, EqualStepSamplingConflictsEvenInTripleBanks)
{
    // Fig. 3: equal steps along an oblique ray put two samples in one slice, so in one node.
    EXPECT_EQ(run(0.0, false, RV_MEMORY_TRIPLE, RV_SAMPLING_EQUAL_STEP).conflicts, 0u);
    for (double angle : {20.0, 45.0}) {
        const measured m = run(angle, false, RV_MEMORY_TRIPLE, RV_SAMPLING_EQUAL_STEP);
        EXPECT_GT(m.conflicts, 0u) << angle;
        EXPECT_GT(m.stalls, 0u) << angle;
    }
    EXPECT_GT(run(30.0, true, RV_MEMORY_TRIPLE, RV_SAMPLING_EQUAL_STEP, RV_CONTINUOUS).conflicts,
              0u);
}

TEST(BankConflicts, OneCopyInZSlicesConflictsUnlessTheRaysRunAlongZ)
{
    // Views in the xy plane sample x- or y-slices: all of a ray's samples share its z bank.
    const measured side = run(0.0, false, RV_MEMORY_SLICES, RV_SAMPLING_PRINCIPAL);
    EXPECT_GT(side.conflicts, 0u);
    // Looking down z, every sample is in another z-slice.
    scene s = sweep_scene(0, false, RV_DISCRETE);
    s.view.eye[0] = 32;
    s.view.eye[1] = 32;
    s.view.eye[2] = 200;
    s.view.up[0] = 0;
    s.view.up[1] = 1;
    s.view.up[2] = 0;
    s.mode.memory = RV_MEMORY_SLICES;
    vp_device d;
    rv_frame_info info{};
    render_vp(d, s, &info);
    EXPECT_GT(info.samples, 0u);
    EXPECT_EQ(info.bank_conflicts, 0u);
}

TEST(BankConflicts, TheMemoryOrganisationDoesNotChangeTheImage)
{
    // The voxels' values are the same wherever they are stored: only the timing differs.
    scene s = sweep_scene(33, true, RV_CONTINUOUS);
    vp_device d1;
    const std::vector<float> triple = render_vp(d1, s);
    for (rv_memory m : {RV_MEMORY_SKEWED, RV_MEMORY_SLICES}) {
        s.mode.memory = m;
        vp_device d2;
        EXPECT_EQ(render_vp(d2, s), triple) << m;
    }
}

TEST(BankConflicts, EqualStepImagesMatchThePlainRenderer)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        scene s = sweep_scene(27, true, model);
        s.mode.sampling = RV_SAMPLING_EQUAL_STEP;
        s.mode.memory = RV_MEMORY_SKEWED;
        vp_device d;
        rv_frame_info info{};
        const std::vector<float> vp = render_vp(d, s, &info);
        const rv::plain::frame plain = render_plain(s);
        EXPECT_EQ(vp, plain.rgba) << model;
        EXPECT_EQ(info.samples, plain.samples);
        // Equal steps of one voxel take more samples than one per slice on an oblique view.
        scene p = s;
        p.mode.sampling = RV_SAMPLING_PRINCIPAL;
        EXPECT_GT(info.samples, render_plain(p).samples);
    }
}

TEST(DriverMisuse, WhatIfModesOutOfRangeAreRefused)
{
    vp_device d;
    rv_mode mode{};
    mode.memory = static_cast<rv_memory>(3);
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BAD_VALUE);
    mode.memory = RV_MEMORY_TRIPLE;
    mode.sampling = static_cast<rv_sampling>(2);
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BAD_VALUE);
    mode.sampling = RV_SAMPLING_PRINCIPAL;
    mode.count_bank_loads = 2;
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BAD_VALUE);
}

} // namespace
