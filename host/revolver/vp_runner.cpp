// SPDX-License-Identifier: MIT
// revolver vp --listen ADDRESS: the platform as its own process, serving its HAL port to one
// client at a time over the protocol of revolver_vp_protocol.h (docs/vp-protocol.md), until
// SIGINT or SIGTERM (or --clients N have been served); then it prints its report.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_outputs.h"
#include "commands.h"
#include "memory_budget.h"
#include "report.h"
#include "revolver/revolver_vp.h"
#include "revolver/revolver_vp_protocol.h"
#include "rv_socket_address.h"
#include "session.h"
#include "vp_connection.h"

namespace rv::cli {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop(int sig)
{
    g_stop_signal = sig;
}

// A unix socket's path may hold a socket left by a runner that died: taken over if nobody
// listens there (the probe's connect is refused). Anything else there (a live runner, a file,
// a socket we cannot probe) is an error, and the path is left as it is.
void claim_unix_path(const rv_socket_address& a, const std::string& text)
{
    struct stat st {};
    if (lstat(a.path, &st) != 0) return;
    if (!S_ISSOCK(st.st_mode))
        throw run_error("cannot listen on " + text + ": the path exists and is not a socket");
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) throw run_error(std::string("socket: ") + std::strerror(errno));
    const int r = connect(fd, reinterpret_cast<const sockaddr*>(&a.storage), a.length);
    const int why = errno;
    close(fd);
    if (r != 0 && why == ECONNREFUSED) {
        unlink(a.path); // stale
        return;
    }
    if (r == 0 || why == EAGAIN || why == EINPROGRESS)
        throw run_error("cannot listen on " + text + ": another runner is listening there");
    throw run_error("cannot listen on " + text + ": " + std::strerror(why));
}

// The listening socket; the address as a client should give it (with the port chosen, for :0).
int listen_on(const std::string& text, rv_socket_address& a, std::string& bound)
{
    char error[256] = "";
    if (rv_socket_address_parse(text.c_str(), &a, error, sizeof error) != 0) throw run_error(error);
    if (a.is_unix) claim_unix_path(a, text);
    const int fd = socket(a.storage.ss_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw run_error(std::string("socket: ") + std::strerror(errno));
    const int on = 1;
    if (!a.is_unix) setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    if (bind(fd, reinterpret_cast<const sockaddr*>(&a.storage), a.length) != 0 ||
        listen(fd, 4) != 0) {
        const std::string why = std::strerror(errno);
        close(fd);
        throw run_error("cannot listen on " + text + ": " + why);
    }
    bound = text;
    if (!a.is_unix) {
        sockaddr_storage got{};
        socklen_t len = sizeof got;
        getsockname(fd, reinterpret_cast<sockaddr*>(&got), &len);
        const unsigned port = ntohs(reinterpret_cast<const sockaddr_in&>(got).sin_port);
        bound = text.substr(0, text.rfind(':')) + ":" + std::to_string(port);
    }
    return fd;
}

nlohmann::json report_json(const runner_counts& c, rv_vp* vp, const std::string& address)
{
    nlohmann::json requests = nlohmann::json::object(), refused = nlohmann::json::object();
    for (unsigned op = RV_VP_OP_HELLO; op <= RV_VP_OP_WAIT_IRQ; ++op)
        requests[op_name(op)] = c.requests[op];
    for (unsigned k = 0; k < c.refused.size(); ++k) refused[refusal_name(k)] = c.refused[k];
    nlohmann::json units = nlohmann::json::object();
    for (const auto& [unit, n] : unit_counts(vp)) units[unit] = n;
    rv_vp_stats stats{};
    rv_vp_stats_get(vp, &stats);
    return {{"address", address},
            {"clients", c.clients},
            {"clients_refused_busy", c.busy_clients},
            {"clients_dropped", c.dropped},
            {"requests", requests},
            {"refused", refused},
            {"block_bytes_in", c.bytes_in},
            {"block_bytes_out", c.bytes_out},
            {"simulated_ps", rv_vp_time_ps(vp)},
            {"simulator_threads", stats.threads},
            {"transactions", units},
            {"trace_events", rv_vp_trace_count(vp)}};
}

void print_report(const nlohmann::json& r, const std::string& trace_path)
{
    std::printf("revolver vp: report\n");
    std::printf("  clients: %llu served, %llu refused (busy), %llu dropped mid-message\n",
                r["clients"].get<unsigned long long>(),
                r["clients_refused_busy"].get<unsigned long long>(),
                r["clients_dropped"].get<unsigned long long>());
    std::printf("  requests:");
    for (const auto& [op, n] : r["requests"].items())
        std::printf(" %s %llu", op.c_str(), n.get<unsigned long long>());
    std::printf("\n  refused:");
    for (const auto& [kind, n] : r["refused"].items())
        std::printf(" %s %llu;", kind.c_str(), n.get<unsigned long long>());
    std::printf("\n  blocks: %llu bytes in, %llu bytes out\n",
                r["block_bytes_in"].get<unsigned long long>(),
                r["block_bytes_out"].get<unsigned long long>());
    std::printf("  simulated time: %.6f ms\n", r["simulated_ps"].get<double>() / 1e9);
    std::printf("  trace: transactions per unit:");
    for (const auto& [unit, n] : r["transactions"].items())
        std::printf(" %s=%llu", unit.c_str(), n.get<unsigned long long>());
    std::printf("\n");
    if (!trace_path.empty())
        std::printf("  trace: %llu transactions recorded, written to %s\n",
                    r["trace_events"].get<unsigned long long>(), trace_path.c_str());
    std::fflush(stdout);
}

} // namespace

