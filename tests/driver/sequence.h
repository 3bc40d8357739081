// SPDX-License-Identifier: MIT
// The driver's bus sequences on the recording HAL: the fake_hal log lines spelled from the
// register map (so an expected sequence reads as register names), and a device opened on it.
// The sequences themselves are documented in docs/driver-api.md, "What the calls put on the bus".
#ifndef RV_TESTS_DRIVER_SEQUENCE_H
#define RV_TESTS_DRIVER_SEQUENCE_H

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "support/fake_hal.h"

namespace rv::test::seq {

using lines = std::vector<std::string>;

inline std::string hex(uint32_t v)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%x", v);
    return b;
}

// A read or write of the SCU register at offset; a block into the stream window; a block read of
// the frame window; the wait for the interrupt.
inline std::string R(uint32_t offset)
{
    return "R " + hex(RV_HOST_SCU_REGS_BASE + offset);
}
inline std::string W(uint32_t offset, uint32_t value)
{
    return "W " + hex(RV_HOST_SCU_REGS_BASE + offset) + " = " + hex(value);
}
inline std::string stream_block(size_t bytes)
{
    return "B " + hex(RV_HOST_STREAM_BASE) + " " + std::to_string(bytes);
}
inline std::string frame_read(size_t bytes)
{
    return "RB " + hex(RV_HOST_FRAME_BASE) + " " + std::to_string(bytes);
}
inline const std::string wait_irq = "I";

inline uint32_t bits(float f)
{
    uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

// The concatenation of sequences.
inline lines cat(std::initializer_list<lines> parts)
{
    lines out;
    for (const lines& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

// A command the SCU takes: room in the FIFO, the code, then STATUS (a refusal shows at once).
inline lines command(uint32_t code)
{
    return {R(RV_SCU_CMD_FREE), W(RV_SCU_CMD, code), R(RV_SCU_STATUS)};
}
// The end of a command that succeeded: the interrupt, its cause, DONE cleared (write 1 to clear).
inline lines done()
{
    return {wait_irq, R(RV_SCU_IRQ_STATUS), W(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE)};
}
// A failed command: its code read, both causes cleared.
inline lines device_error()
{
    return {R(RV_SCU_ERROR), W(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR)};
}
// Streaming `bytes` in the driver's blocks of at most 64 KiB.
inline lines stream(size_t bytes)
{
    lines out;
    for (; bytes > 65536; bytes -= 65536) out.push_back(stream_block(65536));
    out.push_back(stream_block(bytes));
    return out;
}

// A device opened on the recording HAL, which answers as an idle machine would: the ID, an empty
// command FIFO, 512 nodes, DONE whenever the driver waits. The open sequence is off the log.
class on_fake : public ::testing::Test {
protected:
    void SetUp() override
    {
        f.regs[RV_SCU_ID] = RV_ID_VALUE;
        f.regs[RV_SCU_CMD_FREE] = RV_SCU_CMD_FIFO_DEPTH;
        f.regs[RV_SCU_NODES] = RV_MAX_NODES;
        f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_DONE;
        ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
        f.log.clear();
    }
    void TearDown() override { rv_close(dev); }

    // The log since the last call (the log starts again empty; f.written is kept).
    lines take()
    {
        lines out;
        out.swap(f.log);
        return out;
    }

    fake_hal f;
    rv_device* dev = nullptr;
};

} // namespace rv::test::seq

#endif
