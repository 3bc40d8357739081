// SPDX-License-Identifier: MIT
// revolver: the host program of the virtual platform. It reaches the machine only through the
// driver API (revolver.h) and the virtual platform's HAL port (revolver_vp.h).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "phantom.h"
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "revolver/revolver_vp.h"

namespace {

constexpr uint32_t k_default_side = 256;

struct upload_options {
    uint32_t side = k_default_side;
    std::string report_path;
    std::string trace_path;
};

// A linear ramp LUT: grey colour and opacity rising with the voxel value.
std::vector<rv_lut_entry> default_lut()
{
    std::vector<rv_lut_entry> lut(RV_LUT_ENTRIES_8BIT);
    for (size_t i = 0; i < lut.size(); ++i) {
        const float v = static_cast<float>(i) / 255.0f;
        lut[i] = rv_lut_entry{v, v, v, v * 0.05f, 1.0f};
    }
    return lut;
}

nlohmann::json unit_counts(rv_vp* vp)
{
    nlohmann::json counts = nlohmann::json::object();
    char* text = rv_vp_trace_counts(vp);
    if (text == nullptr) {
        return counts;
    }
    std::string lines(text);
    std::free(text);
    size_t pos = 0;
    while (pos < lines.size()) {
        size_t end = lines.find('\n', pos);
        std::string line = lines.substr(pos, end - pos);
        size_t eq = line.find('=');
        if (eq != std::string::npos) {
            counts[line.substr(0, eq)] = std::stoull(line.substr(eq + 1));
        }
        pos = end == std::string::npos ? lines.size() : end + 1;
    }
    return counts;
}

int fail(const std::string& what, rv_status st)
{
    std::cerr << "revolver: " << what << ": " << rv_status_str(st) << '\n';
    return 1;
}

// The main job until the rendering pipeline lands: the default volume into the banks.
int run_upload(const upload_options& opt)
{
    const auto wall_start = std::chrono::steady_clock::now();
    char error[256] = "";
    rv_vp* vp = rv_vp_create(nullptr, error, sizeof error);
    if (vp == nullptr) {
        std::cerr << "revolver: cannot build the virtual platform: " << error << '\n';
        return 1;
    }
    rv_vp_trace_start(vp);
    rv_device* dev = nullptr;
    rv_status st = rv_open(&dev, rv_vp_hal(vp));
    if (st != RV_OK) {
        rv_vp_destroy(vp);
        return fail("open", st);
    }
    const std::vector<uint8_t> volume = rv::host::shepp_logan(opt.side, opt.side, opt.side);
    const rv_volume_desc desc{opt.side, opt.side, opt.side, RV_VOXEL_U8};
    const uint64_t t0 = rv_vp_time_ps(vp);
    st = rv_upload_volume(dev, &desc, volume.data(), volume.size());
    const uint64_t t1 = rv_vp_time_ps(vp);
    if (st == RV_OK) {
        const std::vector<rv_lut_entry> lut = default_lut();
        st = rv_load_lut(dev, lut.data(), lut.size());
    }
    const uint64_t t2 = rv_vp_time_ps(vp);
    int rc = 0;
    if (st != RV_OK) {
        rc = fail("upload", st);
    } else {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                          wall_start).count();
        nlohmann::json report = {
            {"volume", {{"phantom", "shepp-logan"}, {"dims", {opt.side, opt.side, opt.side}},
                        {"type", "uint8"}}},
            {"upload_bytes", volume.size()},
            {"upload_ns", static_cast<double>(t1 - t0) / 1e3},
            {"lut_load_ns", static_cast<double>(t2 - t1) / 1e3},
            {"wall_seconds", wall},
            {"transactions", unit_counts(vp)},
        };
        std::cout << report.dump(2) << '\n';
        if (!opt.report_path.empty()) {
            std::ofstream(opt.report_path) << report.dump(2) << '\n';
        }
        if (!opt.trace_path.empty() && rv_vp_trace_write(vp, opt.trace_path.c_str()) != 0) {
            std::cerr << "revolver: cannot write trace " << opt.trace_path << '\n';
            rc = 1;
        }
    }
    rv_close(dev);
    rv_vp_destroy(vp);
    return rc;
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"revolver: the ReVolver virtual platform (SystemC TLM-2.0 model of the 1995 "
                 "Kyoto University volume-rendering machine)"};
    app.require_subcommand(1);

    upload_options up;
    CLI::App* upload = app.add_subcommand(
        "upload", "Upload the default volume (Shepp-Logan phantom) and a LUT through the SCU and "
                  "print the report");
    upload->add_option("--side", up.side, "Phantom side in voxels (1..512)")
        ->check(CLI::Range(1u, 512u));
    upload->add_option("--report", up.report_path, "Also write the report JSON here");
    upload->add_option("--trace", up.trace_path, "Write the bus trace (Perfetto JSON) here");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (upload->parsed()) {
        return run_upload(up);
    }
    return 2;
}
