// SPDX-License-Identifier: MIT
// `revolver export`: the volume it writes is what the machine renders (a scene reading the file
// renders the same image as the scene that generated it), and the setup holds the driver's view,
// mode and sampled LUT.
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "host/cli_fixture.h"

namespace {

using namespace rv_test_cli;

std::vector<char> bytes_of(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST_F(Cli, ExportWritesTheVolumeAndTheDriversSetup)
{
    json d = small_scene();
    d["datapath"] = {{"opacity_correction", true}};
    const std::string scene = write_scene("s.json", d.dump());
    ASSERT_EQ(
        run("export " + scene + " --volume " + path("v.nrrd") + " --setup " + path("setup.json")),
        0)
        << m_err;

    // The same scene reading the exported file renders the same pixels.
    d["volume"] = {{"file", path("v.nrrd")}};
    const std::string from_file = write_scene("f.json", d.dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("a.exr")), 0) << m_err;
    ASSERT_EQ(run("render " + from_file + " -o " + path("b.exr")), 0) << m_err;
    ASSERT_EQ(run("compare " + path("a.exr") + " " + path("b.exr")), 0) << m_err;
    EXPECT_TRUE(json::parse(std::ifstream(path("stdout.txt")))["identical"].get<bool>());
    const std::vector<char> nrrd = bytes_of(path("v.nrrd"));
    ASSERT_GT(nrrd.size(), 24u * 20 * 16);
    EXPECT_EQ(std::string(nrrd.begin(), nrrd.begin() + 8), "NRRD0004");

    const json s = json::parse(std::ifstream(path("setup.json")));
    EXPECT_EQ(s["volume"]["dims"], json::array({24, 20, 16}));
    EXPECT_EQ(s["volume"]["type"], "uint8");
    EXPECT_EQ(s["volume"]["value_offset"], 0);
    EXPECT_EQ(s["model"], "continuous");
    EXPECT_TRUE(s["opacity_correction"].get<bool>());
    EXPECT_EQ(s["camera"]["projection"], "perspective");
    EXPECT_EQ(s["camera"]["eye"], json::array({36.0, -16.0, 22.0}));
    EXPECT_EQ(s["camera"]["width"], 20);
    ASSERT_EQ(s["lut"].size(), 256u) << "one entry per table index of 8-bit data";
    EXPECT_EQ(s["lut"][0], json::array({0.0, 0.0, 0.0, 0.0}));
    const json last = s["lut"][255];
    EXPECT_FLOAT_EQ(last[1].get<float>(), 0.9f);
    EXPECT_FLOAT_EQ(last[3].get<float>(), 0.2f);

    EXPECT_EQ(run("export " + scene), 1) << "nothing asked for";
    EXPECT_NE(m_err.find("--volume"), std::string::npos) << m_err;
}

} // namespace
