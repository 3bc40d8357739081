// SPDX-License-Identifier: MIT
// `revolver vp --listen unix:...` as a child process for tests: started in a folder of its own,
// ready once it prints its "listening on" line; stopped with a signal, its exit status, stdout
// and stderr kept for assertions.
#ifndef RV_TESTS_SUPPORT_VP_RUNNER_H
#define RV_TESTS_SUPPORT_VP_RUNNER_H

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef RV_REVOLVER_EXE
#error "RV_REVOLVER_EXE: the revolver program's path (tests/CMakeLists.txt)"
#endif

extern char** environ;

namespace rv::test {

class vp_runner {
public:
    // Starts `revolver vp --listen <listen> <extra...>` (by default unix:<its folder>/vp.sock)
    // and waits for it to listen; address() is then the address it printed.
    explicit vp_runner(const std::vector<std::string>& extra = {}, std::string listen = "")
    {
        static int serial = 0;
        m_dir = std::filesystem::temp_directory_path() /
                ("rv_vp_" + std::to_string(::getpid()) + "_" + std::to_string(++serial));
        std::filesystem::create_directories(m_dir);
        if (listen.empty()) listen = "unix:" + (m_dir / "vp.sock").string();
        std::vector<std::string> args = {RV_REVOLVER_EXE, "vp", "--listen", listen};
        args.insert(args.end(), extra.begin(), extra.end());
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);

        int out[2];
        if (pipe(out) != 0) throw std::runtime_error("pipe failed");
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, out[1], 1);
        posix_spawn_file_actions_addclose(&fa, out[0]);
        // In its folder: relative output paths (--report, --trace) land there.
        posix_spawn_file_actions_addchdir_np(&fa, m_dir.c_str());
        const std::string err = (m_dir / "stderr.txt").string();
        posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int r = posix_spawn(&m_pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&fa);
        close(out[1]);
        m_out = out[0];
        if (r != 0) {
            m_pid = -1;
            cleanup();
            throw std::runtime_error("cannot start " + args[0]);
        }
        // Ready when the first line arrives (the platform is built and listening); a runner
        // that does not get there within a minute is stopped and the test fails.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (m_stdout.find('\n') == std::string::npos) {
            if (std::chrono::steady_clock::now() > deadline || (!read_some(1000) && !alive())) {
                const std::string why = "the runner did not start: " + m_stdout + stderr_text();
                stop(SIGKILL);
                cleanup();
                throw std::runtime_error(why);
            }
        }
        const std::string mark = "listening on ";
        const size_t at = m_stdout.find(mark);
        if (at == std::string::npos) throw std::runtime_error("unexpected: " + m_stdout);
        m_address = m_stdout.substr(at + mark.size());
        m_address = m_address.substr(0, m_address.find(' '));
    }
    ~vp_runner()
    {
        if (m_pid > 0) stop();
        cleanup();
    }
    vp_runner(const vp_runner&) = delete;
    vp_runner& operator=(const vp_runner&) = delete;

    const std::string& address() const { return m_address; }
    std::filesystem::path folder() const { return m_dir; }
    // True while the process runs.
    bool alive() { return m_pid > 0 && !reaped(false); }
    // Sends sig (0: none, the runner stops by itself) and waits; the exit code (128 + signal
    // if a signal ended it). stdout() then holds everything it printed.
    int stop(int sig = SIGTERM)
    {
        if (m_pid <= 0) return m_exit;
        if (sig != 0 && m_exit < 0) kill(m_pid, sig);
        // Its output to the end; a runner that does not stop within a minute is killed (and
        // the test then sees 128 + SIGKILL), so a hung runner fails the test, not the suite.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!reaped(false)) {
            if (std::chrono::steady_clock::now() > deadline) {
                kill(m_pid, SIGKILL);
                reaped(true);
                break;
            }
            if (!read_some(100)) usleep(10000);
        }
        while (read_some(0)) {
        }
        m_pid = -1;
        return m_exit;
    }
    const std::string& stdout_text() const { return m_stdout; }
    std::string stderr_text() const
    {
        std::ifstream in(m_dir / "stderr.txt");
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

private:
    void cleanup()
    {
        if (m_out >= 0) close(m_out);
        m_out = -1;
        std::error_code ignored;
        std::filesystem::remove_all(m_dir, ignored);
    }

    // Whether the process has ended (waiting for it if block); its exit code into m_exit.
    bool reaped(bool block)
    {
        if (m_exit >= 0) return true;
        int status = 0;
        if (waitpid(m_pid, &status, block ? 0 : WNOHANG) != m_pid) return false;
        m_exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return true;
    }

    // Reads what stdout has within timeout_ms; false at its end (or on the timeout).
    bool read_some(int timeout_ms)
    {
        pollfd p{m_out, POLLIN, 0};
        if (poll(&p, 1, timeout_ms) <= 0) return false;
        char b[4096];
        const ssize_t n = read(m_out, b, sizeof b);
        if (n <= 0) return false;
        m_stdout.append(b, static_cast<size_t>(n));
        return true;
    }

    std::filesystem::path m_dir;
    std::string m_address, m_stdout;
    pid_t m_pid = -1;
    int m_out = -1;
    int m_exit = -1;
};

} // namespace rv::test

#endif
