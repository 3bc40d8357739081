// SPDX-License-Identifier: MIT
// The fixture of the command-line tests: a temporary folder per test, a small scene, and the
// revolver program run with its exit code and stderr.
#ifndef RV_TESTS_HOST_CLI_FIXTURE_H
#define RV_TESTS_HOST_CLI_FIXTURE_H

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace rv_test_cli {

namespace fs = std::filesystem;
using nlohmann::json;

class Cli : public testing::Test {
protected:
    void SetUp() override
    {
        m_dir = fs::temp_directory_path() /
                ("rv_cli_" + std::to_string(::getpid()) + "_" +
                 testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    static json small_scene()
    {
        return json::parse(R"({
            "volume": {"phantom": "shepp-logan", "dims": [24, 20, 16]},
            "model": "continuous",
            "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 0.9, 0.8, 0.2]]},
            "camera": {"eye": [36, -16, 22], "center": [12, 10, 8], "up": [0, 0, 1],
                       "fov_deg": 40, "width": 20, "height": 16}
        })");
    }
    std::string path(const std::string& name) const { return (m_dir / name).string(); }
    // A file's whole text ("" if it cannot be read).
    static std::string read_text(const fs::path& p)
    {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    // What the last run() printed on standard output.
    std::string stdout_text() const { return read_text(m_dir / "stdout.txt"); }
    std::string write_scene(const std::string& name, const std::string& text)
    {
        std::ofstream(path(name)) << text;
        return path(name);
    }
    // Runs revolver with `args`; returns the exit code, stderr in m_err.
    int run(const std::string& args)
    {
        const std::string cmd = std::string(RV_REVOLVER_EXE) + " " + args + " > " +
                                path("stdout.txt") + " 2> " + path("stderr.txt");
        const int status = std::system(cmd.c_str());
        std::ifstream e(path("stderr.txt"));
        std::stringstream s;
        s << e.rdbuf();
        m_err = s.str();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    // A failing render: exit 1, the message names `needle`, no output (not even partial).
    void expect_failure(const std::string& scene_path, const std::string& needle)
    {
        const std::string out = path("out.exr"), png = path("out.png"), rep = path("r.json");
        EXPECT_EQ(run("render " + scene_path + " -o " + out + " --png " + png + " --report " + rep),
                  1)
            << m_err;
        EXPECT_NE(m_err.find(needle), std::string::npos) << "stderr: " << m_err;
        for (const auto& entry : fs::directory_iterator(m_dir)) {
            const std::string name = entry.path().filename().string();
            EXPECT_TRUE(name.find("out.") != 0 && name.find("r.json") != 0)
                << "left behind: " << name;
        }
    }
    fs::path m_dir;
    std::string m_err;
};

} // namespace rv_test_cli

#endif
