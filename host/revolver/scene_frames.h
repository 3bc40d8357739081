// SPDX-License-Identifier: MIT
// A scene as the subcommands use it: chosen (a file or the built-in scene, with the CLI's
// overrides), loaded (its volume and LUT), put into the machine through the driver, and
// rendered frame by frame with the progress bar and Ctrl-C checks.
#ifndef RV_CLI_SCENE_FRAMES_H
#define RV_CLI_SCENE_FRAMES_H

#include <cstdint>
#include <string>
#include <vector>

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
};

struct loaded_scene {
    rv::host::scene s;
    rv::host::volume v;
    std::vector<rv_lut_entry> lut;
};

// The scene with the options' overrides, its volume not loaded.
rv::host::scene scene_of(const scene_options& o);
// The scene, its volume and LUT; the file's spacing unless the scene gives one.
loaded_scene load(const scene_options& o);

// Upload, LUT, view and mode through the driver; returns the simulated upload and LUT times.
void prepare(session& m, const loaded_scene& l, double& upload_ns, double& lut_ns);

// View, mode, timing, spacing, cut planes, section and ray tracing through the driver (what
// prepare sends after the upload and the LUT); run_error naming the setting refused.
void set_scene_settings(session& m, const rv::host::scene& s);

// Renders one frame with the machine's current settings; its RGBA floats, `info` its figures.
std::vector<float> render_frame(session& m, const loaded_scene& l, rv_frame_info& info);

} // namespace rv::cli

#endif
