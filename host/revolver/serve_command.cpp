// SPDX-License-Identifier: MIT
// `revolver serve`: the interactive viewer (docs/viewer.md). A local HTTP server (cpp-httplib)
// holding one virtual platform (viewer_platform.h); it serves the page (host/web/, nothing
// else) and the JSON API behind it. One render at a time; a client's older pending render is
// answered "superseded" once a newer one of the same client is waiting, so dragging never builds
// a queue. Loopback only (the address form of `revolver vp`); Ctrl-C stops it cleanly.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rv_socket_address.h"
#include "viewer_api.h"
#include "viewer_platform.h"

namespace rv::cli {

using nlohmann::json;

namespace {

// The page's files: next to an installed program (PREFIX/share/revolver/web), else the source
// tree's (a build).
std::filesystem::path web_folder()
{
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed = exe.parent_path().parent_path() / "share" / "revolver" / "web";
        if (std::filesystem::exists(installed / "index.html", ec)) return installed;
    }
    return REVOLVER_WEB_DIR;
}

struct asset {
    std::string content_type, body;
};

std::map<std::string, asset> read_assets()
{
    const std::filesystem::path dir = web_folder();
    std::map<std::string, asset> assets;
    for (const auto& [name, type] :
         std::map<std::string, std::string>{{"index.html", "text/html; charset=utf-8"},
                                            {"viewer.js", "text/javascript; charset=utf-8"},
                                            {"viewer.css", "text/css; charset=utf-8"}}) {
        std::ifstream in(dir / name, std::ios::binary);
        if (!in) throw run_error("serve: the page's file " + (dir / name).string() + " is missing");
        std::stringstream s;
        s << in.rdbuf();
        assets["/" + name] = asset{type, s.str()};
    }
    assets["/"] = assets["/index.html"];
    return assets;
}

void reply(httplib::Response& res, int status, const json& body)
{
    res.status = status;
    res.set_content(body.dump(), "application/json");
}

void send(httplib::Response& res, const api_answer& a)
{
    reply(res, a.status, a.body);
}

} // namespace

int run_serve(const serve_options& opt)
{
    rv_socket_address address{};
    char why[256];
    if (rv_socket_address_parse(opt.listen.c_str(), &address, why, sizeof why) != 0)
        throw run_error(std::string("serve: ") + why);
    if (address.is_unix)
        throw run_error("serve: --listen " + opt.listen +
                        ": the viewer listens on TCP (127.0.0.1:PORT), not on a unix socket");
    const auto* in4 = reinterpret_cast<const sockaddr_in*>(&address.storage);
    char host[INET_ADDRSTRLEN] = "127.0.0.1";
    inet_ntop(AF_INET, &in4->sin_addr, host, sizeof host);
    const int port = ntohs(in4->sin_port);

    const std::map<std::string, asset> assets = read_assets();
    std::fprintf(stderr, "revolver serve: loading the scene and uploading its volume...\n");
    viewer_platform platform(opt.scene);
    viewer_api api(platform);

    httplib::Server server;
    // Small answers at once: without it Nagle's algorithm and the browser's delayed ACKs add
    // about 100 ms to every frame over a kept-alive connection.
    server.set_tcp_nodelay(true);
    server.set_payload_max_length(8u << 20); // a scene is a few kilobytes: 413 beyond 8 MiB
    // Only requests for the loopback address, and POSTs only from its own page: another web
    // page (or a DNS name rebound to 127.0.0.1) cannot drive the platform.
    int bound = -1;
    server.set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
        const std::string port_text = ":" + std::to_string(bound);
        const std::string host_header = req.get_header_value("Host");
        bool ok = false;
        for (const char* name : {"127.0.0.1", "localhost", "[::1]", static_cast<const char*>(host)})
            ok = ok || host_header == std::string(name) + port_text;
        const std::string origin = req.get_header_value("Origin");
        if (ok && req.method == "POST" && !origin.empty()) ok = origin == "http://" + host_header;
        if (ok) return httplib::Server::HandlerResponse::Unhandled;
        reply(res, 403,
              {{"error", "the viewer answers only its own page on the loopback address"}});
        return httplib::Server::HandlerResponse::Handled;
    });
    server.Get(R"(/[a-z.]*)", [&](const httplib::Request& req, httplib::Response& res) {
        const auto it = assets.find(req.path);
        if (it == assets.end()) {
            reply(res, 404, {{"error", "no such page: " + req.path}});
            return;
        }
        res.set_content(it->second.body, it->second.content_type.c_str());
    });
    // Anything else: the status with a JSON error (httplib's own pages are not the API's form).
    server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
        if (res.body.empty())
            res.set_content(
                json{{"error", "HTTP " + std::to_string(res.status) + ": " + req.path}}.dump(),
                "application/json");
    });
    server.Get("/api/scene",
               [&](const httplib::Request&, httplib::Response& res) { send(res, api.scene()); });
    server.Get("/api/volume",
               [&](const httplib::Request&, httplib::Response& res) { send(res, api.volume()); });
    server.Get("/api/report",
               [&](const httplib::Request&, httplib::Response& res) { send(res, api.report()); });
    server.Post("/api/render", [&](const httplib::Request& req, httplib::Response& res) {
        send(res, api.render(req.body));
    });
    server.Post("/api/reference", [&](const httplib::Request& req, httplib::Response& res) {
        send(res, api.reference(req.body));
    });

    bound =
        port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, port) ? port : -1);
    if (bound < 0) throw run_error("serve: cannot listen on " + opt.listen + " (in use?)");
    std::printf("revolver serve: http://%s:%d/ (Ctrl-C stops)\n", host, bound);
    std::fflush(stdout);
    catch_interrupts();
    std::atomic<bool> done{false};
    std::thread watcher([&] {
        while (!done && !interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        server.stop();
    });
    server.listen_after_bind();
    done = true;
    watcher.join();
    std::fprintf(stderr, "revolver serve: stopped\n");
    return 0;
}

} // namespace rv::cli
