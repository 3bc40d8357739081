// SPDX-License-Identifier: MIT
// The command line's overrides of a scene (issue 15, defect 2): --projection parallel on a
// perspective scene without a view height frames what the perspective camera framed, instead of
// a view 1 voxel high.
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

} // namespace
} // namespace rv_test_cli
