// SPDX-License-Identifier: MIT
// What the subcommands report: the bus transactions per unit, the render report JSON, the report
// written beside the outputs and printed, and a bench's CSV lines (to stdout or a file).
#ifndef RV_CLI_REPORT_H
#define RV_CLI_REPORT_H

#include <cstdint>
#include <fstream>
#include <map>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "atomic_outputs.h"
#include "revolver/revolver_vp.h"
#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

// Transactions per unit, as the virtual platform counts them.
using transaction_counts = std::map<std::string, uint64_t>;
transaction_counts unit_counts(rv_vp* vp);
// after - before, per unit; units with no new transaction left out.
nlohmann::json count_difference(const transaction_counts& before, const transaction_counts& after);

// What `render` measured besides the frame info.
struct render_figures {
    double upload_ns = 0, lut_ns = 0;
    transaction_counts counts_before, counts_after; // around the frame
    double render_wall_seconds = 0;
    // The rest of the run's wall time, phase by phase (where a whole command's time goes): the
    // scene and its volume read or generated, the platform built, the volume, LUT and settings
    // sent through the driver, the image files written.
    double load_wall_seconds = 0, platform_wall_seconds = 0, upload_wall_seconds = 0,
           output_wall_seconds = 0;
    clock_type::time_point wall_start; // of the whole run
    rv_vp_stats simulator{};           // what the simulator did for the frame
    // The options the frame's session was made with (the command's, unless a caller's own).
    simulator_options options = current_simulator_options();
};
// The simulator's part of a report: its options and what it computed (not the machine's).
nlohmann::json simulator_report(const rv_vp_stats& stats, const simulator_options& o);
// The render report; its "wall_seconds" is the time since figures.wall_start.
nlohmann::json render_report(const loaded_scene& l, const rv_frame_info& info,
                             const render_figures& figures);

// Writes the report (if asked), renames every output into place, then prints the report.
void write_report(output_set& out, const nlohmann::json& report, const std::string& path);

// A bench's CSV: to stdout, or to a file written as .partial and renamed by out.commit(); with
// `append` the lines are added to an existing file. Lines written to a file are echoed to stdout.
class csv_output {
public:
    csv_output(output_set& out, const std::string& path, bool append);
    void header(const char* line) { stream() << line << '\n'; }
    void line(const char* text);
    // Closes the file (if any) and checks it was written.
    void finish();

private:
    std::ostream& stream();
    std::string m_path;
    std::ofstream m_file;
};

} // namespace rv::cli

#endif
