// SPDX-License-Identifier: MIT
// The SCU alone: a test initiator on its host socket (registers, stream and frame windows) and a
// recording target on its internal-bus socket standing for the bus and every unit behind it, so
// the tests see the exact transactions the SCU issues. (Upload timing through the real buses:
// tests/e2e/platform_test.cpp.)
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "control/scu.h"
#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;

constexpr unsigned k_nodes = 4;
const sc_time k_internal = ns(10); // the fake internal bus: 10 ns a transaction

class Scu : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        scu = &make<rv::scu>("scu", k_nodes, rv::bus_config{});
        host = &make<test_initiator>("host");
        units = &make<recording_target>("internal_bus");
        host->socket.bind(scu->host_in);
        scu->bus_out.bind(units->socket);
        units->latency = k_internal;
        // The units' registers as the SCU's writes leave them, by internal-bus address.
        units->on_transport = [this](tlm::tlm_generic_payload& gp, sc_time&) {
            if (gp.get_command() != tlm::TLM_WRITE_COMMAND) return;
            for (unsigned i = 0; i + 4 <= gp.get_data_length(); i += 4) {
                written[gp.get_address() + i] = rv::load_le32(gp.get_data_ptr() + i);
            }
        };
        // The wires: the interrupt line (recorded) and the frame-done wire (the test drives it).
        irq_line = &make<sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS>>("irq_line");
        frame_line = &make<sc_core::sc_signal<rv::frame_report>>("frame_done_line");
        irq_probe = &make<signal_probe<bool>>("irq_probe");
        scu->irq.bind(*irq_line);
        irq_probe->in.bind(*irq_line);
        scu->frame_done_in.bind(*frame_line);
        abort_line = &make<sc_core::sc_signal<uint64_t>>("frames_aborted_line");
        scu->frames_aborted_in.bind(*abort_line);
        elaborate();
    }
    uint32_t reg(uint32_t offset) { return host->read32(offset); }
    void set(uint32_t offset, uint32_t value)
    {
        ASSERT_EQ(host->write32(offset, value), tlm::TLM_OK_RESPONSE) << std::hex << offset;
    }
    // VOL_DIM_X .. VOL_FORMAT, one burst.
    void volume(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t format = RV_VOL_FORMAT_U8)
    {
        ASSERT_EQ(host->write32s(RV_SCU_VOL_DIM_X, {nx, ny, nz, format}), tlm::TLM_OK_RESPONSE);
    }
    tlm::tlm_response_status stream(const void* data, unsigned len)
    {
        return host->access(tlm::TLM_WRITE_COMMAND, RV_HOST_STREAM_BASE, const_cast<void*>(data),
                            len);
    }
    // A finished command: DONE, then cleared.
    void expect_done()
    {
        run(ns(100000));
        EXPECT_EQ(reg(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_DONE);
        set(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE);
    }
    // 2 x 2 x 2 voxels of 8 bits, bytes 1..8 (x fastest).
    void upload()
    {
        volume(2, 2, 2);
        set(RV_SCU_CMD, RV_SCU_CMD_UPLOAD_VOLUME);
        const uint8_t voxels[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        ASSERT_EQ(stream(voxels, 8), tlm::TLM_OK_RESPONSE);
        expect_done();
    }
    void load_lut()
    {
        set(RV_SCU_LUT_ENTRIES, RV_LUT_ENTRIES_8BIT);
        set(RV_SCU_CMD, RV_SCU_CMD_LOAD_LUT);
        std::vector<uint8_t> table(RV_LUT_ENTRIES_8BIT * RV_LUT_ENTRY_BYTES, 0);
        ASSERT_EQ(stream(table.data(), static_cast<unsigned>(table.size())), tlm::TLM_OK_RESPONSE);
        expect_done();
    }
    // Upload, LUT and a 2 x 2 view; the internal transactions so far are forgotten.
    void ready_to_render()
    {
        upload();
        load_lut();
        set(RV_SCU_IMG_WIDTH, 2);
        set(RV_SCU_IMG_HEIGHT, 2);
        units->seen.clear();
        written.clear();
    }
    uint32_t error_after(uint32_t command)
    {
        set(RV_SCU_CMD, command);
        return reg(RV_SCU_ERROR);
    }

    rv::scu* scu = nullptr;
    test_initiator* host = nullptr;
    recording_target* units = nullptr;
    std::map<uint64_t, uint32_t> written;
    // The levels the interrupt line took, each settled (the SCU drives it as a signal).
    const std::vector<bool>& irq_levels()
    {
        settle();
        return irq_probe->values;
    }
    // The shading unit's frame-done wire: a new report at `when`.
    void frame_done(const sc_time& when, uint64_t rays, uint64_t samples, uint64_t conflicts,
                    uint64_t stalls)
    {
        rv::frame_report r;
        r.frame = ++frames;
        r.done_at = when;
        r.rays = rays;
        r.samples = samples;
        r.conflicts = conflicts;
        r.stall_cycles = stalls;
        frame_line->write(r);
        settle();
    }
    sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS>* irq_line = nullptr;
    sc_core::sc_signal<rv::frame_report>* frame_line = nullptr;
    sc_core::sc_signal<uint64_t>* abort_line = nullptr;
    signal_probe<bool>* irq_probe = nullptr;
    uint64_t frames = 0;
};

TEST_F(Scu, RegisterAccessRules)
{
    EXPECT_EQ(reg(RV_SCU_ID), RV_ID_VALUE);
    EXPECT_EQ(reg(RV_SCU_NODES), k_nodes) << "the nodes it was built with";
    EXPECT_EQ(host->write32(RV_SCU_ID, 1), tlm::TLM_COMMAND_ERROR_RESPONSE) << "ID is read-only";
    uint32_t v = 0;
    EXPECT_EQ(host->read32(RV_SCU_CMD, v), tlm::TLM_COMMAND_ERROR_RESPONSE) << "CMD is write-only";
    EXPECT_EQ(host->read32(0x028, v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "a hole in the block";
    EXPECT_EQ(host->read32(0x00200000, v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "a hole in the map";
    set(RV_SCU_VOL_DIM_X, 77);
    EXPECT_EQ(reg(RV_SCU_VOL_DIM_X), 77u);
    EXPECT_EQ(host->read32(RV_HOST_STREAM_BASE, v), tlm::TLM_COMMAND_ERROR_RESPONSE)
        << "the stream window is write-only";
    EXPECT_EQ(host->write32(RV_HOST_FRAME_BASE, 0), tlm::TLM_COMMAND_ERROR_RESPONSE)
        << "the frame window is read-only";
    // Debug: the registers, never the windows (they have side effects).
    EXPECT_EQ(host->debug(tlm::TLM_READ_COMMAND, RV_SCU_ID, &v, 4), 4u);
    EXPECT_EQ(host->debug(tlm::TLM_READ_COMMAND, RV_HOST_FRAME_BASE, &v, 4), 0u);
    EXPECT_TRUE(units->seen.empty()) << "nothing reached the internal bus";
}

TEST_F(Scu, StreamDataWithoutACommandIsRefusedAndReported)
{
    uint8_t data[16] = {};
    EXPECT_EQ(stream(data, sizeof data), tlm::TLM_GENERIC_ERROR_RESPONSE);
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_ERROR);
    EXPECT_EQ(reg(RV_SCU_ERROR), RV_SCU_ERR_STRAY_DATA);
    // Clearing the interrupt clears the error state.
    set(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_ERROR);
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_ERROR);
}

TEST_F(Scu, BadParametersAndUnknownCommandsFail)
{
    volume(k_nodes + 1, 1, 1);
    EXPECT_EQ(error_after(RV_SCU_CMD_UPLOAD_VOLUME), RV_SCU_ERR_BAD_DIMS) << "wider than the nodes";
    volume(1, 1, 1, 2);
    EXPECT_EQ(error_after(RV_SCU_CMD_UPLOAD_VOLUME), RV_SCU_ERR_BAD_FORMAT);
    EXPECT_EQ(error_after(0x77), RV_SCU_ERR_BAD_COMMAND);
    set(RV_SCU_LUT_ENTRIES, 300);
    EXPECT_EQ(error_after(RV_SCU_CMD_LOAD_LUT), RV_SCU_ERR_BAD_LUT_SIZE);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_NO_VOLUME);
    EXPECT_TRUE(units->seen.empty()) << "a refused command issues nothing";
}

TEST_F(Scu, CommandsQueueBehindAStreamAndRunInOrder)
{
    volume(2, 2, 2);
    set(RV_SCU_LUT_ENTRIES, 256);
    set(RV_SCU_CMD, RV_SCU_CMD_UPLOAD_VOLUME);
    set(RV_SCU_CMD, RV_SCU_CMD_LOAD_LUT);
    EXPECT_EQ(reg(RV_SCU_CMD_FREE), RV_SCU_CMD_FIFO_DEPTH - 1)
        << "LOAD_LUT waits behind the upload";
    EXPECT_EQ(reg(RV_SCU_STREAM_LEFT), 8u);
    const uint8_t voxels[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ASSERT_EQ(stream(voxels, 8), tlm::TLM_OK_RESPONSE);
    run(ns(100000));
    EXPECT_EQ(reg(RV_SCU_STREAM_LEFT), 256u * RV_LUT_ENTRY_BYTES) << "the LUT stream is now active";
    const uint32_t status = reg(RV_SCU_STATUS);
    EXPECT_TRUE(status & RV_SCU_STATUS_VOLUME_VALID);
    EXPECT_TRUE(status & RV_SCU_STATUS_STREAM);
    EXPECT_EQ(units->seen.back().address, RV_LUT_BASE + RV_LUT_ENTRIES) << "LOAD_LUT has started";
}

TEST_F(Scu, ResetReturnsToIdleAndForgetsTheVolume)
{
    upload();
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_VOLUME_VALID);
    set(RV_SCU_CTRL, RV_SCU_CTRL_RESET | RV_SCU_CTRL_IRQ_EN);
    EXPECT_EQ(reg(RV_SCU_STATUS), 0u);
    EXPECT_EQ(reg(RV_SCU_CTRL), RV_SCU_CTRL_IRQ_EN) << "RESET self-clears; IRQ_EN stays";
    EXPECT_EQ(reg(RV_SCU_VOL_DIM_X), 0u) << "the registers are back at reset";
}

TEST_F(Scu, UploadConfiguresEveryNodeThenFansEachPlaneOutToThreeBanks)
{
    upload();
    // Voxel (x, y, z) is byte 1 + x + 2y + 4z. Node x's X bank takes column x of each plane at
    // y + ny z, node y's Y bank row y at x + nx z, node z's Z bank the whole plane.
    struct expected {
        uint64_t address;
        std::vector<unsigned char> data;
    };
    auto geometry = [](uint32_t node) {
        std::vector<unsigned char> d(20);
        const uint32_t w[5] = {2, 2, 2, RV_VOL_FORMAT_U8, RV_VMU_BANK_CTRL_CONFIGURE};
        for (int i = 0; i < 5; ++i) rv::store_le32(d.data() + 4 * i, w[i]);
        return expected{RV_VMU_NODE_BASE(node) + RV_VMU_DIM_X, d};
    };
    const std::vector<expected> want = {
        geometry(0),
        geometry(1),
        {RV_VMU_NODE_BASE(0) + RV_VMU_BANK_X_OFFSET + 0, {1, 3}},
        {RV_VMU_NODE_BASE(1) + RV_VMU_BANK_X_OFFSET + 0, {2, 4}},
        {RV_VMU_NODE_BASE(0) + RV_VMU_BANK_Y_OFFSET + 0, {1, 2}},
        {RV_VMU_NODE_BASE(1) + RV_VMU_BANK_Y_OFFSET + 0, {3, 4}},
        {RV_VMU_NODE_BASE(0) + RV_VMU_BANK_Z_OFFSET, {1, 2, 3, 4}},
        {RV_VMU_NODE_BASE(0) + RV_VMU_BANK_X_OFFSET + 2, {5, 7}},
        {RV_VMU_NODE_BASE(1) + RV_VMU_BANK_X_OFFSET + 2, {6, 8}},
        {RV_VMU_NODE_BASE(0) + RV_VMU_BANK_Y_OFFSET + 2, {5, 6}},
        {RV_VMU_NODE_BASE(1) + RV_VMU_BANK_Y_OFFSET + 2, {7, 8}},
        {RV_VMU_NODE_BASE(1) + RV_VMU_BANK_Z_OFFSET, {5, 6, 7, 8}},
    };
    ASSERT_EQ(units->seen.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(units->seen[i].command, tlm::TLM_WRITE_COMMAND) << i;
        EXPECT_EQ(units->seen[i].address, want[i].address) << "transaction " << i;
        EXPECT_EQ(units->seen[i].data, want[i].data) << "transaction " << i;
    }
    // One after the other on the internal bus: each starts when the previous one has ended.
    for (size_t i = 3; i < 7; ++i) {
        EXPECT_EQ(units->seen[i].at(), units->seen[i - 1].at() + k_internal) << i;
    }
}

TEST_F(Scu, ASmallerVolumeReconfiguresTheNodesTheLargerOneUsed)
{
    volume(4, 1, 1);
    set(RV_SCU_CMD, RV_SCU_CMD_UPLOAD_VOLUME);
    const uint8_t four[4] = {};
    ASSERT_EQ(stream(four, 4), tlm::TLM_OK_RESPONSE);
    expect_done();
    units->seen.clear();
    upload(); // 2 x 2 x 2: nodes 2 and 3 are told too, so they free their banks
    for (uint32_t n = 0; n < 4; ++n) {
        EXPECT_EQ(units->seen[n].address, RV_VMU_NODE_BASE(n) + RV_VMU_DIM_X);
    }
    EXPECT_EQ(units->seen[4].address, RV_VMU_NODE_BASE(0) + RV_VMU_BANK_X_OFFSET)
        << "then the data";
}

TEST_F(Scu, LutLoadForwardsWholeEntriesAndCarriesAPartialOne)
{
    set(RV_SCU_LUT_ENTRIES, RV_LUT_ENTRIES_8BIT);
    set(RV_SCU_CMD, RV_SCU_CMD_LOAD_LUT);
    ASSERT_EQ(units->seen.size(), 1u);
    EXPECT_EQ(units->seen[0].address, RV_LUT_BASE + RV_LUT_ENTRIES);
    EXPECT_EQ(units->seen[0].word(0), RV_LUT_ENTRIES_8BIT);
    std::vector<uint8_t> table(RV_LUT_ENTRIES_8BIT * RV_LUT_ENTRY_BYTES);
    for (size_t i = 0; i < table.size(); ++i) table[i] = static_cast<uint8_t>(i * 7);
    ASSERT_EQ(stream(table.data(), 30), tlm::TLM_OK_RESPONSE); // one entry and half of the next
    ASSERT_EQ(units->seen.size(), 2u);
    EXPECT_EQ(units->seen[1].address, RV_LUT_TABLE_BASE);
    EXPECT_EQ(units->seen[1].data, std::vector<unsigned char>(table.begin(), table.begin() + 20));
    EXPECT_EQ(reg(RV_SCU_STREAM_LEFT), table.size() - 30);
    ASSERT_EQ(stream(table.data() + 30, static_cast<unsigned>(table.size() - 30)),
              tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(units->seen.size(), 3u);
    EXPECT_EQ(units->seen[2].address, RV_LUT_TABLE_BASE + 20) << "the carried half starts it";
    EXPECT_EQ(units->seen[2].data, std::vector<unsigned char>(table.begin() + 20, table.end()));
    expect_done();
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_LUT_VALID);
    uint8_t more[4] = {};
    EXPECT_EQ(stream(more, 4), tlm::TLM_GENERIC_ERROR_RESPONSE) << "more than announced";
}

// The bursts RENDER issues: each unit's registers from the SCU's, in the order of the block
// diagram's parameter load, then the ray generator's START (docs/tracing.md has the same
// sequence on the real buses).
TEST_F(Scu, RenderWritesEachUnitsRegistersInBurstsThenStartsTheRayGenerator)
{
    ready_to_render();
    auto f = [](float v) { return rv::float_to_bits(v); };
    const uint32_t mode = RV_MODE_MODEL_MASK | RV_MODE_SHADING_MASK |
                          (RV_MODE_INDEX_DIFFERENCE << RV_MODE_INDEX_SHIFT) |
                          (RV_MODE_PRECISION_FIXED12 << RV_MODE_PRECISION_SHIFT);
    set(RV_SCU_RENDER_MODE, mode);
    set(RV_SCU_EYE_Z, f(-4.0f));
    set(RV_SCU_VIEW_HEIGHT, f(2.0f));
    set(RV_SCU_BG_B, f(0.75f));
    set(RV_SCU_SHADE_DIFFUSE, f(0.5f));
    set(RV_SCU_SPACING_Z, f(2.0f));
    set(RV_SCU_CUT_COUNT, 1);
    set(RV_SCU_CUT0_NZ, f(1.0f));
    set(RV_SCU_SECTION_CTRL, RV_SECTION_ON | RV_SECTION_OVER_VOLUME);
    set(RV_SCU_SECTION_PZ, f(1.0f));
    set(RV_SCU_CMD, RV_SCU_CMD_RENDER);
    EXPECT_EQ(reg(RV_SCU_ERROR), RV_SCU_ERR_NONE);
    const std::vector<std::pair<uint64_t, size_t>> bursts = {
        {RV_FB_BASE + RV_FB_WIDTH, 3},             // WIDTH, HEIGHT, CTRL
        {RV_BEAM_BASE + RV_BEAM_MODE, 3},          // MODE, RT_DELTA, CYCLE_PS
        {RV_LUT_BASE + RV_LUT_MODE, 2},            // MODE, CYCLE_PS
        {RV_VCP_BASE + RV_VCP_CTRL, 2},            // CTRL, CYCLE_PS
        {RV_SHADE_BASE + RV_SHADE_CTRL, 10},       // CTRL .. SPACING_Z
        {RV_RAYGEN_BASE + RV_RAYGEN_MODE, 7},      // MODE .. CYCLE_PS
        {RV_RAYGEN_BASE + RV_RAYGEN_EYE_X, 14},    // EYE_X .. SPACING_Z
        {RV_RAYGEN_BASE + RV_RAYGEN_CUT_COUNT, 7}, // the count and one plane
        {RV_RAYGEN_BASE + RV_RAYGEN_SECTION_CTRL, 7},
        {RV_RAYGEN_BASE + RV_RAYGEN_CTRL, 1},
    };
    ASSERT_EQ(units->seen.size(), bursts.size());
    for (size_t i = 0; i < bursts.size(); ++i) {
        EXPECT_EQ(units->seen[i].address, bursts[i].first) << "burst " << i;
        EXPECT_EQ(units->seen[i].words(), bursts[i].second) << "burst " << i;
    }
    // Continuous, page pairs: 2 x (160 + 80) ns is every unit's machine cycle (s.4.4).
    for (uint64_t at : {RV_BEAM_BASE + RV_BEAM_CYCLE_PS, RV_LUT_BASE + RV_LUT_CYCLE_PS,
                        RV_VCP_BASE + RV_VCP_CYCLE_PS, RV_SHADE_BASE + RV_SHADE_CYCLE_PS,
                        RV_RAYGEN_BASE + RV_RAYGEN_CYCLE_PS}) {
        EXPECT_EQ(written[at], 480000u) << std::hex << at;
    }
    // Each unit's mode register holds the RENDER_MODE fields it uses, and its own bits.
    EXPECT_EQ(written[RV_FB_BASE + RV_FB_CTRL], RV_FB_CTRL_CONFIGURE);
    EXPECT_EQ(written[RV_BEAM_BASE + RV_BEAM_MODE], RV_MODE_MODEL_MASK);
    EXPECT_EQ(written[RV_LUT_BASE + RV_LUT_MODE],
              (RV_MODE_INDEX_DIFFERENCE << RV_MODE_INDEX_SHIFT) | RV_LUT_MODE_SECTION_OVER);
    EXPECT_EQ(written[RV_VCP_BASE + RV_VCP_CTRL],
              RV_VCP_CTRL_DEPTH | (RV_MODE_PRECISION_FIXED12 << RV_MODE_PRECISION_SHIFT));
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_CTRL], RV_SHADE_CTRL_DEPTH_GRADIENT);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_MODE], mode) << "the generator takes it whole";
    // The view and the rest, each where the register map puts it.
    EXPECT_EQ(written[RV_FB_BASE + RV_FB_HEIGHT], 2u);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_WIDTH], 2u);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_DIM_Z], 2u) << "the uploaded volume's";
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_EYE_Z], f(-4.0f));
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_VIEW_HEIGHT], f(2.0f));
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_SPACING_Z], f(2.0f));
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_SPACING_Z], f(2.0f));
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_BG_B], f(0.75f));
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_DIFFUSE], f(0.5f));
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_CUT_COUNT], 1u);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_CUT0_NZ], f(1.0f));
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_SECTION_CTRL],
              RV_SECTION_ON | RV_SECTION_OVER_VOLUME);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_SECTION_PZ], f(1.0f));
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_CTRL], RV_RAYGEN_CTRL_START);
    // The parameter load is the 10 bursts, one after the other.
    EXPECT_EQ(reg(RV_SCU_FRAME_PARAM_NS), 10u * 10u);
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_BUSY) << "until the frame is done";
}

