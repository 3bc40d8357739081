// SPDX-License-Identifier: MIT
// revolver: the host program of the virtual platform. It reaches the machine only through the
// driver API (revolver.h) and the virtual platform's HAL port (revolver_vp.h).
#include <algorithm>
#include <chrono>
#include <iterator>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "image_writer.h"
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

struct render_options {
    upload_options volume;
    std::string exr_path = "out/default.exr";
    std::string png_path;
    std::string model = "continuous";
    std::string projection = "perspective";
    uint32_t image = 512;
};

// The default scene's transfer function, piecewise linear between points
// (value, r, g, b, opacity), sampled at every integer value: the phantom's ventricles (0) clear,
// brain (51) a faint blue-grey, the small features (76) orange, the skull (255) ivory.
std::vector<rv_lut_entry> default_lut()
{
    struct point {
        float value, r, g, b, opacity;
    };
    const point points[] = {{0, 0, 0, 0, 0},
                            {40, 0.2f, 0.3f, 0.5f, 0.0f},
                            {51, 0.35f, 0.5f, 0.9f, 0.004f},
                            {64, 0.5f, 0.5f, 0.7f, 0.004f},
                            {76, 1.0f, 0.45f, 0.1f, 0.06f},
                            {120, 1.0f, 0.6f, 0.2f, 0.06f},
                            {200, 0.9f, 0.85f, 0.75f, 0.02f},
                            {255, 1.0f, 0.95f, 0.85f, 0.03f}};
    std::vector<rv_lut_entry> lut(RV_LUT_ENTRIES_8BIT);
    size_t seg = 0;
    for (size_t i = 0; i < lut.size(); ++i) {
        const float v = static_cast<float>(i);
        while (seg + 2 < std::size(points) && v > points[seg + 1].value) ++seg;
        const point& a = points[seg];
        const point& b = points[seg + 1];
        const float f = std::clamp((v - a.value) / (b.value - a.value), 0.0f, 1.0f);
        auto mix = [f](float p, float q) { return p + f * (q - p); };
        lut[i] = rv_lut_entry{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b),
                              mix(a.opacity, b.opacity), 1.0f};
    }
    return lut;
}

