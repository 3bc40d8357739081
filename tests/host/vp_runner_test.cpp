// SPDX-License-Identifier: MIT
// The standalone runner (revolver vp --listen) against clients that break its protocol
// (docs/vp-protocol.md): each bad message is refused or its client dropped, and the platform
// serves the next client as if nothing happened; its report counts what it refused.
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "revolver/revolver_socket_hal.h"
#include "revolver/revolver_vp_protocol.h"
#include "rv_socket_address.h"
#include "rv_vp_wire.h"
#include "support/vp_runner.h"

namespace {

using rv::test::vp_runner;

// A client that speaks raw bytes to the runner.
class raw_client {
public:
    explicit raw_client(const std::string& address)
    {
        rv_socket_address a;
        if (rv_socket_address_parse(address.c_str(), &a, nullptr, 0) == 0)
            m_fd = rv_socket_connect(&a, address.c_str(), nullptr, 0);
        // A runner that stops answering fails the test in 10 s instead of hanging it.
        const timeval limit{10, 0};
        if (m_fd >= 0) setsockopt(m_fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    }
    ~raw_client()
    {
        if (m_fd >= 0) close(m_fd);
    }
    bool connected() const { return m_fd >= 0; }
    void send_bytes(const std::vector<unsigned char>& b)
    {
        ASSERT_EQ(send(m_fd, b.data(), b.size(), MSG_NOSIGNAL), static_cast<ssize_t>(b.size()));
    }
    void request(uint32_t op, uint32_t address, uint32_t value, uint32_t length, size_t payload = 0)
    {
        std::vector<unsigned char> b(RV_VP_HEADER_BYTES + payload, 0xA5);
        const rv_vp_words w{{op, address, value, length}};
        rv_vp_encode(&w, b.data());
        send_bytes(b);
    }
    // The reply's status and value (its payload read and kept); false at the connection's end.
    bool reply(int32_t& status, uint32_t& value)
    {
        unsigned char h[RV_VP_HEADER_BYTES];
        if (!read_exactly(h, sizeof h)) return false;
        const rv_vp_words w = rv_vp_decode(h);
        status = static_cast<int32_t>(w.w[0]);
        value = w.w[1];
        payload.resize(w.w[2]);
        return read_exactly(payload.data(), payload.size());
    }
    int32_t status_of(uint32_t op, uint32_t address, uint32_t value, uint32_t length,
                      size_t payload_bytes = 0)
    {
        request(op, address, value, length, payload_bytes);
        int32_t status = 99;
        uint32_t v = 0;
        return reply(status, v) ? status : 99;
    }
    bool closed_by_runner()
    {
        unsigned char b;
        return recv(m_fd, &b, 1, 0) == 0;
    }
    std::vector<unsigned char> payload;

private:
    bool read_exactly(unsigned char* p, size_t n)
    {
        for (size_t done = 0; done < n;) {
            const ssize_t r = recv(m_fd, p + done, n - done, 0);
            if (r <= 0) return false;
            done += static_cast<size_t>(r);
        }
        return true;
    }
    int m_fd = -1;
};

void hello(raw_client& c)
{
    ASSERT_EQ(c.status_of(RV_VP_OP_HELLO, 0, RV_VP_PROTOCOL_VERSION, 0), RV_HAL_OK);
}

// The platform still serves the driver whole: open, upload, LUT, a frame.
void driver_renders(const std::string& address)
{
    rv_socket_hal* port = nullptr;
    char error[256] = "";
    ASSERT_EQ(rv_socket_hal_connect(address.c_str(), &port, error, sizeof error), 0) << error;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, rv_socket_hal_port(port)), RV_OK);
    const rv_volume_desc desc{4, 4, 4, RV_VOXEL_U8};
    const std::vector<uint8_t> v(64, 200);
    EXPECT_EQ(rv_upload_volume(dev, &desc, v.data(), v.size()), RV_OK);
    std::vector<rv_lut_entry> lut(256, rv_lut_entry{0.5f, 0.5f, 0.5f, 0.5f, 1.0f});
    EXPECT_EQ(rv_load_lut(dev, lut.data(), lut.size()), RV_OK);
    rv_view view = RV_VIEW_INIT;
    view.projection = RV_PARALLEL;
    view.eye[0] = view.eye[1] = view.center[0] = view.center[1] = view.center[2] = 2;
    view.eye[2] = -5;
    view.up[1] = 1;
    view.view_height = 4;
    view.width = view.height = 4;
    EXPECT_EQ(rv_set_view(dev, &view), RV_OK);
    EXPECT_EQ(rv_render_start(dev), RV_OK);
    EXPECT_EQ(rv_wait(dev, 1000000), RV_OK);
    std::vector<float> frame(64);
    EXPECT_EQ(rv_read_frame(dev, frame.data(), frame.size()), RV_OK);
    EXPECT_NEAR(frame[3], 1.0 - 0.5 * 0.5 * 0.5 * 0.5, 1e-6) << "4 samples of opacity 0.5";
    rv_close(dev);
    rv_socket_hal_close(port);
}

