// SPDX-License-Identifier: MIT
// revolver: the host program of the virtual platform. It reaches the machine only through the
// driver API (revolver.h) and the virtual platform's HAL port (revolver_vp.h).
#include <algorithm>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "image_writer.h"
#include "image_compare.h"
#include "mode_names.h"
#include "phantom.h"
#include "common/timing.h"
#include "plain/plain_renderer.h"
#include "reference/reference_renderer.h"
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "revolver/revolver_vp.h"
#include "scene.h"

namespace {

using rv::host::name_of;
using rv::host::scene;
using rv::host::volume;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t)
{
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

// A failure with a message for the user; main() prints it and exits with 1.
struct run_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Ctrl-C: the handler only sets the flag; long loops check it and stop cleanly: the outputs
// still under their .partial names are removed and the program exits with 130. It exits
// directly rather than unwinding: an exception thrown after the SystemC kernel has switched
// stacks upsets AddressSanitizer, and there is nothing else to undo.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }
std::vector<std::string>& partial_files()
{
    static std::vector<std::string> files;
    return files;
}
void check_interrupt()
{
    if (!g_interrupted) return;
    for (const std::string& f : partial_files()) std::remove(f.c_str());
    std::fprintf(stderr, "\nrevolver: interrupted\n");
    std::fflush(nullptr);
    std::_Exit(130);
}

// Progress on a terminal (stderr), nothing otherwise.
class progress {
public:
    explicit progress(std::string label) : m_label(std::move(label)), m_tty(isatty(2) != 0) {}
    void show(double fraction, const std::string& detail)
    {
        if (!m_tty) return;
        const int width = 30, done = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
        std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %s   ", m_label.c_str(), std::string(done, '#').c_str(),
                     std::string(width - done, '.').c_str(), 100 * std::clamp(fraction, 0.0, 1.0),
                     detail.c_str());
        std::fflush(stderr);
        m_shown = true;
    }
    ~progress()
    {
        if (m_shown) std::fprintf(stderr, "\r%*s\r", 80, "");
    }

private:
    std::string m_label;
    bool m_tty, m_shown = false;
};

void check(rv_status st, const std::string& what)
{
    if (st != RV_OK) throw run_error(what + ": " + rv_status_str(st));
}

std::map<std::string, uint64_t> unit_counts(rv_vp* vp)
{
    std::map<std::string, uint64_t> counts;
    char* text = rv_vp_transaction_counts(vp);
    if (text == nullptr) return counts;
    const std::string lines(text);
    std::free(text);
    size_t pos = 0;
    while (pos < lines.size()) {
        const size_t end = lines.find('\n', pos);
        const std::string line = lines.substr(pos, end - pos);
        const size_t eq = line.find('=');
        if (eq != std::string::npos) counts[line.substr(0, eq)] = std::stoull(line.substr(eq + 1));
        pos = end == std::string::npos ? lines.size() : end + 1;
    }
    return counts;
}

nlohmann::json count_difference(const std::map<std::string, uint64_t>& before,
                                const std::map<std::string, uint64_t>& after)
{
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [unit, n] : after) {
        const auto it = before.find(unit);
        const uint64_t d = n - (it == before.end() ? 0 : it->second);
        if (d != 0) out[unit] = d;
    }
    return out;
}

// A platform with an opened driver handle; closes both on scope exit.
class session {
public:
    session()
    {
        char error[256] = "";
        m_vp = rv_vp_create(nullptr, error, sizeof error);
        if (m_vp == nullptr) throw run_error(std::string("cannot build the virtual platform: ") + error);
        const rv_status st = rv_open(&m_dev, rv_vp_hal(m_vp));
        if (st != RV_OK) {
            rv_vp_destroy(m_vp);
            throw run_error(std::string("open: ") + rv_status_str(st));
        }
    }
    ~session()
    {
        rv_close(m_dev);
        rv_vp_destroy(m_vp);
    }
    session(const session&) = delete;
    session& operator=(const session&) = delete;
    rv_device* dev() { return m_dev; }
    rv_vp* vp() { return m_vp; }
    double now_ns() const { return static_cast<double>(rv_vp_time_ps(m_vp)) / 1e3; }

private:
    rv_vp* m_vp = nullptr;
    rv_device* m_dev = nullptr;
};

struct loaded_scene {
    scene s;
    volume v;
    std::vector<rv_lut_entry> lut;
};

// Upload, LUT, view and mode through the driver; returns the simulated upload and LUT times.
void prepare(session& m, const loaded_scene& l, double& upload_ns, double& lut_ns)
{
    const rv_volume_desc desc{l.v.dims[0], l.v.dims[1], l.v.dims[2],
                              l.v.voxel_bytes == 2 ? RV_VOXEL_U16 : RV_VOXEL_U8};
    double t0 = m.now_ns();
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    upload_ns = m.now_ns() - t0;
    t0 = m.now_ns();
    check(rv_load_lut(m.dev(), l.lut.data(), l.lut.size()), "LUT load");
    lut_ns = m.now_ns() - t0;
    check(rv_set_view(m.dev(), &l.s.view), "view");
    check(rv_set_mode(m.dev(), &l.s.mode), "mode");
    check(rv_set_timing(m.dev(), &l.s.timing), "timing");
    check(rv_set_spacing(m.dev(), l.s.spacing), "spacing");
    check(rv_set_cut_planes(m.dev(), l.s.cut_planes.data(), static_cast<uint32_t>(l.s.cut_planes.size())),
          "cut planes");
    check(rv_set_section(m.dev(), &l.s.section), "cross-section");
    if (l.s.mode.raytrace) check(rv_set_raytrace(m.dev(), &l.s.raytrace), "ray tracing");
}

// The frame time the progress display expects: (rays + the 12-cycle drain) x the machine cycle
// (docs/design.md, "Timing"), at most with ray tracing; for display only, the report's figures
// are the device's.
double expected_frame_ns(const loaded_scene& l)
{
    const rv_timing& t = l.s.timing;
    const double cycle_ns = rv::machine_cycle_ps(l.s.mode.model == RV_CONTINUOUS, t.dram_access_ps,
                                                 t.dram_page_ps, static_cast<uint32_t>(t.layout),
                                                 l.s.mode.raytrace != 0) / 1e3;
    // Ray tracing: the worst case, 2^(b+1) - 1 rays a pixel (the display shows the share of it).
    const double rays_per_pixel = l.s.mode.raytrace ? (2u << l.s.raytrace.max_bounces) - 1 : 1;
    return (static_cast<double>(l.s.view.width) * l.s.view.height * rays_per_pixel + 12) * cycle_ns;
}

