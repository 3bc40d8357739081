// SPDX-License-Identifier: MIT
// The c/alpha-LUT alone (s.4.2.3): its registers and table memory on the internal-bus socket,
// hand-built batches of voxel values on its link, and the leaves it hands the recording target
// standing for the VCP tree. Leaves are eq. (1)'s K_i = c_i (1 - alpha_i) with alpha the
// transparency (1 = clear); the table is linear between entries and clamped at its ends.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver_regs.h"
#include "support/ray_builders.h"
#include "support/unit_bench.h"
#include "voxel/c_alpha_lut.h"

namespace {

using namespace rv::test;
using rv::eq::ka;

constexpr uint32_t k_cycle_ps = 480000; // the continuous machine cycle, 2 x (160 + 80) ns
constexpr uint64_t k_table = RV_LUT_TABLE_BASE - RV_LUT_BASE;

void expect_leaf(const ka& got, const ka& want, const char* what)
{
    EXPECT_FLOAT_EQ(got.r, want.r) << what;
    EXPECT_FLOAT_EQ(got.g, want.g) << what;
    EXPECT_FLOAT_EQ(got.b, want.b) << what;
    EXPECT_FLOAT_EQ(got.alpha, want.alpha) << what;
}

// One ray of `values.size()` samples along +z (its geometry matters only to opacity correction).
rv::ray_batch samples(std::vector<float> values)
{
    rv::ray_batch b;
    b.rays.push_back(ray_along_z(static_cast<int>(values.size())));
    b.values = std::move(values);
    b.section_values.assign(1, 0.0f);
    return b;
}

class CAlphaLut : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        lut = &make<rv::c_alpha_lut>("lut");
        bus = &make<test_initiator>("scu");
        vmu = &make<test_initiator>("vmu_beam");
        vcp = &make<recording_target>("vcp");
        bus->socket.bind(lut->in);
        vmu->socket.bind(lut->values_in);
        lut->leaves_out.bind(vcp->socket);
        // The hardware's output, every sample's leaf (the simulator's compact output has its
        // own test).
        lut->attach(exact);
        elaborate();
        ASSERT_EQ(bus->write32(RV_LUT_ENTRIES, RV_LUT_ENTRIES_8BIT), tlm::TLM_OK_RESPONSE);
        // Entry 10: orange, 3/4 opaque; entry 11: green, 1/4 opaque; 0 clear; 1 white, opaque.
        entry(10, 1.0f, 0.5f, 0.0f, 0.25f, 1.3f);
        entry(11, 0.0f, 1.0f, 0.0f, 0.75f, 1.5f);
        entry(0, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f);
        entry(1, 1.0f, 1.0f, 1.0f, 0.0f, 1.0f);
        entry(255, 0.0f, 0.0f, 0.5f, 0.5f, 2.0f);
    }
    // Table entry i as streamed: 5 float32 words r, g, b, alpha (transparency), refractive index.
    void entry(uint32_t i, float r, float g, float b, float alpha, float n)
    {
        auto f = [](float x) { return rv::float_to_bits(x); };
        ASSERT_EQ(
            bus->write32s(k_table + RV_LUT_ENTRY_BYTES * i, {f(r), f(g), f(b), f(alpha), f(n)}),
            tlm::TLM_OK_RESPONSE);
    }
    void set_mode(uint32_t mode)
    {
        ASSERT_EQ(bus->write32s(RV_LUT_MODE, {mode, k_cycle_ps}), tlm::TLM_OK_RESPONSE);
    }
    // The batch as the VCP tree received it.
    const rv::ray_batch& classify(rv::ray_batch b)
    {
        EXPECT_EQ(vmu->send(b), tlm::TLM_OK_RESPONSE);
        return vcp->batches().back()->batch;
    }

    rv::simulation exact{rv::simulation_config{1, true, 0.0f}};
    rv::simulation fast{rv::simulation_config{1, false, 0.0f}};
    rv::c_alpha_lut* lut = nullptr;
    test_initiator* bus = nullptr;
    test_initiator* vmu = nullptr;
    recording_target* vcp = nullptr;
};