TEST(VpRunner, MalformedMessagesAreRefusedAndThePlatformServesOn)
{
    vp_runner runner({"--message-timeout-ms", "1000", "--report", "REPORT"});
    {
        raw_client c(runner.address()); // a truncated header, then gone
        ASSERT_TRUE(c.connected());
        c.send_bytes({1, 0, 0, 0, 0, 0, 0});
    }
    {
        raw_client c(runner.address()); // no HELLO first: refused and closed
        EXPECT_EQ(c.status_of(RV_VP_OP_READ32, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, 0, 0),
                  RV_VP_REFUSED_HELLO);
        EXPECT_TRUE(c.closed_by_runner());
    }
    {
        raw_client c(runner.address()); // another protocol version
        EXPECT_EQ(c.status_of(RV_VP_OP_HELLO, 0, 99, 0), RV_VP_REFUSED_HELLO);
        EXPECT_TRUE(c.closed_by_runner());
    }
    {
        raw_client c(runner.address());
        hello(c);
        // An unknown operation: its payload skipped, the stream still in step.
        EXPECT_EQ(c.status_of(77, 0, 0, 24, 24), RV_VP_REFUSED_OP);
        uint32_t id = 0;
        int32_t st = 0;
        c.request(RV_VP_OP_READ32, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, 0, 0);
        ASSERT_TRUE(c.reply(st, id));
        EXPECT_EQ(st, RV_HAL_OK);
        EXPECT_EQ(id, RV_ID_VALUE);
        // Addresses outside the host windows, and a block that runs past the frame window.
        EXPECT_EQ(c.status_of(RV_VP_OP_READ32, 0x60000000u, 0, 0), RV_VP_REFUSED_ADDRESS);
        EXPECT_EQ(c.status_of(RV_VP_OP_WRITE_BLOCK, 0x60000000u, 0, 16, 16), RV_VP_REFUSED_ADDRESS);
        EXPECT_EQ(
            c.status_of(RV_VP_OP_READ_BLOCK, RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE - 16, 0, 32),
            RV_VP_REFUSED_ADDRESS);
        EXPECT_EQ(c.status_of(RV_VP_OP_READ32, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, 0, 0), RV_HAL_OK);
        // A length the runner will not allocate: refused, and the connection closed.
        EXPECT_EQ(c.status_of(RV_VP_OP_WRITE_BLOCK, RV_HOST_STREAM_BASE, 0, 0xFFFFFFF0u),
                  RV_VP_REFUSED_LENGTH);
        EXPECT_TRUE(c.closed_by_runner());
    }
    {
        raw_client c(runner.address()); // gone mid-payload
        hello(c);
        c.request(RV_VP_OP_WRITE_BLOCK, RV_HOST_STREAM_BASE, 0, 1000, 10);
    }
    {
        raw_client c(runner.address()); // stalls mid-header past the message timeout
        hello(c);
        c.send_bytes({2, 0, 0, 0});
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        EXPECT_TRUE(c.closed_by_runner());
    }
    {
        raw_client c(runner.address()); // connects and sends nothing: must not hold the device
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        EXPECT_TRUE(c.closed_by_runner());
    }
    driver_renders(runner.address());
    {
        // While one client is served, a second is refused as busy; the first goes on.
        raw_client first(runner.address());
        hello(first);
        rv_socket_hal* port = nullptr;
        char error[256] = "";
        EXPECT_EQ(rv_socket_hal_connect(runner.address().c_str(), &port, error, sizeof error), -1);
        EXPECT_EQ(port, nullptr);
        EXPECT_NE(std::string(error).find("serves another client"), std::string::npos) << error;
        EXPECT_EQ(first.status_of(RV_VP_OP_READ32, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, 0, 0),
                  RV_HAL_OK);
    }
    ASSERT_TRUE(runner.alive());
    EXPECT_EQ(runner.stop(SIGTERM), 0) << runner.stderr_text();
    const std::string& out = runner.stdout_text();
    EXPECT_NE(out.find("stopped by SIGTERM"), std::string::npos) << out;
    EXPECT_NE(out.find("transactions per unit:"), std::string::npos) << out;
    std::ifstream in(runner.folder() / "REPORT");
    ASSERT_TRUE(in) << "the report file";
    const auto r = nlohmann::json::parse(in);
    EXPECT_EQ(r["refused"]["unknown operation"], 1);
    EXPECT_EQ(r["refused"]["address out of range"], 3);
    EXPECT_EQ(r["refused"]["bad length"], 1);
    EXPECT_EQ(r["refused"]["no hello or another version"], 2);
    EXPECT_EQ(r["clients_refused_busy"], 1);
    EXPECT_EQ(r["clients_dropped"], 4) << "truncated header, gone mid-payload, stalled, idle";
    EXPECT_GT(r["requests"]["wait_irq"].get<int>(), 0);
    EXPECT_GT(r["simulated_ps"].get<double>(), 0);
}

