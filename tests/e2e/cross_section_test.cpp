// SPDX-License-Identifier: MIT
// Cross-sections: the volume's values on a plane through the LUT, alone or over the volume.
#include <cmath>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

std::vector<float> render_section(scene& s, const rv_section& section,
                                  rv_frame_info* info = nullptr)
{
    vp_device d;
    check(rv_set_section(d.dev(), &section), "section");
    const std::vector<float> vp = render_vp(d, s, info);
    const rv::plain::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
    auto settings = rv::plain::settings_from(s.view, s.mode);
    rv::plain::set_section(settings, section);
    const rv::plain::frame plain =
        rv::plain::render(v, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
    EXPECT_EQ(vp, plain.rgba) << "the virtual platform and the plain renderer agree";
    if (info != nullptr) {
        EXPECT_EQ(info->samples, plain.samples);
    }
    return vp;
}

scene random_volume(uint32_t n)
{
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = random_voxels(static_cast<size_t>(n) * n * n, 1, 7);
    s.lut = grey_lut(256);
    return s;
}

TEST(CrossSection, AloneOnASlicePlaneShowsThatSlicesVoxels)
{
    const uint32_t n = 12;
    scene s = random_volume(n);
    s.view.projection = RV_PARALLEL;
    s.view.eye[0] = 6;
    s.view.eye[1] = 6;
    s.view.eye[2] = -5;
    s.view.center[0] = 6;
    s.view.center[1] = 6;
    s.view.center[2] = 6;
    s.view.up[1] = 1;
    s.view.view_height = 12;
    s.view.width = s.view.height = 12; // one pixel per voxel
    s.mode.model = RV_DISCRETE;
    const rv_section section{1, 0, rv_plane{{0, 0, 5.5f}, {0, 0, 1}}};
    rv_frame_info info{};
    const std::vector<float> f = render_section(s, section, &info);
    EXPECT_EQ(info.samples, 144u) << "one sample a ray: the section's";
    const rv::eq::camera cam = rv::plain::settings_from(s.view, s.mode).camera;
    for (uint32_t w = 0; w < n; ++w) {
        for (uint32_t c = 0; c < n; ++c) {
            const rv::eq::ray_geometry r = rv::eq::camera_ray(cam, c, w);
            const int x = static_cast<int>(std::floor(r.origin.x)),
                      y = static_cast<int>(std::floor(r.origin.y));
            const uint8_t v = s.voxels[x + n * (y + n * 5)];
            const float* p = f.data() + 4 * (c + n * w);
            EXPECT_EQ(p[0], v / 255.0f) << c << "," << w;
            EXPECT_EQ(p[3], 1.0f) << "opaque";
        }
    }
}

TEST(CrossSection, ObliqueSectionsAloneAndOverTheVolumeInEveryModel)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (int over : {0, 1}) {
            for (int shaded : {0, 1}) {
                scene s;
                s.desc = rv_volume_desc{24, 20, 16, RV_VOXEL_U8};
                s.voxels = smooth_volume(24, 20, 16, 1);
                s.lut = ramp_lut(256, 0.3f);
                s.view.projection = RV_PERSPECTIVE;
                s.view.eye[0] = 50;
                s.view.eye[1] = -30;
                s.view.eye[2] = 30;
                s.view.center[0] = 12;
                s.view.center[1] = 10;
                s.view.center[2] = 8;
                s.view.up[2] = 1;
                s.view.fov_deg = 40;
                s.view.width = 30;
                s.view.height = 26;
                s.mode.model = model;
                s.mode.depth_gradient_shading = shaded;
                s.mode.shading_ambient = 0.3f;
                s.mode.shading_diffuse = 0.7f;
                const rv_section section{1, over, rv_plane{{12, 10, 8}, {1, -0.5f, 0.3f}}};
                rv_frame_info with{}, without{};
                render_section(s, section, &with);
                render_section(s, rv_section{0, 0, rv_plane{{0, 0, 0}, {0, 0, 1}}}, &without);
                EXPECT_LT(with.samples, without.samples) << "the eye's side is gone";
                if (over) {
                    EXPECT_GT(with.samples, with.rays / 2) << "the volume behind is sampled";
                }
            }
        }
    }
}

TEST(DriverMisuse, CrossSectionsAreChecked)
{
    vp_device d;
    rv_section s{1, 0, rv_plane{{0, 0, 0}, {0, 0, 0}}};
    EXPECT_EQ(rv_set_section(d.dev(), &s), RV_ERR_BAD_VALUE) << "zero normal";
    s.plane.normal[2] = 1;
    s.enabled = 2;
    EXPECT_EQ(rv_set_section(d.dev(), &s), RV_ERR_BAD_VALUE);
    s.enabled = 1;
    EXPECT_EQ(rv_set_section(d.dev(), &s), RV_OK);
    EXPECT_EQ(rv_set_section(d.dev(), nullptr), RV_ERR_NULL);
}

} // namespace
