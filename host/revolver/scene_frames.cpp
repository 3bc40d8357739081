// SPDX-License-Identifier: MIT
// A scene chosen, loaded, put into the machine and rendered (scene_frames.h).
#include "scene_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "memory_budget.h"
#include "plain/plain_renderer.h"
#include "revolver/revolver_regs.h"

namespace rv::cli {

rv::host::scene scene_of(const scene_options& o)
{
    rv::host::scene s =
        o.path.empty() ? rv::host::parse_scene(rv::host::default_scene_json(), ".", "default scene")
                       : rv::host::load_scene(o.path);
    apply_overrides(s, o);
    return s;
}

void apply_overrides(rv::host::scene& s, const scene_options& o)
{
    if (!o.model.empty()) {
        rv::host::set_model(s, o.model);
        rv::host::check_overridden_mode(s, "--model " + o.model);
    }
    // The placement first: a projection made parallel under a view or a fit is framed by it.
    if (!o.view.empty()) {
        s.placement.view = o.view;
        s.placement.orbit = false;
    }
    if (o.fit) s.placement.fit = true;
    if (!o.projection.empty()) rv::host::set_projection(s, o.projection);
    if (o.size != 0) s.view.width = s.view.height = o.size;
    if (!o.normals.empty()) rv::host::set_raytrace_normals(s, o.normals);
    if (o.supersample != 0) rv::host::set_raytrace_supersample(s, o.supersample);
    if (o.size != 0 || o.supersample != 0) rv::host::check_raytrace_rows(s, " with the overrides");
}

void check_scene_memory(const rv::host::scene& s, const std::array<uint32_t, 3>& dims,
                        unsigned voxel_bytes)
{
    const uint64_t voxels = static_cast<uint64_t>(dims[0]) * dims[1] * dims[2];
    const std::string image =
        std::to_string(s.view.width) + " x " + std::to_string(s.view.height) + " pixels";
    rv::host::check_memory("the image of " + image,
                           rv::host::image_memory(s.view.width, s.view.height));
    rv::host::check_memory("a volume of " + std::to_string(dims[0]) + " x " +
                               std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
                               " voxels with an image of " + image,
                           rv::host::volume_memory(voxels, voxel_bytes, 0) +
                               rv::host::image_memory(s.view.width, s.view.height));
}

uint64_t scene_memory(const loaded_scene& l)
{
    const uint64_t voxels = static_cast<uint64_t>(l.v.dims[0]) * l.v.dims[1] * l.v.dims[2];
    return rv::host::volume_memory(voxels, l.v.voxel_bytes, 0) +
           rv::host::image_memory(l.s.view.width, l.s.view.height);
}

loaded_scene load(const scene_options& o)
{
    rv::host::scene s = scene_of(o);
    // The image first: its size is known before the volume is read.
    check_scene_memory(s, {0, 0, 0}, 1);
    rv::host::volume v = rv::host::load_volume(s);
    return load_with_volume(std::move(s), std::move(v));
}

loaded_scene load_with_volume(rv::host::scene s, rv::host::volume v)
{
    loaded_scene l;
    l.s = std::move(s);
    l.v = std::move(v);
    l.lut = rv::host::build_lut(l.s, l.v);
    l.table = rv::host::device_lut(l.s, l.lut);
    if (!l.s.spacing_given) {
        // The file's spacing as the driver takes it (float32, finite, > 0), checked here where
        // it enters, with the file's name, not after the upload (rv_set_spacing's refusal).
        for (int i = 0; i < 3; ++i) {
            const float f = static_cast<float>(l.v.spacing[i]);
            if (!std::isfinite(f) || !(f > 0.0f)) {
                throw rv::host::volume_error(
                    (l.s.volume_path.empty() ? std::string("volume") : l.s.volume_path) +
                    ": spacing " + nlohmann::json(l.v.spacing[i]).dump() + " along " + "xyz"[i] +
                    " is not a float32 > 0 (set \"volume\": {\"spacing\": [...]} in the scene)");
            }
            l.s.spacing[i] = f;
        }
    }
    check_scene_memory(l.s, l.v.dims, l.v.voxel_bytes);
    rv::host::place_camera(l.s, l.v.dims); // the volume's size and spacing known now
    return l;
}

void prepare(session& m, const loaded_scene& l, double& upload_ns, double& lut_ns)
{
    const rv_volume_desc desc{l.v.dims[0], l.v.dims[1], l.v.dims[2],
                              l.v.voxel_bytes == 2 ? RV_VOXEL_U16 : RV_VOXEL_U8};
    double t0 = m.now_ns();
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    upload_ns = m.now_ns() - t0;
    t0 = m.now_ns();
    check(rv_load_lut(m.dev(), l.table.data(), l.table.size()), "LUT load");
    lut_ns = m.now_ns() - t0;
    set_scene_settings(m, l.s);
}

void set_scene_settings(session& m, const rv::host::scene& s)
{
    check(rv_set_view(m.dev(), &s.view), "view");
    check(rv_set_mode(m.dev(), &s.mode), "mode");
    check(rv_set_timing(m.dev(), &s.timing), "timing");
    check(rv_set_spacing(m.dev(), s.spacing), "spacing");
    check(
        rv_set_cut_planes(m.dev(), s.cut_planes.data(), static_cast<uint32_t>(s.cut_planes.size())),
        "cut planes");
    check(rv_set_section(m.dev(), &s.section), "cross-section");
    if (s.mode.raytrace) check(rv_set_raytrace(m.dev(), &s.raytrace), "ray tracing");
}

namespace {

// The frame time the progress display expects: (rays + the 12-cycle drain) x the machine cycle
// (docs/design.md, "Timing"), at most with ray tracing; for display only, the report's figures
// are the device's.
double expected_frame_ns(const loaded_scene& l)
{
    const rv_timing& t = l.s.timing;
    const double cycle_ns =
        rv_machine_cycle_ps(l.s.mode.model == RV_CONTINUOUS, t.dram_access_ps, t.dram_page_ps,
                            static_cast<uint32_t>(t.layout), l.s.mode.raytrace != 0) /
        1e3;
    // Ray tracing: the worst case, 2^(b+1) - 1 rays a pixel (the display shows the share of it),
    // k x k times that supersampled, each ray up to 3 cycles more with gradient normals (its
    // busiest node's 15 reads at 5 a cycle, docs/design.md "Ray-tracing what-ifs").
    double rays_per_pixel = 1;
    if (l.s.mode.raytrace) {
        const double k = l.s.raytrace.supersample > 1 ? l.s.raytrace.supersample : 1;
        rays_per_pixel = ((2u << l.s.raytrace.max_bounces) - 1) * k * k *
                         (l.s.raytrace.normals == RV_NORMALS_GRADIENT ? 4 : 1);
    }
    return (static_cast<double>(l.s.view.width) * l.s.view.height * rays_per_pixel +
            RV_PIPELINE_LATENCY_CYCLES) *
           cycle_ns;
}

} // namespace

std::vector<float> render_frame(session& m, const loaded_scene& l, rv_frame_info& info,
                                const frame_wait& wait)
{
    check(rv_render_start(m.dev()), "render");
    // Wait in slices of device time, for the progress display and Ctrl-C.
    const double expected = expected_frame_ns(l);
    uint32_t slice_us = static_cast<uint32_t>(std::clamp(expected / 1e3 / 40, 100.0, 1e6));
    // A device that never answers is given up on (issue 18, item 3): far beyond what the frame
    // should take, as the bank-conflict what-ifs' stalls can make it take many times longer.
    const double limit_ns = expected * k_frame_timeout_factor + 10e9;
    const double start = m.now_ns();
    progress bar("render");
    for (;;) {
        const rv_status st = rv_wait(m.dev(), slice_us);
        if (st == RV_OK) break;
        if (st != RV_ERR_TIMEOUT) check(st, "render");
        if (wait.between) wait.between();
        const double done = m.now_ns() - start;
        if (done > limit_ns) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "render: the device did not finish the frame in %.0f ms of device time "
                          "(%.0f times what it should take): ",
                          done / 1e6, done / expected);
            throw driver_error(RV_ERR_TIMEOUT, text + std::string(rv_status_str(RV_ERR_TIMEOUT)));
        }
        // Past the expected time, longer slices (half the time waited so far, at most 1 s): the
        // limit is reached in a few dozen waits.
        if (done > expected) {
            slice_us = static_cast<uint32_t>(std::clamp(done / 1e3 / 2, double(slice_us), 1e6));
        }
        if (!wait.progress) continue;
        char detail[64];
        std::snprintf(detail, sizeof detail, "device %.1f / %.1f ms", done / 1e6, expected / 1e6);
        bar.show(done / expected, detail);
    }
    std::vector<float> frame(4 * static_cast<size_t>(l.s.view.width) * l.s.view.height);
    check(rv_read_frame(m.dev(), frame.data(), frame.size()), "frame read");
    check(rv_frame_info_get(m.dev(), &info), "frame info");
    return frame;
}

rv::reference::frame render_reference(const loaded_scene& l, double step)
{
    if (l.s.section.enabled)
        throw run_error("reference: the cross-section has no reference; remove it");
    if (l.s.mode.raytrace) {
        throw run_error(
            "reference: ray tracing has no reference renderer (its surfaces and normals are "
            "the machine's own definition); use \"mode\": \"volume\"");
    }
    rv::reference::settings settings;
    try {
        settings = rv::reference::settings_from(l.s.view, l.s.mode, step, l.s.spacing);
        settings.cut_planes = rv::plain::planes_from(l.s.cut_planes.data(), l.s.cut_planes.size());
    } catch (const std::invalid_argument& e) {
        throw run_error(std::string("reference: ") + e.what());
    }
    const rv::reference::volume_view view{
        {l.v.dims[0], l.v.dims[1], l.v.dims[2]}, l.v.voxel_bytes, l.v.voxels.data()};
    return rv::reference::render(view, l.lut, settings);
}

} // namespace rv::cli
