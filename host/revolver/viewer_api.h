// SPDX-License-Identifier: MIT
// The viewer's JSON API (`revolver serve`, docs/viewer.md) apart from HTTP: each endpoint takes
// the request's body text and gives the status and the JSON answer the server sends. Every
// error is an answer (400 for the request's fault, with the CLI's message; 500 for anything
// else): nothing throws, and the platform goes on serving. One render at a time; a client's
// render that a newer one of the same client waits behind is answered "superseded". The server
// (serve_command.cpp) routes HTTP to it; the fuzz harness calls it directly.
#ifndef RV_CLI_VIEWER_API_H
#define RV_CLI_VIEWER_API_H

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "viewer_platform.h"

namespace rv::cli {

struct api_answer {
    int status = 200;
    nlohmann::json body;
};

class viewer_api {
public:
    explicit viewer_api(viewer_platform& platform) : m_platform(platform) {}

    api_answer scene();                            // GET /api/scene
    api_answer volume();                           // GET /api/volume
    api_answer report();                           // GET /api/report
    api_answer render(const std::string& body);    // POST /api/render
    api_answer reference(const std::string& body); // POST /api/reference

private:
    // Which render of each client is the newest: an older one still waiting is superseded.
    void note(const std::string& client, uint64_t seq);
    bool superseded(const std::string& client, uint64_t seq);

    viewer_platform& m_platform;
    std::mutex m_render_lock; // one render (or reference) at a time
    std::mutex m_newest_lock;
    std::map<std::string, uint64_t> m_newest;
};

} // namespace rv::cli

#endif
