// SPDX-License-Identifier: MIT
// The revolver program as a user runs it: exit codes, messages, and no output left behind on
// any error.
#include <sys/wait.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "host/cli_fixture.h"

namespace {

using namespace rv_test_cli;

TEST_F(Cli, RendersASceneWithEveryOutput)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("o.exr") + " --png " + path("o.png") +
                  " --report " + path("r.json") + " --trace " + path("t.json")),
              0)
        << m_err;
    for (const char* f : {"o.exr", "o.png", "r.json", "t.json"}) {
        EXPECT_TRUE(fs::exists(path(f))) << f;
        EXPECT_FALSE(fs::exists(path(std::string(f) + ".partial"))) << f;
    }
    const json report = json::parse(std::ifstream(path("r.json")));
    for (const char* key :
         {"mode", "model", "simulated_ns", "upload_ns", "lut_load_ns", "wall_seconds", "rays",
          "samples", "machine_cycle_ns", "transactions", "wall_phases_seconds"}) {
        EXPECT_TRUE(report.contains(key)) << key;
    }
    double phases = 0;
    for (const char* phase : {"load", "platform", "upload", "render", "outputs"})
        phases += report["wall_phases_seconds"][phase].get<double>();
    EXPECT_LE(phases, report["wall_seconds"].get<double>()) << "the phases are parts of the run";
    EXPECT_EQ(report["mode"], "volume");
    EXPECT_EQ(report["model"], "continuous");
    EXPECT_EQ(report["rays"], 20 * 16);
    EXPECT_EQ(report["machine_cycle_ns"], 480.0);
    EXPECT_EQ(report["simulated_ns"], (20 * 16 + 12) * 480) << "rays + 12 cycles of drain";
    EXPECT_EQ(report["pipeline_fill_drain_ns"], 12 * 480);
    EXPECT_EQ(report["ray_issue_ns"], 20 * 16 * 480);
    EXPECT_GT(report["parameter_load_ns"].get<double>(), 0.0);
    EXPECT_EQ(report["transactions"]["vmu_beam"], 16 + 1)
        << "one beam read per image row, and the SCU's write of the beam's mode registers";
    EXPECT_GT(report["samples"].get<uint64_t>(), 0u);

    // The EXR: float RGBA of the image's size, with the scene's name, mode and simulated time.
    Imf::InputFile exr(path("o.exr").c_str());
    const Imf::Header& h = exr.header();
    const Imath::Box2i win = h.dataWindow();
    EXPECT_EQ(win.max.x - win.min.x + 1, 20);
    EXPECT_EQ(win.max.y - win.min.y + 1, 16);
    for (const char* c : {"R", "G", "B", "A"}) {
        ASSERT_NE(h.channels().findChannel(c), nullptr) << c;
        EXPECT_EQ(h.channels().findChannel(c)->type, Imf::FLOAT) << c;
    }
    auto attr = [&](const char* name) {
        const auto* a = h.findTypedAttribute<Imf::StringAttribute>(name);
        return a ? a->value() : std::string("(missing)");
    };
    EXPECT_EQ(attr("revolver:scene"), "s");
    EXPECT_EQ(attr("revolver:mode"), "volume");
    EXPECT_EQ(attr("revolver:simulated_ns"), std::to_string((20 * 16 + 12) * 480));
    std::vector<float> alpha(20 * 16, -1.0f);
    Imf::FrameBuffer fb;
    fb.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(alpha.data()), sizeof(float),
                              20 * sizeof(float)));
    exr.setFrameBuffer(fb);
    exr.readPixels(win.min.y, win.max.y);
    size_t covered = 0;
    for (float a : alpha) {
        EXPECT_TRUE(a >= 0.0f && a <= 1.0f) << a;
        covered += a > 0.0f;
    }
    EXPECT_GT(covered, alpha.size() / 4) << "the phantom is in view";
}

