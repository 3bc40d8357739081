// SPDX-License-Identifier: MIT
// "datapath": {"classification": "pre-integrated"} as a user meets it: the render's report names
// the table (entries, bytes, load time), the frame time is the per-sample one, the export says
// it; every misuse is refused with a message naming the key and leaves no output.
#include <fstream>
#include <string>

#include "host/cli_fixture.h"

namespace {

using rv_test_cli::Cli;
using rv_test_cli::json;

json report_of(const std::string& path)
{
    std::ifstream in(path);
    return json::parse(in);
}

TEST_F(Cli, PreIntegratedRenderReportsItsTable)
{
    json d = small_scene();
    d["datapath"] = {{"opacity_correction", true}};
    const std::string per = write_scene("per.json", d.dump());
    d["datapath"]["classification"] = "pre-integrated";
    const std::string pre = write_scene("pre.json", d.dump());
    ASSERT_EQ(run("render " + per + " -o " + path("per.exr") + " --report " + path("per.r.json")),
              0)
        << m_err;
    ASSERT_EQ(run("render " + pre + " -o " + path("pre.exr") + " --report " + path("pre.r.json")),
              0)
        << m_err;
    const json a = report_of(path("per.r.json")), b = report_of(path("pre.r.json"));
    EXPECT_EQ(a["classification"]["kind"], "per-sample");
    EXPECT_EQ(a["classification"]["lut_entries"], 256);
    EXPECT_EQ(b["classification"]["kind"], "pre-integrated");
    EXPECT_EQ(b["classification"]["lut_entries"], 65536);
    EXPECT_EQ(b["classification"]["lut_bytes"], 65536 * 20);
    // 256 times the entries through the same host bus.
    EXPECT_GT(b["lut_load_ns"].get<double>(), 200 * a["lut_load_ns"].get<double>());
    EXPECT_EQ(a["simulated_ns"], b["simulated_ns"]) << "the LUT adds no cycle";
    // The images differ (the same image would mean the mode was not applied).
    EXPECT_EQ(run("compare " + path("per.exr") + " " + path("pre.exr")), 0) << m_err;
    EXPECT_NE(json::parse(stdout_text())["overall"]["rmse"].get<double>(), 0.0);
    ASSERT_EQ(run("export " + pre + " --setup " + path("setup.json")), 0) << m_err;
    EXPECT_EQ(report_of(path("setup.json"))["classification"], "pre-integrated");
}

TEST_F(Cli, PreIntegratedMisuseIsRefusedNamingTheKey)
{
    json d = small_scene();
    d["datapath"] = {{"classification", "pre-integrated"}};
    d["lut"]["index"] = "difference";
    expect_failure(write_scene("diff.json", d.dump()), "datapath.classification");
    d["lut"]["index"] = "pre-integrated";
    expect_failure(write_scene("index.json", d.dump()), "lut.index");
    d["lut"].erase("index");
    d["datapath"]["classification"] = "pre-integral";
    expect_failure(write_scene("typo.json", d.dump()), "datapath.classification");
    // A 16-bit volume: its pairs have no table; the message says how to map it onto 8 bits.
    json w = small_scene();
    w["volume"] = {{"file", "v.raw"}, {"dims", {4, 4, 4}}, {"type", "uint16"}};
    w["datapath"] = {{"classification", "pre-integrated"}};
    std::ofstream(path("v.raw"), std::ios::binary) << std::string(4 * 4 * 4 * 2, '\x01');
    expect_failure(write_scene("wide.json", w.dump()), "volume");
    EXPECT_NE(m_err.find("window"), std::string::npos) << m_err;
    w["volume"]["window"] = "auto";
    EXPECT_EQ(run("render " + write_scene("windowed.json", w.dump()) + " -o " + path("w.exr")), 0)
        << m_err;
}

} // namespace
