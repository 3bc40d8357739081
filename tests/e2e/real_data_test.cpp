// SPDX-License-Identifier: MIT
// The real scans from Debian's packages (scripts/get-real-data.sh): each scene renders with the
// head inside the image, the background untouched, neither empty nor saturated, and 8 views
// around it all show it. Skipped, saying why, when the data is not installed.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "scene.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

struct real_scene {
    const char* file;  // under host/examples/scenes
    const char* needs; // the data file it reads
    const char* package;
};

class RealData : public testing::TestWithParam<real_scene> {};

TEST_P(RealData, RendersTheHeadFromEverySide)
{
    const real_scene& r = GetParam();
    const std::string needs = std::string(r.needs).rfind('/', 0) == 0
                                  ? r.needs
                                  : std::string(RV_SOURCE_DIR) + "/" + r.needs;
    if (!std::filesystem::exists(needs)) {
        GTEST_SKIP() << needs << " is missing: install Debian's " << r.package
                     << " with scripts/get-real-data.sh";
    }
    rv::host::scene s =
        rv::host::load_scene(std::string(RV_SOURCE_DIR) + "/host/examples/scenes/" + r.file);
    const rv::host::volume v = rv::host::load_volume(s);
    const std::vector<rv_lut_entry> lut = rv::host::build_lut(s, v);
    float spacing[3];
    for (int i = 0; i < 3; ++i)
        spacing[i] = s.spacing_given ? s.spacing[i] : static_cast<float>(v.spacing[i]);
    vp_device d;
    const rv_volume_desc desc{v.dims[0], v.dims[1], v.dims[2],
                              v.voxel_bytes == 2 ? RV_VOXEL_U16 : RV_VOXEL_U8};
    check(rv_upload_volume(d.dev(), &desc, v.voxels.data(), v.voxels.size()), "upload");
    check(rv_load_lut(d.dev(), lut.data(), lut.size()), "lut");
    check(rv_set_spacing(d.dev(), spacing), "spacing");
    check(rv_set_mode(d.dev(), &s.mode), "mode");
    if (s.mode.raytrace) check(rv_set_raytrace(d.dev(), &s.raytrace), "ray tracing");
    const double c[3] = {s.view.center[0], s.view.center[1], s.view.center[2]};
    const double e[3] = {s.view.eye[0] - c[0], s.view.eye[1] - c[1], s.view.eye[2] - c[2]};
    const double radius = std::hypot(e[0], e[1]);
    const uint32_t n = 128;
    for (int k = 0; k < 8; ++k) {
        rv_view view = s.view;
        view.width = view.height = n;
        const double a = std::atan2(e[1], e[0]) + k * M_PI / 4;
        view.eye[0] = static_cast<float>(c[0] + radius * std::cos(a));
        view.eye[1] = static_cast<float>(c[1] + radius * std::sin(a));
        check(rv_set_view(d.dev(), &view), "view");
        check(rv_render_start(d.dev()), "start");
        check(rv_wait(d.dev(), 0xFFFFFFFFu), "wait");
        std::vector<float> f(4 * n * n);
        check(rv_read_frame(d.dev(), f.data(), f.size()), "read");
        size_t covered = 0, white = 0, border_covered = 0;
        for (uint32_t y = 0; y < n; ++y) {
            for (uint32_t x = 0; x < n; ++x) {
                const float* p = f.data() + 4 * (x + n * y);
                const bool hit = p[3] > 0.05f;
                covered += hit;
                white += hit && p[0] >= 0.999f && p[1] >= 0.999f && p[2] >= 0.999f;
                if (x == 0 || y == 0 || x == n - 1 || y == n - 1) border_covered += p[3] > 0.05f;
            }
        }
        EXPECT_GT(covered, n * n / 10) << r.file << " view " << k << ": not empty";
        EXPECT_LT(covered, n * n * 9 / 10) << r.file << " view " << k << ": the head fits";
        EXPECT_LT(white, covered / 2) << r.file << " view " << k << ": not saturated";
        EXPECT_LT(border_covered, 4 * n / 10) << r.file << " view " << k << ": inside the image";
        // The corner is background: exactly the scene's background, alpha 0.
        EXPECT_EQ(f[3], 0.0f);
        EXPECT_EQ(f[0], s.view.background[0]);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RealData,
    testing::Values(
        real_scene{"ct-head-bone.json", "out/data/cranium.nhdr", "invesalius-examples"},
        real_scene{"ct-head-skin.json", "out/data/cranium.nhdr", "invesalius-examples"},
        real_scene{"ct-head-glass.json", "out/data/cranium.nhdr", "invesalius-examples"},
        real_scene{"mri-head.json", "/usr/share/mricron/templates/ch2.nii.gz", "mricron-data"},
        real_scene{"mri-head-translucent.json", "/usr/share/mricron/templates/ch2.nii.gz",
                   "mricron-data"}),
    [](const testing::TestParamInfo<real_scene>& i) {
        std::string name = i.param.file;
        name = name.substr(0, name.find('.'));
        for (char& ch : name)
            if (ch == '-') ch = '_';
        return name;
    });

} // namespace
