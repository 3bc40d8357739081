// SPDX-License-Identifier: MIT
// libFuzzer harness of the scene parser: JSON text in, a scene or a scene_error out. What the
// parser accepts is then taken as the CLI takes it (scene_frames.cpp): the LUT built and the
// camera placed for a stand-in volume (8^3, or 16-bit when the scene windows one), and every
// setting handed to the driver, on a device whose HAL only holds registers. The invariant is
// the defect class: a scene the parser accepts is never refused by the driver's own
// checks afterwards (that error would name neither the key nor the value). No SystemC here.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "scene.h"
#include "volume_io.h"

namespace {

// A HAL that answers as an idle ReVolver: the ID, a command queue with room, every command
// done, zeros elsewhere, and every write taken.
int read32(void*, uint32_t addr, uint32_t* value)
{
    *value = 0;
    if (addr == RV_HOST_SCU_REGS_BASE + RV_SCU_ID) *value = RV_ID_VALUE;
    if (addr == RV_HOST_SCU_REGS_BASE + RV_SCU_CMD_FREE) *value = 64;
    if (addr == RV_HOST_SCU_REGS_BASE + RV_SCU_IRQ_STATUS) *value = RV_SCU_IRQ_DONE;
    return 0;
}
int write32(void*, uint32_t, uint32_t)
{
    return 0;
}
int write_block(void*, uint32_t, const void*, size_t)
{
    return 0;
}
int read_block(void*, uint32_t, void* data, size_t len)
{
    std::fill_n(static_cast<uint8_t*>(data), len, 0);
    return 0;
}
int wait_irq(void*, uint32_t)
{
    return 0;
}

void expect_ok(rv_status st, const char* call, const std::string& text)
{
    if (st == RV_OK) return;
    std::fprintf(stderr, "fuzz: the parser accepted a scene that %s refuses (%s):\n%s\n", call,
                 rv_status_str(st), text.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded()) return 0; // not JSON: `revolver` says so before the parser
    rv::host::scene s;
    rv::host::volume v;
    try {
        s = rv::host::parse_scene(doc, rv::fuzz::scratch(), "fuzz");
        // A stand-in for the volume (files and phantoms are other harnesses' and tests' part).
        v.dims = {8, 8, 8};
        const bool wide = s.window != rv::host::scene::window_mode::none;
        v.voxel_bytes = wide ? 2 : 1;
        v.file_type = wide ? rv::host::voxel_type::u16 : rv::host::voxel_type::u8;
        v.voxels.assign(512 * v.voxel_bytes, 0);
        v.format = "phantom";
        if (wide) v = rv::host::apply_window(v, s.window_low, s.window_high);
        const std::vector<rv_lut_entry> lut = rv::host::build_lut(s, v);
        rv::host::place_camera(s, v.dims);
        static const rv_hal hal{nullptr, read32, write32, write_block, read_block, wait_irq};
        rv_device* dev = nullptr;
        expect_ok(rv_open(&dev, &hal), "rv_open", text);
        expect_ok(rv_load_lut(dev, lut.data(), lut.size()), "rv_load_lut", text);
        expect_ok(rv_set_view(dev, &s.view), "rv_set_view", text);
        expect_ok(rv_set_mode(dev, &s.mode), "rv_set_mode", text);
        expect_ok(rv_set_timing(dev, &s.timing), "rv_set_timing", text);
        expect_ok(rv_set_spacing(dev, s.spacing), "rv_set_spacing", text);
        expect_ok(
            rv_set_cut_planes(dev, s.cut_planes.data(), static_cast<uint32_t>(s.cut_planes.size())),
            "rv_set_cut_planes", text);
        expect_ok(rv_set_section(dev, &s.section), "rv_set_section", text);
        if (s.mode.raytrace) expect_ok(rv_set_raytrace(dev, &s.raytrace), "rv_set_raytrace", text);
        rv_close(dev);
    } catch (const rv::host::scene_error&) {
        // Refused, naming the key: what a bad scene must give.
    } catch (const rv::host::volume_error&) {
        // A file the scene names (a LUT or volume file) refused, naming the file.
    }
    return 0;
}
