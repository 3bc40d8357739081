// SPDX-License-Identifier: MIT
// `revolver bench speed-vs-error` as a user runs it: the CI preset of the phantoms' table, and
// scene files (the real scans' presets in the docs).
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "host/cli_fixture.h"

namespace {

using namespace rv_test_cli;

// The CI preset of the speed-against-error report: every configuration, tiny scenes.
TEST_F(Cli, SpeedVsErrorPreset)
{
    ASSERT_EQ(run("bench speed-vs-error --side 24 --image 24 --step 0.25 --csv " + path("se.csv")),
              0)
        << m_err;
    std::ifstream in(path("se.csv"));
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(
        header.rfind(
            "scene,side,image,model,opacity_correction,precision,classification,simulated_ms", 0),
        0u);
    std::map<std::string, double> rmse;
    size_t rows = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
        ASSERT_EQ(f.size(), 13u) << line;
        EXPECT_EQ(f[1], "24");
        rmse[f[0] + "/" + f[3] + "/" + f[4] + "/" + f[5] + "/" + f[6]] = std::stod(f[9]);
        ++rows;
    }
    EXPECT_EQ(rows, 96u)
        << "3 scenes x 2 classifications x 2 models x 2 corrections x 4 precisions";
    // The correction helps on the smooth ball; 8 bits cost accuracy there.
    EXPECT_LT(rmse["radial-ball/continuous/1/float/per-sample"],
              rmse["radial-ball/continuous/0/float/per-sample"]);
    EXPECT_GT(rmse["radial-ball/continuous/1/fixed8/per-sample"],
              rmse["radial-ball/continuous/1/float/per-sample"]);
    // Pre-integrated: closer on the hard-edged phantom (docs/results.md).
    EXPECT_LT(rmse["shepp-logan/continuous/1/float/pre-integrated"],
              rmse["shepp-logan/continuous/1/float/per-sample"]);
    // And on the thin band, where per-sample classification misses the band between samples.
    EXPECT_LT(rmse["thin-band/continuous/1/float/pre-integrated"],
              rmse["thin-band/continuous/1/float/per-sample"]);
}

// Scene files in the table (the real scans' presets in the docs): their own volume, camera and
// size, their shading left out; a 16-bit volume's pre-integrated rows are left out, said why.
TEST_F(Cli, SpeedVsErrorOfSceneFiles)
{
    json d = small_scene();
    d["shading"] = {{"depth_gradient", true}, {"ambient", 0.3}, {"diffuse", 0.7}};
    const std::string scene = write_scene("small,head.json", d.dump());
    ASSERT_EQ(run("bench speed-vs-error --only-scenes --scene " + scene + " --step 0.25 --csv " +
                  path("se.csv")),
              0)
        << m_err;
    std::ifstream in(path("se.csv"));
    std::string line;
    std::getline(in, line);
    size_t rows = 0;
    while (std::getline(in, line)) {
        EXPECT_EQ(line.rfind("small_head,24,20,", 0), 0u) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 32u) << "2 classifications x 2 models x 2 corrections x 4 precisions";
    // 16 bits: no pair table.
    std::string raw(8 * 8 * 8 * 2, '\0');
    for (size_t i = 0; i < raw.size(); i += 2) raw[i + 1] = static_cast<char>(i % 7);
    std::ofstream(path("v16.raw"), std::ios::binary) << raw;
    json w = small_scene();
    w["volume"] = {{"file", path("v16.raw")}, {"dims", {8, 8, 8}}, {"type", "uint16"}};
    w["lut"] = {{"points", {{0, 0, 0, 0, 0}, {2000, 1, 0.9, 0.8, 0.3}}}};
    ASSERT_EQ(run("bench speed-vs-error --only-scenes --scene " + write_scene("w.json", w.dump()) +
                  " --step 0.25 --csv " + path("se16.csv")),
              0)
        << m_err;
    EXPECT_NE(m_err.find("16-bit volume has no pre-integrated table"), std::string::npos) << m_err;
    std::ifstream in16(path("se16.csv"));
    rows = 0;
    while (std::getline(in16, line)) rows += line.find("per-sample") != std::string::npos;
    EXPECT_EQ(rows, 16u);
    // A ray-traced scene has no reference: refused, no CSV written.
    json rt = small_scene();
    rt["mode"] = "raytrace";
    rt["model"] = "discrete";
    rt["raytrace"] = {{"delta", 50}};
    EXPECT_EQ(run("bench speed-vs-error --only-scenes --scene " +
                  write_scene("rt.json", rt.dump()) + " --csv " + path("rt.csv")),
              1);
    EXPECT_NE(m_err.find("no reference"), std::string::npos) << m_err;
    EXPECT_FALSE(fs::exists(path("rt.csv")));
}

} // namespace
