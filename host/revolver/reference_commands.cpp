// SPDX-License-Identifier: MIT
// `reference` (a scene through the high-accuracy reference renderer, no virtual platform: the
// ground truth for errors) and `compare` (the error between two EXR images).
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "commands.h"
#include "image_compare.h"
#include "image_writer.h"
#include "plain/plain_renderer.h"
#include "reference/reference_renderer.h"
#include "report.h"
#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

int run_reference(const reference_options& opt)
{
    const auto wall_start = clock_type::now();
    check_exr_path(opt.exr_path);
    output_set::check({opt.exr_path, opt.png_path, opt.report_path});
    const loaded_scene l = load(opt.scene);
    const rv::reference::frame f = render_reference(l, opt.step);
    output_set out;
    rv::host::write_exr(out.temp_for(opt.exr_path), f.rgba, f.width, f.height,
                        {{"revolver:scene", l.s.name},
                         {"revolver:mode", "reference"},
                         {"revolver:model", l.s.model_name},
                         {"revolver:reference_step", std::to_string(opt.step)}});
    if (!opt.png_path.empty())
        rv::host::write_png(out.temp_for(opt.png_path), f.rgba, f.width, f.height);
    const nlohmann::json report = {
        {"scene", l.s.name},       {"mode", "reference"},
        {"model", l.s.model_name}, {"projection", l.s.projection},
        {"step_voxels", opt.step}, {"rays", f.rays},
        {"samples", f.samples},    {"wall_seconds", seconds_since(wall_start)},
    };
    write_report(out, report, opt.report_path);
    return 0;
}

int run_compare(const compare_options& opt)
{
    output_set::check({opt.diff_path});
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

} // namespace rv::cli
