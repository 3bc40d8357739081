// SPDX-License-Identifier: MIT
// The register helper alone (model/common/reg.h, reg_field.h, mmio_unit.h): banks built from the
// shared register list, VCML's access rules (a wrong access is a COMMAND_ERROR, a hole an
// ADDRESS_ERROR, a bad burst a BURST_ERROR, debug access has no side effects), W1C, hooks, the
// typed views, and the mmio_unit base that serves a bank on a target socket.
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"

namespace {

using rv::reg_bank;
using rv::reg_field; // RV_REG_FIELD names it unqualified
using tlm::TLM_ADDRESS_ERROR_RESPONSE;
using tlm::TLM_BURST_ERROR_RESPONSE;
using tlm::TLM_COMMAND_ERROR_RESPONSE;
using tlm::TLM_OK_RESPONSE;

// The SCU's block has every access kind: ID RO, CTRL RW, IRQ_STATUS W1C, CMD WO, and a hole
// at 0x024..0x02C (docs/register-map.md).
constexpr uint32_t k_hole = 0x024;

tlm::tlm_response_status write_words(reg_bank& bank, uint32_t offset,
                                     std::initializer_list<uint32_t> words, bool debug = false)
{
    std::vector<unsigned char> b(4 * words.size());
    size_t i = 0;
    for (uint32_t w : words) rv::store_le32(b.data() + 4 * i++, w);
    return bank.access(true, offset, b.data(), static_cast<unsigned>(b.size()), debug);
}

tlm::tlm_response_status read_word(reg_bank& bank, uint32_t offset, uint32_t& v, bool debug = false)
{
    unsigned char b[4] = {0xEE, 0xEE, 0xEE, 0xEE};
    const auto st = bank.access(false, offset, b, 4, debug);
    v = rv::load_le32(b);
    return st;
}

TEST(RegBank, ResetValuesComeFromTheRegisterList)
{
    reg_bank scu("SCU"), raygen("RAYGEN"), vcp("VCP"), lut("LUT");
    EXPECT_EQ(scu.get(RV_SCU_ID), RV_ID_VALUE);
    EXPECT_EQ(scu.get(RV_SCU_VERSION), RV_VERSION_VALUE);
    EXPECT_EQ(scu.get(RV_SCU_CMD_FREE), RV_SCU_CMD_FIFO_DEPTH);
    EXPECT_EQ(scu.get(RV_SCU_DRAM_ACCESS_PS), RV_DRAM_ACCESS_PS);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_X), 0u);
    EXPECT_EQ(raygen.get(RV_RAYGEN_SPACING_Y), RV_SPACING_ONE);
    EXPECT_EQ(raygen.get(RV_RAYGEN_RT_SKIP), 1u);
    EXPECT_EQ(vcp.get(RV_VCP_LEVELS), 9u) << "log2 of 512 nodes";
    EXPECT_EQ(lut.get(RV_LUT_LATENCY), RV_LUT_LATENCY_CYCLES);
}

TEST(RegBank, AnUnknownUnitOrOffsetIsRefused)
{
    EXPECT_THROW(reg_bank("NOPE"), std::invalid_argument);
    reg_bank scu("SCU");
    EXPECT_THROW(scu.get(k_hole), std::out_of_range);
    EXPECT_THROW(scu.set(k_hole, 1), std::out_of_range);
    EXPECT_THROW(scu.on_write(k_hole, [](uint32_t) {}), std::out_of_range);
}

TEST(RegBank, ReadWriteRegistersKeepWhatIsWritten)
{
    reg_bank scu("SCU");
    ASSERT_EQ(write_words(scu, RV_SCU_VOL_DIM_X, {77}), TLM_OK_RESPONSE);
    uint32_t v = 0;
    ASSERT_EQ(read_word(scu, RV_SCU_VOL_DIM_X, v), TLM_OK_RESPONSE);
    EXPECT_EQ(v, 77u);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_X), 77u);
    // Little-endian on the bus: byte 0 is the least significant.
    unsigned char b[4] = {0x44, 0x33, 0x22, 0x11};
    ASSERT_EQ(scu.access(true, RV_SCU_VOL_DIM_Y, b, 4, false), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_Y), 0x11223344u);
}