std::vector<float> render_frame(session& m, const loaded_scene& l, rv_frame_info& info)
{
    check(rv_render_start(m.dev()), "render");
    // Wait in slices of device time, for the progress display and Ctrl-C.
    const double expected = expected_frame_ns(l);
    const uint32_t slice_us = static_cast<uint32_t>(std::clamp(expected / 1e3 / 40, 100.0, 1e6));
    const double start = m.now_ns();
    progress bar("render");
    for (;;) {
        const rv_status st = rv_wait(m.dev(), slice_us);
        if (st == RV_OK) break;
        if (st != RV_ERR_TIMEOUT) check(st, "render");
        check_interrupt();
        const double done = m.now_ns() - start;
        char detail[64];
        std::snprintf(detail, sizeof detail, "device %.1f / %.1f ms", done / 1e6, expected / 1e6);
        bar.show(done / expected, detail);
    }
    std::vector<float> frame(4 * static_cast<size_t>(l.s.view.width) * l.s.view.height);
    check(rv_read_frame(m.dev(), frame.data(), frame.size()), "frame read");
    check(rv_frame_info_get(m.dev(), &info), "frame info");
    return frame;
}

struct scene_options {
    std::string path; // empty: the built-in default scene
    std::string model, projection;
    uint32_t size = 0;
};

scene scene_of(const scene_options& o)
{
    scene s = o.path.empty()
                  ? rv::host::parse_scene(rv::host::default_scene_json(), ".", "default scene")
                  : rv::host::load_scene(o.path);
    if (!o.model.empty()) rv::host::set_model(s, o.model);
    if (!o.projection.empty()) rv::host::set_projection(s, o.projection);
    if (o.size != 0) s.view.width = s.view.height = o.size;
    return s;
}

loaded_scene load(const scene_options& o)
{
    loaded_scene l;
    l.s = scene_of(o);
    l.v = rv::host::load_volume(l.s);
    l.lut = rv::host::build_lut(l.s, l.v);
    if (!l.s.spacing_given) {
        for (int i = 0; i < 3; ++i) l.s.spacing[i] = static_cast<float>(l.v.spacing[i]);
    }
    return l;
}

// Writes all outputs under temporary names and renames them only when every one succeeded, so
// that a failure leaves no partial output and no earlier file is clobbered.
class output_set {
public:
    std::string temp_for(const std::string& path)
    {
        if (path.empty()) return {};
        const std::string temp = path + ".partial";
        m_files.emplace_back(temp, path);
        partial_files().push_back(temp);
        return temp;
    }
    void commit()
    {
        for (const auto& [temp, final_path] : m_files) {
            std::filesystem::rename(temp, final_path);
            forget(temp);
        }
        m_files.clear();
    }
    ~output_set()
    {
        for (const auto& [temp, final_path] : m_files) {
            std::remove(temp.c_str());
            forget(temp);
        }
    }

private:
    static void forget(const std::string& temp)
    {
        auto& all = partial_files();
        all.erase(std::remove(all.begin(), all.end(), temp), all.end());
    }
    std::vector<std::pair<std::string, std::string>> m_files;
};

// Writes the report (if asked), renames every output into place, then prints the report.
void write_report(output_set& out, const nlohmann::json& report, const std::string& path)
{
    if (!path.empty()) {
        std::ofstream f(out.temp_for(path));
        f << report.dump(2) << '\n';
        if (!f) throw run_error("cannot write the report " + path);
    }
    out.commit();
    std::cout << report.dump(2) << '\n';
}

// A bench's CSV: to stdout, or to a file written as .partial and renamed by commit(); with
// `append` the lines are added to an existing file. Lines written to a file are echoed to stdout.
class csv_output {
public:
    csv_output(output_set& out, const std::string& path, bool append) : m_path(path)
    {
        if (path.empty()) return;
        const std::string temp = out.temp_for(path);
        if (append && std::filesystem::exists(path)) {
            std::filesystem::copy_file(path, temp, std::filesystem::copy_options::overwrite_existing);
        }
        m_file.open(temp, append ? std::ios::app : std::ios::trunc);
        if (!m_file) throw run_error("cannot write " + path);
    }
    void header(const char* line) { stream() << line << '\n'; }
    void line(const char* text)
    {
        stream() << text;
        if (!m_path.empty()) std::cout << text << std::flush;
    }
    // Closes the file (if any) and checks it was written.
    void finish()
    {
        if (m_path.empty()) return;
        m_file.close();
        if (!m_file) throw run_error("cannot write " + m_path);
    }

private:
    std::ostream& stream() { return m_path.empty() ? std::cout : m_file; }
    std::string m_path;
    std::ofstream m_file;
};

struct render_options {
    scene_options scene;
    std::string exr_path = "out/default.exr";
    std::string png_path, report_path, trace_path;
};

