// SPDX-License-Identifier: MIT
// Transfer-function presets (issue 15): each renders a synthetic head in the data's units (HU:
// air, soft tissue, a bone shell, an air-filled cavity) to a frame that is neither empty nor
// saturated; a preset works with and without a window; unknown names are listed.
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <cmath>
#include <cstdint>

#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

struct rgba_image {
    int w = 0, h = 0;
    std::vector<float> r, g, b, a;
};

rgba_image read_rgba(const std::string& p)
{
    Imf::InputFile exr(p.c_str());
    const Imath::Box2i win = exr.header().dataWindow();
    rgba_image im;
    im.w = win.max.x - win.min.x + 1;
    im.h = win.max.y - win.min.y + 1;
    Imf::FrameBuffer fb;
    for (auto [name, v] : {std::pair{"R", &im.r}, {"G", &im.g}, {"B", &im.b}, {"A", &im.a}}) {
        v->assign(static_cast<size_t>(im.w) * im.h, 0.0f);
        fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v->data()), sizeof(float),
                                   im.w * sizeof(float)));
    }
    exr.setFrameBuffer(fb);
    exr.readPixels(win.min.y, win.max.y);
    return im;
}

// A 32^3 int16 head in HU, x fastest: air outside a sphere of radius 14, a bone shell from 12,
// soft tissue inside, an air cavity of radius 4 off the centre.
std::string write_head(const std::string& path)
{
    std::string bytes;
    for (int z = 0; z < 32; ++z)
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const double r = std::hypot(x - 15.5, y - 15.5, z - 15.5);
                const double cavity = std::hypot(x - 19.5, y - 13.5, z - 15.5);
                const int16_t hu = r > 14 ? -1000 : r > 12 ? 700 : cavity < 4 ? -800 : 40;
                bytes.push_back(static_cast<char>(hu & 0xff));
                bytes.push_back(static_cast<char>((hu >> 8) & 0xff));
            }
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

TEST_F(Cli, EveryPresetRendersTheSyntheticHeadNeitherEmptyNorSaturated)
{
    const std::string raw = write_head(path("head.raw"));
    for (const char* preset :
         {"ct-skin", "ct-bone", "ct-soft-tissue", "ct-lung", "mr-brain", "mr-angio", "grey"}) {
        for (const bool windowed : {false, true}) {
            json s = small_scene();
            s["volume"] = {{"file", raw}, {"dims", {32, 32, 32}}, {"type", "int16"}};
            if (windowed) s["volume"]["window"] = {-1024, 3071};
            s["lut"] = preset;
            s["camera"] = {
                {"view", "left"}, {"fit", true}, {"fov_deg", 30}, {"width", 32}, {"height", 32}};
            const std::string scene = write_scene("p.json", s.dump());
            ASSERT_EQ(run("render " + scene + " -o " + path("p.exr")), 0) << preset << m_err;
            const rgba_image im = read_rgba(path("p.exr"));
            size_t seen = 0, white = 0;
            for (size_t i = 0; i < im.a.size(); ++i) {
                if (im.a[i] < 0.05f) continue;
                ++seen;
                white += (im.r[i] + im.g[i] + im.b[i]) / 3 > 0.95f;
            }
            const std::string what = std::string(preset) + (windowed ? " windowed" : "");
            EXPECT_GT(seen, im.a.size() / 20) << what << ": empty";
            EXPECT_LT(white, seen * 95 / 100 + 1) << what << ": saturated";
        }
    }
}

// The imports render too: Slicer's CT-AAA and the hand-written ParaView bone map on the head.
TEST_F(Cli, ImportedTransferFunctionsRenderTheSyntheticHead)
{
    const std::string raw = write_head(path("head.raw"));
    const std::string data = std::string(RV_SOURCE_DIR) + "/tests/data/transfer_functions/";
    for (const json& lut : {json{{"slicer", data + "ct-aaa.vp"}},
                            json{{"paraview", data + "bone-hu.paraview.json"}}}) {
        json s = small_scene();
        s["volume"] = {{"file", raw}, {"dims", {32, 32, 32}}, {"type", "int16"}};
        s["lut"] = lut;
        s["camera"] = {
            {"view", "anterior"}, {"fit", true}, {"fov_deg", 30}, {"width", 32}, {"height", 32}};
        ASSERT_EQ(run("render " + write_scene("i.json", s.dump()) + " -o " + path("i.exr")), 0)
            << lut.dump() << m_err;
        const rgba_image im = read_rgba(path("i.exr"));
        size_t seen = 0;
        for (float a : im.a) seen += a > 0.05f;
        EXPECT_GT(seen, im.a.size() / 20) << lut.dump();
    }
}

TEST_F(Cli, PresetsAreNamedAndExclusiveWithPoints)
{
    json s = small_scene();
    s["lut"] = "ct-bones";
    EXPECT_EQ(run("render " + write_scene("a.json", s.dump()) + " -o " + path("a.exr")), 1);
    EXPECT_NE(m_err.find("lut: \"ct-bones\" is not a preset: one of \"ct-skin\""),
              std::string::npos)
        << m_err;
    s["lut"] = {{"preset", "grey"}, {"points", {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}}};
    EXPECT_EQ(run("render " + write_scene("b.json", s.dump()) + " -o " + path("b.exr")), 1);
    EXPECT_NE(m_err.find("give one of \"points\", \"preset\""), std::string::npos) << m_err;
    s["lut"] = {{"preset", "grey"}, {"index", "value"}};
    EXPECT_EQ(run("render " + write_scene("c.json", s.dump()) + " -o " + path("c.exr")), 0)
        << m_err;
}

} // namespace
} // namespace rv_test_cli
