// SPDX-License-Identifier: MIT
// The CLI's session with the machine: a virtual platform with an opened driver handle, Ctrl-C
// handling (a flag the long loops check), the progress bar on a terminal, the wall clock, and
// run_error, the failure main() prints.
#ifndef RV_CLI_SESSION_H
#define RV_CLI_SESSION_H

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "revolver/revolver.h"
#include "revolver/revolver_vp.h"

namespace rv::cli {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t);

// A failure with a message for the user; main() prints it and exits with 1.
struct run_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A driver call that did not return RV_OK: its status, for callers that tell them apart (the
// Python package names it).
struct driver_error : run_error {
    driver_error(rv_status st, const std::string& message) : run_error(message), status(st) {}
    rv_status status;
};

// Throws driver_error("what: <status>") unless st is RV_OK.
void check(rv_status st, const std::string& what);

// A trace's memory, bounded before it is spent (issue 18, item 4): the recording starts with
// room for what the memory budget leaves beside `in_use` bytes (the scene's volume and image);
// check_trace then throws rv::host::budget_error, naming the trace's file and what it needed,
// if the recording reached that limit and left transactions out (no output is written).
void start_trace(rv_vp* vp, uint64_t in_use);
void check_trace(rv_vp* vp, const std::string& path);

// Ctrl-C: the handler only sets a flag; long loops call check_interrupt(), which stops cleanly:
// the outputs still under their .partial names are removed and the program exits with 130.
void catch_interrupts();
void check_interrupt();
// Whether Ctrl-C was pressed (for a loop that stops on its own: the viewer's server).
bool interrupted();

// Progress on a terminal (stderr), nothing otherwise.
class progress {
public:
    explicit progress(std::string label);
    void show(double fraction, const std::string& detail);
    ~progress();

private:
    std::string m_label;
    bool m_tty, m_shown = false;
};

// The simulator's options of this run (--threads, --exhaustive, --early-termination): every
// session the command opens uses them.
struct simulator_options {
    unsigned threads = 0; // 0: every core
    bool exhaustive = false;
    float early_termination = 0.0f; // 0: off
};
void set_simulator_options(const simulator_options& o);
const simulator_options& current_simulator_options();

// A platform with an opened driver handle; closes both on scope exit.
class session {
public:
    session() : session(current_simulator_options()) {}
    explicit session(const simulator_options& options);
    ~session();
    session(const session&) = delete;
    session& operator=(const session&) = delete;
    rv_device* dev() { return m_dev; }
    rv_vp* vp() { return m_vp; }
    double now_ns() const { return static_cast<double>(rv_vp_time_ps(m_vp)) / 1e3; }

private:
    rv_vp* m_vp = nullptr;
    rv_device* m_dev = nullptr;
};

} // namespace rv::cli

#endif
