// SPDX-License-Identifier: MIT
// Two VMU nodes and the beam read over them, alone: each node's registers and banks written
// through its own socket (as the SCU's fan-out does), hand-built ray batches sent to the beam, and
// what it hands the recording target standing for the LUT.
//
// The volume: 2 x 2 x 2 voxels of 8 bits, v(x, y, z) = 10 + x + 2y + 4z. Triple storage
// (s.4.2.2): node i's X bank holds slice x = i with (y, z) at y + 2z, its Y bank slice y = i with
// (x, z) at x + 2z, its Z bank slice z = i with (x, y) at x + 2y.
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"
#include "voxel/vmu_array.h"

namespace {

using namespace rv::test;

constexpr uint32_t k_cycle_ps = 160000;

uint8_t v(uint32_t x, uint32_t y, uint32_t z)
{
    return static_cast<uint8_t>(10 + x + 2 * y + 4 * z);
}
float fv(uint32_t x, uint32_t y, uint32_t z)
{
    return v(x, y, z);
} // as the VMU hands it on

// A ray with its slices as the ray generator would give them (sampling.h), written out by hand.
rv::ray_record ray(rv::eq::vec3 origin, rv::eq::vec3 dir, unsigned axis, int first, int step,
                   int count, uint32_t first_value)
{
    rv::ray_record r;
    r.pixel = 0;
    r.geom = {origin, dir};
    r.slices = rv::eq::slice_range{};
    r.slices.axis = axis;
    r.slices.u = axis == 0 ? 1 : 0;
    r.slices.v = axis == 2 ? 1 : 2;
    r.slices.first = first;
    r.slices.step = step;
    r.slices.count = count;
    r.tree_span = 2;
    r.first_value = first_value;
    return r;
}

// Along +z through (x, y): slices 0, 1. Along -x through (y, z) = (1.5, 0.5): slices 1, 0.
rv::ray_record along_z(double x, double y, uint32_t first_value = 0)
{
    return ray({x, y, -1.0}, {0, 0, 1}, 2, 0, 1, 2, first_value);
}
rv::ray_record along_minus_x(uint32_t first_value = 0)
{
    return ray({3.0, 1.5, 0.5}, {-1, 0, 0}, 0, 1, -1, 2, first_value);
}

rv::ray_batch make_batch(std::vector<rv::ray_record> rays, bool last = false)
{
    rv::ray_batch b;
    uint32_t samples = 0;
    for (const auto& r : rays) samples += static_cast<uint32_t>(r.slices.count);
    b.rays = std::move(rays);
    b.values.assign(samples, -1.0f);
    b.last = last;
    return b;
}

class VmuArray : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        nodes = &make<sc_core::sc_vector<rv::vmu_node>>("vmu", 2, [](const char* n, size_t i) {
            return new rv::vmu_node(n, static_cast<unsigned>(i));
        });
        node_bus = &make<sc_core::sc_vector<test_initiator>>("node_bus", 2);
        beam = &make<rv::vmu_array>("vmu_beam", *nodes);
        bus = &make<test_initiator>("scu");
        raygen = &make<test_initiator>("raygen");
        lut = &make<recording_target>("lut");
        for (unsigned i = 0; i < 2; ++i) (*node_bus)[i].socket.bind((*nodes)[i].in);
        bus->socket.bind(beam->in);
        raygen->socket.bind(beam->rays_in);
        beam->values_out.bind(lut->socket);
        elaborate();
    }
    test_initiator& node(unsigned i) { return (*node_bus)[i]; }
    // The volume above, as the SCU writes it: the geometry, CONFIGURE, then the three banks.
    void upload()
    {
        for (uint32_t i = 0; i < 2; ++i) {
            ASSERT_EQ(node(i).write32s(RV_VMU_DIM_X,
                                       {2, 2, 2, RV_VOL_FORMAT_U8, RV_VMU_BANK_CTRL_CONFIGURE}),
                      tlm::TLM_OK_RESPONSE);
            uint8_t xb[4] = {v(i, 0, 0), v(i, 1, 0), v(i, 0, 1), v(i, 1, 1)};
            uint8_t yb[4] = {v(0, i, 0), v(1, i, 0), v(0, i, 1), v(1, i, 1)};
            uint8_t zb[4] = {v(0, 0, i), v(1, 0, i), v(0, 1, i), v(1, 1, i)};
            ASSERT_EQ(node(i).access(tlm::TLM_WRITE_COMMAND, RV_VMU_BANK_X_OFFSET, xb, 4),
                      tlm::TLM_OK_RESPONSE);
            ASSERT_EQ(node(i).access(tlm::TLM_WRITE_COMMAND, RV_VMU_BANK_Y_OFFSET, yb, 4),
                      tlm::TLM_OK_RESPONSE);
            ASSERT_EQ(node(i).access(tlm::TLM_WRITE_COMMAND, RV_VMU_BANK_Z_OFFSET, zb, 4),
                      tlm::TLM_OK_RESPONSE);
        }
    }
    void set_mode(uint32_t mode)
    {
        ASSERT_EQ(bus->write32s(RV_BEAM_MODE, {mode, 0, k_cycle_ps}), tlm::TLM_OK_RESPONSE);
    }
    static sc_time cycles(double n) { return ps(n * k_cycle_ps); }

    sc_core::sc_vector<rv::vmu_node>* nodes = nullptr;
    sc_core::sc_vector<test_initiator>* node_bus = nullptr;
    rv::vmu_array* beam = nullptr;
    test_initiator* bus = nullptr;
    test_initiator* raygen = nullptr;
    recording_target* lut = nullptr;
};

