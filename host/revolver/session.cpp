// SPDX-License-Identifier: MIT
// The CLI's session with the machine (session.h): the platform and driver handle, Ctrl-C, the
// progress bar.
#include "session.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>

#include "atomic_outputs.h"
#include "common/trace.h"
#include "memory_budget.h"

namespace rv::cli {

double seconds_since(clock_type::time_point t)
{
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

void check(rv_status st, const std::string& what)
{
    if (st != RV_OK) throw driver_error(st, what + ": " + rv_status_str(st));
}

// The program exits directly rather than unwinding: an exception thrown after the SystemC
// kernel has switched stacks upsets AddressSanitizer, and there is nothing else to undo.
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int)
{
    g_interrupted = 1;
}
} // namespace

static_assert(3 * sizeof(rv::trace_event) <= rv::host::k_trace_event_bytes,
              "a recorded event's share of the memory budget");

void start_trace(rv_vp* vp, uint64_t in_use)
{
    const uint64_t limit = rv::host::trace_event_limit(in_use);
    rv_vp_trace_set_limit(vp, static_cast<size_t>(std::min<uint64_t>(limit, SIZE_MAX)));
    rv_vp_trace_start(vp);
}

void check_trace(rv_vp* vp, const std::string& path)
{
    if (rv_vp_trace_truncated(vp) != 1) return;
    const uint64_t kept = rv_vp_trace_count(vp);
    throw rv::host::budget_error(
        "the trace " + path + " needs more than " + std::to_string(kept) + " transactions (about " +
        rv::host::memory_size_text(kept * rv::host::k_trace_event_bytes) +
        "), more than the memory budget of " +
        rv::host::memory_size_text(rv::host::memory_budget()) +
        " leaves beside the volume and the image (--max-memory; without --trace-upload the "
        "trace holds the frame alone)");
}

void catch_interrupts()
{
    std::signal(SIGINT, on_interrupt);
}

bool interrupted()
{
    return g_interrupted != 0;
}

void check_interrupt()
{
    if (!g_interrupted) return;
    remove_partial_outputs();
    std::fprintf(stderr, "\nrevolver: interrupted\n");
    std::fflush(nullptr);
    std::_Exit(130);
}

progress::progress(std::string label) : m_label(std::move(label)), m_tty(isatty(2) != 0) {}

void progress::show(double fraction, const std::string& detail)
{
    if (!m_tty) return;
    const int width = 30, done = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %s   ", m_label.c_str(),
                 std::string(done, '#').c_str(), std::string(width - done, '.').c_str(),
                 100 * std::clamp(fraction, 0.0, 1.0), detail.c_str());
    std::fflush(stderr);
    m_shown = true;
}

progress::~progress()
{
    if (m_shown) std::fprintf(stderr, "\r%*s\r", 80, "");
}

namespace {
simulator_options g_simulator;
} // namespace

void set_simulator_options(const simulator_options& o)
{
    g_simulator = o;
}

const simulator_options& current_simulator_options()
{
    return g_simulator;
}

session::session(const simulator_options& options)
{
    char error[256] = "";
    rv_vp_config config;
    rv_vp_config_default(&config);
    config.threads = options.threads;
    config.exhaustive = options.exhaustive ? 1 : 0;
    config.early_termination = options.early_termination;
    m_vp = rv_vp_create(&config, error, sizeof error);
    if (m_vp == nullptr)
        throw run_error(std::string("cannot build the virtual platform: ") + error);
    const rv_status st = rv_open(&m_dev, rv_vp_hal(m_vp));
    if (st != RV_OK) {
        rv_vp_destroy(m_vp);
        throw driver_error(st, std::string("open: ") + rv_status_str(st));
    }
}

session::~session()
{
    rv_close(m_dev);
    rv_vp_destroy(m_vp);
}

} // namespace rv::cli
