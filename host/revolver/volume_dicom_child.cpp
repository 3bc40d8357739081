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
#include <linux/close_range.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "memory_budget.h"
#include "volume_dicom_reader.h"

// Sanitizer builds: a sanitizer's report in the child ends the child (status 1), and is not a
// crash of the fuzzer whose death callback it inherited (weak: absent in other builds).
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace rv::host {

detail::dicom_child_hooks detail::dicom_hooks;

namespace {

// Records from the child: a byte saying what follows, then its fields. A request to the child
// is the folder, the largest side and the series.
constexpr char k_reading = 'F'; // a file name: the child is about to read that file
constexpr char k_error = 'E';   // a volume_error's message
constexpr char k_volume = 'V';  // the volume
// What the child may need beside the budget: GDCM's work on one file (its data set, a frame, a
// codec's buffers) and the stack; its dictionaries and the code are already in its share of the
// parent's address space.
constexpr uint64_t k_child_overhead = uint64_t{64} << 20;
constexpr uint32_t k_max_text = 1u << 20;

// Both ends write whole fields; false once the other end has gone. MSG_NOSIGNAL: a child that
// died is an error to report, not the parent's SIGPIPE.
bool send_all(int fd, const void* data, size_t size)
{
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<size_t>(n);
    }
    return true;
}

struct writer {
    int fd;
    bool ok = true;
    void bytes(const void* data, size_t size) { ok = ok && send_all(fd, data, size); }
    template <class T>
    void value(const T& v)
    {
        bytes(&v, sizeof v);
    }
    void text(const std::string& s)
    {
        const auto n = static_cast<uint32_t>(std::min<size_t>(s.size(), k_max_text));
        value(n);
        bytes(s.data(), n);
    }
};

struct reader {
    int fd;
    bool ok = true; // false once the stream ended early or held what it may not
    void bytes(void* data, size_t size)
    {
        char* p = static_cast<char*>(data);
        while (ok && size > 0) {
            const ssize_t n = ::recv(fd, p, size, 0);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                ok = false;
                break;
            }
            p += n;
            size -= static_cast<size_t>(n);
        }
    }
    template <class T>
    T value()
    {
        T v{};
        bytes(&v, sizeof v);
        return v;
    }
    std::string text()
    {
        const auto n = value<uint32_t>();
        if (!ok || n > k_max_text) {
            ok = false;
            return {};
        }
        std::string s(n, '\0');
        bytes(s.data(), n);
        return s;
    }
};

// --- the child's side -------------------------------------------------------------------------

void send_volume(writer& out, const volume& v)
{
    out.value(k_volume);
    for (uint32_t d : v.dims) out.value(d);
    out.value(static_cast<uint8_t>(v.file_type));
    out.value(v.voxel_bytes);
    out.value(v.value_offset);
    for (double s : v.spacing) out.value(s);
    out.value(v.slope);
    out.value(v.intercept);
    out.text(v.format);
    out.text(v.orientation);
    out.value(static_cast<uint8_t>(v.has_directions));
    for (const auto& d : v.directions)
        for (double c : d) out.value(c);
    out.text(v.directions_note);
    out.text(v.stored_from);
    out.text(v.series);
    out.value(static_cast<uint64_t>(v.voxels.size()));
    out.bytes(v.voxels.data(), v.voxels.size());
}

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

// One request: the series read and sent, or its error.
void serve(writer& out, const std::string& folder, const volume_load_options& options,
           uint64_t budget)
{
    std::string file = "it";
    try {
        const volume v = detail::read_dicom_series_here(folder, options, [&](const std::string& f) {
            file = f;
            out.value(k_reading);
            out.text(f);
        });
        send_volume(out, v);
    } catch (const volume_error& e) {
        out.value(k_error);
        out.text(e.what());
    } catch (const std::bad_alloc&) {
        out.value(k_error);
        out.text(folder + ": reading " + file + " needs more than the memory budget of " +
                 memory_size_text(budget) + " (--max-memory)");
    } catch (const std::exception& e) {
        out.value(k_error);
        out.text(folder + ": " + e.what());
    }
}

[[noreturn]] void run_child(int fd, int stderr_fd, uint64_t budget)
{
    // GDCM's assertion is the child's end, not a crash of the program's (a fuzzer's SIGABRT
    // handler would report it as its own); Ctrl-C and a stop are the parent's to handle.
    std::signal(SIGABRT, SIG_DFL);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    std::signal(SIGPIPE, SIG_DFL);
    if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
    if (stderr_fd >= 0) dup2(stderr_fd, STDERR_FILENO); // GDCM's assertion text, for the parent
    // Only the connection stays open: a copy of another reader's socket (a viewer reading two
    // series at once) would keep that reader's child from seeing its end.
    if (fd != 3) {
        dup2(fd, 3);
        fd = 3;
    }
    close_range(4, ~0u, 0);
    limit_memory(budget);
    reader in{fd};
    writer out{fd};
    for (;;) {
        const std::string folder = in.text();
        volume_load_options options;
        options.max_side = in.value<uint32_t>();
        options.series = in.text();
        if (!in.ok) break; // the parent closed its end: done
        // What this request writes on the standard error is what the parent reads if it fails.
        if (stderr_fd >= 0 && ftruncate(STDERR_FILENO, 0) == 0) lseek(STDERR_FILENO, 0, SEEK_SET);
        if (detail::dicom_hooks.before_request != nullptr) detail::dicom_hooks.before_request();
        serve(out, folder, options, budget);
        if (detail::dicom_hooks.after_request != nullptr) detail::dicom_hooks.after_request();
        if (!out.ok) break;
    }
    _exit(0); // no atexit handler, no stdio buffer of the parent's flushed twice
}