// A ray-traced scene: the report says so and gives its figures; the EXR header names the mode;
// the reference renderer refuses it; a raytrace scene with the continuous model fails naming it.
// The trace records the frame; with --trace-upload also the upload (its VMU bank writes).
TEST_F(Cli, TheTraceHoldsTheFrameAndOnRequestTheUpload)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("o.exr") + " --trace " + path("f.json")), 0)
        << m_err;
    ASSERT_EQ(run("render " + scene + " -o " + path("o.exr") + " --trace " + path("u.json") +
                  " --trace-upload"),
              0)
        << m_err;
    // Events (complete, "X") served by the VMU nodes: only the upload writes the nodes' banks.
    auto node_events = [](const json& trace, size_t& all) {
        std::map<int, std::string> names;
        for (const json& e : trace["traceEvents"])
            if (e["ph"] == "M" && e["name"] == "thread_name") names[e["tid"]] = e["args"]["name"];
        size_t nodes = 0;
        all = 0;
        for (const json& e : trace["traceEvents"]) {
            if (e["ph"] != "X") continue;
            ++all;
            const std::string unit = names[e["tid"].get<int>()];
            nodes += unit.size() > 3 && unit.rfind("vmu", 0) == 0 && std::isdigit(unit[3]);
        }
        return nodes;
    };
    size_t frame_all = 0, upload_all = 0;
    const size_t frame_nodes = node_events(json::parse(std::ifstream(path("f.json"))), frame_all);
    const size_t upload_nodes = node_events(json::parse(std::ifstream(path("u.json"))), upload_all);
    EXPECT_GT(frame_all, 0u) << "the frame's transactions";
    EXPECT_GT(upload_nodes, frame_nodes) << "the upload's bank writes only with --trace-upload";
    EXPECT_GT(upload_all, frame_all + 100);
}

