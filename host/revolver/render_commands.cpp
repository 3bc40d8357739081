// SPDX-License-Identifier: MIT
// `render` (one frame through the virtual platform: EXR, PNG, trace, report) and `orbit` (the
// eye turned about the scene's centre: numbered PNGs, an animated GIF, a report per frame).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "commands.h"
#include "image_writer.h"
#include "report.h"
#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

namespace {

// --inject: armed once the platform is open (its own opening is not struck).
void arm_fault(session& m, const std::string& spec)
{
    if (spec.empty()) return;
    uint32_t fault = 0;
    uint64_t n = 0;
    char error[160] = "the platform refused it";
    if (rv_vp_fault_parse(spec.c_str(), &fault, &n, error, sizeof error) != 0 ||
        rv_vp_inject_fault(m.vp(), fault, n) != 0) {
        throw run_error("--inject " + spec + ": " + error);
    }
}

// A driver call that failed in a run with a fault injected: the message says whether it struck.
driver_error with_fault(session& m, const std::string& spec, const driver_error& e)
{
    if (spec.empty()) return e;
    const bool struck = rv_vp_fault_fired(m.vp()) == 1;
    return driver_error(e.status, std::string(e.what()) + " [injected fault " + spec +
                                      (struck ? " struck]" : " had not struck]"));
}

} // namespace

int run_render(const render_options& opt)
{
    check_exr_path(opt.exr_path);
    output_set::check({opt.exr_path, opt.png_path, opt.report_path, opt.trace_path});
    render_figures figures;
    figures.wall_start = clock_type::now();
    const loaded_scene l = load(opt.scene);
    figures.load_wall_seconds = seconds_since(figures.wall_start);
    auto phase_start = clock_type::now();
    session m;
    figures.platform_wall_seconds = seconds_since(phase_start);
    if (opt.verify_upload) check(rv_set_upload_verify(m.dev(), 1), "upload verification");
    arm_fault(m, opt.inject);
    // The trace holds the frame; with --trace-upload also the upload and the LUT load before it.
    if (!opt.trace_path.empty() && opt.trace_upload) start_trace(m.vp(), scene_memory(l));
    rv_frame_info info{};
    std::vector<float> frame;
    try {
        phase_start = clock_type::now();
        prepare(m, l, figures.upload_ns, figures.lut_ns);
        figures.upload_wall_seconds = seconds_since(phase_start);
        if (!opt.trace_path.empty() && !opt.trace_upload) start_trace(m.vp(), scene_memory(l));
        figures.counts_before = unit_counts(m.vp());
        const auto render_start = clock_type::now();
        frame = render_frame(m, l, info);
        figures.render_wall_seconds = seconds_since(render_start);
    } catch (const driver_error& e) {
        throw with_fault(m, opt.inject, e);
    }
    figures.counts_after = unit_counts(m.vp());
    rv_vp_stats_get(m.vp(), &figures.simulator);

    if (!opt.trace_path.empty()) check_trace(m.vp(), opt.trace_path);
    phase_start = clock_type::now();
    output_set out;
    const uint32_t w = l.s.view.width, h = l.s.view.height;
    rv::host::write_exr(out.temp_for(opt.exr_path), frame, w, h,
                        {{"revolver:scene", l.s.name},
                         {"revolver:mode", l.s.mode.raytrace ? "raytrace" : "volume"},
                         {"revolver:model", l.s.model_name},
                         {"revolver:simulated_ns", std::to_string(info.simulated_ns)}});
    if (!opt.png_path.empty()) rv::host::write_png(out.temp_for(opt.png_path), frame, w, h);
    if (!opt.trace_path.empty() &&
        rv_vp_trace_write(m.vp(), out.temp_for(opt.trace_path).c_str()) != 0) {
        throw run_error("cannot write the trace " + opt.trace_path);
    }
    figures.output_wall_seconds = seconds_since(phase_start);
    nlohmann::json report = render_report(l, info, figures);
    if (opt.verify_upload) report["upload_verified"] = true; // else the keys of every report
    if (!opt.inject.empty()) {
        // A fault that struck and still let the run end well: the upload's, unverified.
        report["fault"] = {{"injected", opt.inject}, {"struck", rv_vp_fault_fired(m.vp()) == 1}};
    }
    write_report(out, report, opt.report_path);
    return 0;
}

// The eye turned about the camera's up axis through the centre, `frames` steps of 360 / frames
// degrees: numbered PNGs, an animated GIF and a report per frame.
int run_orbit(const orbit_options& opt)
{
    // The frames' folder, checked before anything is computed.
    std::error_code ec;
    if (std::filesystem::exists(opt.dir, ec) && !std::filesystem::is_directory(opt.dir, ec))
        throw run_error("cannot write the orbit into " + opt.dir + ": it is a file, not a folder");
    const loaded_scene l = load(opt.scene);
    session m;
    double upload_ns = 0, lut_ns = 0;
    prepare(m, l, upload_ns, lut_ns);
    std::filesystem::create_directories(opt.dir);
    const rv_view& v0 = l.s.view;
    // Not glm::normalize (x times the inverse square root): x / |x|, as the frames always had.
    const glm::dvec3 up(glm::make_vec3(v0.up));
    const glm::dvec3 axis = up / glm::length(up);
    const glm::dvec3 center(glm::make_vec3(v0.center));
    const glm::dvec3 e(glm::make_vec3(v0.eye) - glm::make_vec3(v0.center)); // in float, as the view
    std::vector<std::vector<float>> frames;
    nlohmann::json report = {{"scene", l.s.name}, {"frames", nlohmann::json::array()}};
    progress bar("orbit");
    for (unsigned k = 0; k < opt.frames; ++k) {
        // Rodrigues: e cos a + (axis x e) sin a + axis (axis . e)(1 - cos a), written out in this
        // order so that the frames stay bit-identical by construction (glm::rotate and
        // glm::angleAxis round differently in double precision).
        const double a = 2 * M_PI * k / opt.frames, c = std::cos(a), s = std::sin(a);
        const glm::dvec3 eye =
            center + e * c + glm::cross(axis, e) * s + axis * glm::dot(axis, e) * (1 - c);
        rv_view view = v0;
        for (int i = 0; i < 3; ++i) view.eye[i] = static_cast<float>(eye[i]);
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
        report["frames"].push_back({{"file", name},
                                    {"angle_deg", 360.0 * k / opt.frames},
                                    {"simulated_ns", info.simulated_ns},
                                    {"samples", info.samples},
                                    {"wall_seconds", seconds_since(t)}});
        bar.show(static_cast<double>(k + 1) / opt.frames,
                 "frame " + std::to_string(k + 1) + "/" + std::to_string(opt.frames));
        check_interrupt();
    }
    output_set out;
    rv::host::write_gif(out.temp_for((std::filesystem::path(opt.dir) / "orbit.gif").string()),
                        frames, v0.width, v0.height, opt.delay_ms);
    write_report(out, report, (std::filesystem::path(opt.dir) / "orbit.json").string());
    return 0;
}

} // namespace rv::cli
