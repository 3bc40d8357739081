// SPDX-License-Identifier: MIT
// The subcommands about the input data: `info` and `resample` (volume files), `default-scene`
// (the built-in scene as a file to start from) and `upload` (the default volume and LUT into the
// machine through the SCU, nothing rendered).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "commands.h"
#include "report.h"
#include "scene.h"
#include "scene_frames.h"
#include "session.h"
#include "volume_io.h"

namespace rv::cli {

using rv::host::volume;

// What a volume file holds: dims, type, spacing, value range and a histogram.
namespace {

// --dims and --type describe a raw file: on a file with a header of its own they would read
// its header as voxels.
void refuse_raw_options_on(const std::string& command, const std::string& path,
                           const std::vector<uint32_t>& dims, const std::string& type,
                           const std::string& series)
{
    const bool folder = rv::host::is_volume_folder(path);
    if (!series.empty() && !folder)
        throw run_error(command + ": --series chooses a DICOM series in a folder; " + path +
                        " is a file");
    if (dims.empty() && type.empty()) return;
    if (folder)
        throw run_error(command + ": " + path +
                        " is a folder (a DICOM series); --dims and --type are for raw files");
    if (const rv::host::volume_loader* loader = rv::host::loader_for(path))
        throw run_error(command + ": " + path + " is a " + loader->format +
                        " file with a header of its own; --dims and --type are for raw files");
}

} // namespace

int run_info(const info_options& opt)
{
    refuse_raw_options_on("info", opt.path, opt.dims, opt.type, opt.series);
    volume v;
    if (!opt.dims.empty() || !opt.type.empty()) {
        if (opt.dims.size() != 3 || opt.type.empty()) {
            throw run_error("info: a raw file needs --dims NX NY NZ and --type");
        }
        v = rv::host::load_raw(opt.path, {opt.dims[0], opt.dims[1], opt.dims[2]},
                               rv::host::parse_voxel_type(opt.type));
    } else {
        rv::host::volume_load_options options;
        options.series = opt.series;
        v = rv::host::load_volume_file(opt.path, options);
    }
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    auto stored = [&](size_t i) { return static_cast<double>(rv::host::stored_value(v, i)); };
    auto value = [&](double s) { return rv::host::data_value(v, s); };
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < count; ++i) {
        lo = std::min(lo, stored(i));
        hi = std::max(hi, stored(i));
    }
    constexpr int bins = 16;
    std::vector<uint64_t> histogram(bins, 0);
    for (size_t i = 0; i < count; ++i) {
        const int b =
            hi > lo ? std::min(bins - 1, static_cast<int>((stored(i) - lo) / (hi - lo) * bins)) : 0;
        ++histogram[b];
    }
    const double vlo = std::min(value(lo), value(hi)), vhi = std::max(value(lo), value(hi));
    nlohmann::json info = {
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
        {"note", "the orientation is reported, not applied; a voxel's world position is its "
                 "index times the spacing"},
    };
    if (!v.series.empty()) info["series"] = v.series;
    if (v.has_directions) {
        info["space_directions"] = v.directions;
        if (!v.directions_note.empty()) info["directions_note"] = v.directions_note;
    }
    std::cout << info.dump(2) << '\n';
    return 0;
}

// Halves a volume (repeatedly, until every side fits the machine's 512 nodes) into a NRRD file.
int run_resample(const resample_options& opt)
{
    if (!opt.dims.empty() && (opt.dims.size() != 3 || opt.type.empty())) {
        throw run_error("resample: a raw file needs --dims NX NY NZ and --type");
    }
    refuse_raw_options_on("resample", opt.path, opt.dims, opt.type, opt.series);
    output_set::check({opt.output});
    rv::host::volume_load_options large;
    large.max_side = 8192;
    large.series = opt.series;
    volume v = opt.dims.empty()
                   ? rv::host::load_volume_file(opt.path, large)
                   : rv::host::load_raw(opt.path, {opt.dims.at(0), opt.dims.at(1), opt.dims.at(2)},
                                        rv::host::parse_voxel_type(opt.type), large);
    const auto before = v.dims;
    // Halved until every side fits: a volume that fits already is written as it is (NRRD).
    unsigned halvings = 0;
    for (; std::max({v.dims[0], v.dims[1], v.dims[2]}) > rv::host::k_max_side; ++halvings)
        v = rv::host::halve(v);
    output_set out;
    rv::host::write_nrrd(out.temp_for(opt.output), v, true); // the data's units kept
    out.commit();
    std::cout << nlohmann::json{{"input", opt.path},    {"input_dims", before},
                                {"output", opt.output}, {"output_dims", v.dims},
                                {"halvings", halvings}, {"spacing", v.spacing}}
                     .dump(2)
              << '\n';
    return 0;
}

int run_default_scene()
{
    std::cout << rv::host::default_scene_json().dump(2) << '\n';
    return 0;
}

// The default phantom and LUT into the machine, nothing rendered.
int run_upload(const upload_options& opt)
{
    output_set::check({opt.report_path, opt.trace_path});
    const auto wall_start = clock_type::now();
    session m;
    loaded_scene l;
    l.s = scene_of(scene_options{});
    l.s.dims = {opt.side, opt.side, opt.side};
    l.v = rv::host::load_volume(l.s);
    l.lut = l.table = rv::host::build_lut(l.s, l.v);
    const rv_volume_desc desc{opt.side, opt.side, opt.side, RV_VOXEL_U8};
    if (!opt.trace_path.empty()) start_trace(m.vp(), scene_memory(l));
    double t0 = m.now_ns();
    check(rv_upload_volume(m.dev(), &desc, l.v.voxels.data(), l.v.voxels.size()), "upload");
    const double upload_ns = m.now_ns() - t0;
    t0 = m.now_ns();
    check(rv_load_lut(m.dev(), l.lut.data(), l.lut.size()), "LUT load");
    const double lut_ns = m.now_ns() - t0;
    if (!opt.trace_path.empty()) check_trace(m.vp(), opt.trace_path);
    output_set out;
    if (!opt.trace_path.empty() &&
        rv_vp_trace_write(m.vp(), out.temp_for(opt.trace_path).c_str()) != 0) {
        throw run_error("cannot write the trace " + opt.trace_path);
    }
    const nlohmann::json report = {
        {"volume",
         {{"phantom", "shepp-logan"}, {"dims", {opt.side, opt.side, opt.side}}, {"type", "uint8"}}},
        {"upload_bytes", l.v.voxels.size()},
        {"upload_ns", upload_ns},
        {"lut_load_ns", lut_ns},
        {"wall_seconds", seconds_since(wall_start)},
        {"transactions", count_difference({}, unit_counts(m.vp()))},
    };
    write_report(out, report, opt.report_path);
    return 0;
}

} // namespace rv::cli