TEST(RegBank, WrongAccessesAreCommandErrorsAndChangeNothing)
{
    reg_bank scu("SCU");
    EXPECT_EQ(write_words(scu, RV_SCU_ID, {1}), TLM_COMMAND_ERROR_RESPONSE) << "ID is read-only";
    EXPECT_EQ(scu.get(RV_SCU_ID), RV_ID_VALUE);
    uint32_t v = 0;
    EXPECT_EQ(read_word(scu, RV_SCU_CMD, v), TLM_COMMAND_ERROR_RESPONSE) << "CMD is write-only";
    EXPECT_EQ(v, 0xEEEEEEEEu) << "a refused read leaves the data alone";
    EXPECT_EQ(write_words(scu, RV_SCU_CMD, {3}), TLM_OK_RESPONSE);
}

TEST(RegBank, HolesAreAddressErrorsAndBadBurstsBurstErrors)
{
    reg_bank scu("SCU");
    uint32_t v = 0;
    EXPECT_EQ(read_word(scu, k_hole, v), TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(write_words(scu, 0xFFC, {1}), TLM_ADDRESS_ERROR_RESPONSE);
    unsigned char b[8] = {};
    EXPECT_EQ(scu.access(false, RV_SCU_CTRL + 2, b, 4, false), TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(scu.access(false, RV_SCU_CTRL, b, 3, false), TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(scu.access(false, RV_SCU_CTRL, b, 0, false), TLM_BURST_ERROR_RESPONSE);
    EXPECT_EQ(scu.access(true, RV_SCU_CTRL, b, 6, true), TLM_BURST_ERROR_RESPONSE) << "debug too";
}

TEST(RegBank, ABurstCoversConsecutiveRegisters)
{
    reg_bank scu("SCU");
    ASSERT_EQ(write_words(scu, RV_SCU_VOL_DIM_X, {4, 5, 6, RV_VOL_FORMAT_U16}), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_X), 4u);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_Y), 5u);
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_Z), 6u);
    EXPECT_EQ(scu.get(RV_SCU_VOL_FORMAT), RV_VOL_FORMAT_U16);
    unsigned char b[12];
    ASSERT_EQ(scu.access(false, RV_SCU_VOL_DIM_Y, b, 12, false), TLM_OK_RESPONSE);
    EXPECT_EQ(rv::load_le32(b), 5u);
    EXPECT_EQ(rv::load_le32(b + 8), RV_VOL_FORMAT_U16);
}

TEST(RegBank, AFailingBurstChangesNoRegister)
{
    reg_bank scu("SCU");
    int hooks = 0;
    scu.on_write(RV_SCU_LUT_ENTRIES, [&](uint32_t) { ++hooks; });
    // VOL_FORMAT (RW), LUT_ENTRIES (RW), STREAM_LEFT (RO): refused as a whole.
    EXPECT_EQ(write_words(scu, RV_SCU_VOL_FORMAT, {1, 256, 9}), TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_VOL_FORMAT), 0u);
    EXPECT_EQ(scu.get(RV_SCU_LUT_ENTRIES), 0u);
    // Debug access ignores RO but not holes: LUT_ENTRIES, STREAM_LEFT, then the hole at 0x048.
    EXPECT_EQ(write_words(scu, RV_SCU_LUT_ENTRIES, {256, 9, 1}, true), TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_LUT_ENTRIES), 0u);
    EXPECT_EQ(hooks, 0);
}