int run_vp(const vp_options& opt)
{
    // Before the platform serves anyone: a run's report is not lost at its end to a folder
    // that does not exist.
    output_set::check({opt.trace_path, opt.report_path});
    rv_socket_address where{};
    std::string address;
    const int listener = listen_on(opt.listen, where, address);
    std::signal(SIGINT, on_stop);
    std::signal(SIGTERM, on_stop);
    std::signal(SIGPIPE, SIG_IGN);

    rv_vp_config config;
    rv_vp_config_default(&config);
    config.nodes = opt.nodes;
    config.threads = current_simulator_options().threads;
    config.exhaustive = current_simulator_options().exhaustive ? 1 : 0;
    config.early_termination = current_simulator_options().early_termination;
    char error[256] = "";
    rv_vp* vp = rv_vp_create(&config, error, sizeof error);
    if (vp == nullptr) {
        close(listener);
        if (where.is_unix) unlink(where.path);
        throw run_error(std::string("cannot build the platform: ") + error);
    }
    // Its volumes come later, over the wire: the trace may take half the budget.
    if (!opt.trace_path.empty()) start_trace(vp, rv::host::memory_budget() / 2);
    const rv_hal hal = *rv_vp_hal(vp);
    std::printf("revolver vp: listening on %s (protocol %u, %u nodes)\n", address.c_str(),
                RV_VP_PROTOCOL_VERSION, opt.nodes);
    std::fflush(stdout);

    runner_counts counts;
    std::unique_ptr<vp_connection> client;
    // Connections refused as busy: kept until the client has gone (or for a second), so that
    // the refusal is not lost to a reset of a socket closed with the HELLO unread.
    struct refused {
        int fd;
        clock_type::time_point until;
    };
    std::vector<refused> lingering;
    while (g_stop_signal == 0 && (opt.clients == 0 || counts.clients < opt.clients || client)) {
        std::vector<pollfd> fds = {{listener, POLLIN, 0}, {client ? client->fd() : -1, POLLIN, 0}};
        for (const refused& r : lingering) fds.push_back({r.fd, POLLIN, 0});
        if (poll(fds.data(), fds.size(), 200) < 0) continue;
        // The client first: a client that has just left frees the platform for the next one.
        if (client && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) && !client->serve_one())
            client.reset();
        if (client && client->hello_overdue()) {
            std::fprintf(stderr, "revolver vp: a client sent no HELLO in time; dropped\n");
            ++counts.dropped;
            client.reset();
        }
        for (size_t i = lingering.size(); i-- > 0;) {
            char sink[256];
            const bool gone = (fds[2 + i].revents & (POLLIN | POLLHUP | POLLERR)) &&
                              recv(lingering[i].fd, sink, sizeof sink, MSG_DONTWAIT) <= 0;
            if (gone || clock_type::now() > lingering[i].until) {
                close(lingering[i].fd);
                lingering.erase(lingering.begin() + static_cast<std::ptrdiff_t>(i));
            }
        }
        if (fds[0].revents & POLLIN) {
            const int fd = accept4(listener, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
            if (fd >= 0 && !client) {
                client = std::make_unique<vp_connection>(fd, hal, counts, opt.message_timeout_ms);
            } else if (fd >= 0) {
                vp_connection::refuse_busy(fd, counts);
                if (lingering.size() < 64) // a flood of connections is closed at once
                    lingering.push_back({fd, clock_type::now() + std::chrono::seconds(1)});
                else
                    close(fd);
            }
        }
    }
    for (const refused& r : lingering) close(r.fd);
    client.reset();
    close(listener);
    if (where.is_unix) unlink(where.path);

    const nlohmann::json report = report_json(counts, vp, address);
    output_set out;
    if (!opt.trace_path.empty()) check_trace(vp, opt.trace_path);
    if (!opt.trace_path.empty() && rv_vp_trace_write(vp, out.temp_for(opt.trace_path).c_str()) != 0)
        throw run_error("cannot write the trace to " + opt.trace_path);
    if (!opt.report_path.empty() &&
        !(std::ofstream(out.temp_for(opt.report_path)) << report.dump(2) << '\n'))
        throw run_error("cannot write the report to " + opt.report_path);
    out.commit();
    if (g_stop_signal != 0)
        std::printf("revolver vp: stopped by %s\n",
                    g_stop_signal == SIGTERM ? "SIGTERM" : "SIGINT");
    print_report(report, opt.trace_path);
    rv_vp_destroy(vp);
    return 0;
}

} // namespace rv::cli
