// SPDX-License-Identifier: MIT
// The interactive viewer's platform (viewer_platform.h).
#include "viewer_platform.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "commands.h"
#include "image_compare.h"
#include "lut_presets.h"
#include "report.h"

namespace rv::cli {

using nlohmann::json;

namespace {

// The table index of a value in the data's units (the inverse of the LUT's sampling).
double table_index_of(const rv::host::volume& v, double value, size_t entries)
{
    const double stored = (value - v.intercept) / v.slope + v.value_offset;
    return std::clamp(stored, 0.0, static_cast<double>(entries - 1));
}

// The data's range in its own units.
void data_range(const rv::host::volume& v, double& lo, double& hi)
{
    rv::host::value_range(v, lo, hi);
    if (!(hi > lo)) hi = lo + 1;
}

// The transfer function as points for the editor: the scene's own, or the table sampled at 17
// values over the data's range (a preset, an import, separate colour and opacity lists).
json points_of(const json& lut_section, const rv::host::volume& v,
               const std::vector<rv_lut_entry>& table)
{
    // Points as the scene gives them, unless rescaled onto the data's range: then, as for the
    // other forms, the table sampled (the editor works in the data's units).
    if (lut_section.is_object() && lut_section.contains("points") &&
        !lut_section.value("rescale", false))
        return lut_section["points"];
    double lo, hi;
    data_range(v, lo, hi);
    json points = json::array();
    for (int i = 0; i <= 16; ++i) {
        const double value = lo + (hi - lo) * i / 16.0;
        const rv_lut_entry& e =
            table[static_cast<size_t>(std::lround(table_index_of(v, value, table.size())))];
        points.push_back({value, e.r, e.g, e.b, e.opacity});
    }
    return points;
}

// dims, spacing, the data's value range and a 64-bin histogram over it.
json summary_of(const rv::host::volume& v, const float spacing[3])
{
    double lo, hi;
    data_range(v, lo, hi);
    constexpr int bins = 64;
    std::vector<uint64_t> counts(bins, 0);
    const size_t n = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    for (size_t i = 0; i < n; ++i) {
        const double x = rv::host::data_value(v, rv::host::stored_value(v, i));
        ++counts[static_cast<size_t>(std::clamp((x - lo) / (hi - lo) * bins, 0.0, bins - 1.0))];
    }
    return {{"dims", v.dims},
            {"spacing", {spacing[0], spacing[1], spacing[2]}},
            {"value_range", {lo, hi}},
            {"histogram", {{"bins", bins}, {"counts", counts}}}};
}

} // namespace

viewer_platform::viewer_platform(const scene_options& options) : m_base(load(options))
{
    if (options.path.empty()) {
        m_document = rv::host::default_scene_json();
        m_base_dir = ".";
    } else {
        std::ifstream in(options.path);
        m_document = json::parse(in); // load() read it already: it is JSON
        m_base_dir = std::filesystem::path(options.path).parent_path().string();
        if (m_base_dir.empty()) m_base_dir = ".";
    }
    // The command line's overrides, as load() applied them: the page starts from what the
    // server shows.
    json& camera = m_document["camera"];
    if (!options.model.empty()) m_document["model"] = options.model;
    if (!options.view.empty()) {
        for (const char* key : {"eye", "up", "azimuth", "elevation", "distance"}) camera.erase(key);
        camera["view"] = options.view;
    }
    if (options.fit) camera["fit"] = true;
    if (!options.projection.empty()) {
        camera["projection"] = options.projection;
        if (options.projection == "parallel" && !camera.contains("view_height"))
            camera["view_height"] = m_base.s.view.view_height;
        if (options.projection == "perspective" && !camera.contains("fov_deg"))
            camera["fov_deg"] = m_base.s.view.fov_deg;
    }
    if (options.size != 0) camera["width"] = camera["height"] = options.size;
    double upload_ns = 0, lut_ns = 0;
    prepare(m_session, m_base, upload_ns, lut_ns);
    m_document_lut = m_base.lut;
    m_loaded_lut = m_base.table;
    m_volume_summary = summary_of(m_base.v, m_base.s.spacing);
}

json viewer_platform::scene_document() const
{
    std::lock_guard<std::mutex> hold(m_lock);
    json doc = m_document;
    doc["lut_points"] = points_of(doc.value("lut", json()), m_base.v, m_document_lut);
    json presets = json::array();
    for (const rv::host::lut_preset& p : rv::host::lut_presets()) presets.push_back(p.name);
    doc["presets"] = presets;
    return doc;
}

json viewer_platform::volume_summary() const
{
    return m_volume_summary; // made once: the volume does not change
}

rv::host::scene viewer_platform::scene_of_request(const json& request) const
{
    if (!request.is_object() || !request.contains("scene") || !request["scene"].is_object())
        throw bad_request("the request needs \"scene\": a scene document (docs/scene-format.md)");
    json doc = request["scene"];
    doc.erase("lut_points"); // what /api/scene adds to the document
    doc.erase("presets");
    if (doc.value("volume", json()) != m_document.value("volume", json()))
        throw bad_request("volume: the server's volume is fixed (" +
                          m_document.value("volume", json()).dump() +
                          "); start `revolver serve` with another scene to view another");
    // A request reads no file of the server's: a transfer function imported from a file is the
    // server's scene's own, or none.
    const json lut = doc.value("lut", json());
    if (lut.is_object() && (lut.contains("paraview") || lut.contains("slicer")) &&
        lut != m_document.value("lut", json()))
        throw bad_request("lut: the viewer reads no files for a request; give \"points\" or a "
                          "preset (or start `revolver serve` with a scene that imports the file)");
    rv::host::scene s;
    try {
        s = rv::host::parse_scene(doc, m_base_dir, "scene");
        if (!s.spacing_given)
            for (int i = 0; i < 3; ++i) s.spacing[i] = static_cast<float>(m_base.v.spacing[i]);
        rv::host::place_camera(s, m_base.v.dims);
    } catch (const std::exception& e) {
        throw bad_request(e.what());
    }
    return s;
}

viewer_frame viewer_platform::render(const json& request)
{
    rv::host::scene s = scene_of_request(request);
    const double scale = request.value("scale", 1.0);
    if (!(scale > 0.0 && scale <= 1.0)) throw bad_request("scale: must be in (0, 1]");
    viewer_frame out;
    const rv_view& v = s.view;
    out.camera = {{"projection", s.projection},
                  {"eye", {v.eye[0], v.eye[1], v.eye[2]}},
                  {"center", {v.center[0], v.center[1], v.center[2]}},
                  {"up", {v.up[0], v.up[1], v.up[2]}},
                  {"width", v.width},
                  {"height", v.height}};
    if (s.projection == "perspective")
        out.camera["fov_deg"] = v.fov_deg;
    else
        out.camera["view_height"] = v.view_height;
    s.view.width = std::max(1u, static_cast<uint32_t>(std::lround(v.width * scale)));
    s.view.height = std::max(1u, static_cast<uint32_t>(std::lround(v.height * scale)));
    try { // the image within the memory budget before the frame buffer is allocated for it
        check_scene_memory(s, m_base.v.dims, m_base.v.voxel_bytes);
    } catch (const std::exception& e) {
        throw bad_request(e.what());
    }

    std::lock_guard<std::mutex> hold(m_lock);
    const auto wall_start = clock_type::now();
    std::vector<rv_lut_entry> tf, lut; // the transfer function, the table the device loads
    try {
        tf = rv::host::build_lut(s, m_base.v);
        // The pair table again only when the function or the classification changed (0.2 s).
        const bool same_table = s.mode.lut_index == m_base.s.mode.lut_index &&
                                tf.size() == m_base.lut.size() &&
                                std::equal(tf.begin(), tf.end(), m_base.lut.begin(),
                                           [](const rv_lut_entry& a, const rv_lut_entry& b) {
                                               return std::memcmp(&a, &b, sizeof a) == 0;
                                           });
        lut = same_table ? m_base.table : rv::host::device_lut(s, tf);
    } catch (const std::exception& e) {
        throw bad_request(e.what());
    }
    render_figures figures;
    figures.wall_start = wall_start;
    rv_device* dev = m_session.dev();
    const bool new_lut = lut.size() != m_loaded_lut.size() ||
                         !std::equal(lut.begin(), lut.end(), m_loaded_lut.begin(),
                                     [](const rv_lut_entry& a, const rv_lut_entry& b) {
                                         return std::memcmp(&a, &b, sizeof a) == 0;
                                     });
    if (new_lut) {
        const double t0 = m_session.now_ns();
        check(rv_load_lut(dev, lut.data(), lut.size()), "LUT load");
        figures.lut_ns = m_session.now_ns() - t0;
        m_loaded_lut = lut;
    }
    try {
        set_scene_settings(m_session, s);
    } catch (const run_error& e) {
        throw bad_request(e.what());
    }
    m_base.s = s; // what the machine now holds
    m_base.lut = tf;
    m_base.table = lut;
    figures.counts_before = unit_counts(m_session.vp());
    const auto render_start = clock_type::now();
    rv_frame_info info{};
    // The start checks the mode with the section (ray tracing has none): the request's too.
    if (const rv_status st = rv_render_start(dev); st != RV_OK)
        throw bad_request(std::string("render: ") + rv_status_str(st));
    check(rv_wait(dev, 0xFFFFFFFFu), "render");
    out.width = s.view.width;
    out.height = s.view.height;
    out.rgba.resize(4 * static_cast<size_t>(out.width) * out.height);
    check(rv_read_frame(dev, out.rgba.data(), out.rgba.size()), "frame read");
    check(rv_frame_info_get(dev, &info), "frame info");
    figures.render_wall_seconds = seconds_since(render_start);
    figures.counts_after = unit_counts(m_session.vp());
    rv_vp_stats_get(m_session.vp(), &figures.simulator);
    out.report = render_report(m_base, info, figures);
    const json& lut_section = request["scene"].value("lut", json());
    if (!(lut_section.is_object() && lut_section.contains("points") &&
          !lut_section.value("rescale", false)))
        out.lut_points = points_of(lut_section, m_base.v, lut);
    m_last_report = out.report;
    return out;
}

json viewer_platform::reference_error(const json& request)
{
    json r = request;
    r["scale"] = request.value("scale", 1.0);
    const viewer_frame machine = render(r);
    std::lock_guard<std::mutex> hold(m_lock);
    // The scene just rendered, at the frame's size; the reference's messages are the CLI's.
    const auto start = clock_type::now();
    rv::reference::frame f;
    try {
        f = render_reference(m_base, 0.125);
    } catch (const run_error& e) {
        throw bad_request(e.what());
    }
    const rv::host::image a{machine.width, machine.height, machine.rgba};
    const rv::host::image b{f.width, f.height, f.rgba};
    json error = rv::host::compare_images(a, b).at("overall");
    error["reference_wall_seconds"] = seconds_since(start);
    error["width"] = f.width;
    error["height"] = f.height;
    return error;
}

json viewer_platform::last_report() const
{
    std::lock_guard<std::mutex> hold(m_lock);
    return m_last_report;
}

} // namespace rv::cli