TEST(RegBank, WriteOneToClearClearsOnlyTheOnesWritten)
{
    reg_bank scu("SCU");
    std::vector<uint32_t> written;
    scu.on_write(RV_SCU_IRQ_STATUS, [&](uint32_t v) { written.push_back(v); });
    scu.set(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR);
    ASSERT_EQ(write_words(scu, RV_SCU_IRQ_STATUS, {RV_SCU_IRQ_DONE}), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_ERROR);
    ASSERT_EQ(write_words(scu, RV_SCU_IRQ_STATUS, {0}), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_ERROR) << "writing 0 clears nothing";
    ASSERT_EQ(write_words(scu, RV_SCU_IRQ_STATUS, {RV_SCU_IRQ_ERROR}), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_IRQ_STATUS), 0u);
    EXPECT_EQ(written, (std::vector<uint32_t>{RV_SCU_IRQ_DONE, 0, RV_SCU_IRQ_ERROR}))
        << "the hook sees the value written, not the register's";
}

TEST(RegBank, DebugAccessSetsValuesWithoutRulesOrHooks)
{
    reg_bank scu("SCU");
    int hooks = 0;
    scu.on_write(RV_SCU_CTRL, [&](uint32_t) { ++hooks; });
    scu.on_write(RV_SCU_IRQ_STATUS, [&](uint32_t) { ++hooks; });
    ASSERT_EQ(write_words(scu, RV_SCU_ID, {0x1234}, true), TLM_OK_RESPONSE) << "RO, debug";
    EXPECT_EQ(scu.get(RV_SCU_ID), 0x1234u);
    ASSERT_EQ(write_words(scu, RV_SCU_IRQ_STATUS, {RV_SCU_IRQ_DONE}, true), TLM_OK_RESPONSE);
    EXPECT_EQ(scu.get(RV_SCU_IRQ_STATUS), RV_SCU_IRQ_DONE) << "a debug write sets, not clears";
    ASSERT_EQ(write_words(scu, RV_SCU_CTRL, {2}, true), TLM_OK_RESPONSE);
    EXPECT_EQ(hooks, 0);
    scu.set(RV_SCU_CMD, 7);
    uint32_t v = 0;
    ASSERT_EQ(read_word(scu, RV_SCU_CMD, v, true), TLM_OK_RESPONSE) << "WO, debug";
    EXPECT_EQ(v, 7u);
    ASSERT_EQ(write_words(scu, RV_SCU_CTRL, {2}), TLM_OK_RESPONSE);
    EXPECT_EQ(hooks, 1) << "an ordinary write runs the hook";
}

TEST(RegBank, HooksSeeTheStoredValueAndReadHooksAnswerReads)
{
    reg_bank scu("SCU");
    uint32_t stored_in_hook = 0;
    scu.on_write(RV_SCU_VOL_DIM_X, [&](uint32_t) { stored_in_hook = scu.get(RV_SCU_VOL_DIM_X); });
    ASSERT_EQ(write_words(scu, RV_SCU_VOL_DIM_X, {12}), TLM_OK_RESPONSE);
    EXPECT_EQ(stored_in_hook, 12u) << "the hook runs after the value is stored";
    scu.on_read(RV_SCU_STATUS, [] { return 0xABCDu; });
    uint32_t v = 0;
    ASSERT_EQ(read_word(scu, RV_SCU_STATUS, v), TLM_OK_RESPONSE);
    EXPECT_EQ(v, 0xABCDu);
    ASSERT_EQ(read_word(scu, RV_SCU_STATUS, v, true), TLM_OK_RESPONSE);
    EXPECT_EQ(v, 0xABCDu) << "debug reads see the hook's value too";
    EXPECT_EQ(scu.get(RV_SCU_STATUS), 0u) << "get() is the stored value";
    // reset() restores the values and keeps the hooks.
    scu.reset();
    EXPECT_EQ(scu.get(RV_SCU_VOL_DIM_X), 0u);
    ASSERT_EQ(read_word(scu, RV_SCU_STATUS, v), TLM_OK_RESPONSE);
    EXPECT_EQ(v, 0xABCDu);
}