int run_render(const render_options& opt)
{
    const auto wall_start = clock_type::now();
    const loaded_scene l = load(opt.scene);
    session m;
    if (!opt.trace_path.empty()) rv_vp_trace_start(m.vp());
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    const auto counts_before = unit_counts(m.vp());
    const auto render_start = clock_type::now();
    rv_frame_info info{};
    const std::vector<float> frame = render_frame(m, l, info);
    const double render_wall = seconds_since(render_start);
    const auto counts_after = unit_counts(m.vp());

    output_set out;
    const uint32_t w = l.s.view.width, h = l.s.view.height;
    rv::host::write_exr(out.temp_for(opt.exr_path), frame, w, h,
                        {{"revolver:scene", l.s.name},
                         {"revolver:mode", l.s.mode.raytrace ? "raytrace" : "volume"},
                         {"revolver:model", l.s.model_name},
                         {"revolver:simulated_ns", std::to_string(info.simulated_ns)}});
    if (!opt.png_path.empty()) rv::host::write_png(out.temp_for(opt.png_path), frame, w, h);
    if (!opt.trace_path.empty() && rv_vp_trace_write(m.vp(), out.temp_for(opt.trace_path).c_str()) != 0) {
        throw run_error("cannot write the trace " + opt.trace_path);
    }
    nlohmann::json report = {
        {"scene", l.s.name},
        {"mode", l.s.mode.raytrace ? "raytrace" : "volume"},
        {"model", l.s.model_name},
        {"projection", l.s.projection},
        {"lut_index", l.s.index_name},
        {"depth_gradient_shading", l.s.mode.depth_gradient_shading != 0},
        {"volume", {{"dims", l.v.dims}, {"type", rv::host::voxel_type_name(l.v.file_type)},
                    {"spacing", {l.s.spacing[0], l.s.spacing[1], l.s.spacing[2]}}}},
        {"image", {{"width", w}, {"height", h}}},
        {"simulated_ns", info.simulated_ns},
        {"ray_issue_ns", static_cast<double>(info.rays) * info.machine_cycle_ps / 1e3},
        {"pipeline_fill_drain_ns", info.pipeline_fill_ns},
        {"parameter_load_ns", info.parameter_load_ns},
        {"upload_ns", upload_ns},
        {"lut_load_ns", lut_ns},
        {"machine_cycle_ns", info.machine_cycle_ps / 1e3},
        {"timing", {{"dram_access_ns", l.s.timing.dram_access_ps / 1e3},
                    {"dram_page_ns", l.s.timing.dram_page_ps / 1e3},
                    {"layout", name_of(rv::host::k_layout_names, l.s.timing.layout)}}},
        {"rays", info.rays},
        {"samples", info.samples},
        {"vmu", {{"memory", name_of(rv::host::k_memory_names, l.s.mode.memory)},
                 {"sampling", name_of(rv::host::k_sampling_names, l.s.mode.sampling)},
                 {"bank_conflicts", info.bank_conflicts},
                 {"conflicts_per_ray", info.rays ? static_cast<double>(info.bank_conflicts) / info.rays : 0.0},
                 {"stall_cycles", info.stall_cycles}}},
        {"transactions", count_difference(counts_before, counts_after)},
        {"transactions_total", count_difference({}, counts_after)},
        {"render_wall_seconds", render_wall},
        {"wall_seconds", seconds_since(wall_start)},
    };
    if (l.s.mode.raytrace) {
        const double pixels = static_cast<double>(w) * h;
        report["raytrace"] = {
            {"delta", l.s.raytrace.delta},
            {"max_bounces", l.s.raytrace.max_bounces},
            {"skip", l.s.raytrace.skip},
            {"weighting", name_of(rv::host::k_weighting_names, l.s.raytrace.weighting)},
            {"reflect", l.s.raytrace.reflect},
            {"transmit", l.s.raytrace.transmit},
            {"rays_per_pixel", info.rays / pixels},
            {"max_rays_per_pixel", (2u << l.s.raytrace.max_bounces) - 1},
        };
    }
    write_report(out, report, opt.report_path);
    return 0;
}

