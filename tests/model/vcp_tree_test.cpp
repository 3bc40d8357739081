// SPDX-License-Identifier: MIT
// The VCP tree unit alone (s.4.3): its control registers on the internal-bus socket, hand-built
// batches of leaves on its link, and the composited rays it hands the recording target standing
// for the shading unit. (compositing_test.cpp checks eq. (4)'s arithmetic itself.)
//
// The leaves used below, front to back: L0 = (0.5, 0, 0; 0.5) and L1 = (0, 0.8, 0; 0.2), with
// alpha the transparency. eq. (4): K = K0 + a0 K1 = (0.5, 0.4, 0), A = a0 a1 = 0.1.
#include <vector>

#include <gtest/gtest.h>

#include "pixel/vcp_tree.h"
#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;
using rv::eq::ka;

constexpr uint32_t k_cycle_ps = 160000;
constexpr ka k_l0{0.5f, 0.0f, 0.0f, 0.5f};
constexpr ka k_l1{0.0f, 0.8f, 0.0f, 0.2f};

void expect_ka(const ka& got, const ka& want, const char* what)
{
    EXPECT_FLOAT_EQ(got.r, want.r) << what;
    EXPECT_FLOAT_EQ(got.g, want.g) << what;
    EXPECT_FLOAT_EQ(got.b, want.b) << what;
    EXPECT_FLOAT_EQ(got.alpha, want.alpha) << what;
}

// A ray along +z from z = -1 sampling slices first, first + step of a 4-slice axis (4 leaves).
rv::ray_record ray(int first, int step, int count, uint32_t first_value)
{
    rv::ray_record r;
    r.pixel = 0;
    r.geom = {{0.5, 0.5, -1.0}, {0, 0, step}};
    r.slices = rv::eq::slice_range{};
    r.slices.axis = 2;
    r.slices.u = 0;
    r.slices.v = 1;
    r.slices.first = first;
    r.slices.step = step;
    r.slices.count = count;
    r.tree_span = 4;
    r.first_value = first_value;
    return r;
}

rv::ray_batch leaves(std::vector<rv::ray_record> rays, std::vector<ka> l)
{
    rv::ray_batch b;
    b.rays = std::move(rays);
    b.leaves = std::move(l);
    b.values.assign(b.leaves.size(), 0.0f);
    return b;
}

class VcpTreeUnit : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        vcp = &make<rv::vcp_tree>("vcp");
        bus = &make<test_initiator>("scu");
        lut = &make<test_initiator>("lut");
        shading = &make<recording_target>("shading");
        bus->socket.bind(vcp->in);
        lut->socket.bind(vcp->leaves_in);
        vcp->pixels_out.bind(shading->socket);
        elaborate();
    }
    void set_ctrl(uint32_t ctrl)
    {
        ASSERT_EQ(bus->write32s(RV_VCP_CTRL, {ctrl, k_cycle_ps}), tlm::TLM_OK_RESPONSE);
    }
    const rv::ray_batch& composite(rv::ray_batch b)
    {
        EXPECT_EQ(lut->send(b), tlm::TLM_OK_RESPONSE);
        return shading->batches().back()->batch;
    }

    rv::vcp_tree* vcp = nullptr;
    test_initiator* bus = nullptr;
    test_initiator* lut = nullptr;
    recording_target* shading = nullptr;
};

