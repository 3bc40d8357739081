// SPDX-License-Identifier: MIT
#include "support/fake_hal.h"

#include <cstdio>

namespace rv::test {

namespace {

fake_hal& self(void* ctx)
{
    return *static_cast<fake_hal*>(ctx);
}

bool fails(fake_hal& f)
{
    return f.accesses++ == f.fail_access;
}

std::string hex(uint32_t v)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%x", v);
    return b;
}

} // namespace

fake_hal::fake_hal()
{
    hal.ctx = this;
    hal.read32 = [](void* ctx, uint32_t addr, uint32_t* value) {
        fake_hal& f = self(ctx);
        f.log.push_back("R " + hex(addr));
        if (fails(f)) return RV_HAL_BUS_ERROR;
        *value = f.regs.count(addr) ? f.regs[addr] : 0u;
        return RV_HAL_OK;
    };
    hal.write32 = [](void* ctx, uint32_t addr, uint32_t value) {
        fake_hal& f = self(ctx);
        f.log.push_back("W " + hex(addr) + " = " + hex(value));
        return fails(f) ? RV_HAL_BUS_ERROR : RV_HAL_OK;
    };
    hal.write_block = [](void* ctx, uint32_t addr, const void* data, size_t len) {
        fake_hal& f = self(ctx);
        f.log.push_back("B " + hex(addr) + " " + std::to_string(len));
        const auto* bytes = static_cast<const unsigned char*>(data);
        f.written.insert(f.written.end(), bytes, bytes + len);
        return fails(f) ? RV_HAL_BUS_ERROR : RV_HAL_OK;
    };
    hal.read_block = [](void* ctx, uint32_t addr, void*, size_t len) {
        fake_hal& f = self(ctx);
        f.log.push_back("RB " + hex(addr) + " " + std::to_string(len));
        return fails(f) ? RV_HAL_BUS_ERROR : RV_HAL_OK;
    };
    hal.wait_irq = [](void* ctx, uint32_t) {
        fake_hal& f = self(ctx);
        f.log.push_back("I");
        return f.wait_result;
    };
}

} // namespace rv::test
