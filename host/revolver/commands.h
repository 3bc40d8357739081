// SPDX-License-Identifier: MIT
// The subcommands main() wires to the command line: each one's options (with their defaults)
// and the function that runs it, returning the exit code. A failure throws (run_error, or the
// host library's scene_error / volume_error); main() prints it and exits with 1.
#ifndef RV_CLI_COMMANDS_H
#define RV_CLI_COMMANDS_H

#include <cstdint>
#include <string>
#include <vector>

#include "reference/reference_renderer.h"
#include "revolver/revolver_vp_protocol.h"
#include "scene_frames.h"

namespace rv::cli {

// render_commands.cpp: a frame and an orbit through the virtual platform.
struct render_options {
    scene_options scene;
    std::string exr_path = "out/default.exr";
    std::string png_path, report_path, trace_path;
    bool trace_upload = false;
    std::string inject;         // a fault to inject, "NAME[@N]" (rv_vp_fault_parse)
    bool verify_upload = false; // rv_set_upload_verify
};
int run_render(const render_options& opt);

struct orbit_options {
    scene_options scene;
    unsigned frames = 36;
    std::string dir = "out/orbit";
    unsigned delay_ms = 80;
};
int run_orbit(const orbit_options& opt);

// bench_commands.cpp: bench frame, bench conflicts, bench speed-vs-error.
struct bench_options {
    scene_options scene;
    unsigned runs = 3;
    bool json = false; // one JSON object on one line
};
int run_bench(const bench_options& opt);

struct conflict_options {
    std::vector<uint32_t> sizes{256, 512};
    double step_deg = 10;
    uint32_t image = 512;
    std::string model = "discrete";
    std::string csv_path;
};
int run_conflicts(const conflict_options& opt);

struct speed_error_options {
    uint32_t side = 128;
    uint32_t image = 256;
    double step = 0.125;
    std::string csv_path;
    bool append = false;
    // Scene files measured after the phantoms, each with its own volume, camera and transfer
    // function (the real scans' presets); with `only_scenes` the phantoms are left out.
    std::vector<std::string> scenes;
    bool only_scenes = false;
};
int run_speed_vs_error(const speed_error_options& opt);

// paper_table_command.cpp: the paper's performance table.
int run_paper_table();

// reference_commands.cpp: the reference renderer and image comparison.
struct reference_options {
    scene_options scene;
    std::string exr_path = "out/reference.exr";
    std::string png_path, report_path;
    double step = 0.125;
};
int run_reference(const reference_options& opt);

struct compare_options {
    std::string a, b, diff_path;
    double full_scale = 0;
};
int run_compare(const compare_options& opt);

// data_commands.cpp: volume files (info, resample), the built-in scene, the upload alone.
struct info_options {
    std::string path;
    std::vector<uint32_t> dims;
    std::string type;
    std::string series; // a DICOM folder's series
};
int run_info(const info_options& opt);

struct resample_options {
    std::string path, output;
    std::vector<uint32_t> dims;
    std::string type;
    std::string series;
};
int run_resample(const resample_options& opt);

int run_default_scene();

struct upload_options {
    uint32_t side = 256;
    std::string report_path, trace_path;
};
int run_upload(const upload_options& opt);

// export_command.cpp: a scene's volume and settings as the driver takes them, for other renderers.
struct export_options {
    scene_options scene;
    std::string volume_path, setup_path;
};
int run_export(const export_options& opt);

// vp_runner.cpp: the platform as its own process, serving the driver over a socket.
struct vp_options {
    std::string listen;      // unix:PATH or 127.0.0.1:PORT (docs/vp-protocol.md)
    uint32_t nodes = 512;    // VMU nodes
    unsigned clients = 0;    // stop after this many clients (0: at SIGINT or SIGTERM)
    std::string trace_path;  // record every transaction; Perfetto JSON here on exit
    std::string report_path; // the report as JSON here on exit (it is printed either way)
    unsigned message_timeout_ms = RV_VP_MESSAGE_TIMEOUT_MS; // a stalled client is dropped
};
int run_vp(const vp_options& opt);

// The interactive viewer (serve_command.cpp, docs/viewer.md).
struct serve_options {
    scene_options scene;
    std::string listen = "127.0.0.1:8080";
};
int run_serve(const serve_options& opt);

} // namespace rv::cli

#endif