TEST_F(Scu, RayTracingAddsItsParameterBursts)
{
    ready_to_render();
    auto f = [](float v) { return rv::float_to_bits(v); };
    set(RV_SCU_RENDER_MODE, RV_MODE_RAYTRACE_MASK);
    set(RV_SCU_RT_DELTA, f(0.5f));
    set(RV_SCU_RT_SKIP, 2);
    set(RV_SCU_CMD, RV_SCU_CMD_RENDER);
    ASSERT_EQ(reg(RV_SCU_ERROR), RV_SCU_ERR_NONE);
    ASSERT_EQ(units->seen.size(), 13u);
    EXPECT_EQ(units->seen[5].address, RV_LUT_BASE + RV_LUT_RT_DELTA);
    EXPECT_EQ(units->seen[6].address, RV_SHADE_BASE + RV_SHADE_RT_WEIGHTING);
    EXPECT_EQ(units->seen[6].words(), 6u) << "WEIGHTING, REFLECT, TRANSMIT, DIM_X..Z";
    EXPECT_EQ(units->seen[7].address, RV_RAYGEN_BASE + RV_RAYGEN_RT_BOUNCES);
    EXPECT_EQ(written[RV_BEAM_BASE + RV_BEAM_RT_DELTA], f(0.5f));
    EXPECT_EQ(written[RV_LUT_BASE + RV_LUT_RT_DELTA], f(0.5f));
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_DIM_Y], 2u);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_RT_BOUNCES], RV_RT_DEFAULT_BOUNCES);
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_RT_SKIP], 2u);
    // 5 reads: 3 random and 2 page-mode, 3 x 160 + 2 x 80 = 640 ns (s.5.3).
    EXPECT_EQ(written[RV_RAYGEN_BASE + RV_RAYGEN_CYCLE_PS], 640000u);
    EXPECT_EQ(written[RV_SHADE_BASE + RV_SHADE_CTRL], RV_MODE_RAYTRACE_MASK);
}