struct bench_options {
    scene_options scene;
    unsigned runs = 3;
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The same frame through the virtual platform and through the plain renderer, several times.
int run_bench(const bench_options& opt)
{
    const loaded_scene l = load(opt.scene);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    std::vector<double> vp_times, plain_times;
    rv_frame_info info{};
    std::vector<float> vp_frame;
    const rv::plain::volume_view view{{l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes,
                                      l.v.voxels.data()};
    const auto table = rv::plain::hardware_table(l.lut.data(), l.lut.size());
    auto settings = rv::plain::settings_from(l.s.view, l.s.mode, l.s.spacing);
    settings.cut_planes = rv::plain::planes_from(l.s.cut_planes.data(), l.s.cut_planes.size());
    rv::plain::set_section(settings, l.s.section);
    rv::plain::set_raytrace(settings, l.s.raytrace);
    rv::plain::frame plain;
    for (unsigned i = 0; i < opt.runs; ++i) {
        // Interleaved, so that a change in the machine's load affects both alike.
        auto t = clock_type::now();
        vp_frame = render_frame(m, l, info);
        vp_times.push_back(seconds_since(t));
        t = clock_type::now();
        plain = rv::plain::render(view, table, settings);
        plain_times.push_back(seconds_since(t));
    }
    const bool same = vp_frame == plain.rgba;
    const double vp_s = median(vp_times), plain_s = median(plain_times);
    const nlohmann::json result = {
        {"scene", l.s.name},
        {"model", l.s.model_name},
        {"projection", l.s.projection},
        {"runs", opt.runs},
        {"rays", info.rays},
        {"samples", info.samples},
        {"simulated_ns", info.simulated_ns},
        {"vp_median_seconds", vp_s},
        {"plain_median_seconds", plain_s},
        {"vp_over_plain", plain_s > 0 ? vp_s / plain_s : 0.0},
        {"vp_samples_per_second", vp_s > 0 ? info.samples / vp_s : 0.0},
        {"plain_samples_per_second", plain_s > 0 ? plain.samples / plain_s : 0.0},
        {"same_image", same},
    };
    std::cout << result.dump(2) << '\n';
    if (!same) {
        std::cerr << "revolver: bench: the virtual platform and the plain renderer disagree\n";
        return 1;
    }
    return 0;
}

// The paper's performance table (s.4.4, s.5.3) from frames the model renders: a 512^3 volume on
// all 512 nodes, a 512^2 screen, the default 160 / 80 ns DRAM.
int run_paper_table()
{
    scene_options so;
    loaded_scene l;
    l.s = scene_of(so);
    l.s.name = "paper table (radial ball 512^3)";
    l.s.phantom = "radial-ball";
    l.s.dims = {512, 512, 512};
    const float c = 256.0f;
    const float eye[3] = {c + 1.2f * 512, c - 1.4f * 512, c + 0.6f * 512}; // as the default scene
    for (int i = 0; i < 3; ++i) {
        l.s.view.eye[i] = eye[i];
        l.s.view.center[i] = c;
    }
    l.s.view.width = l.s.view.height = 512;
    std::cout << "Generating the 512^3 volume and uploading it (3 copies: 384 MiB of banks)...\n" << std::flush;
    const auto t0 = clock_type::now();
    l.v = rv::host::load_volume(l.s);
    l.lut = rv::host::build_lut(l.s, l.v);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    struct row {
        rv_model model;
        double paper_ms;    // as printed in the paper
        double formula_ms;  // the paper's own formula
    };
    const row rows[] = {{RV_DISCRETE, 42, 512.0 * 512 * 160e-6},
                        {RV_CONTINUOUS, 125, 512.0 * 512 * 480e-6}};
    std::printf("\nReVolver performance, s.4.4 / s.5.3: 512^3 volume, 512 x 512 screen, DRAM 160 ns "
                "random / 80 ns page mode\n\n");
    std::printf("| mode | machine cycle | model frame (simulated) | paper | paper's formula | model / formula | wall |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const row& r : rows) {
        l.s.mode.model = r.model;
        check(rv_set_mode(m.dev(), &l.s.mode), "mode");
        rv_frame_info info{};
        const auto t = clock_type::now();
        render_frame(m, l, info);
        const double wall = seconds_since(t);
        const double ms = static_cast<double>(info.simulated_ns) / 1e6;
        std::printf("| %s | %.0f ns | %.3f ms (%u rays, %.1f M samples) | %.0f ms | %.2f ms | %.5f | %.1f s |\n",
                    name_of(rv::host::k_model_names, r.model), info.machine_cycle_ps / 1e3, ms,
                    info.rays, info.samples / 1e6, r.paper_ms, r.formula_ms, ms / r.formula_ms, wall);
    }
    // Ray tracing (s.5.3): the paper's worst case, 3 intersections for every pixel. Nested
    // shells seen from their centre give it: every ray of the first 3 generations meets a shell,
    // so each pixel issues 1 + 2 + 4 + 8 = 15 rays. Fixed shares and one refractive index, so
    // that no total internal reflection cuts a ray tree short.
    std::cerr << "(generating the 512^3 nested shells and uploading them)\n";
    l.s.phantom = "nested-shells";
    l.v = rv::host::load_volume(l.s);
    std::vector<rv_lut_entry> shells(256);
    for (unsigned i = 0; i < 256; ++i) {
        shells[i] = i >= 100 ? rv_lut_entry{0.9f, 0.8f, 0.6f, 0.02f, 1.0f} : rv_lut_entry{0, 0, 0, 0, 1.0f};
    }
    const rv_volume_desc desc{512, 512, 512, RV_VOXEL_U8};
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    check(rv_load_lut(m.dev(), shells.data(), shells.size()), "LUT load");
    l.s.view.projection = RV_PERSPECTIVE;
    const float inside[3] = {256, 256, 256}, towards[3] = {256.3f, 512, 270};
    for (int i = 0; i < 3; ++i) {
        l.s.view.eye[i] = inside[i];
        l.s.view.center[i] = towards[i];
    }
    l.s.view.fov_deg = 60;
    check(rv_set_view(m.dev(), &l.s.view), "view");
    l.s.mode.model = RV_DISCRETE;
    l.s.mode.raytrace = 1;
    check(rv_set_mode(m.dev(), &l.s.mode), "mode");
    l.s.raytrace = rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f};
    check(rv_set_raytrace(m.dev(), &l.s.raytrace), "ray tracing");
    {
        rv_frame_info info{};
        const auto t = clock_type::now();
        render_frame(m, l, info);
        const double wall = seconds_since(t);
        const double ms = static_cast<double>(info.simulated_ns) / 1e6;
        const double formula_ms = 512.0 * 512 * 15 * 640e-6;
        std::printf("| ray tracing, 3 bounces (nested shells, eye inside) | %.0f ns | %.3f ms (%u rays = "
                    "%.2f per pixel, %.1f M samples) | 2520 ms | %.2f ms | %.5f | %.1f s |\n",
                    info.machine_cycle_ps / 1e3, ms, info.rays, info.rays / (512.0 * 512),
                    info.samples / 1e6, formula_ms, ms / formula_ms, wall);
    }
    std::printf("\nupload %.1f ms simulated; total wall %.1f s\n", upload_ns / 1e6, seconds_since(t0));
    return 0;
}

struct conflict_options {
    std::vector<uint32_t> sizes{256, 512};
    double step_deg = 10;
    uint32_t image = 512;
    std::string model = "discrete";
    std::string csv_path;
};

// The bank-conflict study (s.6.1): frame time against view angle for each memory organisation x
// sampling, from frames the model renders with bank accounting on.
int run_conflicts(const conflict_options& opt)
{
    struct arch {
        rv_memory memory;
        rv_sampling sampling;
    };
    const arch archs[] = {
        {RV_MEMORY_TRIPLE, RV_SAMPLING_PRINCIPAL}, {RV_MEMORY_TRIPLE, RV_SAMPLING_EQUAL_STEP},
        {RV_MEMORY_SKEWED, RV_SAMPLING_PRINCIPAL}, {RV_MEMORY_SKEWED, RV_SAMPLING_EQUAL_STEP},
        {RV_MEMORY_SLICES, RV_SAMPLING_PRINCIPAL}, {RV_MEMORY_SLICES, RV_SAMPLING_EQUAL_STEP}};
    output_set out;
    csv_output csv(out, opt.csv_path, false);
    csv.header("size,sweep,angle_deg,memory,sampling,model,rays,samples,conflicts,conflicts_per_ray,"
               "stall_cycles,frame_ms");
    const double pi = 3.14159265358979323846;
    for (uint32_t n : opt.sizes) {
        loaded_scene l;
        l.s = scene_of(scene_options{});
        l.s.name = "bank conflicts";
        l.s.phantom = "radial-ball";
        l.s.dims = {n, n, n};
        rv::host::set_model(l.s, opt.model);
        rv::host::set_projection(l.s, "parallel");
        l.s.view.width = l.s.view.height = opt.image;
        l.s.view.view_height = 1.8f * n; // the cube's diagonal is 1.73 n
        l.v = rv::host::load_volume(l.s);
        l.lut = rv::host::build_lut(l.s, l.v);
        session m;
        double upload_ns = 0, lut_ns = 0;
        prepare(m, l, upload_ns, lut_ns);
        for (const char* sweep : {"about-z", "oblique"}) {
            for (double angle = 0; angle <= 90.0 + 1e-9; angle += opt.step_deg) {
                const double t = angle * pi / 180.0, e = 30.0 * pi / 180.0;
                // about-z: the eye turns from +x to -y in the xy plane (ray steps of mixed sign in
                // x and y); oblique: the eye 30 degrees above the xy plane, turning from +x to +y.
                const double dir[3] = {
                    std::strcmp(sweep, "about-z") == 0 ? std::cos(t) : std::cos(t) * std::cos(e),
                    std::strcmp(sweep, "about-z") == 0 ? -std::sin(t) : std::sin(t) * std::cos(e),
                    std::strcmp(sweep, "about-z") == 0 ? 0.0 : std::sin(e)};
                for (int i = 0; i < 3; ++i) {
                    l.s.view.center[i] = n / 2.0f;
                    l.s.view.eye[i] = static_cast<float>(n / 2.0 + 2.0 * n * dir[i]);
                }
                l.s.view.up[0] = 0;
                l.s.view.up[1] = 0;
                l.s.view.up[2] = 1;
                check(rv_set_view(m.dev(), &l.s.view), "view");
                for (const arch& a : archs) {
                    rv_mode mode = l.s.mode;
                    mode.memory = a.memory;
                    mode.sampling = a.sampling;
                    mode.count_bank_loads = 1;
                    check(rv_set_mode(m.dev(), &mode), "mode");
                    rv_frame_info info{};
                    render_frame(m, l, info);
                    char line[256];
                    std::snprintf(line, sizeof line,
                                  "%u,%s,%.1f,%s,%s,%s,%u,%llu,%llu,%.4f,%llu,%.4f\n", n, sweep,
                                  angle, name_of(rv::host::k_memory_names, a.memory),
                                  name_of(rv::host::k_sampling_names, a.sampling), l.s.model_name.c_str(),
                                  info.rays, static_cast<unsigned long long>(info.samples),
                                  static_cast<unsigned long long>(info.bank_conflicts),
                                  static_cast<double>(info.bank_conflicts) / info.rays,
                                  static_cast<unsigned long long>(info.stall_cycles),
                                  info.simulated_ns / 1e6);
                    csv.line(line);
                }
            }
        }
    }
    csv.finish();
    out.commit();
    return 0;
}

struct reference_options {
    scene_options scene;
    std::string exr_path = "out/reference.exr";
    std::string png_path, report_path;
    double step = 0.125;
};

// The high-accuracy reference of a scene (no virtual platform): the ground truth for errors.
int run_reference(const reference_options& opt)
{
    const auto wall_start = clock_type::now();
    const loaded_scene l = load(opt.scene);
    if (l.s.section.enabled) throw run_error("reference: the cross-section has no reference; remove it");
    if (l.s.mode.raytrace) {
        throw run_error("reference: ray tracing has no reference renderer (its surfaces and normals are "
                        "the machine's own definition); use \"mode\": \"volume\"");
    }
    rv::reference::settings settings;
    try {
        settings = rv::reference::settings_from(l.s.view, l.s.mode, opt.step, l.s.spacing);
        settings.cut_planes = rv::plain::planes_from(l.s.cut_planes.data(), l.s.cut_planes.size());
    } catch (const std::invalid_argument& e) {
        throw run_error(std::string("reference: ") + e.what());
    }
    const rv::plain::volume_view view{{l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes,
                                      l.v.voxels.data()};
    const rv::reference::frame f = rv::reference::render(view, l.lut, settings);
    output_set out;
    rv::host::write_exr(out.temp_for(opt.exr_path), f.rgba, f.width, f.height,
                        {{"revolver:scene", l.s.name},
                         {"revolver:mode", "reference"},
                         {"revolver:model", l.s.model_name},
                         {"revolver:reference_step", std::to_string(opt.step)}});
    if (!opt.png_path.empty()) rv::host::write_png(out.temp_for(opt.png_path), f.rgba, f.width, f.height);
    const nlohmann::json report = {
        {"scene", l.s.name},
        {"mode", "reference"},
        {"model", l.s.model_name},
        {"projection", l.s.projection},
        {"step_voxels", opt.step},
        {"rays", f.rays},
        {"samples", f.samples},
        {"wall_seconds", seconds_since(wall_start)},
    };
    write_report(out, report, opt.report_path);
    return 0;
}

struct compare_options {
    std::string a, b, diff_path;
    double full_scale = 0;
};

int run_compare(const compare_options& opt)
{
    const rv::host::image a = rv::host::read_exr(opt.a), b = rv::host::read_exr(opt.b);
    nlohmann::json result;
    try {
        result = rv::host::compare_images(a, b);
    } catch (const std::invalid_argument& e) {
        throw run_error(std::string("compare: ") + e.what());
    }
    result["a"] = opt.a;
    result["b"] = opt.b;
    if (!opt.diff_path.empty()) {
        output_set out;
        rv::host::write_difference_png(out.temp_for(opt.diff_path), a, b, opt.full_scale);
        out.commit();
        result["difference_image"] = opt.diff_path;
    }
    std::cout << result.dump(2) << '\n';
    return 0;
}

struct speed_error_options {
    uint32_t side = 128;
    uint32_t image = 256;
    double step = 0.125;
    std::string csv_path;
    bool append = false;
};

// Speed against error (docs/results.md): for each scene and datapath configuration, the
// simulated frame time, the simulator's wall time and the error against the reference.
int run_speed_vs_error(const speed_error_options& opt)
{
    struct config {
        rv_model model;
        int correction;
        rv_precision precision;
    };
    std::vector<config> configs;
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS})
        for (int correction : {0, 1})
            for (rv_precision p : {RV_PRECISION_FLOAT, RV_PRECISION_FIXED16, RV_PRECISION_FIXED12,
                                   RV_PRECISION_FIXED8})
                configs.push_back(config{model, correction, p});
    output_set out;
    csv_output csv(out, opt.csv_path, opt.append);
    if (!opt.append) {
        csv.header("scene,side,image,model,opacity_correction,precision,simulated_ms,wall_seconds,"
                   "rmse,psnr_db,max_abs,reference_wall_seconds");
    }
    for (const char* name : {"shepp-logan", "radial-ball"}) {
        loaded_scene l;
        l.s = scene_of(scene_options{});
        l.s.name = name;
        l.s.phantom = name;
        l.s.dims = {opt.side, opt.side, opt.side};
        l.s.view.width = l.s.view.height = opt.image;
        const float c = opt.side / 2.0f;
        const float eye[3] = {c + 1.2f * opt.side, c - 1.4f * opt.side, c + 0.6f * opt.side};
        for (int i = 0; i < 3; ++i) {
            l.s.view.eye[i] = eye[i];
            l.s.view.center[i] = c;
        }
        if (std::strcmp(name, "radial-ball") == 0) {
            // Translucent shells: opacity rises with the value.
            l.s.lut_points = {{0, 0, 0, 0, 0, 1}, {128, 0.9, 0.7, 0.4, 0.01, 1},
                              {255, 1, 0.95, 0.8, 0.15, 1}};
        }
        l.v = rv::host::load_volume(l.s);
        l.lut = rv::host::build_lut(l.s, l.v);
        // The truth: the continuous field, trilinear, small steps.
        rv_mode truth_mode = l.s.mode;
        truth_mode.model = RV_CONTINUOUS;
        const rv::plain::volume_view view{{l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes,
                                          l.v.voxels.data()};
        auto t = clock_type::now();
        const rv::reference::frame truth = rv::reference::render(
            view, l.lut, rv::reference::settings_from(l.s.view, truth_mode, opt.step, l.s.spacing));
        const double ref_wall = seconds_since(t);
        const rv::host::image truth_image{truth.width, truth.height, truth.rgba};
        session m;
        double upload_ns = 0, lut_ns = 0;
        prepare(m, l, upload_ns, lut_ns);
        for (const config& cfg : configs) {
            rv_mode mode = l.s.mode;
            mode.model = cfg.model;
            mode.opacity_correction = cfg.correction;
            mode.precision = cfg.precision;
            check(rv_set_mode(m.dev(), &mode), "mode");
            rv_frame_info info{};
            t = clock_type::now();
            const std::vector<float> frame = render_frame(m, l, info);
            const double wall = seconds_since(t);
            const nlohmann::json e = rv::host::compare_images(
                truth_image, rv::host::image{l.s.view.width, l.s.view.height, frame})["overall"];
            char line[320];
            std::snprintf(line, sizeof line, "%s,%u,%u,%s,%d,%s,%.4f,%.4f,%.6g,%.3f,%.6g,%.3f\n",
                          name, opt.side, opt.image, name_of(rv::host::k_model_names, cfg.model),
                          cfg.correction, name_of(rv::host::k_precision_names, cfg.precision),
                          info.simulated_ns / 1e6, wall, e["rmse"].get<double>(),
                          e["psnr_db"].is_null() ? 999.0 : e["psnr_db"].get<double>(),
                          e["max_abs"].get<double>(), ref_wall);
            csv.line(line);
        }
    }
    csv.finish();
    out.commit();
    return 0;
}

struct info_options {
    std::string path;
    std::vector<uint32_t> dims;
    std::string type;
};

// What a volume file holds: dims, type, spacing, value range and a histogram.
int run_info(const info_options& opt)
{
    volume v;
    if (!opt.dims.empty() || !opt.type.empty()) {
        if (opt.dims.size() != 3 || opt.type.empty()) {
            throw run_error("info: a raw file needs --dims NX NY NZ and --type");
        }
        v = rv::host::load_raw(opt.path, {opt.dims[0], opt.dims[1], opt.dims[2]},
                               rv::host::parse_voxel_type(opt.type));
    } else {
        v = rv::host::load_volume_file(opt.path);
    }
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    auto stored = [&](size_t i) {
        return v.voxel_bytes == 2 ? static_cast<double>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                                  : static_cast<double>(v.voxels[i]);
    };
    auto value = [&](double s) { return v.slope * (s - v.value_offset) + v.intercept; };
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < count; ++i) {
        lo = std::min(lo, stored(i));
        hi = std::max(hi, stored(i));
    }
    constexpr int bins = 16;
    std::vector<uint64_t> histogram(bins, 0);
    for (size_t i = 0; i < count; ++i) {
        const int b = hi > lo ? std::min(bins - 1, static_cast<int>((stored(i) - lo) / (hi - lo) * bins)) : 0;
        ++histogram[b];
    }
    const double vlo = std::min(value(lo), value(hi)), vhi = std::max(value(lo), value(hi));
    const nlohmann::json info = {
        {"file", opt.path},
        {"format", v.format},
        {"dims", v.dims},
        {"type", v.stored_from.empty() ? std::string(rv::host::voxel_type_name(v.file_type))
                                       : v.stored_from + " (mapped onto uint16 over its range)"},
        {"spacing", v.spacing},
        {"orientation", v.orientation.empty() ? "(none in the header)" : v.orientation},
        {"voxels", count},
        {"value_range", {vlo, vhi}},
        {"scaling", {{"slope", v.slope}, {"intercept", v.intercept}}},
        {"histogram", {{"bins", bins}, {"low", vlo}, {"high", vhi}, {"counts", histogram}}},
        {"note", "the orientation is reported, not applied; the spacing is (world = index x "
                 "spacing)"},
    };
    std::cout << info.dump(2) << '\n';
    return 0;
}

