// SPDX-License-Identifier: MIT
// A recording HAL with register values set by the test: the driver's behaviour without a model.
#ifndef RV_TESTS_SUPPORT_FAKE_HAL_H
#define RV_TESTS_SUPPORT_FAKE_HAL_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "revolver/revolver_hal.h"

namespace rv::test {

struct fake_hal {
    fake_hal();
    rv_hal hal{};
    std::map<uint32_t, uint32_t> regs;  // what reads return (default 0)
    std::vector<std::string> log;       // "R 0x..", "W 0x.. = 0x..", "B 0x.. n", "RB 0x.. n", "I"
    std::vector<unsigned char> written; // the bytes of every write_block, in order
    int fail_access = -1;               // the n-th access (0-based) answers with a bus error
    int accesses = 0;
    int wait_result = RV_HAL_OK;
};

} // namespace rv::test

#endif
