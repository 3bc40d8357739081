// SPDX-License-Identifier: MIT
// The subcommands' reports (report.h): transaction counts, the render report, the report file,
// the CSV sink.
#include "report.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "mode_names.h"

namespace rv::cli {

using rv::host::name_of;

transaction_counts unit_counts(rv_vp* vp)
{
    transaction_counts counts;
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

nlohmann::json count_difference(const transaction_counts& before, const transaction_counts& after)
{
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [unit, n] : after) {
        const auto it = before.find(unit);
        const uint64_t d = n - (it == before.end() ? 0 : it->second);
        if (d != 0) out[unit] = d;
    }
    return out;
}

nlohmann::json simulator_report(const rv_vp_stats& stats, const simulator_options& o)
{
    return {{"threads", stats.threads},
            {"exhaustive", o.exhaustive},
            {"early_termination", o.early_termination > 0 ? nlohmann::json(o.early_termination)
                                                          : nlohmann::json(nullptr)},
            {"computed_samples", stats.computed_samples}};
}

// The gradient-shading what-if's terms and its cost: the machine cycles per ray, with the
// stalls its extra reads cause (docs/design.md, "Gradient shading"); false when off.
static nlohmann::json gradient_report(const rv_mode& m, const rv_frame_info& info)
{
    if (!m.gradient_shading) return false;
    const bool headlight = m.light[0] == 0 && m.light[1] == 0 && m.light[2] == 0;
    return {{"ambient", m.shading_ambient},
            {"diffuse", m.shading_diffuse},
            {"specular", m.shading_specular},
            {"shininess", m.shading_shininess},
            {"light", headlight ? nlohmann::json("headlight")
                                : nlohmann::json{m.light[0], m.light[1], m.light[2]}},
            {"cycles_per_ray",
             info.rays ? static_cast<double>(info.rays + info.stall_cycles) / info.rays : 0.0}};
}

nlohmann::json render_report(const loaded_scene& l, const rv_frame_info& info,
                             const render_figures& figures)
{
    const uint32_t w = l.s.view.width, h = l.s.view.height;
    nlohmann::json report = {
        {"scene", l.s.name},
        {"mode", l.s.mode.raytrace ? "raytrace" : "volume"},
        {"model", l.s.model_name},
        {"projection", l.s.projection},
        {"lut_index",
         l.s.mode.lut_index == RV_INDEX_PREINTEGRATED ? "pre-integrated" : l.s.index_name},
        {"classification",
         {{"kind", rv::host::classification_name(l.s)},
          // The table as the LUT holds it (docs/design.md, "Pre-integrated classification").
          {"lut_entries", l.table.size()},
          {"lut_bytes", l.table.size() * RV_LUT_ENTRY_BYTES}}},
        {"depth_gradient_shading", l.s.mode.depth_gradient_shading != 0},
        {"gradient_shading", gradient_report(l.s.mode, info)},
        {"volume",
         {{"dims", l.v.dims},
          {"type", rv::host::voxel_type_name(l.v.file_type)},
          {"spacing", {l.s.spacing[0], l.s.spacing[1], l.s.spacing[2]}}}},
        {"image", {{"width", w}, {"height", h}}},
        {"simulated_ns", info.simulated_ns},
        {"ray_issue_ns", static_cast<double>(info.rays) * info.machine_cycle_ps / 1e3},
        {"pipeline_fill_drain_ns", info.pipeline_fill_ns},
        {"parameter_load_ns", info.parameter_load_ns},
        {"upload_ns", figures.upload_ns},
        {"lut_load_ns", figures.lut_ns},
        {"machine_cycle_ns", info.machine_cycle_ps / 1e3},
        {"timing",
         {{"dram_access_ns", l.s.timing.dram_access_ps / 1e3},
          {"dram_page_ns", l.s.timing.dram_page_ps / 1e3},
          {"layout", name_of(rv::host::k_layout_names, l.s.timing.layout)}}},
        {"rays", info.rays},
        {"samples", info.samples},
        {"vmu",
         {{"memory", name_of(rv::host::k_memory_names, l.s.mode.memory)},
          {"sampling", name_of(rv::host::k_sampling_names, l.s.mode.sampling)},
          {"bank_conflicts", info.bank_conflicts},
          {"conflicts_per_ray",
           info.rays ? static_cast<double>(info.bank_conflicts) / info.rays : 0.0},
          {"stall_cycles", info.stall_cycles}}},
        {"transactions", count_difference(figures.counts_before, figures.counts_after)},
        {"transactions_total", count_difference({}, figures.counts_after)},
        {"simulator", simulator_report(figures.simulator, figures.options)},
        {"render_wall_seconds", figures.render_wall_seconds},
        {"wall_phases_seconds",
         {{"load", figures.load_wall_seconds},
          {"platform", figures.platform_wall_seconds},
          {"upload", figures.upload_wall_seconds},
          {"render", figures.render_wall_seconds},
          {"outputs", figures.output_wall_seconds}}},
        {"wall_seconds", seconds_since(figures.wall_start)},
    };
    if (l.s.mode.raytrace) {
        const double pixels = static_cast<double>(w) * h;
        const uint32_t k = l.s.raytrace.supersample > 1 ? l.s.raytrace.supersample : 1;
        report["raytrace"] = {
            {"delta", l.s.raytrace.delta},
            {"max_bounces", l.s.raytrace.max_bounces},
            {"skip", l.s.raytrace.skip},
            {"weighting", name_of(rv::host::k_weighting_names, l.s.raytrace.weighting)},
            {"reflect", l.s.raytrace.reflect},
            {"transmit", l.s.raytrace.transmit},
            {"rays_per_pixel", info.rays / pixels},
            {"max_rays_per_pixel", ((2u << l.s.raytrace.max_bounces) - 1) * k * k},
            {"normals", name_of(rv::host::k_normals_names, l.s.raytrace.normals)},
            {"supersample", k},
        };
        // The gradient normals' reads (docs/design.md, "Ray-tracing what-ifs"): the frame's
        // only stalls, in cycles and in simulated time.
        if (l.s.raytrace.normals == RV_NORMALS_GRADIENT) {
            report["raytrace"]["gradient_normals"] = {
                {"reads_per_normal_at_most", 54},
                {"stall_cycles", info.stall_cycles},
                {"stall_ms", static_cast<double>(info.stall_cycles) * info.machine_cycle_ps / 1e9},
            };
        }
    }
    return report;
}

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

csv_output::csv_output(output_set& out, const std::string& path, bool append) : m_path(path)
{
    if (path.empty()) return;
    const std::string temp = out.temp_for(path);
    if (append && std::filesystem::exists(path)) {
        std::filesystem::copy_file(path, temp, std::filesystem::copy_options::overwrite_existing);
    }
    m_file.open(temp, append ? std::ios::app : std::ios::trunc);
    if (!m_file) throw run_error("cannot write " + path);
}

void csv_output::line(const char* text)
{
    stream() << text; // the file, or standard output without one: never both
}

void csv_output::finish()
{
    if (m_path.empty()) return;
    m_file.close();
    if (!m_file) throw run_error("cannot write " + m_path);
}

std::ostream& csv_output::stream()
{
    return m_path.empty() ? std::cout : m_file;
}

} // namespace rv::cli
