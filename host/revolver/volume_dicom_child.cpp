// SPDX-License-Identifier: MIT
// A DICOM series is read in a child process. Debian's GDCM 3.0.21 is built with assertions and
// aborts the process on some malformed files, and allocates what some claim before it reads
// them (docs/reliability.md): our checks (dicom_checks.cpp) catch what the fuzzer found, but
// GDCM is 100,000 lines of parser that the next file may reach differently. So the reading runs
// in a fork()ed child, under an address-space limit of the memory budget, and sends the volume
// (or its volume_error) back through a socket; a child that GDCM stopped is a volume_error naming
// the file it was reading, and the program (the CLI, the viewer, Python) goes on.
//
// The child only reads files and allocates: it never touches a thread, a lock or an output of
// the parent, and leaves with _exit (no atexit handler, no stdio buffer flushed twice).
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <linux/close_range.h>
#include <optional>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "dicom_child_wire.h"
#include "memory_budget.h"
#include "volume_dicom_reader.h"

// Sanitizer builds: a sanitizer's report in the child ends the child (status 1), and is not a
// crash of the fuzzer whose death callback it inherited (weak: absent in other builds).
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace rv::host {

detail::dicom_child_hooks detail::dicom_hooks;

namespace {

using detail::wire_reader;
using detail::wire_writer;

// What the child may need beside the budget: GDCM's work on one file (its data set, a frame, a
// codec's buffers) and the stack; its dictionaries and the code are already in its share of the
// parent's address space.
constexpr uint64_t k_child_overhead = uint64_t{64} << 20;
constexpr int k_child_socket = 3;

// --- the child's side -------------------------------------------------------------------------

// The child's address space: what it has now (its share of the parent's) and the budget.
void limit_memory(uint64_t budget)
{
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
        std::fclose(f);
    }
    if (pages <= 0) return; // no /proc: the budget's own checks remain
    const uint64_t now =
        static_cast<uint64_t>(pages) * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
    const uint64_t cap = now + budget + k_child_overhead;
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0) return;
    if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur <= cap) return;
    limit.rlim_cur = cap;
    setrlimit(RLIMIT_AS, &limit);
}

// Only the connection (on fd 3) and the standard error stay open, the standard input and output
// on /dev/null: a copy of another reader's socket (a viewer reading two series at once) would
// keep that reader's child from seeing its end. Both are moved above the standard three first
// (the parent may have started with one of those closed, making the socket or the memfd one of
// them). False if the standard error is not the memfd.
bool keep_only_connection(int socket_fd, int stderr_fd)
{
    const int sock = fcntl(socket_fd, F_DUPFD, 10);
    const int err = stderr_fd >= 0 ? fcntl(stderr_fd, F_DUPFD, 10) : -1;
    if (sock < 0) _exit(71);
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0) {
        dup2(null, STDIN_FILENO);
        dup2(null, STDOUT_FILENO);
    }
    const bool own_stderr = err >= 0 && dup2(err, STDERR_FILENO) == STDERR_FILENO;
    if (dup2(sock, k_child_socket) != k_child_socket) _exit(71);
    if (close_range(k_child_socket + 1, ~0u, 0) != 0) { // before Linux 5.9, or refused
        rlimit files{};
        const int top = getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < 65536
                            ? static_cast<int>(files.rlim_cur)
                            : 65536;
        for (int fd = k_child_socket + 1; fd < top; ++fd) close(fd);
    }
    return own_stderr;
}

// One request. The answer is sent after the hook: the fuzz harness's copy of the child's
// coverage is complete once the parent has it.
void serve(wire_writer& out, const std::string& folder, const volume_load_options& options,
           uint64_t budget)
{
    std::string file = "it", error;
    std::optional<volume> v;
    try {
        v = detail::read_dicom_series_here(folder, options, [&](const std::string& f) {
            file = f;
            out.value(detail::k_record_reading);
            out.text(f);
        });
    } catch (const volume_error& e) {
        error = e.what();
    } catch (const std::bad_alloc&) {
        error = folder + ": reading " + file + " needs more than the memory budget of " +
                memory_size_text(budget) + " (--max-memory)";
    } catch (const std::exception& e) {
        error = folder + ": " + e.what();
    }
    if (detail::dicom_hooks.after_request != nullptr) detail::dicom_hooks.after_request();
    if (v) {
        detail::send_volume(out, *v);
    } else {
        out.value(detail::k_record_error);
        out.text(error);
    }
}