// --- the parent's side ------------------------------------------------------------------------

// The volume the child sent, checked as any file's header is before its voxels are allocated.
bool receive_volume(reader& in, volume& v, uint32_t max_side)
{
    for (uint32_t& d : v.dims) d = in.value<uint32_t>();
    const auto type = in.value<uint8_t>();
    v.voxel_bytes = in.value<unsigned>();
    v.value_offset = in.value<decltype(v.value_offset)>();
    for (double& s : v.spacing) s = in.value<double>();
    v.slope = in.value<double>();
    v.intercept = in.value<double>();
    v.format = in.text();
    v.orientation = in.text();
    v.has_directions = in.value<uint8_t>() != 0;
    for (auto& d : v.directions)
        for (double& c : d) c = in.value<double>();
    v.directions_note = in.text();
    v.stored_from = in.text();
    v.series = in.text();
    const auto size = in.value<uint64_t>();
    if (!in.ok || type > static_cast<uint8_t>(voxel_type::i16) ||
        (v.voxel_bytes != 1 && v.voxel_bytes != 2))
        return false;
    v.file_type = static_cast<voxel_type>(type);
    uint64_t count = v.voxel_bytes;
    for (uint32_t d : v.dims) {
        if (d == 0 || d > max_side) return false;
        count *= d;
    }
    if (size != count) return false;
    v.voxels.resize(size);
    in.bytes(v.voxels.data(), size);
    return in.ok;
}

// What the child wrote on its standard error during the request (GDCM's assertion, a
// sanitizer's report), from its beginning: enough for the lines that say why it stopped.
std::string child_errors(int fd)
{
    if (fd < 0 || lseek(fd, 0, SEEK_SET) != 0) return {};
    std::string text(16384, '\0');
    const ssize_t n = ::read(fd, text.data(), text.size());
    text.resize(n > 0 ? static_cast<size_t>(n) : 0);
    return text;
}

// The line of the child's errors that says why GDCM stopped (glibc's "...: Assertion `...'
// failed."), shortened; empty if there is none.
std::string assertion_in(const std::string& errors)
{
    const size_t at = errors.find("Assertion");
    if (at == std::string::npos) return {};
    const size_t end = std::min(errors.find('\n', at), at + 200);
    return errors.substr(at, end - at);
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
        const std::string assertion = assertion_in(errors);
        if (!assertion.empty()) why += " (" + assertion + ")";
        return why + ": the file is malformed";
    }
    if (detail::ran_out_of_memory(errors))
        return "needs more than the memory budget of " + memory_size_text(budget) +
               " (--max-memory)";
    if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) != 0)
        return "ended its reading process with status " + std::to_string(WEXITSTATUS(status)) +
               " (out of memory?)";
    return "ended its reading process before it sent the volume";
}

} // namespace

namespace detail {

bool ran_out_of_memory(const std::string& child_errors)
{
    return child_errors.find("AddressSanitizer: out-of-memory") != std::string::npos ||
           child_errors.find("AddressSanitizer: allocator is out of memory") != std::string::npos ||
           child_errors.find("AddressSanitizer: allocation-size-too-big") != std::string::npos;
}

void dicom_reader_process::start()
{
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        throw volume_error(std::string("cannot connect to a process to read DICOM series (") +
                           std::strerror(errno) + ")");
    // A file, not a pipe, for the child's standard error: nothing to drain while it works.
    m_errors = memfd_create("revolver-dicom-stderr", MFD_CLOEXEC);
    m_budget = memory_budget(); // (the child reads no setting of the parent's)
    const pid_t child = fork();
    if (child < 0) {
        const int e = errno;
        close(fds[0]);
        close(fds[1]);
        stop();
        throw volume_error(std::string("cannot start a process to read DICOM series (") +
                           std::strerror(e) + ")");
    }
    if (child == 0) {
        close(fds[0]);
        run_child(fds[1], m_errors, m_budget);
    }
    close(fds[1]);
    m_child = child;
    m_socket = fds[0];
}

int dicom_reader_process::stop()
{
    if (m_socket >= 0) close(m_socket); // the child reads the end of its requests and exits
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
    if (m_errors >= 0) close(m_errors);
    m_errors = -1;
    return status;
}

dicom_reader_process::~dicom_reader_process()
{
    stop();
}

volume dicom_reader_process::read(const std::string& folder, const volume_load_options& options)
{
    writer request{m_socket};
    if (m_child > 0) {
        request.text(folder);
        request.value(options.max_side);
        request.text(options.series);
    }
    if (m_child <= 0 || !request.ok) { // none yet, or it has gone since the last request
        stop();
        start();
        request = writer{m_socket};
        request.text(folder);
        request.value(options.max_side);
        request.text(options.series);
    }
    reader in{m_socket};
    std::string file;
    bool garbled = false; // the child sent what it may not (a fault of ours, not the file's)
    while (request.ok && in.ok) {
        const auto kind = in.value<char>();
        if (!in.ok) break;
        if (kind == k_reading) {
            file = in.text();
        } else if (kind == k_error) {
            std::string error = in.text();
            if (in.ok) throw volume_error(error);
        } else if (kind == k_volume) {
            volume v;
            if (receive_volume(in, v, options.max_side)) return v;
            garbled = in.ok;
            in.ok = false;
        } else {
            garbled = true;
            in.ok = false;
        }
    }
    // The child ended (or sent what it may not: it is ended too).
    if (m_child > 0) kill(m_child, SIGKILL);
    const std::string errors = child_errors(m_errors);
    const uint64_t budget = m_budget;
    const int status = stop();
    if (dicom_hooks.ended != nullptr) dicom_hooks.ended(status, errors);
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