TEST(RegisterList, EveryUnitHasABankOfAlignedDistinctOffsets)
{
    std::set<std::string> units;
    std::set<std::pair<std::string, uint32_t>> seen;
    for (const rv::reg_def& d : rv::register_list()) {
        units.insert(d.unit);
        EXPECT_EQ(d.offset % 4, 0u) << d.unit << "." << d.name;
        EXPECT_TRUE(seen.insert({d.unit, d.offset}).second) << d.unit << "." << d.name << " twice";
    }
    EXPECT_EQ(units,
              (std::set<std::string>{"SCU", "VMU", "BEAM", "LUT", "RAYGEN", "VCP", "SHADE", "FB"}));
    for (const std::string& u : units) EXPECT_NO_THROW(reg_bank{u}) << u;
    EXPECT_STREQ(rv::reg_access_name(rv::reg_access::w1c), "W1C");
    EXPECT_STREQ(rv::reg_access_name(rv::reg_access::wo), "WO");
}

TEST(RegHelpers, WordsAndFloatsAreLittleEndianIeee754)
{
    unsigned char b[4];
    rv::store_le32(b, 0x11223344u);
    EXPECT_EQ(b[0], 0x44);
    EXPECT_EQ(b[3], 0x11);
    EXPECT_EQ(rv::load_le32(b), 0x11223344u);
    EXPECT_EQ(rv::bits_to_float(0x3F800000u), 1.0f);
    EXPECT_EQ(rv::float_to_bits(-2.0f), 0xC0000000u);
}

