// SPDX-License-Identifier: MIT
// A scene as the subcommands use it: chosen (a file or the built-in scene, with the CLI's
// overrides), loaded (its volume and LUT), put into the machine through the driver, and
// rendered frame by frame with the progress bar and Ctrl-C checks.
#ifndef RV_CLI_SCENE_FRAMES_H
#define RV_CLI_SCENE_FRAMES_H

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reference/reference_renderer.h"
#include "revolver/revolver.h"
#include "scene.h"
#include "session.h"

namespace rv::cli {

// The scene arguments every rendering subcommand takes.
struct scene_options {
    std::string path; // empty: the built-in default scene
    std::string model, projection;
    uint32_t size = 0;
    std::string view; // a named view instead of the scene's eye and up
    bool fit = false; // frame the volume
    // Ray tracing's what-ifs: empty and 0 keep the scene's.
    std::string normals;
    uint32_t supersample = 0;
};

struct loaded_scene {
    rv::host::scene s;
    rv::host::volume v;
    std::vector<rv_lut_entry> lut;   // the transfer function (the reference renders it)
    std::vector<rv_lut_entry> table; // what the device loads: lut, or its pre-integrated table
};

// What the loaded scene's volume and image need (memory_budget.h), checked already by load().
uint64_t scene_memory(const loaded_scene& l);
// The scene with the options' overrides, its volume not loaded.
rv::host::scene scene_of(const scene_options& o);
// The options' overrides (all but the path) applied to a scene; scene_error as the CLI's.
void apply_overrides(rv::host::scene& s, const scene_options& o);
// The scene, its volume and LUT; the file's spacing unless the scene gives one.
loaded_scene load(const scene_options& o);
// The same for a scene whose volume is given (the Python package's numpy arrays): its LUT, the
// volume's spacing unless the scene gives one, the camera placed.
loaded_scene load_with_volume(rv::host::scene s, rv::host::volume v);

// What the scene's volume and image need together, against the memory budget, before the
// platform allocates its banks and frame buffer (memory_budget.h): budget_error if over it.
void check_scene_memory(const rv::host::scene& s, const std::array<uint32_t, 3>& dims,
                        unsigned voxel_bytes);

// Upload, LUT, view and mode through the driver; returns the simulated upload and LUT times.
void prepare(session& m, const loaded_scene& l, double& upload_ns, double& lut_ns);

// View, mode, timing, spacing, cut planes, section and ray tracing through the driver (what
// prepare sends after the upload and the LUT); run_error naming the setting refused.
void set_scene_settings(session& m, const rv::host::scene& s);

// How render_frame waits for the device: in slices of device time, each followed by
// `between` (the CLI's Ctrl-C check by default; it may throw to abandon the frame, the device
// left with the frame started), with a progress bar on a terminal unless `progress` is false.
struct frame_wait {
    bool progress = true;
    std::function<void()> between = check_interrupt;
};

// Renders one frame with the machine's current settings; its RGBA floats, `info` its figures.
// A frame not done within k_frame_timeout_factor times its expected device time (plus 10 s) is
// given up on: driver_error(RV_ERR_TIMEOUT), the device still busy (rv_reset recovers it).
constexpr double k_frame_timeout_factor = 1024;
std::vector<float> render_frame(session& m, const loaded_scene& l, rv_frame_info& info,
                                const frame_wait& wait = {});

// The scene's frame through the reference renderer (`step` voxels at most); run_error for what
// has no reference (the cross-section, ray tracing, depth-gradient shading, the difference index).
rv::reference::frame render_reference(const loaded_scene& l, double step);

} // namespace rv::cli

#endif
