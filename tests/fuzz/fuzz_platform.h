// SPDX-License-Identifier: MIT
// What the harnesses that run the virtual platform share (fuzz_driver, fuzz_runner): one
// platform of 16 nodes for the whole run, and a known scene whose frame after a reset must be
// the one a fresh device renders (the invariant that the device survives every input).
#ifndef RV_TESTS_FUZZ_PLATFORM_H
#define RV_TESTS_FUZZ_PLATFORM_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "revolver/revolver_vp.h"

namespace rv::fuzz {

constexpr uint32_t k_nodes = 16;

struct known_platform {
    rv_vp* vp = nullptr;
    const rv_hal* hal = nullptr;
    std::vector<uint8_t> voxels; // 20^3 16-bit voxels: every upload takes a prefix
    std::vector<rv_lut_entry> lut8, lut16;
    rv_view view = RV_VIEW_INIT;
    std::vector<float> golden;

    known_platform()
    {
        setenv("REVOLVER_PROTOCOL_CHECK", "1", 0);
        setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 1);
        rv_vp_config c;
        rv_vp_config_default(&c);
        c.nodes = k_nodes;
        c.threads = 1;
        char error[256] = "";
        vp = rv_vp_create(&c, error, sizeof error);
        if (vp == nullptr) {
            std::fprintf(stderr, "fuzz: rv_vp_create: %s\n", error);
            std::abort();
        }
        hal = rv_vp_hal(vp);
        voxels.resize(20 * 20 * 20 * 2);
        for (size_t i = 0; i < voxels.size(); ++i)
            voxels[i] = static_cast<uint8_t>(i * 37 + i / 400);
        lut8.resize(RV_LUT_ENTRIES_8BIT);
        for (size_t i = 0; i < lut8.size(); ++i) {
            const float f = static_cast<float>(i) / 255.0f;
            lut8[i] = rv_lut_entry{f, 1.0f - f, 0.5f, 0.2f * f, 1.0f + f};
        }
        lut16.assign(RV_LUT_ENTRIES_16BIT, rv_lut_entry{0.3f, 0.6f, 0.9f, 0.01f, 1.2f});
        const float eye[3] = {30, -14, 26}, centre[3] = {8, 8, 8}, up[3] = {0, 0, 1};
        for (int i = 0; i < 3; ++i) {
            view.eye[i] = eye[i];
            view.center[i] = centre[i];
            view.up[i] = up[i];
        }
        view.width = view.height = 12;
        golden = known_frame();
        if (golden.empty()) {
            std::fprintf(stderr, "fuzz: the known scene does not render on a fresh device\n");
            std::abort();
        }
    }

    // The known scene on a freshly opened device (rv_open resets it); empty if a call fails.
    std::vector<float> known_frame()
    {
        rv_device* dev = nullptr;
        if (rv_open(&dev, hal) != RV_OK) return {};
        std::vector<float> frame = known_frame_on(dev);
        rv_close(dev);
        return frame;
    }

    // The known scene through an open handle; empty if any call fails.
    std::vector<float> known_frame_on(rv_device* dev)
    {
        const rv_volume_desc desc{k_nodes, k_nodes, k_nodes, RV_VOXEL_U8};
        const rv_mode mode = RV_MODE_INIT;
        std::vector<float> frame(4 * view.width * view.height);
        const bool ok =
            rv_upload_volume(dev, &desc, voxels.data(), k_nodes * k_nodes * k_nodes) == RV_OK &&
            rv_load_lut(dev, lut8.data(), lut8.size()) == RV_OK &&
            rv_set_view(dev, &view) == RV_OK && rv_set_mode(dev, &mode) == RV_OK &&
            rv_render_start(dev) == RV_OK && rv_wait(dev, 1000000) == RV_OK &&
            rv_read_frame(dev, frame.data(), frame.size()) == RV_OK;
        if (!ok) frame.clear();
        return frame;
    }

    // Aborts, saying `after`, unless `frame` is the known one.
    void expect_golden(const std::vector<float>& frame, const char* after) const
    {
        if (frame.size() == golden.size() &&
            std::memcmp(frame.data(), golden.data(), frame.size() * sizeof(float)) == 0) {
            return;
        }
        std::fprintf(stderr, "fuzz: %s the known scene renders %s\n", after,
                     frame.empty() ? "not at all" : "another image");
        std::abort();
    }
};

// RV_FUZZ_RECORD=DIR: every input kept, numbered, so that a finding that needs the inputs
// before it (the platform lives on from input to input) can be replayed in order.
inline void record_input(const uint8_t* data, size_t size)
{
    const char* dir = std::getenv("RV_FUZZ_RECORD");
    if (dir == nullptr) return;
    static unsigned n = 0;
    char name[4096];
    std::snprintf(name, sizeof name, "%s/%08u", dir, n++);
    FILE* f = std::fopen(name, "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) ||
        std::fclose(f) != 0) {
        std::perror("fuzz: RV_FUZZ_RECORD");
        std::abort();
    }
}

} // namespace rv::fuzz

#endif