TEST_F(VcpTreeUnit, RegistersAndTheirDecoding)
{
    EXPECT_EQ(bus->read32(RV_VCP_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->read32(RV_VCP_LEVELS), 9u) << "512 leaves";
    EXPECT_EQ(bus->read32(RV_VCP_LATENCY), 9u) << "one cycle per level";
    EXPECT_EQ(bus->write32(RV_VCP_LEVELS, 3), tlm::TLM_COMMAND_ERROR_RESPONSE);
    set_ctrl(RV_VCP_CTRL_DEPTH | (RV_MODE_PRECISION_FIXED12 << RV_MODE_PRECISION_SHIFT));
    rv::kernel::vcp_config c = vcp->config();
    EXPECT_TRUE(c.depth);
    EXPECT_EQ(c.fixed_bits, 12u);
    EXPECT_FALSE(c.raytrace);
    set_ctrl(RV_MODE_RAYTRACE_MASK);
    c = vcp->config();
    EXPECT_FALSE(c.depth);
    EXPECT_EQ(c.fixed_bits, 0u) << "float";
    EXPECT_TRUE(c.raytrace);
}

TEST_F(VcpTreeUnit, LeavesSitAtTheirSlicesAndTheRestAreClear)
{
    set_ctrl(0);
    // Ray 0 samples slices 1, 2 (+z): leaves [clear, L0, L1, clear]. Ray 1 runs along -z over
    // slices 2, 1: its first sample is leaf 4 - 1 - 2 = 1 in depth order, the same tree. Ray 2
    // misses the volume: the clear leaf.
    rv::ray_batch b =
        leaves({ray(1, 1, 2, 0), ray(2, -1, 2, 2), ray(0, 1, 0, 4)}, {k_l0, k_l1, k_l0, k_l1});
    const rv::ray_batch& out = composite(b);
    ASSERT_EQ(out.composited.size(), 3u);
    expect_ka(out.composited[0], {0.5f, 0.4f, 0.0f, 0.1f}, "eq. (4): L0 in front of L1");
    expect_ka(out.composited[1], {0.5f, 0.4f, 0.0f, 0.1f}, "reversed ray, same depth order");
    expect_ka(out.composited[2], rv::eq::clear_leaf, "no sample");
    EXPECT_TRUE(out.depth.empty()) << "no depth channel without DEPTH";
    // The other order shows the tree does not commute: L1 in front gives (0.1, 0.8, 0; 0.1).
    const rv::ray_batch& swapped = composite(leaves({ray(1, 1, 2, 0)}, {k_l1, k_l0}));
    expect_ka(swapped.composited[0], {0.1f, 0.8f, 0.0f, 0.1f}, "L1 in front of L0");
}

TEST_F(VcpTreeUnit, TheDepthChannelIsCompositedLikeColour)
{
    set_ctrl(RV_VCP_CTRL_DEPTH);
    // Slices 1, 2 from z = -1: t = 2.5 and 3.5. D = t0 (1 - a0) + a0 t1 (1 - a1)
    // = 2.5 x 0.5 + 0.5 x 3.5 x 0.8 = 2.65.
    const rv::ray_batch& out = composite(leaves({ray(1, 1, 2, 0)}, {k_l0, k_l1}));
    ASSERT_EQ(out.depth.size(), 1u);
    EXPECT_FLOAT_EQ(out.depth[0], 2.65f);
    expect_ka(out.composited[0], {0.5f, 0.4f, 0.0f, 0.1f}, "colour unchanged by the depth channel");
}

TEST_F(VcpTreeUnit, FixedPointRoundsEveryLeafAndEveryNode)
{
    set_ctrl(RV_MODE_PRECISION_FIXED8 << RV_MODE_PRECISION_SHIFT);
    // 8 bits, one = 255. Leaves: L0 = (128, 0, 0; 128) (127.5 rounds up), L1 = (0, 204, 0; 51),
    // clear = (0, 0, 0; 255). A node's product rounds (a b + 127) / 255.
    // Level 1: [clear, L0] -> (0 + 255x128 -> 128, 0, 0; 128); [L1, clear] -> (0, 204, 0; 51).
    // Root: (128 + 128x0, 0 + 128x204 -> 102, 0; 128x51 -> 26).
    const rv::ray_batch& out = composite(leaves({ray(1, 1, 2, 0)}, {k_l0, k_l1}));
    const float s = 1.0f / 255.0f;
    expect_ka(out.composited[0], {128 * s, 102 * s, 0.0f, 26 * s}, "8-bit datapath");
}

TEST_F(VcpTreeUnit, TheSectionsLeafGoesInFront)
{
    set_ctrl(RV_VCP_CTRL_DEPTH);
    rv::ray_batch b = leaves({ray(1, 1, 2, 0)}, {k_l0, k_l1});
    b.rays[0].section = true;
    b.rays[0].section_t = 2.0;
    b.section_leaves = {ka{0.2f, 0.0f, 0.0f, 0.5f}};
    const rv::ray_batch& out = composite(b);
    // front (0.2, 0, 0; 0.5) over (0.5, 0.4, 0; 0.1): (0.45, 0.2, 0; 0.05);
    // depth 2 x (1 - 0.5) + 0.5 x 2.65 = 2.325.
    expect_ka(out.composited[0], {0.45f, 0.2f, 0.0f, 0.05f}, "section in front");
    EXPECT_FLOAT_EQ(out.depth[0], 2.325f);
}

TEST_F(VcpTreeUnit, RayTracingCompositesUpToTheSampleBeforeTheHit)
{
    set_ctrl(RV_MODE_RAYTRACE_MASK);
    // Three samples at slices 0..2; the main ray's candidate at sample 2: the pixel is eq. (1)
    // over samples 0 and 1 only (s.5.1).
    rv::ray_batch b = leaves({ray(0, 1, 3, 0)}, {k_l0, k_l1, ka{1, 1, 1, 0}});
    b.values = {10, 10, 20};
    b.refraction = {1.0f, 1.0f, 1.5f};
    b.candidates = {0, 0, 1};
    b.rays[0].read_main = 3;
    const rv::ray_batch& out = composite(b);
    ASSERT_EQ(out.hits.size(), 1u);
    EXPECT_EQ(out.hits[0].main, 2);
    EXPECT_EQ(out.hits[0].n_before, 1.0f) << "sample hit - 2";
    EXPECT_EQ(out.hits[0].n_after, 1.5f) << "sample hit + 1, clamped to the last";
    expect_ka(out.composited[0], {0.5f, 0.4f, 0.0f, 0.1f}, "the white sample at the hit is not in");
}

TEST_F(VcpTreeUnit, LatencyIsOneCyclePerLevelAndErrorsComeBack)
{
    set_ctrl(0);
    rv::ray_batch b = leaves({ray(1, 1, 2, 0)}, {k_l0, k_l1});
    sc_time delay = ns(1);
    ASSERT_EQ(lut->send(b, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(shading->seen.back().delay, ns(1) + ps(9.0 * k_cycle_ps));
    shading->answer = tlm::TLM_BURST_ERROR_RESPONSE;
    EXPECT_EQ(lut->send(b), tlm::TLM_BURST_ERROR_RESPONSE) << "the shading unit's answer";
    EXPECT_EQ(lut->send_without_batch(), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(shading->seen.size(), 2u);
}

} // namespace
