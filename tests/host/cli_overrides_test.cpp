// SPDX-License-Identifier: MIT
// The command line's reading of a scene and a volume file (issue 15): --projection parallel on a
// perspective scene without a view height frames what the perspective camera framed, instead of
// a view 1 voxel high (defect 2); `info` shows a NRRD's space directions and the spacing they
// give (defect 3).
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

// The pixels of an EXR whose alpha is above zero.
size_t covered_pixels(const std::string& exr_path)
{
    Imf::InputFile exr(exr_path.c_str());
    const Imath::Box2i win = exr.header().dataWindow();
    const int w = win.max.x - win.min.x + 1, h = win.max.y - win.min.y + 1;
    std::vector<float> alpha(static_cast<size_t>(w) * h, -1.0f);
    Imf::FrameBuffer fb;
    fb.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(alpha.data()), sizeof(float),
                              w * sizeof(float)));
    exr.setFrameBuffer(fb);
    exr.readPixels(win.min.y, win.max.y);
    size_t covered = 0;
    for (float a : alpha) covered += a > 0.0f;
    return covered;
}

TEST_F(Cli, AParallelOverrideFramesWhatThePerspectiveCameraFramed)
{
    json s = small_scene(); // perspective, fov 40, no view_height; 20 x 16 pixels
    s["camera"]["width"] = 64;
    s["camera"]["height"] = 48;
    const std::string scene = write_scene("s.json", s.dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("persp.exr")), 0) << m_err;
    ASSERT_EQ(run("render " + scene + " --projection parallel -o " + path("par.exr")), 0) << m_err;
    const size_t persp = covered_pixels(path("persp.exr")), par = covered_pixels(path("par.exr"));
    ASSERT_GT(persp, 64u * 48 / 8) << "the phantom is in view";
    EXPECT_LT(persp, 64u * 48) << "and does not fill it";
    // The same framing at the centre: the parallel view shows about as much of the phantom (its
    // near half larger and far half smaller in perspective). Before the fix the view was 1 voxel
    // high and the phantom filled every pixel.
    EXPECT_LT(par, 64u * 48) << "a view of the whole phantom, not of 1 voxel";
    EXPECT_NEAR(static_cast<double>(par), static_cast<double>(persp), 0.35 * persp);
    // Given in the scene, the view height is kept.
    s["camera"]["view_height"] = 2.0;
    const std::string tight = write_scene("t.json", s.dump());
    ASSERT_EQ(run("render " + tight + " --projection parallel -o " + path("tight.exr")), 0)
        << m_err;
    EXPECT_EQ(covered_pixels(path("tight.exr")), 64u * 48) << "2 voxels high: all phantom";
}

TEST_F(Cli, InfoShowsANrrdsSpaceDirectionsAndTheirSpacing)
{
    std::ofstream(path("v.nrrd"), std::ios::binary)
        << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
           "space: left-posterior-superior\nspace directions: (0,0.5,0) (0.5,0,0) (0,0,2)\n\n"
        << std::string(8, '\x01');
    ASSERT_EQ(run("info " + path("v.nrrd")), 0) << m_err;
    const json info = json::parse(std::ifstream(path("stdout.txt")));
    EXPECT_EQ(info["spacing"], json({0.5, 0.5, 2.0}));
    EXPECT_EQ(info["space_directions"], json({{0, 0.5, 0}, {0.5, 0, 0}, {0, 0, 2}}));
    EXPECT_NE(info["directions_note"].get<std::string>().find("rotated or oblique"),
              std::string::npos)
        << "x and y swapped: not the space's axes";
}

// --model continuous on a ray-traced scene: the message a scene file with the same setting gets
// (defect 6), naming the key and the reason, not "the device does not support this".
TEST_F(Cli, AModelOverrideTheModeCannotTakeIsNamedAsInTheScene)
{
    json s = small_scene();
    s["model"] = "discrete";
    s["mode"] = "raytrace";
    s["raytrace"] = {{"delta", 50}};
    const std::string scene = write_scene("rt.json", s.dump());
    EXPECT_EQ(run("render " + scene + " --model continuous -o " + path("a.exr")), 1);
    const std::string from_cli = m_err;
    s["model"] = "continuous";
    EXPECT_EQ(run("render " + write_scene("rtc.json", s.dump()) + " -o " + path("b.exr")), 1);
    const std::string from_file = m_err;
    EXPECT_NE(from_cli.find("--model continuous"), std::string::npos) << from_cli;
    EXPECT_EQ(from_cli.find("does not support"), std::string::npos) << from_cli;
    // The same key and reason after the origin.
    const std::string reason = from_file.substr(from_file.find(": ", from_file.find("rtc")));
    EXPECT_NE(from_cli.find(reason.substr(0, reason.size() - 1)), std::string::npos)
        << from_cli << " vs " << from_file;
}

// --view and --fit on the command line, and a camera that is only {"fit": true}: the phantom is
// in view and framed (it covers a good part of the image without touching every pixel).
TEST_F(Cli, ViewAndFitFrameThePhantom)
{
    json s = small_scene();
    s["camera"]["width"] = s["camera"]["height"] = 48;
    const std::string scene = write_scene("s.json", s.dump());
    ASSERT_EQ(run("render " + scene + " --view left --fit -o " + path("left.exr")), 0) << m_err;
    // The bounding sphere of the box fills the view; the phantom's ellipsoids, inside the box,
    // cover about 15 % of it (a camera that missed, or a view 1 voxel wide, gives 0 or 100 %).
    const size_t left = covered_pixels(path("left.exr"));
    EXPECT_GT(left, 48u * 48 / 10);
    EXPECT_LT(left, 48u * 48);
    json f = small_scene();
    f["camera"] = {{"fit", true}, {"fov_deg", 30}, {"width", 48}, {"height", 48}};
    ASSERT_EQ(run("render " + write_scene("f.json", f.dump()) + " -o " + path("fit.exr")), 0)
        << m_err;
    EXPECT_GT(covered_pixels(path("fit.exr")), 48u * 48 / 10);
    EXPECT_EQ(run("render " + scene + " --view sideways"), 2) << "not a view name";
}

} // namespace
} // namespace rv_test_cli
