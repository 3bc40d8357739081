// SPDX-License-Identifier: MIT
// Rendering one scene through the virtual platform (driver calls only) and through the plain
// renderer, for the tests that compare them.
#ifndef RV_TESTS_SUPPORT_RENDER_SUPPORT_H
#define RV_TESTS_SUPPORT_RENDER_SUPPORT_H

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "plain/plain_renderer.h"
#include "support/scene.h"
#include "support/vp_device.h"

namespace rv::test {

inline void check(rv_status st, const char* what)
{
    if (st != RV_OK) throw std::runtime_error(std::string(what) + ": " + rv_status_str(st));
}

// The scene's volume, LUT, view and mode into the device behind `dev`.
inline void load_scene(rv_device* dev, const scene& s)
{
    check(rv_upload_volume(dev, &s.desc, s.voxels.data(), s.voxels.size()), "upload");
    check(rv_load_lut(dev, s.lut.data(), s.lut.size()), "lut");
    check(rv_set_view(dev, &s.view), "view");
    check(rv_set_mode(dev, &s.mode), "mode");
}

// The scene through the driver on an open handle; returns RGBA float, row 0 at the top.
inline std::vector<float> render_on(rv_device* dev, const scene& s, rv_frame_info* info = nullptr)
{
    load_scene(dev, s);
    check(rv_render_start(dev), "start");
    check(rv_wait(dev, 0xFFFFFFFFu), "wait");
    std::vector<float> frame(4 * static_cast<size_t>(s.view.width) * s.view.height);
    check(rv_read_frame(dev, frame.data(), frame.size()), "read");
    if (info != nullptr) check(rv_frame_info_get(dev, info), "info");
    return frame;
}

// The scene through the driver and the virtual platform.
inline std::vector<float> render_vp(vp_device& d, const scene& s, rv_frame_info* info = nullptr)
{
    return render_on(d.dev(), s, info);
}

inline plain::frame render_plain(const scene& s)
{
    const plain::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz},
                               s.desc.format == RV_VOXEL_U16 ? 2u : 1u,
                               s.voxels.data()};
    return plain::render(v, plain::hardware_table(s.lut.data(), s.lut.size()),
                         plain::settings_from(s.view, s.mode));
}

// The scene through the VP with ray tracing `rt`, and through the plain renderer.
struct traced {
    std::vector<float> vp;
    rv::plain::frame plain;
    rv_frame_info info{};
};

inline traced render_both(const scene& s, const rv_raytrace& rt,
                          const std::vector<rv_plane>& cuts = {}, const float* spacing = nullptr)
{
    traced out;
    rv::test::vp_device d;
    rv::test::check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    if (!cuts.empty()) {
        rv::test::check(rv_set_cut_planes(d.dev(), cuts.data(), static_cast<uint32_t>(cuts.size())),
                        "cuts");
    }
    if (spacing != nullptr) rv::test::check(rv_set_spacing(d.dev(), spacing), "spacing");
    out.vp = rv::test::render_vp(d, s, &out.info);
    const rv::plain::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz},
                                   s.desc.format == RV_VOXEL_U16 ? 2u : 1u,
                                   s.voxels.data()};
    auto settings = rv::plain::settings_from(s.view, s.mode, spacing);
    rv::plain::set_raytrace(settings, rt);
    settings.cut_planes = rv::plain::planes_from(cuts.data(), cuts.size());
    out.plain =
        rv::plain::render(v, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
    return out;
}

// A volume of `bytes`-byte voxels (x fastest, little-endian) holding field(x, y, z) in [0, 1]
// scaled to the type's range and rounded.
template <class Field>
std::vector<uint8_t> volume_of(uint32_t nx, uint32_t ny, uint32_t nz, unsigned bytes,
                               const Field& field)
{
    std::vector<uint8_t> v(static_cast<size_t>(nx) * ny * nz * bytes);
    const double top = bytes == 2 ? 65535.0 : 255.0;
    for (uint32_t z = 0; z < nz; ++z)
        for (uint32_t y = 0; y < ny; ++y)
            for (uint32_t x = 0; x < nx; ++x) {
                const uint32_t q = static_cast<uint32_t>(std::lround(field(x, y, z) * top));
                const size_t i =
                    (x + static_cast<size_t>(nx) * (y + static_cast<size_t>(ny) * z)) * bytes;
                v[i] = static_cast<uint8_t>(q);
                if (bytes == 2) v[i + 1] = static_cast<uint8_t>(q >> 8);
            }
    return v;
}

// A smooth volume with structure on every axis (so that every index mode sees varied values).
inline std::vector<uint8_t> smooth_volume(uint32_t nx, uint32_t ny, uint32_t nz, unsigned bytes)
{
    return volume_of(nx, ny, nz, bytes, [](uint32_t x, uint32_t y, uint32_t z) {
        return 0.5 + 0.25 * std::sin(0.41 * x + 0.2 * z) +
               0.25 * std::cos(0.33 * y - 0.17 * x + 0.05 * z * z);
    });
}

// Translucent ramp: colour varies with the value, opacity up to `max_opacity`.
inline std::vector<rv_lut_entry> ramp_lut(size_t entries, float max_opacity)
{
    std::vector<rv_lut_entry> lut(entries);
    for (size_t i = 0; i < entries; ++i) {
        const float f = static_cast<float>(i) / static_cast<float>(entries - 1);
        lut[i] = rv_lut_entry{f, 1.0f - f, 0.5f * f, max_opacity * f * f, 1.0f + 0.5f * f};
    }
    return lut;
}

// The default machine with `nodes` VMU nodes (a small one builds and renders fast).
inline rv_vp_config machine_of(uint32_t nodes)
{
    rv_vp_config c;
    rv_vp_config_default(&c);
    c.nodes = nodes;
    return c;
}

// A smooth volume of `nx` x `ny` x `nz` under a translucent ramp, seen from off every axis at
// `side` x `side` pixels, continuous model.
inline scene off_axis_scene(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t side)
{
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, RV_VOXEL_U8};
    s.voxels = smooth_volume(nx, ny, nz, 1);
    s.lut = ramp_lut(RV_LUT_ENTRIES_8BIT, 0.4f);
    s.view = RV_VIEW_INIT;
    const float c[3] = {nx / 2.0f, ny / 2.0f, nz / 2.0f};
    const float eye[3] = {c[0] + 3.0f * nx, c[1] - 2.0f * ny, c[2] + 2.5f * nz}, up[3] = {0, 0, 1};
    aim(s.view, eye, c, up);
    s.view.width = s.view.height = side;
    s.mode.model = RV_CONTINUOUS;
    return s;
}

} // namespace rv::test

#endif
