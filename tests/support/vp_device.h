// SPDX-License-Identifier: MIT
// A virtual platform with an opened driver handle, for tests (one per test: a fresh kernel).
#ifndef RV_TESTS_SUPPORT_VP_DEVICE_H
#define RV_TESTS_SUPPORT_VP_DEVICE_H

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "host_link/vp_hal.h"
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"

namespace rv::test {

class vp_device {
public:
    explicit vp_device(const rv_vp_config* config = nullptr)
    {
        char error[256] = "";
        m_vp = rv_vp_create(config, error, sizeof error);
        if (m_vp == nullptr) {
            throw std::runtime_error(error);
        }
        if (rv_open(&m_dev, rv_vp_hal(m_vp)) != RV_OK) {
            throw std::runtime_error("rv_open failed");
        }
    }
    ~vp_device()
    {
        rv_close(m_dev);
        rv_vp_destroy(m_vp);
    }
    vp_device(const vp_device&) = delete;
    vp_device& operator=(const vp_device&) = delete;

    rv_device* dev() { return m_dev; }
    rv_vp* vp() { return m_vp; }
    platform& machine() { return vp_platform(m_vp); }
    trace_recorder& recorder() { return vp_recorder(m_vp); }

    // Reads a bank word range through the internal bus's debug transport.
    std::vector<uint8_t> debug_read(uint64_t address, unsigned len)
    {
        std::vector<uint8_t> out(len);
        if (machine().debug_access(tlm::TLM_READ_COMMAND, address, out.data(), len) != len) {
            throw std::runtime_error("debug read failed");
        }
        return out;
    }

private:
    rv_vp* m_vp = nullptr;
    rv_device* m_dev = nullptr;
};

// A deterministic random volume, x fastest.
inline std::vector<uint8_t> random_voxels(size_t count, unsigned bytes_per_voxel, uint32_t seed)
{
    std::mt19937 rng(seed);
    std::vector<uint8_t> v(count * bytes_per_voxel);
    for (auto& b : v) {
        b = static_cast<uint8_t>(rng());
    }
    return v;
}

inline std::vector<rv_lut_entry> grey_lut(size_t entries)
{
    std::vector<rv_lut_entry> lut(entries);
    for (size_t i = 0; i < entries; ++i) {
        const float v = static_cast<float>(i) / static_cast<float>(entries - 1);
        lut[i] = rv_lut_entry{v, v, v, v, 1.0f};
    }
    return lut;
}

} // namespace rv::test

#endif