TEST_F(Scu, RenderChecksItsParametersBeforeWritingAnything)
{
    upload();
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_NO_LUT);
    set(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_ERROR);
    load_lut();
    units->seen.clear();
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_BAD_VIEW) << "no image size";
    set(RV_SCU_IMG_WIDTH, 2);
    set(RV_SCU_IMG_HEIGHT, 2);
    set(RV_SCU_RENDER_MODE, 1u << 14);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_UNSUPPORTED) << "an unknown mode bit";
    set(RV_SCU_RENDER_MODE, RV_MODE_GRADIENT_MASK);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_BAD_VIEW) << "gradient shininess 0";
    set(RV_SCU_SHADE_SHININESS, 0x41a00000u); // 20.0f
    set(RV_SCU_RENDER_MODE, RV_MODE_GRADIENT_MASK | RV_MODE_SAMPLING_MASK);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_UNSUPPORTED)
        << "gradient shading reads around a slice's point";
    set(RV_SCU_RENDER_MODE, RV_MODE_RAYTRACE_MASK | RV_MODE_SHADING_MASK);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_UNSUPPORTED)
        << "ray tracing does not shade";
    set(RV_SCU_RENDER_MODE, RV_MODE_RAYTRACE_MASK);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_BAD_RAYTRACE) << "RT_DELTA 0";
    set(RV_SCU_RENDER_MODE, 0);
    set(RV_SCU_CUT_COUNT, RV_MAX_CUT_PLANES + 1);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_BAD_VIEW);
    set(RV_SCU_CUT_COUNT, 0);
    set(RV_SCU_DRAM_ACCESS_PS, 0);
    EXPECT_EQ(error_after(RV_SCU_CMD_RENDER), RV_SCU_ERR_BAD_TIMING);
    EXPECT_TRUE(units->seen.empty());
}

