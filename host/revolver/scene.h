// SPDX-License-Identifier: MIT
// Scene files (docs/scene-format.md): JSON describing the volume, the LUT, the camera and the
// rendering mode. Every problem is a scene_error whose message names the key.
#ifndef RV_HOST_SCENE_H
#define RV_HOST_SCENE_H

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "volume_io.h"

namespace rv::host {

class scene_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One point of the piecewise-linear transfer function, in the file's value units.
struct lut_point {
    double value, r, g, b, opacity, refractive_index;
};

// Where the camera goes once the volume's size is known (scene_placement.cpp): a named view, or
// azimuth and elevation about the centre, and/or framing the volume ("fit").
struct camera_placement {
    std::string view;   // "anterior", ...; empty: none
    bool orbit = false; // azimuth / elevation given
    double azimuth_deg = 0, elevation_deg = 0;
    double distance = 0;       // from the centre; 0: what frames the volume
    bool center_given = false; // else the volume's centre
    bool fit = false;          // frame the volume's bounding sphere
    bool pending() const { return fit || orbit || !view.empty(); }
};

struct scene {
    std::string name;
    // Volume: a file (raw or NRRD) or a generated phantom.
    // raw: dims and type from the scene; nrrd: any file with a header (NRRD, NIfTI, MetaImage)
    // or a folder of DICOM files.
    enum class source { raw, nrrd, phantom } volume_source = source::phantom;
    std::string volume_path;          // resolved against the scene file's folder
    std::string series;               // a DICOM folder's series, by Series Instance UID
    std::array<uint32_t, 3> dims{};   // raw and phantom
    voxel_type type = voxel_type::u8; // raw
    std::string phantom;              // "shepp-logan"
    std::string model_name = "discrete";
    std::string index_name = "value";
    std::vector<lut_point> lut_points;
    std::string lut_preset;   // "lut": "ct-bone": the points come from it once the data is known
    bool lut_rescale = false; // "lut.rescale": the points' range spread over the data's
    std::string projection = "perspective";
    rv_view view{};
    camera_placement placement;
    rv_mode mode{};
    rv_timing timing{RV_DRAM_ACCESS_PS, RV_DRAM_PAGE_PS, RV_LAYOUT_PAGE_PAIRS};
    // World units per voxel: the scene's "volume.spacing", else the file's (after load).
    float spacing[3] = {1.0f, 1.0f, 1.0f};
    bool spacing_given = false;
    bool view_height_given = false;   // the camera's own (else --projection parallel derives it)
    std::vector<rv_plane> cut_planes; // at most 6
    rv_section section{};             // "cross_section"
    // "mode": "raytrace" and its "raytrace" parameters (s.5).
    rv_raytrace raytrace{0.0f, RV_RT_DEFAULT_BOUNCES,    1, RV_WEIGHT_FRESNEL, 0.0f,
                         0.0f, RV_NORMALS_PARALLEL_RAYS, 1};
    // "volume.window": the data's [low, high] onto 8 bits ("auto": the data's range).
    enum class window_mode { none, given, automatic } window = window_mode::none;
    double window_low = 0, window_high = 0;
};

// Parses and checks a scene; `base_dir` resolves relative paths, `origin` prefixes messages.
scene parse_scene(const nlohmann::json& doc, const std::string& base_dir,
                  const std::string& origin);
// Reads a scene file (its name, without the folder and .json, is the scene's default name).
scene load_scene(const std::string& path);
// The built-in default scene, as JSON (docs/scene-format.md shows it).
nlohmann::json default_scene_json();

// Sets model and projection by name, as the CLI's overrides do; throws scene_error.
void set_model(scene& s, const std::string& model);
void set_projection(scene& s, const std::string& projection);
// Ray tracing's what-ifs as the CLI overrides them (--normals, --supersample): the scene must be
// ray traced; scene_error naming what is wrong.
void set_raytrace_normals(scene& s, const std::string& normals);
void set_raytrace_supersample(scene& s, uint32_t k);
// A supersampled ray-traced scene's rows fit the ray generator: width x k^2 primary rays at most
// RV_RT_MAX_ROW_RAYS; scene_error naming both and the fix otherwise. `what` says where the
// values came from (the scene, or an override).
void check_raytrace_rows(const scene& s, const std::string& what);
// The mode check a scene file gets (rv_check_mode, with the scene's key), after the command
// line changed the scene (`what`: "--model continuous"); throws scene_error.
void check_overridden_mode(const scene& s, const std::string& what);

// The names of the views (from the patient's side, with the volume's axes read as DICOM's
// LPS: x to the left, y to the back, z up): "anterior", "posterior", "left", "right",
// "superior", "inferior".
const std::vector<std::string>& view_names();
// Places the camera as s.placement says, for a volume of `dims` voxels at s.spacing (after the
// volume is loaded); nothing without a placement. Throws scene_error.
void place_camera(scene& s, const std::array<uint32_t, 3>& dims);

// The scene's volume, loaded or generated.
volume load_volume(const scene& s);
// The LUT the driver loads: the points sampled at every table index (value + value_offset),
// 256 entries for 8-bit volumes, 65536 for 16-bit ones; clamped beyond the first and last point.
std::vector<rv_lut_entry> build_lut(const scene& s, const volume& v);
// The table the device loads for the transfer function `tf` (build_lut's): `tf` itself, or,
// with "datapath": {"classification": "pre-integrated"}, the 65536 segments
// rv_preintegrate_lut makes of it (an 8-bit volume's 256 entries; else scene_error).
std::vector<rv_lut_entry> device_lut(const scene& s, const std::vector<rv_lut_entry>& tf);
// The name of the scene's classification: "per-sample" (the paper's) or "pre-integrated".
const char* classification_name(const scene& s);

} // namespace rv::host

#endif