nlohmann::json unit_counts(rv_vp* vp)
{
    nlohmann::json counts = nlohmann::json::object();
    char* text = rv_vp_transaction_counts(vp);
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

// A virtual platform with the default configuration; prints why when it cannot be built.
rv_vp* make_platform()
{
    char error[256] = "";
    rv_vp* vp = rv_vp_create(nullptr, error, sizeof error);
    if (vp == nullptr) {
        std::cerr << "revolver: cannot build the virtual platform: " << error << '\n';
    }
    return vp;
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
    rv_vp* vp = make_platform();
    if (vp == nullptr) {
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

// The built-in default scene through the virtual platform: Shepp-Logan phantom, continuous
// model, perspective, 512 x 512.
int run_render(const render_options& opt)
{
    const auto wall_start = std::chrono::steady_clock::now();
    rv_vp* vp = make_platform();
    if (vp == nullptr) {
        return 1;
    }
    if (!opt.volume.trace_path.empty()) rv_vp_trace_start(vp);
    rv_device* dev = nullptr;
    rv_status st = rv_open(&dev, rv_vp_hal(vp));
    const uint32_t n = opt.volume.side;
    const std::vector<uint8_t> volume = rv::host::shepp_logan(n, n, n);
    const rv_volume_desc desc{n, n, n, RV_VOXEL_U8};
    const std::vector<rv_lut_entry> lut = default_lut();
    rv_view view{};
    view.projection = opt.projection == "parallel" ? RV_PARALLEL : RV_PERSPECTIVE;
    const float c = n / 2.0f;
    view.eye[0] = c + 1.2f * n; view.eye[1] = c - 1.4f * n; view.eye[2] = c + 0.6f * n;
    view.center[0] = view.center[1] = view.center[2] = c;
    view.up[2] = 1.0f;
    view.fov_deg = 30.0f;
    view.view_height = 1.1f * n;
    view.width = view.height = opt.image;
    view.background[0] = view.background[1] = view.background[2] = 0.02f;
    rv_mode mode{};
    mode.model = opt.model == "discrete" ? RV_DISCRETE : RV_CONTINUOUS;
    uint64_t t_upload = 0, t_lut = 0;
    if (st == RV_OK) {
        const uint64_t t0 = rv_vp_time_ps(vp);
        st = rv_upload_volume(dev, &desc, volume.data(), volume.size());
        t_upload = rv_vp_time_ps(vp) - t0;
    }
    if (st == RV_OK) {
        const uint64_t t0 = rv_vp_time_ps(vp);
        st = rv_load_lut(dev, lut.data(), lut.size());
        t_lut = rv_vp_time_ps(vp) - t0;
    }
    if (st == RV_OK) st = rv_set_view(dev, &view);
    if (st == RV_OK) st = rv_set_mode(dev, &mode);
    const auto render_start = std::chrono::steady_clock::now();
    if (st == RV_OK) st = rv_render_start(dev);
    if (st == RV_OK) st = rv_wait(dev, 600000000u);
    const double render_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                             render_start).count();
    std::vector<float> frame(4 * static_cast<size_t>(opt.image) * opt.image);
    if (st == RV_OK) st = rv_read_frame(dev, frame.data(), frame.size());
    rv_frame_info info{};
    if (st == RV_OK) st = rv_frame_info_get(dev, &info);
    int rc = 0;
    if (st != RV_OK) {
        rc = fail("render", st);
    } else {
        try {
            const std::map<std::string, std::string> attrs = {
                {"revolver:scene", "default (shepp-logan)"},
                {"revolver:mode", "volume"},
                {"revolver:simulated_ns", std::to_string(info.simulated_ns)}};
            rv::host::write_exr(opt.exr_path, frame, opt.image, opt.image, attrs);
            if (!opt.png_path.empty()) {
                rv::host::write_png(opt.png_path, frame, opt.image, opt.image);
            }
        } catch (const std::exception& e) {
            std::remove(opt.exr_path.c_str());
            if (!opt.png_path.empty()) std::remove(opt.png_path.c_str());
            std::cerr << "revolver: " << e.what() << '\n';
            rc = 1;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                          wall_start).count();
        nlohmann::json report = {
            {"scene", "default"},
            {"mode", "volume"},
            {"model", opt.model},
            {"projection", opt.projection},
            {"simulated_ns", info.simulated_ns},
            {"upload_ns", static_cast<double>(t_upload) / 1e3},
            {"lut_load_ns", static_cast<double>(t_lut) / 1e3},
            // One ray enters per machine cycle, so the device's own figures give the cycle.
            {"machine_cycle_ns", info.rays ? static_cast<double>(info.simulated_ns) / info.rays : 0.0},
            {"rays", info.rays},
            {"samples", info.samples},
            {"render_wall_seconds", render_wall},
            {"wall_seconds", wall},
        };
        if (!opt.volume.trace_path.empty()) report["transactions"] = unit_counts(vp);
        std::cout << report.dump(2) << '\n';
        if (rc == 0 && !opt.volume.report_path.empty()) {
            std::ofstream(opt.volume.report_path) << report.dump(2) << '\n';
        }
        if (rc == 0 && !opt.volume.trace_path.empty() &&
            rv_vp_trace_write(vp, opt.volume.trace_path.c_str()) != 0) {
            std::cerr << "revolver: cannot write trace " << opt.volume.trace_path << '\n';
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

    render_options rd;
    CLI::App* render = app.add_subcommand(
        "render", "Render the built-in default scene (256^3 Shepp-Logan phantom, translucent) "
                  "through the virtual platform");
    render->add_option("-o,--output", rd.exr_path, "OpenEXR output (32-bit float RGBA)");
    render->add_option("--png", rd.png_path, "Also write an 8-bit sRGB PNG preview");
    render->add_option("--report", rd.volume.report_path, "Also write the report JSON here");
    render->add_option("--trace", rd.volume.trace_path, "Write the bus trace (Perfetto JSON)");
    render->add_option("--model", rd.model, "Volume model")
        ->check(CLI::IsMember({"discrete", "continuous"}));
    render->add_option("--projection", rd.projection, "Projection")
        ->check(CLI::IsMember({"parallel", "perspective"}));
    render->add_option("--size", rd.image, "Image side in pixels")->check(CLI::Range(1u, 8192u));
    render->add_option("--side", rd.volume.side, "Phantom side in voxels")
        ->check(CLI::Range(1u, 512u));

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (upload->parsed()) {
        return run_upload(up);
    }
    if (render->parsed()) {
        return run_render(rd);
    }
    return 2;
}