TEST_F(Scu, AnInternalBusErrorFailsTheCommand)
{
    units->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    volume(1, 1, 1);
    EXPECT_EQ(error_after(RV_SCU_CMD_UPLOAD_VOLUME), RV_SCU_ERR_INTERNAL_BUS);
    EXPECT_EQ(units->seen.size(), 1u) << "it stops at the first refusal";
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_STREAM);
}

TEST_F(Scu, FrameDoneFillsTheFrameRegistersAndRaisesDoneAtItsTime)
{
    ready_to_render();
    set(RV_SCU_CTRL, RV_SCU_CTRL_IRQ_EN);
    settle();
    irq_probe->values.clear();
    set(RV_SCU_CMD, RV_SCU_CMD_RENDER);
    // Discrete: 160 ns a cycle. The frame starts after the 10 parameter bursts.
    const sc_time frame_start = units->seen.back().at() + k_internal;
    frame_done(frame_start + ns(1000), 4, 8, 1, 2);
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_FRAME_VALID);
    EXPECT_EQ(reg(RV_SCU_FRAME_NS_LO), 1000u);
    EXPECT_EQ(reg(RV_SCU_FRAME_RAYS), 4u);
    EXPECT_EQ(reg(RV_SCU_FRAME_SAMPLES_LO), 8u);
    EXPECT_EQ(reg(RV_SCU_FRAME_CONFLICTS_LO), 1u);
    EXPECT_EQ(reg(RV_SCU_FRAME_STALLS_LO), 2u);
    EXPECT_EQ(reg(RV_SCU_FRAME_CYCLE_PS), RV_DRAM_ACCESS_PS);
    // Beyond (rays + stalls) x cycle = 6 x 160 = 960 ns: 40 ns of pipeline fill and drain.
    EXPECT_EQ(reg(RV_SCU_FRAME_FILL_NS), 40u);
    EXPECT_EQ(reg(RV_SCU_IRQ_STATUS), 0u) << "DONE comes at the frame's end, not before";
    run(frame_start + ns(999) - sc_core::sc_time_stamp());
    EXPECT_EQ(reg(RV_SCU_IRQ_STATUS), 0u);
    run(ns(2));
    EXPECT_EQ(reg(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_DONE);
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_BUSY);
    EXPECT_EQ(irq_levels(), std::vector<bool>{true});
    set(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE);
    EXPECT_EQ(irq_levels(), (std::vector<bool>{true, false}));
    // A second frame-done without a render is ignored.
    frame_done(sc_core::sc_time_stamp(), 99, 0, 0, 0);
    EXPECT_EQ(reg(RV_SCU_FRAME_RAYS), 4u);
}