TEST_F(Cli, RendersARayTracedScene)
{
    json d = json::parse(R"({
        "volume": {"phantom": "glass-ball", "dims": [32, 32, 32]},
        "mode": "raytrace",
        "raytrace": {"delta": 100},
        "lut": {"points": [[0, 0, 0, 0, 0, 1], [19, 0, 0, 0, 0, 1], [20, 0.2, 0.4, 1, 0.05, 1],
                           [110, 1, 0.5, 0.1, 0.1, 1], [111, 0, 0, 0, 0, 1], [200, 1, 1, 1, 0.01, 1.5]]},
        "camera": {"eye": [16, -40, 20], "center": [16, 16, 16], "up": [0, 0, 1],
                   "fov_deg": 40, "width": 24, "height": 24}
    })");
    const std::string scene = write_scene("rt.json", d.dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("rt.exr") + " --report " + path("rt.out.json")),
              0)
        << m_err;
    const json report = json::parse(std::ifstream(path("rt.out.json")));
    EXPECT_EQ(report["mode"], "raytrace");
    EXPECT_EQ(report["machine_cycle_ns"], 640.0);
    EXPECT_GT(report["rays"].get<double>(), 24.0 * 24.0) << "the glass ball is hit";
    EXPECT_EQ(report["raytrace"]["max_rays_per_pixel"], 15);
    EXPECT_EQ(report["simulated_ns"], (report["rays"].get<uint64_t>() + 12) * 640);
    EXPECT_EQ(report["raytrace"]["normals"], "parallel-rays");
    EXPECT_FALSE(report["raytrace"].contains("gradient_normals"));
    {
        // The what-ifs: the gradient normals' reads are the frame's stalls, in its time.
        json w = d;
        w["raytrace"]["normals"] = "gradient";
        w["raytrace"]["supersample"] = 2;
        ASSERT_EQ(run("render " + write_scene("rtw.json", w.dump()) + " -o " + path("rtw.exr") +
                      " --report " + path("rtw.out.json")),
                  0)
            << m_err;
        const json r = json::parse(std::ifstream(path("rtw.out.json")));
        EXPECT_EQ(r["raytrace"]["normals"], "gradient");
        EXPECT_EQ(r["raytrace"]["supersample"], 2);
        EXPECT_EQ(r["raytrace"]["max_rays_per_pixel"], 60);
        EXPECT_GT(r["rays"].get<double>(), 4 * report["rays"].get<double>() - 1);
        const uint64_t stalls = r["raytrace"]["gradient_normals"]["stall_cycles"].get<uint64_t>();
        EXPECT_GT(stalls, 0u);
        EXPECT_EQ(r["vmu"]["stall_cycles"], stalls);
        EXPECT_EQ(r["simulated_ns"], (r["rays"].get<uint64_t>() + stalls + 12) * 640);
        // The same through the CLI's overrides on the paper's scene: the same bits.
        ASSERT_EQ(
            run("render " + scene + " --normals gradient --supersample 2 -o " + path("rto.exr")), 0)
            << m_err;
        EXPECT_EQ(run("compare " + path("rto.exr") + " " + path("rtw.exr")), 0) << m_err;
        EXPECT_TRUE(json::parse(stdout_text())["identical"].get<bool>()) << stdout_text();
        // A volume-rendered scene has no normals to override: refused, nothing written.
        EXPECT_EQ(run("render " + write_scene("vol.json", small_scene().dump()) +
                      " --normals gradient -o " + path("vol.exr")),
                  1);
        EXPECT_NE(m_err.find("needs a ray-traced scene"), std::string::npos) << m_err;
        EXPECT_FALSE(fs::exists(path("vol.exr")));
        EXPECT_EQ(run("render " + path("vol.json") + " --supersample 2 -o " + path("vol.exr")), 1);
        EXPECT_NE(m_err.find("--supersample: needs a ray-traced scene"), std::string::npos)
            << m_err;
        // 4 x 4 rays a pixel on 1024 pixels: 16384 primary rays a row, more than a row holds.
        EXPECT_EQ(run("render " + scene + " --size 1024 --supersample 4 -o " + path("big.exr")), 1);
        EXPECT_NE(m_err.find("16384 primary rays a row"), std::string::npos) << m_err;
        EXPECT_FALSE(fs::exists(path("big.exr")));
    }
    Imf::InputFile exr(path("rt.exr").c_str());
    const auto* mode = exr.header().findTypedAttribute<Imf::StringAttribute>("revolver:mode");
    ASSERT_NE(mode, nullptr);
    EXPECT_EQ(mode->value(), "raytrace");
    EXPECT_EQ(run("reference " + scene + " -o " + path("ref.exr")), 1);
    EXPECT_NE(m_err.find("ray tracing"), std::string::npos) << m_err;
    EXPECT_FALSE(fs::exists(path("ref.exr")));
    d["model"] = "continuous";
    expect_failure(write_scene("rtc.json", d.dump()), "discrete");
}

TEST_F(Cli, TheScenesDramTimesSetTheFrameTime)
{
    // Continuous model, page pairs: cycle = 2 x (100 + 30) = 260 ns; random: 4 x 100 = 400 ns.
    for (const auto& [layout, cycle_ns] : {std::pair<const char*, int>{"page-pairs", 260},
                                           std::pair<const char*, int>{"random", 400}}) {
        json d = small_scene();
        d["timing"] = {{"dram_access_ns", 100}, {"dram_page_ns", 30}, {"layout", layout}};
        const std::string scene = write_scene("t.json", d.dump());
        ASSERT_EQ(
            run("render " + scene + " -o " + path("t.exr") + " --report " + path("t.json.out")), 0)
            << m_err;
        const json report = json::parse(std::ifstream(path("t.json.out")));
        EXPECT_EQ(report["machine_cycle_ns"], cycle_ns) << layout;
        EXPECT_EQ(report["simulated_ns"], (20 * 16 + 12) * cycle_ns) << layout;
        EXPECT_EQ(report["timing"]["dram_access_ns"], 100.0);
        EXPECT_EQ(report["timing"]["layout"], layout);
    }
}