struct resample_options {
    std::string path, output;
    std::vector<uint32_t> dims;
    std::string type;
};

// Halves a volume (repeatedly, until every side fits the machine's 512 nodes) into a NRRD file.
int run_resample(const resample_options& opt)
{
    rv::host::volume_load_options large;
    large.max_side = 8192;
    volume v = opt.dims.empty() ? rv::host::load_volume_file(opt.path, large)
                                : rv::host::load_raw(opt.path, {opt.dims.at(0), opt.dims.at(1), opt.dims.at(2)},
                                                     rv::host::parse_voxel_type(opt.type), large);
    const auto before = v.dims;
    do {
        v = rv::host::halve(v);
    } while (std::max({v.dims[0], v.dims[1], v.dims[2]}) > rv::host::k_max_side);
    output_set out;
    rv::host::write_nrrd(out.temp_for(opt.output), v);
    out.commit();
    std::cout << nlohmann::json{{"input", opt.path}, {"input_dims", before}, {"output", opt.output},
                                {"output_dims", v.dims}, {"spacing", v.spacing}}.dump(2) << '\n';
    return 0;
}

struct orbit_options {
    scene_options scene;
    unsigned frames = 36;
    std::string dir = "out/orbit";
    unsigned delay_ms = 80;
};

// The eye turned about the camera's up axis through the centre, `frames` steps of 360 / frames
// degrees: numbered PNGs, an animated GIF and a report per frame.
int run_orbit(const orbit_options& opt)
{
    const loaded_scene l = load(opt.scene);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    std::filesystem::create_directories(opt.dir);
    const rv_view& v0 = l.s.view;
    double axis[3] = {v0.up[0], v0.up[1], v0.up[2]};
    const double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (double& a : axis) a /= len;
    const double e[3] = {v0.eye[0] - v0.center[0], v0.eye[1] - v0.center[1], v0.eye[2] - v0.center[2]};
    std::vector<std::vector<float>> frames;
    nlohmann::json report = {{"scene", l.s.name}, {"frames", nlohmann::json::array()}};
    progress bar("orbit");
    for (unsigned k = 0; k < opt.frames; ++k) {
        // Rodrigues: e cos a + (axis x e) sin a + axis (axis . e)(1 - cos a).
        const double a = 2 * M_PI * k / opt.frames, c = std::cos(a), s = std::sin(a);
        const double dot = axis[0] * e[0] + axis[1] * e[1] + axis[2] * e[2];
        const double cr[3] = {axis[1] * e[2] - axis[2] * e[1], axis[2] * e[0] - axis[0] * e[2],
                              axis[0] * e[1] - axis[1] * e[0]};
        rv_view view = v0;
        for (int i = 0; i < 3; ++i) {
            view.eye[i] = static_cast<float>(v0.center[i] + e[i] * c + cr[i] * s + axis[i] * dot * (1 - c));
        }
        check(rv_set_view(m.dev(), &view), "view");
        rv_frame_info info{};
        const auto t = clock_type::now();
        frames.push_back(render_frame(m, l, info));
        char name[64];
        std::snprintf(name, sizeof name, "frame_%04u.png", k);
        output_set out;
        rv::host::write_png(out.temp_for((std::filesystem::path(opt.dir) / name).string()),
                            frames.back(), view.width, view.height);
        out.commit();
        report["frames"].push_back({{"file", name}, {"angle_deg", 360.0 * k / opt.frames},
                                    {"simulated_ns", info.simulated_ns}, {"samples", info.samples},
                                    {"wall_seconds", seconds_since(t)}});
        bar.show(static_cast<double>(k + 1) / opt.frames, "frame " + std::to_string(k + 1) + "/" + std::to_string(opt.frames));
        check_interrupt();
    }
    output_set out;
    rv::host::write_gif(out.temp_for((std::filesystem::path(opt.dir) / "orbit.gif").string()), frames,
                        v0.width, v0.height, opt.delay_ms);
    write_report(out, report, (std::filesystem::path(opt.dir) / "orbit.json").string());
    return 0;
}