// noexcept: nothing may unwind into the parent's code, on the parent's stack, in the child.
[[noreturn]] void run_child(int socket_fd, int stderr_fd, uint64_t budget, bool limited,
                            pid_t parent) noexcept
{
    try {
        // GDCM's assertion is the child's end, not a crash of the program's (a fuzzer's SIGABRT
        // handler would report it as its own); Ctrl-C and a stop are the parent's to handle.
        for (int sig : {SIGABRT, SIGINT, SIGTERM, SIGPIPE}) std::signal(sig, SIG_DFL);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        prctl(PR_SET_PDEATHSIG, SIGKILL); // no reader outlives the thread that started it
        if (getppid() != parent) _exit(72);
        if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
        const bool own_stderr = keep_only_connection(socket_fd, stderr_fd);
        if (limited) limit_memory(budget);
        wire_reader in{k_child_socket};
        wire_writer out{k_child_socket};
        for (;;) {
            const std::string folder = in.text();
            volume_load_options options;
            options.max_side = in.value<uint32_t>();
            options.series = in.text();
            if (!in.ok) break; // the parent closed its end: done
            // What this request writes on the standard error is what the parent reads if it
            // fails.
            if (own_stderr && ftruncate(STDERR_FILENO, 0) == 0) lseek(STDERR_FILENO, 0, SEEK_SET);
            if (detail::dicom_hooks.before_request != nullptr) detail::dicom_hooks.before_request();
            serve(out, folder, options, budget);
            if (!out.ok) break;
        }
    } catch (...) {
        _exit(70); // out of memory outside a request's reading
    }
    _exit(0); // no atexit handler, no stdio buffer of the parent's flushed twice
}

// --- the parent's side ------------------------------------------------------------------------

// What the child wrote on its standard error during the request (GDCM's assertion, a
// sanitizer's report), from its beginning: enough for the lines that say why it stopped.
std::string child_errors(int fd)
{
    if (fd < 0) return {};
    std::string text(16384, '\0');
    ssize_t n;
    do n = ::pread(fd, text.data(), text.size(), 0);
    while (n < 0 && errno == EINTR);
    text.resize(n > 0 ? static_cast<size_t>(n) : 0);
    return text;
}

// The first line of `errors` that holds `what`, from `what` on, shortened; empty if none.
std::string line_with(const std::string& errors, const char* what)
{
    const size_t at = errors.find(what);
    if (at == std::string::npos) return {};
    const size_t end = std::min(errors.find('\n', at), at + 200);
    return errors.substr(at, end - at);
}

// The first line the child wrote, shortened.
std::string first_line(const std::string& errors)
{
    const size_t start = errors.find_first_not_of("\n=");
    if (start == std::string::npos) return {};
    return errors.substr(start, std::min(errors.find('\n', start), start + 200) - start);
}

// Why a child that ended during a request did.
std::string why_it_ended(int status, const std::string& errors, uint64_t budget)
{
    if (status >= 0 && WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const std::string name = strsignal(sig);
        if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP || sig == SIGKILL)
            return "was stopped (" + name + ") before the series was read"; // Ctrl-C, a kill
        std::string why = sig == SIGABRT ? "made GDCM abort" : "made GDCM fail (" + name + ")";
        std::string said = detail::gdcm_assertion(errors);
        if (said.empty()) said = first_line(errors); // a check of glibc's, a terminate
        if (!said.empty()) why += " (" + said + ")";
        return why + ": the file is malformed";
    }
    if (detail::ran_out_of_memory(errors))
        return "needs more than the memory budget of " + memory_size_text(budget) +
               " (--max-memory)";
    const std::string sanitizer = line_with(errors, "SUMMARY: ");
    if (!sanitizer.empty()) return "made its reading process report an error (" + sanitizer + ")";
    if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) != 0)
        return "ended its reading process with status " + std::to_string(WEXITSTATUS(status)) +
               (WEXITSTATUS(status) == 70 ? " (out of memory)" : "");
    return "ended its reading process before it sent the volume";
}

} // namespace