TEST_F(Cli, BadScenesFailWithTheirKeyAndLeaveNoOutput)
{
    json d = small_scene();
    d["camera"].erase("eye");
    expect_failure(write_scene("a.json", d.dump()), "camera.eye");
    d = small_scene();
    d["camera"]["up"] = {-24, 26, -14}; // center - eye
    expect_failure(write_scene("b.json", d.dump()), "camera.up");
    for (int fov : {0, 180}) {
        d = small_scene();
        d["camera"]["fov_deg"] = fov;
        expect_failure(write_scene("c.json", d.dump()), "camera.fov_deg");
    }
    std::string text = small_scene().dump();
    text.replace(text.find("40"), 2, "NaN");
    expect_failure(write_scene("d.json", text), "not valid JSON");
    d = small_scene();
    d["colour"] = "red";
    expect_failure(write_scene("e.json", d.dump()), "colour");
}

TEST_F(Cli, CorruptVolumeFilesFailAndLeaveEarlierOutputAlone)
{
    std::ofstream(path("v.raw"), std::ios::binary) << std::string(100, 'x');
    json d = small_scene();
    d["volume"] = {{"file", "v.raw"}, {"dims", {5, 5, 5}}, {"type", "uint8"}};
    expect_failure(write_scene("raw.json", d.dump()), "truncated");
    std::ofstream(path("v.nrrd"), std::ios::binary)
        << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n"
        << std::string(60, 'x');
    d["volume"] = {{"file", "v.nrrd"}};
    expect_failure(write_scene("nrrd.json", d.dump()), "truncated");
    // A file's spacing beyond float32: named with the file before anything is uploaded.
    std::ofstream(path("v.mha"), std::ios::binary)
        << "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
        << "ElementSpacing = 1 1e308 1.5\nElementDataFile = LOCAL\n"
        << std::string(64, 'x');
    d["volume"] = {{"file", "v.mha"}};
    expect_failure(write_scene("mha.json", d.dump()), "v.mha: spacing 1e+308 along y");
    // An output from an earlier run stays as it was.
    std::ofstream(path("keep.exr")) << "earlier";
    EXPECT_EQ(run("render " + path("nrrd.json") + " -o " + path("keep.exr")), 1);
    std::ifstream keep(path("keep.exr"));
    std::string content;
    keep >> content;
    EXPECT_EQ(content, "earlier");
}

TEST_F(Cli, UsageErrorsExitWithTwo)
{
    EXPECT_EQ(run("render --no-such-option"), 2);
    EXPECT_EQ(run("render " + path("missing.json")), 2);
    EXPECT_EQ(run("render --model voxel"), 2);
    EXPECT_EQ(run(""), 2);
    EXPECT_EQ(run("render --help"), 0);
    std::ifstream help(path("stdout.txt"));
    std::stringstream text;
    text << help.rdbuf();
    EXPECT_NE(text.str().find("--trace"), std::string::npos) << text.str();
}