struct upload_options {
    uint32_t side = 256;
    std::string report_path, trace_path;
};

// The default phantom and LUT into the machine, nothing rendered.
int run_upload(const upload_options& opt)
{
    const auto wall_start = clock_type::now();
    session m;
    rv_vp_trace_start(m.vp());
    loaded_scene l;
    l.s = scene_of(scene_options{});
    l.s.dims = {opt.side, opt.side, opt.side};
    l.v = rv::host::load_volume(l.s);
    l.lut = rv::host::build_lut(l.s, l.v);
    const rv_volume_desc desc{opt.side, opt.side, opt.side, RV_VOXEL_U8};
    double t0 = m.now_ns();
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    const double upload_ns = m.now_ns() - t0;
    t0 = m.now_ns();
    check(rv_load_lut(m.dev(), l.lut.data(), l.lut.size()), "LUT load");
    const double lut_ns = m.now_ns() - t0;
    output_set out;
    if (!opt.trace_path.empty() && rv_vp_trace_write(m.vp(), out.temp_for(opt.trace_path).c_str()) != 0) {
        throw run_error("cannot write the trace " + opt.trace_path);
    }
    const nlohmann::json report = {
        {"volume", {{"phantom", "shepp-logan"}, {"dims", {opt.side, opt.side, opt.side}}, {"type", "uint8"}}},
        {"upload_bytes", l.v.voxels.size()},
        {"upload_ns", upload_ns},
        {"lut_load_ns", lut_ns},
        {"wall_seconds", seconds_since(wall_start)},
        {"transactions", count_difference({}, unit_counts(m.vp()))},
    };
    write_report(out, report, opt.report_path);
    return 0;
}