TEST(VpRunner, ServesTcpOnLoopbackAndStopsAfterItsClientsWithTheTrace)
{
    vp_runner runner({"--clients", "1", "--trace", "t.json", "--nodes", "8"}, "127.0.0.1:0");
    EXPECT_EQ(runner.address().rfind("127.0.0.1:", 0), 0u) << runner.address();
    EXPECT_NE(runner.address(), "127.0.0.1:0") << "the port chosen is printed";
    driver_renders(runner.address());
    EXPECT_EQ(runner.stop(0), 0) << "stops by itself after one client; " << runner.stderr_text();
    EXPECT_NE(runner.stdout_text().find("transactions recorded, written to t.json"),
              std::string::npos)
        << runner.stdout_text();
    std::ifstream in(runner.folder() / "t.json");
    ASSERT_TRUE(in) << "the trace file";
    const auto t = nlohmann::json::parse(in);
    EXPECT_GT(t["traceEvents"].size(), 10u);
}

// Runs revolver with args; its exit code, stderr into err.
int run_revolver(const std::string& args, std::string& err)
{
    const std::string log = testing::TempDir() + "rv_vp_err.txt";
    // Under `timeout`: a runner that should have refused but serves fails the test in a minute
    // instead of hanging it.
    const int status = std::system(
        ("timeout 60 " + std::string(RV_REVOLVER_EXE) + " " + args + " > /dev/null 2> " + log)
            .c_str());
    std::ifstream in(log);
    err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(VpRunner, RefusesWhatItCannotServeAndTouchesNothing)
{
    std::string err;
    EXPECT_EQ(run_revolver("vp --listen bogus", err), 1);
    EXPECT_NE(err.find("expected unix:PATH or HOST:PORT"), std::string::npos) << err;
    EXPECT_EQ(run_revolver("vp --listen 10.1.2.3:5000", err), 1);
    EXPECT_NE(err.find("only loopback"), std::string::npos) << err;
    EXPECT_EQ(run_revolver("vp --listen 127.0.0.1:70000", err), 1);
    EXPECT_NE(err.find("port"), std::string::npos) << err;

    vp_runner first;
    const std::string file = (first.folder() / "a-file").string();
    std::ofstream(file) << "keep me";
    EXPECT_EQ(run_revolver("vp --listen unix:" + file, err), 1);
    EXPECT_NE(err.find("not a socket"), std::string::npos) << err;
    std::ifstream kept(file);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "keep me");
    EXPECT_EQ(run_revolver("vp --listen " + first.address(), err), 1);
    EXPECT_NE(err.find("another runner is listening"), std::string::npos) << err;
    EXPECT_EQ(run_revolver("vp --listen unix:" + (first.folder() / "b").string() + " --trace " +
                               file + "/t.json",
                           err),
              1);
    EXPECT_NE(err.find("is not a folder"), std::string::npos) << err;
    EXPECT_TRUE(first.alive());
    driver_renders(first.address()); // the first runner unharmed
}

// Reads a program's stdout; its exit code into code.
std::string output_of(const std::string& cmd, int& code)
{
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    if (p == nullptr) return out;
    char b[512];
    while (std::fgets(b, sizeof b, p) != nullptr) out += b;
    const int status = pclose(p);
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

// The C example firmware, a process with the driver library only, renders through the runner
// the frame the in-process example renders: the same figures, to the last printed digit.
TEST(VpRunner, TheFirmwareExampleRendersAsInProcess)
{
    vp_runner runner;
    int code = -1;
    const std::string over = output_of(std::string(RV_FIRMWARE_EXE) + " " + runner.address(), code);
    EXPECT_EQ(code, 0) << over;
    const std::string local = output_of(RV_RENDER_MINIMAL_EXE, code);
    EXPECT_EQ(code, 0) << local;
    const size_t a = over.find("(frame "), b = local.find("; frame ");
    ASSERT_NE(a, std::string::npos) << over;
    ASSERT_NE(b, std::string::npos) << local;
    EXPECT_EQ(over.substr(a + 1), local.substr(b + 2));
    EXPECT_NE(over.find("4096 rays"), std::string::npos) << over;
}

TEST(SocketHal, ConnectFailuresSayWhy)
{
    rv_socket_hal* port = reinterpret_cast<rv_socket_hal*>(1);
    char error[256] = "";
    EXPECT_EQ(rv_socket_hal_connect("unix:/nonexistent/vp.sock", &port, error, sizeof error), -1);
    EXPECT_EQ(port, nullptr);
    EXPECT_NE(std::string(error).find("cannot connect to unix:/nonexistent/vp.sock"),
              std::string::npos)
        << error;
    EXPECT_EQ(rv_socket_hal_connect("localhost:x", &port, error, sizeof error), -1);
    EXPECT_NE(std::string(error).find("port"), std::string::npos) << error;
    EXPECT_EQ(rv_socket_hal_connect(nullptr, &port, error, sizeof error), -1);
    EXPECT_EQ(rv_socket_hal_connect("unix:", &port, nullptr, 0), -1);
    EXPECT_EQ(rv_socket_hal_port(nullptr), nullptr);
    rv_socket_hal_close(nullptr);
}

} // namespace