// The ray generator's abort wire: a unit answered the frame's rays with an error, so no
// frame-done will come; the command fails at once instead of leaving the SCU busy.
TEST_F(Scu, AnAbortedFrameFailsTheRenderCommand)
{
    abort_line->write(1);
    settle();
    EXPECT_EQ(reg(RV_SCU_ERROR), RV_SCU_ERR_NONE) << "no frame in flight: ignored";
    ready_to_render();
    set(RV_SCU_CTRL, RV_SCU_CTRL_IRQ_EN);
    settle();
    irq_probe->values.clear();
    set(RV_SCU_CMD, RV_SCU_CMD_RENDER);
    EXPECT_TRUE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_BUSY);
    abort_line->write(2);
    settle();
    EXPECT_EQ(reg(RV_SCU_ERROR), RV_SCU_ERR_INTERNAL_BUS);
    EXPECT_EQ(reg(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_ERROR);
    EXPECT_EQ(irq_levels(), std::vector<bool>{true});
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_BUSY);
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_FRAME_VALID);
    // A late frame-done of the aborted frame changes nothing.
    frame_done(sc_core::sc_time_stamp(), 4, 8, 0, 0);
    EXPECT_FALSE(reg(RV_SCU_STATUS) & RV_SCU_STATUS_FRAME_VALID);
}

TEST_F(Scu, TheFrameWindowReadsTheFrameBufferOverTheInternalBus)
{
    units->read_fill = 0x3C;
    float px[4] = {};
    EXPECT_EQ(host->access(tlm::TLM_READ_COMMAND, RV_HOST_FRAME_BASE + 32, px, 16),
              tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(units->seen.size(), 1u);
    EXPECT_EQ(units->seen[0].command, tlm::TLM_READ_COMMAND);
    EXPECT_EQ(units->seen[0].address, RV_FB_MEM_BASE + 32u);
    EXPECT_EQ(units->seen[0].data.size(), 16u);
    EXPECT_EQ(rv::float_to_bits(px[0]), 0x3C3C3C3Cu) << "the frame buffer's bytes";
    units->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    EXPECT_EQ(host->access(tlm::TLM_READ_COMMAND, RV_HOST_FRAME_BASE, px, 16),
              tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

} // namespace
