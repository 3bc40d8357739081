// SPDX-License-Identifier: MIT
// The viewer's JSON API (viewer_api.h).
#include "viewer_api.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "image_writer.h"

namespace rv::cli {

using nlohmann::json;

namespace {

std::string base64(const std::vector<uint8_t>& bytes)
{
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = (static_cast<uint32_t>(bytes[i]) << 16) |
                           (i + 1 < bytes.size() ? static_cast<uint32_t>(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

// Runs `f` (the API's work): its JSON, a bad request's message with 400, anything else with 500.
template <class F>
api_answer answer(F f)
{
    try {
        return {200, f()};
    } catch (const bad_request& e) {
        return {400, {{"error", e.what()}}};
    } catch (const json::exception& e) {
        return {400, {{"error", std::string("the request is not the JSON expected: ") + e.what()}}};
    } catch (const std::exception& e) {
        return {500, {{"error", e.what()}}};
    }
}

json parse_body(const std::string& body)
{
    try {
        return json::parse(body);
    } catch (const json::exception& e) { // not JSON, or a number beyond a double
        throw bad_request(std::string("the request is not JSON: ") + e.what());
    }
}

double ms_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

void viewer_api::note(const std::string& client, uint64_t seq)
{
    std::lock_guard<std::mutex> hold(m_newest_lock);
    if (m_newest.size() >= 4096 && m_newest.count(client) == 0) m_newest.clear(); // bounded
    uint64_t& newest = m_newest[client];
    newest = std::max(newest, seq);
}

bool viewer_api::superseded(const std::string& client, uint64_t seq)
{
    std::lock_guard<std::mutex> hold(m_newest_lock);
    return seq < m_newest[client];
}

api_answer viewer_api::scene()
{
    return answer([&] { return m_platform.scene_document(); });
}

api_answer viewer_api::volume()
{
    return answer([&] { return m_platform.volume_summary(); });
}

api_answer viewer_api::report()
{
    return answer([&] { return m_platform.last_report(); });
}

api_answer viewer_api::render(const std::string& body)
{
    return answer([&]() -> json {
        const auto received = std::chrono::steady_clock::now();
        const json request = parse_body(body);
        const std::string client = request.value("client", std::string("anonymous"));
        const uint64_t seq = request.value("seq", uint64_t{0});
        note(client, seq);
        std::lock_guard<std::mutex> one_at_a_time(m_render_lock);
        if (superseded(client, seq)) return {{"superseded", true}, {"seq", seq}};
        const std::string format = request.value("format", std::string("png"));
        if (format != "png" && format != "jpeg")
            throw bad_request("format: \"png\" or \"jpeg\", not \"" + format + "\"");
        const bool jpeg = format == "jpeg";
        const double waited_ms = ms_since(received);
        const viewer_frame f = m_platform.render(request);
        const double rendered_ms = ms_since(received);
        json out = {{"seq", seq},
                    {"superseded", false},
                    {"width", f.width},
                    {"height", f.height},
                    {"camera", f.camera},
                    {"report", f.report},
                    {"lut_points", f.lut_points},
                    {"image_type", jpeg ? "image/jpeg" : "image/png"},
                    {"image", base64(jpeg ? rv::host::encode_jpeg(f.rgba, f.width, f.height, 85)
                                          : rv::host::encode_png(f.rgba, f.width, f.height))}};
        if (request.value("exr", false)) {
            // OpenEXR writes files: through a temporary one.
            const std::string tmp = (std::filesystem::temp_directory_path() /
                                     ("revolver-serve-" + std::to_string(::getpid()) + ".exr"))
                                        .string();
            rv::host::write_exr(tmp, f.rgba, f.width, f.height, {{"revolver:mode", "volume"}});
            std::ifstream in(tmp, std::ios::binary);
            const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                             std::istreambuf_iterator<char>());
            std::filesystem::remove(tmp);
            out["exr"] = base64(bytes);
        }
        // Where the server's time went: waiting for the platform, the render (scene, driver
        // calls, frame), and the answer (PNG, base64).
        out["server_ms"] = {{"waited", waited_ms},
                            {"rendered", rendered_ms - waited_ms},
                            {"answered", ms_since(received) - rendered_ms}};
        return out;
    });
}

api_answer viewer_api::reference(const std::string& body)
{
    return answer([&] {
        const json request = parse_body(body);
        std::lock_guard<std::mutex> one_at_a_time(m_render_lock);
        return m_platform.reference_error(request);
    });
}

} // namespace rv::cli
