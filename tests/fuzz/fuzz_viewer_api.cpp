// SPDX-License-Identifier: MIT
// libFuzzer harness of the viewer's JSON API (issue 18, item 1; docs/viewer.md): the input's
// first byte picks the endpoint (render, reference, scene, volume, report), the rest is the
// request's body, answered by the server's own code (viewer_api.cpp, viewer_platform.cpp) on
// one platform holding a small scene for the whole run. The invariants: no crash (ASan, UBSan),
// no hang, every answer 200 with a JSON object or 400 with an "error" naming what was wrong
// (a 500 is an error the API did not expect: a finding), and every 16th input, and on the
// corpus's first, the known request renders the known image: a bad request leaves the platform
// serving. A memory budget of 4 MiB keeps a request's image small (it is refused above it).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "memory_budget.h"
#include "viewer_api.h"

namespace {

using nlohmann::json;

// The server's scene: the body of every seed's "scene" has this volume.
const char* const k_scene = R"({
    "volume": {"phantom": "shepp-logan", "dims": [16, 12, 10]},
    "model": "continuous",
    "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 0.9, 0.8, 0.3]]},
    "camera": {"eye": [40, -20, 30], "center": [8, 6, 5], "up": [0, 0, 1],
               "fov_deg": 30, "width": 16, "height": 16}
})";

[[noreturn]] void fail(const std::string& what)
{
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
}

struct harness {
    rv::cli::viewer_platform* platform = nullptr;
    rv::cli::viewer_api* api = nullptr;
    std::string known_request, known_image;
    uint64_t inputs = 0;

    harness()
    {
        setenv("REVOLVER_PROTOCOL_CHECK", "1", 0);
        setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 1);
        rv::host::set_memory_budget(4u << 20);
        rv::cli::simulator_options sim;
        sim.threads = 1;
        rv::cli::set_simulator_options(sim);
        const std::string path = rv::fuzz::scratch() + "/viewer-scene.json";
        std::ofstream(path) << k_scene;
        rv::cli::scene_options o;
        o.path = path;
        // Built once and kept for the process (its platform's SystemC kernel lives as long).
        platform = new rv::cli::viewer_platform(o);
        api = new rv::cli::viewer_api(*platform);
        // The largest sequence number: no request of the fuzzer's supersedes it.
        known_request = json{
            {"scene", json::parse(k_scene)},
            {"scale", 0.5},
            {"client", "known"},
            {"seq",
             UINT64_MAX}}.dump();
        known_image = render_known();
    }

    std::string render_known()
    {
        const rv::cli::api_answer a = api->render(known_request);
        if (a.status != 200 || !a.body.contains("image"))
            fail("the known request: " + a.body.dump());
        return a.body["image"].get<std::string>();
    }
};

harness& the_harness()
{
    static harness h;
    return h;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    harness& h = the_harness();
    if (size == 0) return 0;
    const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
    rv::cli::api_answer a;
    switch (data[0] % 5) {
    case 0: a = h.api->render(body); break;
    case 1: a = h.api->reference(body); break;
    case 2: a = h.api->scene(); break;
    case 3: a = h.api->volume(); break;
    default: a = h.api->report(); break;
    }
    if (a.status == 200) {
        if (!a.body.is_object() && !a.body.is_null()) fail("a 200 answer that is not an object");
    } else if (a.status == 400) {
        if (!a.body.is_object() || !a.body.contains("error") || !a.body["error"].is_string() ||
            a.body["error"].get<std::string>().empty()) {
            fail("a 400 answer without its error: " + a.body.dump());
        }
    } else {
        fail("answer " + std::to_string(a.status) + ": " + a.body.dump());
    }
    if (h.inputs++ % 16 == 0 && h.render_known() != h.known_image)
        fail("after a request the known request renders another image");
    return 0;
}