TEST_F(VmuArray, ANodesRegistersAndBanks)
{
    EXPECT_EQ(node(1).read32(RV_VMU_ID), RV_ID_VALUE);
    EXPECT_EQ(node(1).read32(RV_VMU_INDEX), 1u);
    EXPECT_EQ(node(1).write32(RV_VMU_INDEX, 5), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(node(1).read32(RV_VMU_LATENCY), RV_VMU_LATENCY_CYCLES);
    uint32_t s = 0;
    EXPECT_EQ(node(1).read32(RV_VMU_BANK_CTRL, s), tlm::TLM_COMMAND_ERROR_RESPONSE) << "write-only";
    EXPECT_EQ(node(1).read32(RV_VMU_BANK_STATUS), 0u) << "no banks before CONFIGURE";
    uint8_t b[4] = {};
    EXPECT_EQ(node(1).access(tlm::TLM_WRITE_COMMAND, RV_VMU_BANK_X_OFFSET, b, 1),
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
    upload();
    EXPECT_EQ(node(1).read32(RV_VMU_BANK_STATUS),
              RV_VMU_BANK_X_PRESENT | RV_VMU_BANK_Y_PRESENT | RV_VMU_BANK_Z_PRESENT);
    const rv::vmu_node& n1 = (*nodes)[1];
    EXPECT_EQ(n1.voxel(rv::axis_x, 1, 1), v(1, 1, 1)) << "X bank: (y, z) = (1, 1)";
    EXPECT_EQ(n1.voxel(rv::axis_y, 1, 0), v(1, 1, 0)) << "Y bank: (x, z) = (1, 0)";
    EXPECT_EQ(n1.voxel(rv::axis_z, 0, 1), v(0, 1, 1)) << "Z bank: (x, y) = (0, 1)";
    EXPECT_EQ(node(1).access(tlm::TLM_READ_COMMAND, RV_VMU_BANK_Z_OFFSET + 2, b, 2),
              tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b[0], v(0, 1, 1));
    EXPECT_EQ(node(1).access(tlm::TLM_READ_COMMAND, RV_VMU_BANK_Z_OFFSET + 2, b, 3),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "past the 4 voxels this volume allocated";
    EXPECT_EQ(node(1).access(tlm::TLM_READ_COMMAND, 0x00080000, b, 1),
              tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "between the registers and the X bank";
}

TEST_F(VmuArray, ANodeHoldsOnlyTheSlicesTheVolumeHasAndReadsSixteenBitsLittleEndian)
{
    // 1 x 2 x 2, 16 bits: node 1 holds no x slice; its Z bank holds the plane z = 1.
    ASSERT_EQ(
        node(1).write32s(RV_VMU_DIM_X, {1, 2, 2, RV_VOL_FORMAT_U16, RV_VMU_BANK_CTRL_CONFIGURE}),
        tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(node(1).read32(RV_VMU_BANK_STATUS), RV_VMU_BANK_Y_PRESENT | RV_VMU_BANK_Z_PRESENT);
    EXPECT_EQ((*nodes)[1].bank_bytes(rv::axis_z), 4u) << "1 x 2 voxels of 2 bytes";
    uint8_t z1[4] = {0x34, 0x12, 0xCD, 0xAB};
    ASSERT_EQ(node(1).access(tlm::TLM_WRITE_COMMAND, RV_VMU_BANK_Z_OFFSET, z1, 4),
              tlm::TLM_OK_RESPONSE);
    EXPECT_EQ((*nodes)[1].voxel(rv::axis_z, 0, 1), 0xABCDu);
    EXPECT_EQ((*nodes)[1].voxel_bytes(), 2u);
}

TEST_F(VmuArray, TheBeamsRegisters)
{
    EXPECT_EQ(bus->read32(RV_BEAM_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->write32(RV_BEAM_ID, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);
    const uint32_t mode = RV_MODE_MODEL_MASK | (RV_MODE_MEMORY_SKEWED << RV_MODE_MEMORY_SHIFT) |
                          RV_MODE_ACCOUNT_MASK | RV_MODE_RAYTRACE_MASK;
    ASSERT_EQ(bus->write32s(RV_BEAM_MODE, {mode, rv::float_to_bits(0.25f), k_cycle_ps}),
              tlm::TLM_OK_RESPONSE);
    const rv::kernel::vmu_config c = beam->config();
    EXPECT_TRUE(c.continuous);
    EXPECT_EQ(c.memory, RV_MODE_MEMORY_SKEWED);
    EXPECT_TRUE(c.account);
    EXPECT_TRUE(c.raytrace);
    EXPECT_EQ(c.rt_delta, 0.25f);
    EXPECT_FALSE(c.read_everything);
    EXPECT_EQ(bus->read32(RV_BEAM_CYCLE_PS), k_cycle_ps);
}

TEST_F(VmuArray, DiscreteReadsTheCrossedVoxelOfEachSliceInDepthOrder)
{
    upload();
    set_mode(0);
    // Ray 0 along +z through (1.5, 0.5): voxel (1, 0) of z-slices 0 then 1. Ray 1 along -x
    // through (y, z) = (1.5, 0.5): voxel (1, 0) of x-slices 1 then 0.
    rv::ray_batch b = make_batch({along_z(1.5, 0.5, 0), along_minus_x(2)});
    sc_time delay = ns(7);
    ASSERT_EQ(raygen->send(b, delay), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(lut->batches().size(), 1u);
    const rv::ray_batch& out = lut->batches()[0]->batch;
    EXPECT_EQ(out.values, (std::vector<float>{fv(1, 0, 0), fv(1, 0, 1), fv(1, 1, 0), fv(0, 1, 0)}));
    EXPECT_EQ(out.conflicts, 0u);
    EXPECT_TRUE(out.section_values.empty()) << "no section on these rays: no section value";
    // Latency: the node's LATENCY (1 cycle) of BEAM_CYCLE_PS, on top of what came in.
    EXPECT_EQ(lut->batches()[0]->delay, ns(7) + cycles(1));
    EXPECT_EQ(delay, ns(7) + cycles(1));
}

TEST_F(VmuArray, ContinuousReadsAreBilinearInTheSlice)
{
    upload();
    set_mode(RV_MODE_MODEL_MASK);
    // Through (1.0, 0.5): halfway between the grid values x = 0 and 1 (at 0.5 and 1.5), on y = 0.
    rv::ray_batch b = make_batch({along_z(1.0, 0.5)});
    ASSERT_EQ(raygen->send(b), tlm::TLM_OK_RESPONSE);
    const rv::ray_batch& out = lut->batches().at(0)->batch;
    EXPECT_EQ(out.values, (std::vector<float>{10.5f, 14.5f}));
}

TEST_F(VmuArray, TheSectionsSampleIsReadAtItsPoint)
{
    upload();
    set_mode(0);
    rv::ray_record r = along_z(1.5, 0.5);
    r.section = true;
    r.section_point = {1.5, 0.5, 1.0}; // on the plane z = 1: the cell of slice 1
    rv::ray_batch b = make_batch({r});
    ASSERT_EQ(raygen->send(b), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(lut->batches().at(0)->batch.section_values, (std::vector<float>{fv(1, 0, 1)}));
}

TEST_F(VmuArray, ConflictingReadsStallThisRowAndEveryLaterRowOfTheFrame)
{
    upload();
    // One copy, z-slice i in bank i: the ray along -x reads both samples (z = 0) from bank 0.
    // A bank serves one read a cycle (discrete), so the ray takes 2 cycles: 1 conflict, 1 stall.
    set_mode(RV_MODE_MEMORY_SLICES << RV_MODE_MEMORY_SHIFT);
    rv::ray_batch first = make_batch({along_minus_x()});
    ASSERT_EQ(raygen->send(first), tlm::TLM_OK_RESPONSE);
    rv::ray_batch last = make_batch({along_minus_x()}, true);
    ASSERT_EQ(raygen->send(last), tlm::TLM_OK_RESPONSE);
    rv::ray_batch next_frame = make_batch({along_minus_x()});
    ASSERT_EQ(raygen->send(next_frame), tlm::TLM_OK_RESPONSE);
    const auto out = lut->batches();
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0]->batch.conflicts, 1u);
    EXPECT_EQ(out[0]->batch.stall_cycles, 1u);
    EXPECT_EQ(out[0]->batch.values, (std::vector<float>{fv(1, 1, 0), fv(0, 1, 0)}));
    EXPECT_EQ(out[0]->delay, cycles(1 + 1));
    EXPECT_EQ(out[1]->delay, cycles(1 + 2)) << "the first row's stall delays the second";
    EXPECT_EQ(out[2]->delay, cycles(1 + 1)) << "a new frame starts without stalls";
    // The machine's own triple storage, counted (ACCOUNT): slices 1 and 0 are in nodes 1 and 0.
    // The SCU writes MODE when a frame starts, so the unfinished frame's stall is forgotten.
    set_mode(RV_MODE_ACCOUNT_MASK);
    rv::ray_batch triple = make_batch({along_minus_x()}, true);
    ASSERT_EQ(raygen->send(triple), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(lut->batches().at(3)->batch.conflicts, 0u);
    EXPECT_EQ(lut->batches().at(3)->delay, cycles(1)) << "a MODE write starts a frame: no stall";
}

TEST_F(VmuArray, ErrorsComeBackAndAPayloadWithoutABatchIsRefused)
{
    upload();
    set_mode(0);
    lut->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    rv::ray_batch b = make_batch({along_z(0.5, 0.5)});
    EXPECT_EQ(raygen->send(b), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "the LUT's answer, passed back";
    lut->answer = tlm::TLM_OK_RESPONSE;
    EXPECT_EQ(raygen->send_without_batch(), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(lut->seen.size(), 1u) << "nothing is forwarded for the wrong payload";
}

} // namespace