void add_scene_options(CLI::App* cmd, scene_options& o)
{
    cmd->add_option("scene", o.path, "Scene file (JSON, docs/scene-format.md); default: the built-in scene")
        ->check(CLI::ExistingFile);
    cmd->add_option("--model", o.model, "Override the scene's volume model")
        ->check(CLI::IsMember({"discrete", "continuous"}));
    cmd->add_option("--projection", o.projection, "Override the scene's projection")
        ->check(CLI::IsMember({"parallel", "perspective"}));
    cmd->add_option("--size", o.size, "Override the image size: N x N pixels")
        ->check(CLI::Range(1u, RV_MAX_IMAGE_SIDE));
}

} // namespace

int main(int argc, char** argv)
{
    std::signal(SIGINT, on_interrupt);
    CLI::App app{"revolver: the ReVolver virtual platform (SystemC TLM-2.0 model of the 1995 "
                 "Kyoto University volume-rendering machine)"};
    app.require_subcommand(1);

    render_options rd;
    CLI::App* render = app.add_subcommand(
        "render", "Render a scene (default: the built-in 256^3 Shepp-Logan phantom, translucent) "
                  "through the virtual platform");
    add_scene_options(render, rd.scene);
    render->add_option("-o,--output", rd.exr_path, "OpenEXR output (32-bit float RGBA)");
    render->add_option("--png", rd.png_path, "Also write an 8-bit sRGB PNG preview");
    render->add_option("--report", rd.report_path, "Also write the report JSON here");
    render->add_option("--trace", rd.trace_path, "Write the bus and link trace (Perfetto JSON)");

    bench_options bn;
    CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
    bench->require_subcommand(1);
    CLI::App* bench_frame = bench->add_subcommand(
        "frame", "Render a frame through the virtual platform and the plain renderer; print the "
                 "median wall times, their ratio and samples per second");
    add_scene_options(bench_frame, bn.scene);
    bench_frame->add_option("--runs", bn.runs, "Frames per renderer")->check(CLI::Range(1u, 100u));

    conflict_options cf;
    CLI::App* bench_conflicts = bench->add_subcommand(
        "conflicts", "Frame time against view angle for each memory organisation (triple, skewed, "
                     "slices) x sampling (principal-axis, equal-step), with bank accounting (CSV)");
    bench_conflicts->add_option("--sizes", cf.sizes, "Volume sides (each 1..512)")
        ->check(CLI::Range(1u, 512u));
    bench_conflicts->add_option("--step", cf.step_deg, "Angle step in degrees")
        ->check(CLI::Range(0.5, 90.0));
    bench_conflicts->add_option("--image", cf.image, "Image side in pixels")
        ->check(CLI::Range(1u, RV_MAX_IMAGE_SIDE));
    bench_conflicts->add_option("--model", cf.model, "Volume model")
        ->check(CLI::IsMember({"discrete", "continuous"}));
    bench_conflicts->add_option("--csv", cf.csv_path, "Write the CSV here (default: stdout)");

    speed_error_options se;
    CLI::App* bench_error = bench->add_subcommand(
        "speed-vs-error", "For each scene and datapath configuration (model, opacity correction, "
                          "precision): simulated frame time, wall time and error against the "
                          "reference (CSV)");
    bench_error->add_option("--side", se.side, "Volume side (1..512)")->check(CLI::Range(1u, 512u));
    bench_error->add_option("--image", se.image, "Image side")->check(CLI::Range(1u, 2048u));
    bench_error->add_option("--step", se.step, "Reference step in voxels")->check(CLI::Range(1e-3, 1.0));
    bench_error->add_option("--csv", se.csv_path, "Write the CSV here (default: stdout)");
    bench_error->add_flag("--append", se.append, "Add the lines to the CSV file (no header)");

    upload_options up;
    CLI::App* upload = app.add_subcommand(
        "upload", "Upload the default volume (Shepp-Logan phantom) and LUT through the SCU and "
                  "print the report");
    upload->add_option("--side", up.side, "Phantom side in voxels (1..512)")->check(CLI::Range(1u, 512u));
    upload->add_option("--report", up.report_path, "Also write the report JSON here");
    upload->add_option("--trace", up.trace_path, "Write the bus trace (Perfetto JSON) here");

    reference_options rf;
    CLI::App* reference = app.add_subcommand(
        "reference", "Render a scene with the high-accuracy reference (double, equal steps, "
                     "trilinear, opacity corrected for the step): the ground truth for errors");
    add_scene_options(reference, rf.scene);
    reference->add_option("-o,--output", rf.exr_path, "OpenEXR output (32-bit float RGBA)");
    reference->add_option("--png", rf.png_path, "Also write an 8-bit sRGB PNG preview");
    reference->add_option("--report", rf.report_path, "Also write the report JSON here");
    reference->add_option("--step", rf.step, "Largest step along the ray, in voxels")
        ->check(CLI::Range(1e-3, 1.0));

    compare_options cp;
    CLI::App* compare = app.add_subcommand(
        "compare", "Error between two EXR images: RMSE, PSNR, max absolute error per channel and "
                   "overall (JSON); optionally a false-colour difference image");
    compare->add_option("a", cp.a, "First image (EXR)")->required()->check(CLI::ExistingFile);
    compare->add_option("b", cp.b, "Second image (EXR)")->required()->check(CLI::ExistingFile);
    compare->add_option("--diff", cp.diff_path, "Write the difference as a false-colour PNG");
    compare->add_option("--full-scale", cp.full_scale,
                        "Difference at the top of the colour ramp (default: the largest)")
        ->check(CLI::PositiveNumber);

    CLI::App* paper = app.add_subcommand(
        "paper-table", "Render the paper's configurations (512^3, 512^2, 160/80 ns) and print the "
                       "model's frame times beside the paper's (s.4.4, s.5.3)");

    info_options io;
    CLI::App* info = app.add_subcommand(
        "info", "Print what a volume file holds: dims, type, spacing, value range, histogram");
    info->add_option("volume", io.path,
                     "Volume file (" + rv::host::volume_extension_list() +
                         ", or raw with --dims and --type)")
        ->required()
        ->check(CLI::ExistingFile);
    info->add_option("--dims", io.dims, "Raw files: NX NY NZ")->expected(3);
    info->add_option("--type", io.type, "Raw files: voxel type")
        ->check(CLI::IsMember({"uint8", "uint16", "int16"}));

    resample_options rs;
    CLI::App* resample = app.add_subcommand(
        "resample", "Halve a volume (2 x 2 x 2 means) until every side fits 512; writes NRRD");
    resample->add_option("volume", rs.path, "Volume file (as for info)")->required()->check(CLI::ExistingFile);
    resample->add_option("-o,--output", rs.output, "Output NRRD file")->required();
    resample->add_option("--dims", rs.dims, "Raw files: NX NY NZ")->expected(3);
    resample->add_option("--type", rs.type, "Raw files: voxel type")
        ->check(CLI::IsMember({"uint8", "uint16", "int16"}));

    orbit_options ob;
    CLI::App* orbit = app.add_subcommand(
        "orbit", "Render an orbit around the scene's centre: numbered PNGs, an animated GIF and a "
                 "report per frame");
    add_scene_options(orbit, ob.scene);
    orbit->add_option("--frames", ob.frames, "Frames in the orbit")->check(CLI::Range(1u, 3600u));
    orbit->add_option("-o,--output", ob.dir, "Output folder");
    orbit->add_option("--delay-ms", ob.delay_ms, "GIF delay between frames")->check(CLI::Range(10u, 10000u));

    CLI::App* default_scene = app.add_subcommand(
        "default-scene", "Print the built-in default scene as a scene file to start from");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        if (render->parsed()) return run_render(rd);
        if (bench_frame->parsed()) return run_bench(bn);
        if (bench_conflicts->parsed()) return run_conflicts(cf);
        if (bench_error->parsed()) return run_speed_vs_error(se);
        if (upload->parsed()) return run_upload(up);
        if (paper->parsed()) return run_paper_table();
        if (reference->parsed()) return run_reference(rf);
        if (compare->parsed()) return run_compare(cp);
        if (info->parsed()) return run_info(io);
        if (orbit->parsed()) return run_orbit(ob);
        if (resample->parsed()) {
            if (!rs.dims.empty() && (rs.dims.size() != 3 || rs.type.empty())) {
                throw run_error("resample: a raw file needs --dims NX NY NZ and --type");
            }
            return run_resample(rs);
        }
        if (default_scene->parsed()) {
            std::cout << rv::host::default_scene_json().dump(2) << '\n';
            return 0;
        }
    } catch (const std::exception& e) {
        std::cerr << "revolver: " << e.what() << '\n';
        return 1;
    }
    return 2;
}