TEST_F(Cli, ReferenceAndCompare)
{
    json d = small_scene();
    const std::string scene = write_scene("s.json", d.dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("vp.exr")), 0) << m_err;
    ASSERT_EQ(run("reference " + scene + " -o " + path("ref.exr") + " --step 0.25"), 0) << m_err;
    ASSERT_EQ(run("compare " + path("vp.exr") + " " + path("vp.exr")), 0) << m_err;
    EXPECT_TRUE(json::parse(std::ifstream(path("stdout.txt")))["identical"].get<bool>());
    ASSERT_EQ(run("compare " + path("vp.exr") + " " + path("ref.exr") + " --diff " + path("d.png")),
              0)
        << m_err;
    const json m = json::parse(std::ifstream(path("stdout.txt")));
    EXPECT_FALSE(m["identical"].get<bool>());
    EXPECT_GT(m["overall"]["rmse"].get<double>(), 0.0);
    EXPECT_LT(m["overall"]["rmse"].get<double>(), 0.2) << "the same scene, nearly";
    EXPECT_TRUE(fs::exists(path("d.png")));
    // A reference of a shaded scene is refused; images of other sizes cannot be compared.
    d["shading"] = {{"depth_gradient", true}};
    EXPECT_EQ(run("reference " + write_scene("sh.json", d.dump()) + " -o " + path("x.exr")), 1);
    EXPECT_NE(m_err.find("shading"), std::string::npos) << m_err;
    EXPECT_FALSE(fs::exists(path("x.exr")));
    ASSERT_EQ(run("render " + scene + " --size 8 -o " + path("small.exr")), 0);
    EXPECT_EQ(run("compare " + path("vp.exr") + " " + path("small.exr")), 1);
    EXPECT_NE(m_err.find("size"), std::string::npos) << m_err;
    EXPECT_EQ(run("compare " + path("vp.exr") + " " + path("missing.exr")), 2);
}

TEST_F(Cli, InfoReportsWhatAVolumeFileHolds)
{
    std::ofstream(path("v.nrrd"), std::ios::binary)
        << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 2 1\nspacings: 0.5 0.5 2\nencoding: "
           "raw\n\n"
        << std::string("\x00\x10\x20\x30\x40\x50\x60\xff", 8);
    ASSERT_EQ(run("info " + path("v.nrrd")), 0) << m_err;
    const json j = json::parse(std::ifstream(path("stdout.txt")));
    EXPECT_EQ(j["format"], "nrrd");
    EXPECT_EQ(j["dims"], json::array({4, 2, 1}));
    EXPECT_EQ(j["spacing"][2], 2.0);
    EXPECT_EQ(j["value_range"], json::array({0.0, 255.0}));
    EXPECT_EQ(j["histogram"]["counts"][0], 1);
    EXPECT_EQ(j["histogram"]["counts"][15], 1);
    std::ofstream(path("r.raw"), std::ios::binary) << std::string(7, 'x');
    EXPECT_EQ(run("info " + path("r.raw") + " --dims 2 2 2 --type uint8"), 1);
    EXPECT_NE(m_err.find("truncated"), std::string::npos) << m_err;
    EXPECT_EQ(run("info " + path("r.raw")), 1);
    EXPECT_NE(m_err.find("unknown volume format"), std::string::npos) << m_err;
}

