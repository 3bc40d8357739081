// SPDX-License-Identifier: MIT
// `export`: a scene's volume (NRRD, the values the machine receives, in the file's type) and a
// setup JSON with everything the driver is given for it (view, mode, spacing, the sampled LUT), so
// that another renderer can draw the same frame from the same data (scripts/bench_vtk.py) without
// re-implementing the scene format, the volume loaders or the phantoms.
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "commands.h"
#include "mode_names.h"
#include "volume_io.h"

namespace rv::cli {

namespace {

nlohmann::json vec3(const float v[3])
{
    return nlohmann::json::array({v[0], v[1], v[2]});
}

// The driver's inputs: the float32 view as written to the registers, the mode, and the LUT as
// loaded (one entry per table index; index = file value + value_offset).
nlohmann::json setup_json(const loaded_scene& l)
{
    const rv_view& v = l.s.view;
    nlohmann::json lut = nlohmann::json::array();
    for (const rv_lut_entry& e : l.lut) lut.push_back({e.r, e.g, e.b, e.opacity});
    return {
        {"scene", l.s.name},
        {"volume",
         {{"dims", l.v.dims},
          {"type", rv::host::voxel_type_name(l.v.file_type)},
          {"spacing", vec3(l.s.spacing)},
          {"value_offset", l.v.value_offset}}},
        {"model", rv::host::name_of(rv::host::k_model_names, l.s.mode.model)},
        {"lut_index", rv::host::name_of(rv::host::k_lut_index_names, l.s.mode.lut_index)},
        {"opacity_correction", l.s.mode.opacity_correction != 0},
        {"classification", rv::host::classification_name(l.s)},
        {"depth_gradient_shading", l.s.mode.depth_gradient_shading != 0},
        {"raytrace", l.s.mode.raytrace != 0},
        {"cut_planes", l.s.cut_planes.size()},
        {"cross_section", l.s.section.enabled != 0},
        {"camera",
         {{"projection", rv::host::name_of(rv::host::k_projection_names, v.projection)},
          {"eye", vec3(v.eye)},
          {"center", vec3(v.center)},
          {"up", vec3(v.up)},
          {"fov_deg", v.fov_deg},
          {"view_height", v.view_height},
          {"width", v.width},
          {"height", v.height}}},
        {"background", vec3(v.background)},
        {"lut", lut},
    };
}

} // namespace

int run_export(const export_options& opt)
{
    if (opt.volume_path.empty() && opt.setup_path.empty())
        throw run_error("export: give --volume or --setup (or both)");
    output_set::check({opt.volume_path, opt.setup_path});
    loaded_scene l = load(opt.scene);
    output_set out;
    if (!opt.volume_path.empty()) {
        // The scene's spacing (its own or the file's), which is what the machine renders with.
        for (int i = 0; i < 3; ++i) l.v.spacing[i] = l.s.spacing[i];
        rv::host::write_nrrd(out.temp_for(opt.volume_path), l.v);
    }
    if (!opt.setup_path.empty()) {
        std::ofstream f(out.temp_for(opt.setup_path));
        f << setup_json(l).dump(1) << '\n';
        if (!f) throw run_error("cannot write " + opt.setup_path);
    }
    out.commit();
    std::cout << nlohmann::json{{"scene", l.s.name},
                                {"dims", l.v.dims},
                                {"type", rv::host::voxel_type_name(l.v.file_type)},
                                {"volume", opt.volume_path},
                                {"setup", opt.setup_path}}
                     .dump(2)
              << '\n';
    return 0;
}

} // namespace rv::cli