namespace detail {

bool ran_out_of_memory(const std::string& child_errors)
{
    for (const char* report : {"AddressSanitizer: out of memory", "AddressSanitizer: out-of-memory",
                               "AddressSanitizer: allocator is out of memory",
                               "AddressSanitizer: requested allocation size",
                               "AddressSanitizer: allocation-size-too-big"})
        if (child_errors.find(report) != std::string::npos) return true;
    return false;
}

std::string gdcm_assertion(const std::string& child_errors)
{
    // glibc's "PROGRAM: FILE:LINE: FUNCTION: Assertion `EXPR' failed.", FILE one of GDCM's.
    size_t start = 0;
    while (start < child_errors.size()) {
        size_t end = child_errors.find('\n', start);
        if (end == std::string::npos) end = child_errors.size();
        const std::string line = child_errors.substr(start, end - start);
        const size_t at = line.find("Assertion `");
        if (at != std::string::npos && line.find("' failed.", at) != std::string::npos &&
            line.rfind("/gdcm", at) != std::string::npos)
            return line.substr(at, 200);
        start = end + 1;
    }
    return {};
}

void dicom_reader_process::start(bool limited)
{
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        throw volume_error(std::string("cannot connect to a process to read DICOM series (") +
                           std::strerror(errno) + ")");
    // A file, not a pipe, for the child's standard error: nothing to drain while it works.
    m_errors = memfd_create("revolver-dicom-stderr", MFD_CLOEXEC);
    m_budget = memory_budget(); // (the child reads no setting of the parent's)
    const pid_t parent = getpid();
    const pid_t child = fork();
    if (child < 0) {
        const int e = errno;
        close(fds[0]);
        close(fds[1]);
        stop();
        throw volume_error(std::string("cannot start a process to read DICOM series (") +
                           std::strerror(e) + ")");
    }
    if (child == 0) run_child(fds[1], m_errors, m_budget, limited, parent);
    close(fds[1]);
    m_child = child;
    m_socket = fds[0];
}

int dicom_reader_process::reap()
{
    if (m_socket >= 0) {
        // The child reads the end of its requests and exits, whatever other copy of this end
        // a fork elsewhere in the program holds.
        shutdown(m_socket, SHUT_RDWR);
        close(m_socket);
    }
    m_socket = -1;
    int status = -1;
    if (m_child > 0) {
        while (waitpid(m_child, &status, 0) < 0) {
            if (errno != EINTR) { // SIGCHLD ignored: the child was reaped, status unknown
                status = -1;
                break;
            }
        }
    }
    m_child = -1;
    return status;
}

void dicom_reader_process::stop()
{
    reap();
    if (m_errors >= 0) close(m_errors);
    m_errors = -1;
}

dicom_reader_process::~dicom_reader_process()
{
    stop();
}

volume dicom_reader_process::read(const std::string& folder, const volume_load_options& options)
{
    const auto ask = [&] {
        wire_writer request{m_socket};
        request.text(folder);
        request.value(options.max_side);
        request.text(options.series);
        return request.ok;
    };
    // None yet, or it has gone since the last request. A resample's read (a larger side) is
    // not held to the budget, as the other readers' are not (volume_file_support.cpp).
    if (m_child <= 0 || !ask()) {
        stop();
        start(options.max_side <= k_max_side);
        if (!ask()) ended(folder, "", false);
    }
    wire_reader in{m_socket};
    std::string file;
    try {
        while (in.ok) {
            const auto kind = in.value<char>();
            if (!in.ok) break;
            if (kind == k_record_reading) {
                file = in.text();
            } else if (kind == k_record_error) {
                std::string error = in.text();
                if (in.ok) throw volume_error(error);
            } else if (kind == k_record_volume) {
                volume v;
                if (receive_volume(in, v, options.max_side)) return v;
                if (in.ok) ended(folder, file, true);
            } else {
                ended(folder, file, true);
            }
        }
    } catch (const volume_error&) {
        throw; // the child's answer: it waits for the next request
    } catch (...) {
        // This process could not take the answer (out of memory): the child is mid-record.
        if (m_child > 0) kill(m_child, SIGKILL);
        stop();
        throw;
    }
    ended(folder, file, false);
}

void dicom_reader_process::ended(const std::string& folder, const std::string& file, bool garbled)
{
    if (m_child > 0 && garbled) kill(m_child, SIGKILL);
    const uint64_t budget = m_budget;
    const int status = reap();
    const std::string errors = child_errors(m_errors);
    stop();
    if (dicom_hooks.ended != nullptr) dicom_hooks.ended(status, errors);
    // A sanitizer build's report (other than running out of memory) is shown whole: it is a
    // defect to fix, not a file to refuse.
    if (!ran_out_of_memory(errors) && errors.find("Sanitizer") != std::string::npos)
        std::fprintf(stderr, "%s", errors.c_str());
    throw volume_error(folder + ": reading " + (file.empty() ? std::string("it") : file) +
                       (garbled ? ": the reading process sent what is not a volume"
                                : " " + why_it_ended(status, errors, budget)));
}

} // namespace detail

volume load_dicom_series(const std::string& folder, const volume_load_options& options)
{
    detail::dicom_reader_process reader;
    return reader.read(folder, options);
}

} // namespace rv::host