TEST_F(Cli, TooLargeVolumesSayHowToResampleAndResampleFits)
{
    // 600 x 4 x 3 uint8: too long for 512 nodes. Voxel value = x % 200.
    std::string raw(600 * 4 * 3, '\0');
    for (size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<char>((i % 600) % 200);
    std::ofstream(path("big.raw"), std::ios::binary) << raw;
    EXPECT_EQ(run("info " + path("big.raw") + " --dims 600 4 3 --type uint8"), 1);
    EXPECT_NE(m_err.find("revolver resample"), std::string::npos) << m_err;
    ASSERT_EQ(
        run("resample " + path("big.raw") + " --dims 600 4 3 --type uint8 -o " + path("half.nrrd")),
        0)
        << m_err;
    ASSERT_EQ(run("info " + path("half.nrrd")), 0) << m_err;
    const json j = json::parse(std::ifstream(path("stdout.txt")));
    EXPECT_EQ(j["dims"], json::array({300, 2, 2}));
    EXPECT_EQ(j["spacing"], json::array({2.0, 2.0, 2.0}));
    // Voxel (10, 0, 0) is the mean of x = 20, 21 (rows and slices repeat): 20.5 rounds to 21.
    std::ifstream in(path("half.nrrd"), std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string voxels = all.substr(all.find("\n\n") + 2);
    ASSERT_EQ(voxels.size(), 300u * 2 * 2);
    EXPECT_EQ(static_cast<unsigned char>(voxels[10]), 21);
    // Odd sides: the last voxel of 3 slices is its own mean.
    EXPECT_EQ(static_cast<unsigned char>(voxels[10 + 300 * 2]), 21);
}

TEST_F(Cli, OrbitWritesNumberedFramesAGifAndAReport)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    ASSERT_EQ(run("orbit " + scene + " --frames 4 --size 24 -o " + path("orbit")), 0) << m_err;
    for (const char* f : {"frame_0000.png", "frame_0003.png", "orbit.gif", "orbit.json"}) {
        EXPECT_TRUE(fs::exists(path("orbit") + "/" + f)) << f;
    }
    EXPECT_FALSE(fs::exists(path("orbit") + "/frame_0004.png"));
    std::ifstream gif(path("orbit") + "/orbit.gif", std::ios::binary);
    char magic[6];
    gif.read(magic, 6);
    EXPECT_EQ(std::string(magic, 6), "GIF89a");
    const json r = json::parse(std::ifstream(path("orbit") + "/orbit.json"));
    ASSERT_EQ(r["frames"].size(), 4u);
    EXPECT_EQ(r["frames"][2]["angle_deg"], 180.0);
    EXPECT_EQ(r["frames"][1]["simulated_ns"], (24 * 24 + 12) * 480);
    EXPECT_TRUE(m_err.empty()) << "no progress display when stderr is not a terminal: " << m_err;
}

TEST_F(Cli, AProgressBarOnATerminal)
{
    // `script` gives the program a pseudo-terminal, as a user's shell would.
    if (std::system("command -v script > /dev/null") != 0)
        GTEST_SKIP() << "no `script` (util-linux)";
    json d = small_scene();
    d["camera"]["width"] = d["camera"]["height"] = 256;
    const std::string scene = write_scene("p.json", d.dump());
    const std::string cmd = "script -qfec '" + std::string(RV_REVOLVER_EXE) + " render " + scene +
                            " -o " + path("p.exr") + " > /dev/null' /dev/null > " + path("tty.txt");
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream in(path("tty.txt"));
    std::stringstream tty;
    tty << in.rdbuf();
    EXPECT_NE(tty.str().find("render ["), std::string::npos) << tty.str();
    EXPECT_NE(tty.str().find("device"), std::string::npos) << tty.str();
}

TEST_F(Cli, CtrlCStopsCleanlyWithoutPartialFiles)
{
    // A small volume and a 2048 x 2048 frame: seconds of rendering, interrupted after one.
    json d = small_scene();
    d["camera"]["width"] = d["camera"]["height"] = 2048;
    const std::string scene = write_scene("big.json", d.dump());
    const std::string out = path("int.exr");
    const std::string cmd = "timeout --preserve-status -s INT 1 " + std::string(RV_REVOLVER_EXE) +
                            " render " + scene + " -o " + out + " --png " + path("int.png") +
                            " > " + path("o.txt") + " 2> " + path("e.txt");
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    std::ifstream e(path("e.txt"));
    std::stringstream err;
    err << e.rdbuf();
    EXPECT_NE(err.str().find("interrupted"), std::string::npos) << err.str();
    for (const auto& entry : fs::directory_iterator(m_dir)) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(name.rfind("int.", 0) != 0) << "left behind: " << name;
    }
}

TEST_F(Cli, DefaultSceneRoundTrips)
{
    ASSERT_EQ(run("default-scene"), 0);
    const json d = json::parse(std::ifstream(path("stdout.txt")));
    EXPECT_EQ(d["volume"]["phantom"], "shepp-logan");
    EXPECT_EQ(d["model"], "continuous");
    EXPECT_EQ(d["camera"]["width"], 512);
}

} // namespace
