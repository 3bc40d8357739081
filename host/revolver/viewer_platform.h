// SPDX-License-Identifier: MIT
// The interactive viewer's platform (`revolver serve`, docs/viewer.md): one virtual platform
// holding the server's scene, its volume uploaded once; each request's scene (the page's camera,
// transfer function and mode) goes through the driver and is rendered, one at a time. What the
// page needs besides: the scene as a document, the volume's histogram, the last report, the
// error against the reference renderer for a view.
#ifndef RV_CLI_VIEWER_PLATFORM_H
#define RV_CLI_VIEWER_PLATFORM_H

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene_frames.h"
#include "session.h"

namespace rv::cli {

// A request the viewer cannot render: its message is for the page (HTTP 400).
struct bad_request : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct viewer_frame {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba;
    nlohmann::json report;
    nlohmann::json
        camera; // the camera as rendered: eye, center, up, the projection's angle or height
    nlohmann::json lut_points; // the LUT as points when the scene gave another form (a preset)
};

class viewer_platform {
public:
    // Loads the scene (the CLI's options), builds the platform and uploads the volume.
    explicit viewer_platform(const scene_options& options);

    // The scene as the page edits it: the file's JSON (or the built-in scene's), with the
    // transfer function also as points ("lut_points": [value, r, g, b, opacity] in the data's
    // units) whatever form the scene gives it in, and the presets' names ("presets").
    nlohmann::json scene_document() const;
    // dims, spacing, the data's value range and a 64-bin histogram over it.
    nlohmann::json volume_summary() const;

    // Renders request["scene"] (a scene document; its "volume" must be the server's) at
    // request["scale"] (0 < scale <= 1) of its image size. Throws bad_request.
    viewer_frame render(const nlohmann::json& request);
    // The error of the machine's frame against the reference renderer for request["scene"]
    // (RMSE, PSNR, max abs, wall times). Throws bad_request.
    nlohmann::json reference_error(const nlohmann::json& request);
    // The report of the last frame rendered (null before the first).
    nlohmann::json last_report() const;

private:
    // The request's scene parsed, checked against the server's volume and placed.
    rv::host::scene scene_of_request(const nlohmann::json& request) const;

    mutable std::mutex m_lock; // one render at a time
    session m_session;
    loaded_scene m_base; // the server's scene; its s and lut are replaced by each request's
    nlohmann::json m_document;
    std::string m_base_dir;
    std::vector<rv_lut_entry> m_loaded_lut;   // what the machine's LUT holds
    std::vector<rv_lut_entry> m_document_lut; // the server's scene's
    nlohmann::json m_volume_summary;          // volume_summary, made once
    nlohmann::json m_last_report;
};

} // namespace rv::cli

#endif