TEST_F(CAlphaLut, RegistersAndTheirDecoding)
{
    EXPECT_EQ(bus->read32(RV_LUT_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->read32(RV_LUT_LATENCY), RV_LUT_LATENCY_CYCLES);
    EXPECT_EQ(bus->write32(RV_LUT_LATENCY, 5), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(bus->read32(RV_LUT_ENTRIES), RV_LUT_ENTRIES_8BIT);
    set_mode((RV_MODE_INDEX_DIFFERENCE << RV_MODE_INDEX_SHIFT) | RV_MODE_OPACITY_CORRECT_MASK |
             RV_LUT_MODE_SECTION_OVER | RV_MODE_RAYTRACE_MASK);
    ASSERT_EQ(bus->write32(RV_LUT_RT_DELTA, rv::float_to_bits(12.5f)), tlm::TLM_OK_RESPONSE);
    const rv::kernel::lut_config c = lut->config();
    EXPECT_EQ(c.indexing, rv::eq::lut_indexing::difference);
    EXPECT_TRUE(c.opacity_correct);
    EXPECT_TRUE(c.section_over);
    EXPECT_TRUE(c.raytrace);
    EXPECT_EQ(c.rt_delta, 12.5f);
    set_mode(0);
    EXPECT_EQ(lut->config().indexing, rv::eq::lut_indexing::value);
    EXPECT_FALSE(lut->config().section_over);
}

TEST_F(CAlphaLut, TheTableMemoryIsWordsOfEntries)
{
    uint32_t w[5] = {};
    ASSERT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table + RV_LUT_ENTRY_BYTES * 11, w, 20),
              tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(rv::bits_to_float(w[1]), 1.0f) << "word 1: green";
    EXPECT_EQ(rv::bits_to_float(w[3]), 0.75f) << "word 3: transparency";
    EXPECT_EQ(rv::bits_to_float(w[4]), 1.5f) << "word 4: refractive index";
    const rv::eq::lut_entry e = lut->lookup(10.5f);
    EXPECT_FLOAT_EQ(e.r, 0.5f);
    EXPECT_FLOAT_EQ(e.refractive_index, 1.4f);
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table + 2, w, 4), tlm::TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table, w, 6), tlm::TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table + RV_LUT_ENTRY_BYTES * 255 + 16, w, 8),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "runs past entry 255";
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, 0x1000, w, 4), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "between the registers and the table";
    // ENTRIES reallocates (cleared); a size above 65536 leaves no table.
    ASSERT_EQ(bus->write32(RV_LUT_ENTRIES, RV_LUT_ENTRIES_8BIT), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table + RV_LUT_ENTRY_BYTES * 11, w, 20),
              tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(w[1], 0u);
    ASSERT_EQ(bus->write32(RV_LUT_ENTRIES, RV_LUT_ENTRIES_16BIT + 1), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(bus->access(tlm::TLM_READ_COMMAND, k_table, w, 4), tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

TEST_F(CAlphaLut, ValueIndexGivesEachSampleItsLeafLinearBetweenEntries)
{
    set_mode(0);
    const rv::ray_batch& out = classify(samples({10.0f, 11.0f, 10.5f, 300.0f, -3.0f}));
    ASSERT_EQ(out.leaves.size(), 5u);
    expect_leaf(out.leaves[0], {0.75f, 0.375f, 0.0f, 0.25f}, "entry 10: c (1 - 0.25)");
    expect_leaf(out.leaves[1], {0.0f, 0.25f, 0.0f, 0.75f}, "entry 11: c (1 - 0.75)");
    // 10.5: the entry (0.5, 0.75, 0, 0.5) halfway, then K = c (1 - 0.5).
    expect_leaf(out.leaves[2], {0.25f, 0.375f, 0.0f, 0.5f}, "halfway");
    expect_leaf(out.leaves[3], {0.0f, 0.0f, 0.25f, 0.5f}, "clamped to entry 255");
    expect_leaf(out.leaves[4], {0.0f, 0.0f, 0.0f, 1.0f}, "clamped to entry 0, clear");
    EXPECT_EQ(out.values, (std::vector<float>{10.0f, 11.0f, 10.5f, 300.0f, -3.0f}))
        << "the values travel on unchanged";
}

TEST_F(CAlphaLut, CompactOutputKeepsExactlyTheLeavesThatAreNotClear)
{
    // The simulator's acceleration (docs/design.md, "Simulation speed"): with a clean table the
    // LUT hands on only the leaves that are not exactly (0, 0, 0, 1), with their sample numbers.
    set_mode(0);
    const std::vector<float> values{10.0f, -3.0f, 11.0f, 0.0f, 0.25f};
    const rv::ray_batch dense = classify(samples(values));
    lut->attach(fast);
    const rv::ray_batch& out = classify(samples(values));
    ASSERT_TRUE(out.compact);
    ASSERT_FALSE(dense.compact);
    ASSERT_EQ(out.rays[0].leaf_count, 3u) << "samples 1 and 3 read entry 0, which is clear";
    const uint32_t kept[] = {0, 2, 4};
    for (unsigned i = 0; i < 3; ++i) {
        EXPECT_EQ(out.leaf_at[i], kept[i]);
        expect_leaf(out.leaves[i], dense.leaves[kept[i]], "the same leaf as the dense output");
    }
    // A table with a sign bit set (-0 green in entry 11) is not clean: nothing is dropped.
    entry(11, 0.0f, -0.0f, 0.0f, 0.75f, 1.5f);
    set_mode(0);
    EXPECT_FALSE(classify(samples(values)).compact);
}

TEST_F(CAlphaLut, DifferenceIndexUsesAdjacentSamples)
{
    set_mode(RV_MODE_INDEX_DIFFERENCE << RV_MODE_INDEX_SHIFT);
    // |v_j - v_(j-1)|: 0 (the first sample has none), 1, 0.5.
    const rv::ray_batch& out = classify(samples({10.0f, 11.0f, 10.5f}));
    expect_leaf(out.leaves[0], {0.0f, 0.0f, 0.0f, 1.0f}, "index 0: clear");
    expect_leaf(out.leaves[1], {1.0f, 1.0f, 1.0f, 0.0f}, "index 1: white, opaque");
    expect_leaf(out.leaves[2], {0.25f, 0.25f, 0.5f, 0.5f}, "index 0.5: (0.5, 0.5, 1) x (1 - 0.5)");
}

// Pre-integrated: the leaf of sample j is the entry of the pair (v_(j-1), v_j); the first sample
// is half a step of its own value (transparency^0.5), the last its segment in front of half a
// step of its own. A table of 256 entries cannot be read so: the batch is refused.
TEST_F(CAlphaLut, PairIndexReadsTheSegmentsEntries)
{
    set_mode(RV_MODE_INDEX_PAIR << RV_MODE_INDEX_SHIFT);
    rv::ray_batch two = samples({10.0f, 11.0f});
    EXPECT_EQ(vmu->send(two), tlm::TLM_COMMAND_ERROR_RESPONSE)
        << "256 entries under the pair index";
    ASSERT_EQ(bus->write32(RV_LUT_ENTRIES, RV_LUT_ENTRIES_16BIT), tlm::TLM_OK_RESPONSE);
    entry(10 * 256 + 10, 0.0f, 0.0f, 1.0f, 0.25f, 1.0f); // (10, 10)
    entry(10 * 256 + 11, 1.0f, 0.0f, 0.0f, 0.5f, 1.0f);  // (10, 11)
    entry(11 * 256 + 11, 0.0f, 1.0f, 0.0f, 0.64f, 1.0f); // (11, 11)
    const rv::ray_batch& out = classify(samples({10.0f, 11.0f}));
    expect_leaf(out.leaves[0], {0.0f, 0.0f, 0.5f, 0.5f}, "(10, 10) for half a step: 0.25^0.5");
    // (10, 11): K = (1, 0, 0) 0.5, alpha 0.5; then (11, 11) for half a step: alpha 0.8,
    // K = (0, 1, 0) 0.2, behind it: K = (0.5, 0.5 0.2, 0), alpha 0.5 0.8.
    expect_leaf(out.leaves[1], {0.5f, 0.1f, 0.0f, 0.4f}, "the last: its segment, then half a step");
}

TEST_F(CAlphaLut, OpacityCorrectionRaisesTransparencyToTheStep)
{
    set_mode(RV_MODE_OPACITY_CORRECT_MASK);
    rv::ray_batch b = samples({10.0f});
    // Direction (0.6, 0.8, 0): principal axis y, one sample per slice stands for 1 / 0.8 = 1.25
    // voxels, so alpha = 0.25^1.25 = 2^-2.5.
    b.rays[0].geom.direction = {0.6, 0.8, 0.0};
    b.rays[0].slices.axis = 1;
    const rv::ray_batch& out = classify(b);
    const float alpha = static_cast<float>(std::pow(2.0, -2.5));
    expect_leaf(out.leaves[0], {1.0f - alpha, 0.5f * (1.0f - alpha), 0.0f, alpha}, "0.25^1.25");
}

TEST_F(CAlphaLut, TheSectionsLeafIsOpaqueAloneAndTheTablesOverTheVolume)
{
    set_mode(0);
    rv::ray_batch b = samples({11.0f});
    b.rays[0].section = true;
    b.section_values[0] = 10.0f;
    expect_leaf(classify(b).section_leaves.at(0), {1.0f, 0.5f, 0.0f, 0.0f},
                "alone: colour, opaque");
    set_mode(RV_LUT_MODE_SECTION_OVER);
    expect_leaf(classify(b).section_leaves.at(0), {0.75f, 0.375f, 0.0f, 0.25f}, "over: the leaf");
}

TEST_F(CAlphaLut, RayTracingMarksSurfaceCandidatesOfAllFiveRays)
{
    set_mode(RV_MODE_RAYTRACE_MASK);
    ASSERT_EQ(bus->write32(RV_LUT_RT_DELTA, rv::float_to_bits(0.75f)), tlm::TLM_OK_RESPONSE);
    // Main ray 10, 10, 11, 11: |11 - 10| = 1 >= 0.75 at sample 2 only. Parallel rays, 4 values a
    // sample (W, E, S, N): east steps by 1 at sample 1, north by 0.5 (below delta) at sample 1.
    rv::ray_batch b = samples({10.0f, 10.0f, 11.0f, 11.0f});
    b.rays[0].read_main = 4;
    b.rays[0].read_parallel = 2;
    b.rays[0].first_parallel = 0;
    b.parallel_values = {10, 10, 10, 10, /* sample 1 */ 10, 11, 10, 10.5f};
    const rv::ray_batch& out = classify(b);
    EXPECT_EQ(out.candidates, (std::vector<uint8_t>{0, 2u << rv::rt::east, 1u, 0}));
    EXPECT_EQ(out.refraction, (std::vector<float>{1.3f, 1.3f, 1.5f, 1.5f})) << "entries 10, 11";
    expect_leaf(out.leaves[2], {0.0f, 0.25f, 0.0f, 0.75f}, "leaves as without ray tracing");
}

TEST_F(CAlphaLut, LatencyErrorsAndAPayloadWithoutABatch)
{
    set_mode(0);
    rv::ray_batch b = samples({10.0f});
    sc_time delay = ns(3);
    ASSERT_EQ(vmu->send(b, delay), tlm::TLM_OK_RESPONSE);
    // LATENCY (1) machine cycles of CYCLE_PS, added before the leaves go on.
    EXPECT_EQ(vcp->seen.back().delay, ns(3) + ps(k_cycle_ps));
    EXPECT_EQ(delay, ns(3) + ps(k_cycle_ps));
    vcp->answer = tlm::TLM_GENERIC_ERROR_RESPONSE;
    EXPECT_EQ(vmu->send(b), tlm::TLM_GENERIC_ERROR_RESPONSE) << "the tree's answer, passed back";
    EXPECT_EQ(vmu->send_without_batch(), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(vcp->seen.size(), 2u) << "nothing is forwarded for the wrong payload";
}

} // namespace
