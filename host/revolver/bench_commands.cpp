// SPDX-License-Identifier: MIT
// The benches: `bench frame` (the virtual platform against the plain renderer on one frame),
// `bench conflicts` (frame time against view angle per memory organisation and sampling, s.6.1)
// and `bench speed-vs-error` (each datapath configuration's frame time and error against the
// reference, docs/results.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "commands.h"
#include "image_compare.h"
#include "mode_names.h"
#include "plain/plain_renderer.h"
#include "reference/reference_renderer.h"
#include "report.h"
#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

using rv::host::k_memory_names;
using rv::host::k_model_names;
using rv::host::k_precision_names;
using rv::host::k_sampling_names;
using rv::host::name_of;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of the whole process (every thread), in seconds: on a shared machine it shows what a
// frame cost even when other jobs took the cores from it.
double process_cpu_seconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

} // namespace

// The same frame through the virtual platform and through the plain renderer, several times.
int run_bench(const bench_options& opt)
{
    const loaded_scene l = load(opt.scene);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    std::vector<double> vp_times, plain_times, vp_cpu, plain_cpu;
    rv_frame_info info{};
    std::vector<float> vp_frame;
    const rv::plain::volume_view view{
        {l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes, l.v.voxels.data()};
    const auto table = rv::plain::hardware_table(l.table.data(), l.table.size());
    auto settings = rv::plain::settings_from(l.s.view, l.s.mode, l.s.spacing);
    settings.cut_planes = rv::plain::planes_from(l.s.cut_planes.data(), l.s.cut_planes.size());
    rv::plain::set_section(settings, l.s.section);
    rv::plain::set_raytrace(settings, l.s.raytrace);
    // The plain renderer with the same simulator options, kept across its runs as the
    // platform keeps its own (what it learns of the volume is built once, in the first run).
    const simulator_options& o = current_simulator_options();
    rv::simulation plain_sim(rv::simulation_config{o.threads, o.exhaustive, o.early_termination});
    settings.sim = &plain_sim;
    rv::plain::frame plain;
    for (unsigned i = 0; i < opt.runs; ++i) {
        // Interleaved, so that a change in the machine's load affects both alike.
        auto t = clock_type::now();
        double cpu = process_cpu_seconds();
        vp_frame = render_frame(m, l, info);
        vp_times.push_back(seconds_since(t));
        vp_cpu.push_back(process_cpu_seconds() - cpu);
        t = clock_type::now();
        cpu = process_cpu_seconds();
        plain = rv::plain::render(view, table, settings);
        plain_times.push_back(seconds_since(t));
        plain_cpu.push_back(process_cpu_seconds() - cpu);
    }
    const bool same = vp_frame == plain.rgba;
    const double vp_s = median(vp_times), plain_s = median(plain_times);
    rv_vp_stats stats{};
    rv_vp_stats_get(m.vp(), &stats);
    const nlohmann::json result = {
        {"scene", l.s.name},
        {"model", l.s.model_name},
        {"projection", l.s.projection},
        {"image", {l.s.view.width, l.s.view.height}},
        {"volume", l.v.dims},
        {"runs", opt.runs},
        {"threads", stats.threads},
        {"exhaustive", o.exhaustive},
        {"early_termination", o.early_termination},
        {"rays", info.rays},
        {"samples", info.samples},
        {"computed_samples", stats.computed_samples},
        {"plain_computed_samples", plain.computed_samples},
        {"simulated_ns", info.simulated_ns},
        {"vp_seconds", vp_s},
        {"plain_seconds", plain_s},
        {"vp_over_plain", plain_s > 0 ? vp_s / plain_s : 0.0},
        {"vp_cpu_seconds", median(vp_cpu)},
        {"plain_cpu_seconds", median(plain_cpu)},
        {"vp_runs_seconds", vp_times},
        {"plain_runs_seconds", plain_times},
        {"vp_samples_per_second", vp_s > 0 ? info.samples / vp_s : 0.0},
        {"plain_samples_per_second", plain_s > 0 ? plain.samples / plain_s : 0.0},
        {"same_image", same},
    };
    std::cout << (opt.json ? result.dump() : result.dump(2)) << '\n';
    if (!same) {
        std::cerr << "revolver: bench: the virtual platform and the plain renderer disagree\n";
        return 1;
    }
    return 0;
}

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
    csv.header(
        "size,sweep,angle_deg,memory,sampling,model,rays,samples,conflicts,conflicts_per_ray,"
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
        l.lut = l.table = rv::host::build_lut(l.s, l.v);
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
                                  angle, name_of(k_memory_names, a.memory),
                                  name_of(k_sampling_names, a.sampling), l.s.model_name.c_str(),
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

namespace {

// One row of the speed-against-error table for each datapath configuration.
struct speed_error_config {
    rv_lut_index classification; // RV_INDEX_VALUE (per sample) or RV_INDEX_PREINTEGRATED
    rv_model model;
    int correction;
    rv_precision precision;
};

// A phantom scene of the table: the volume's side, the image's, an oblique camera. The thin
// band (issue 19): the radial ball's smooth ramp seen through a transfer function opaque over 2
// of its 256 values, a thin spherical shell met at every angle.
loaded_scene phantom_scene(const std::string& name, const speed_error_options& opt)
{
    loaded_scene l;
    l.s = scene_of(scene_options{});
    l.s.name = name;
    l.s.phantom = name == "thin-band" ? "radial-ball" : name;
    l.s.dims = {opt.side, opt.side, opt.side};
    l.s.view.width = l.s.view.height = opt.image;
    const float c = opt.side / 2.0f;
    const float eye[3] = {c + 1.2f * opt.side, c - 1.4f * opt.side, c + 0.6f * opt.side};
    for (int i = 0; i < 3; ++i) {
        l.s.view.eye[i] = eye[i];
        l.s.view.center[i] = c;
    }
    if (name == "radial-ball") {
        // Translucent shells: opacity rises with the value.
        l.s.lut_points = {
            {0, 0, 0, 0, 0, 1}, {128, 0.9, 0.7, 0.4, 0.01, 1}, {255, 1, 0.95, 0.8, 0.15, 1}};
    } else if (name == "thin-band") {
        l.s.lut_points = {{0, 0, 0, 0, 0, 1},         {199, 0, 0, 0, 0, 1},
                          {200, 1, 0.8, 0.5, 0.9, 1}, {201, 1, 0.8, 0.5, 0.9, 1},
                          {202, 0, 0, 0, 0, 1},       {255, 0, 0, 0, 0, 1}};
    }
    l.v = rv::host::load_volume(l.s);
    l.lut = l.table = rv::host::build_lut(l.s, l.v);
    return l;
}

// The scene's rows: the reference once (the continuous field, trilinear, small steps), then
// each configuration through the platform. A configuration the scene cannot have (a 16-bit
// volume's pre-integrated table) is left out, said on stderr.
void measure_scene(loaded_scene& l, const std::string& name, uint32_t side,
                   const std::vector<speed_error_config>& configs, const speed_error_options& opt,
                   csv_output& csv)
{
    rv_mode truth_mode = l.s.mode;
    truth_mode.model = RV_CONTINUOUS;
    truth_mode.lut_index = RV_INDEX_VALUE;
    const rv::reference::volume_view view{
        {l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes, l.v.voxels.data()};
    rv::reference::settings truth_settings =
        rv::reference::settings_from(l.s.view, truth_mode, opt.step, l.s.spacing);
    // A scene file's cut planes cut the reference as they cut the platform's image.
    truth_settings.cut_planes =
        rv::plain::planes_from(l.s.cut_planes.data(), l.s.cut_planes.size());
    auto t = clock_type::now();
    const rv::reference::frame truth = rv::reference::render(view, l.lut, truth_settings);
    const double ref_wall = seconds_since(t);
    const rv::host::image truth_image{truth.width, truth.height, truth.rgba};
    session m;
    double upload_ns = 0, lut_ns = 0;
    l.table = l.lut; // the per-sample table first, whatever the scene's own classification
    prepare(m, l, upload_ns, lut_ns);
    rv_lut_index loaded = RV_INDEX_VALUE;
    bool told = false;
    for (const speed_error_config& cfg : configs) {
        if (cfg.classification == RV_INDEX_PREINTEGRATED && l.v.voxel_bytes != 1) {
            if (!told) {
                std::fprintf(stderr,
                             "speed-vs-error: %s: a 16-bit volume has no pre-integrated "
                             "table (give it a volume.window): its rows are left out\n",
                             name.c_str());
            }
            told = true;
            continue;
        }
        if (cfg.classification != loaded) { // the pair table of the same function
            rv::host::scene pre = l.s;
            pre.mode.lut_index = cfg.classification;
            const std::vector<rv_lut_entry> table = rv::host::device_lut(pre, l.lut);
            check(rv_load_lut(m.dev(), table.data(), table.size()), "LUT load");
            loaded = cfg.classification;
        }
        rv_mode mode = l.s.mode;
        mode.lut_index = cfg.classification;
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
        char line[512];
        std::snprintf(line, sizeof line, "%s,%u,%u,%s,%d,%s,%s,%.4f,%.4f,%.6g,%.3f,%.6g,%.3f\n",
                      name.c_str(), side, l.s.view.width, name_of(k_model_names, cfg.model),
                      cfg.correction, name_of(k_precision_names, cfg.precision),
                      cfg.classification == RV_INDEX_PREINTEGRATED ? "pre-integrated"
                                                                   : "per-sample",
                      info.simulated_ns / 1e6, wall, e["rmse"].get<double>(),
                      e["psnr_db"].is_null() ? 999.0 : e["psnr_db"].get<double>(),
                      e["max_abs"].get<double>(), ref_wall);
        csv.line(line);
    }
}

// A scene file's name in the table: its file name without the directory and ".json" (no
// comma: it is a CSV cell).
std::string table_name(const std::string& path)
{
    std::string name = std::filesystem::path(path).stem().string();
    std::replace(name.begin(), name.end(), ',', '_');
    return name;
}

} // namespace

// Speed against error (docs/results.md): for each scene and datapath configuration, the
// simulated frame time, the simulator's wall time and the error against the reference.
int run_speed_vs_error(const speed_error_options& opt)
{
    // The classification outermost: the LUT is loaded once for each.
    std::vector<speed_error_config> configs;
    for (rv_lut_index classification : {RV_INDEX_VALUE, RV_INDEX_PREINTEGRATED})
        for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS})
            for (int correction : {0, 1})
                for (rv_precision p : {RV_PRECISION_FLOAT, RV_PRECISION_FIXED16,
                                       RV_PRECISION_FIXED12, RV_PRECISION_FIXED8})
                    configs.push_back(speed_error_config{classification, model, correction, p});
    // Every scene file is read before anything is measured: a bad one fails the run at once.
    std::vector<loaded_scene> files;
    for (const std::string& path : opt.scenes) {
        scene_options o;
        o.path = path;
        files.push_back(load(o));
        loaded_scene& l = files.back();
        if (l.s.mode.raytrace || l.s.section.enabled)
            throw run_error("speed-vs-error: " + path +
                            ": ray tracing and cross-sections have "
                            "no reference; give a volume-rendered scene");
        // The datapath's error alone: the reference has no shading of either kind.
        l.s.mode.depth_gradient_shading = 0;
        l.s.mode.gradient_shading = 0;
    }
    output_set out;
    csv_output csv(out, opt.csv_path, opt.append);
    if (!opt.append) {
        csv.header("scene,side,image,model,opacity_correction,precision,classification,"
                   "simulated_ms,wall_seconds,rmse,psnr_db,max_abs,reference_wall_seconds");
    }
    if (!opt.only_scenes) {
        for (const char* name : {"shepp-logan", "radial-ball", "thin-band"}) {
            loaded_scene l = phantom_scene(name, opt);
            measure_scene(l, name, opt.side, configs, opt, csv);
        }
    }
    for (size_t i = 0; i < files.size(); ++i) {
        loaded_scene& l = files[i];
        const uint32_t side = std::max({l.v.dims[0], l.v.dims[1], l.v.dims[2]});
        measure_scene(l, table_name(opt.scenes[i]), side, configs, opt, csv);
    }
    csv.finish();
    out.commit();
    return 0;
}

} // namespace rv::cli