TEST(RegHelpers, PlainPayloadCheck)
{
    tlm::tlm_generic_payload gp;
    unsigned char data[8] = {};
    unsigned char enables[8] = {};
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_data_ptr(data);
    gp.set_data_length(8);
    gp.set_streaming_width(8);
    EXPECT_EQ(rv::check_plain_payload(gp), TLM_OK_RESPONSE);
    gp.set_streaming_width(4);
    EXPECT_EQ(rv::check_plain_payload(gp), TLM_BURST_ERROR_RESPONSE);
    gp.set_streaming_width(8);
    gp.set_byte_enable_ptr(enables);
    EXPECT_EQ(rv::check_plain_payload(gp), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    gp.set_byte_enable_ptr(nullptr);
    gp.set_command(tlm::TLM_IGNORE_COMMAND);
    EXPECT_EQ(rv::check_plain_payload(gp), TLM_COMMAND_ERROR_RESPONSE);
}

TEST(RegViews, TypedValuesAndFieldsFollowTheRegister)
{
    reg_bank raygen("RAYGEN");
    const rv::reg_value<float> spacing(raygen, RV_RAYGEN_SPACING_X);
    const rv::reg_value<uint32_t> width(raygen, RV_RAYGEN_WIDTH);
    const rv::reg_value<bool> any_mode(raygen, RV_RAYGEN_MODE);
    const auto precision = RV_REG_FIELD(uint32_t, raygen, RV_RAYGEN_MODE, MODE_PRECISION);
    const auto model = RV_REG_FIELD(uint32_t, raygen, RV_RAYGEN_MODE, MODE_MODEL);
    const auto raytrace = RV_REG_FIELD(bool, raygen, RV_RAYGEN_MODE, MODE_RAYTRACE);
    EXPECT_EQ(spacing.get(), 1.0f) << "reset 0x3F800000";
    EXPECT_FALSE(any_mode.get());
    raygen.set(RV_RAYGEN_SPACING_X, rv::float_to_bits(0.625f));
    raygen.set(RV_RAYGEN_WIDTH, 640);
    // precision FIXED16 (3 at bits 10-11), continuous (bit 0), ray tracing (bit 12).
    raygen.set(RV_RAYGEN_MODE, (3u << 10) | 1u | (1u << 12));
    EXPECT_EQ(static_cast<float>(spacing), 0.625f);
    EXPECT_EQ(static_cast<uint32_t>(width), 640u);
    EXPECT_TRUE(any_mode.get());
    EXPECT_EQ(precision.get(), RV_MODE_PRECISION_FIXED16);
    EXPECT_EQ(model.get(), RV_MODE_MODEL_CONTINUOUS);
    EXPECT_TRUE(raytrace.get());
    raygen.set(RV_RAYGEN_MODE, 1u << 10);
    EXPECT_EQ(precision.get(), RV_MODE_PRECISION_FIXED8);
    EXPECT_EQ(model.get(), RV_MODE_MODEL_DISCRETE);
    EXPECT_FALSE(raytrace.get());
    EXPECT_THROW(rv::reg_value<uint32_t>(raygen, 0x0FC), std::out_of_range)
        << "a view of a missing register fails when it is made";
}

// mmio_unit: the bank on a target socket, before any memory.
class MmioUnit : public rv::test::unit_bench {};

TEST_F(MmioUnit, ServesItsBankOnTheTargetSocketAndNothingAboveIt)
{
    auto& unit = make<rv::mmio_unit>("fb", "FB", RV_FB_SIZE);
    auto& bus = make<rv::test::test_initiator>("bus");
    bus.socket.bind(unit.in);
    elaborate();
    EXPECT_EQ(bus.read32(RV_FB_ID), RV_ID_VALUE);
    EXPECT_EQ(bus.write32(RV_FB_WIDTH, 33), TLM_OK_RESPONSE);
    EXPECT_EQ(unit.regs().get(RV_FB_WIDTH), 33u);
    EXPECT_EQ(bus.write32(RV_FB_ID, 1), TLM_COMMAND_ERROR_RESPONSE);
    uint32_t v = 0;
    EXPECT_EQ(bus.read32(RV_FB_CTRL, v), TLM_COMMAND_ERROR_RESPONSE) << "CTRL is write-only";
    EXPECT_EQ(bus.read32(0x010, v), TLM_ADDRESS_ERROR_RESPONSE) << "a hole in the block";
    EXPECT_EQ(bus.read32(RV_FB_SIZE, v), TLM_ADDRESS_ERROR_RESPONSE) << "no memory by default";
    // The delay is the caller's: a register access takes no time of its own.
    sc_core::sc_time delay = rv::test::ns(5);
    EXPECT_EQ(bus.access(tlm::TLM_READ_COMMAND, RV_FB_ID, &v, 4, delay), TLM_OK_RESPONSE);
    EXPECT_EQ(delay, rv::test::ns(5));
    // Debug: the bytes on success, 0 on an error; RO is writable.
    uint32_t id = 0x1111;
    EXPECT_EQ(bus.debug(tlm::TLM_WRITE_COMMAND, RV_FB_ID, &id, 4), 4u);
    EXPECT_EQ(unit.regs().get(RV_FB_ID), 0x1111u);
    EXPECT_EQ(bus.debug(tlm::TLM_READ_COMMAND, 0x010, &v, 4), 0u);
}

TEST_F(MmioUnit, RefusesByteEnablesAndNarrowStreams)
{
    auto& unit = make<rv::mmio_unit>("fb", "FB", RV_FB_SIZE);
    auto& bus = make<rv::test::test_initiator>("bus");
    bus.socket.bind(unit.in);
    elaborate();
    unsigned char data[8] = {};
    unsigned char enables[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(RV_FB_WIDTH);
    gp.set_data_ptr(data);
    gp.set_data_length(8);
    gp.set_streaming_width(4);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    bus.socket->b_transport(gp, delay);
    EXPECT_EQ(gp.get_response_status(), TLM_BURST_ERROR_RESPONSE);
    gp.set_streaming_width(8);
    gp.set_byte_enable_ptr(enables);
    gp.set_byte_enable_length(8);
    bus.socket->b_transport(gp, delay);
    EXPECT_EQ(gp.get_response_status(), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    EXPECT_EQ(unit.regs().get(RV_FB_WIDTH), 0u);
}

} // namespace
