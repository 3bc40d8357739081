// SPDX-License-Identifier: MIT
// Volume ray tracing (s.5): the virtual platform against the plain renderer, and the hard cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/raytrace.h"
#include "phantom.h"
#include "support/render_support.h"

namespace {

using rv::test::scene;

// A ball of radius `radius` about `centre`, value `inside` (0 outside). `antialiased`: each
// voxel holds the share of it inside the ball, estimated from the distance of its centre
// (partial-volume data, as a scanner measures it).
std::vector<uint8_t> ball(uint32_t n, double cx, double cy, double cz, double radius,
                          uint8_t inside, bool antialiased)
{
    std::vector<uint8_t> v(static_cast<size_t>(n) * n * n);
    for (uint32_t z = 0; z < n; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const double d =
                    std::sqrt((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) +
                              (z + 0.5 - cz) * (z + 0.5 - cz));
                const double share = antialiased ? std::clamp(radius - d + 0.5, 0.0, 1.0)
                                                 : (d <= radius ? 1.0 : 0.0);
                v[x + static_cast<size_t>(n) * (y + static_cast<size_t>(n) * z)] =
                    static_cast<uint8_t>(std::lround(inside * share));
            }
    return v;
}

// Clear everywhere; refractive index 1 below `glass_from`, `index` from it on.
std::vector<rv_lut_entry> glass_lut(unsigned glass_from, float index, float glass_opacity = 0.0f)
{
    std::vector<rv_lut_entry> lut(256);
    for (unsigned i = 0; i < 256; ++i) {
        const bool glass = i >= glass_from;
        lut[i] = rv_lut_entry{0.2f + 0.6f * i / 255.0f, 0.5f, 1.0f - 0.6f * i / 255.0f,
                              glass ? glass_opacity : 0.0f, glass ? index : 1.0f};
    }
    return lut;
}

rv_view parallel_view(uint32_t n, const float eye[3], uint32_t pixels, float height)
{
    rv_view v{};
    v.projection = RV_PARALLEL;
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = eye[i];
        v.center[i] = n / 2.0f;
    }
    v.up[2] = 1;
    v.view_height = height;
    v.width = v.height = pixels;
    v.background[0] = 0.1f;
    v.background[1] = 0.2f;
    v.background[2] = 0.3f;
    return v;
}

rv_raytrace fresnel(float delta, uint32_t bounces = 3)
{
    return rv_raytrace{delta, bounces, 1, RV_WEIGHT_FRESNEL, 0.0f, 0.0f};
}

double angle_deg(const rv::eq::vec3& a, const rv::eq::vec3& b)
{
    const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

// The scene through the VP with ray tracing `rt`, and through the plain renderer.
struct traced {
    std::vector<float> vp;
    rv::plain::frame plain;
    rv_frame_info info{};
};

traced render_both(const scene& s, const rv_raytrace& rt, const std::vector<rv_plane>& cuts = {},
                   const float* spacing = nullptr)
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

rv_view perspective_view(const float eye[3], const float centre[3], uint32_t pixels, float fov)
{
    rv_view v{};
    v.projection = RV_PERSPECTIVE;
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = eye[i];
        v.center[i] = centre[i];
    }
    v.up[2] = 1;
    v.fov_deg = fov;
    v.width = v.height = pixels;
    v.background[0] = 0.1f;
    v.background[1] = 0.2f;
    v.background[2] = 0.3f;
    return v;
}

// A LUT with a translucent cloud from 20 to 110 and glass of index 1.5 from 200 on.
std::vector<rv_lut_entry> cloud_and_glass_lut()
{
    std::vector<rv_lut_entry> lut(256);
    for (unsigned i = 0; i < 256; ++i) {
        const float f = i / 255.0f;
        if (i >= 200)
            lut[i] = rv_lut_entry{0.9f, 0.95f, 1.0f, 0.003f, 1.5f};
        else if (i >= 20 && i <= 110)
            lut[i] = rv_lut_entry{f * 3, 0.5f, 1 - f * 2, 0.05f, 1.0f};
        else
            lut[i] = rv_lut_entry{0, 0, 0, 0, 1.0f};
    }
    return lut;
}

// Ray-traced scenes through the VP and the plain renderer (which reads every sample of all 5
// rays, where the VMU model stops early): the same bits and the same ray count.
TEST(RaytraceVpAgainstPlain, SameBitsAndRays)
{
    struct variant {
        const char* name;
        uint32_t nx, ny, nz;
        bool perspective, cut, anisotropic, opacity_correction, u16, difference_index;
        rv_raytrace rt;
        bool diagonal = false; // parallel rays with |dx| = |dy|: a tie of the principal axis
    };
    const variant variants[] = {
        {"glass ball, perspective, Fresnel", 64, 64, 64, true, false, false, false, false, false,
         fresnel(100)},
        {"glass ball, parallel, fixed shares", 64, 64, 64, false, false, false, false, false, false,
         rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.6f}},
        {"non-cubic, cut plane, anisotropic", 48, 40, 56, true, true, true, false, false, false,
         fresnel(100, 2)},
        {"opacity correction, 5 bounces, skip 0", 64, 48, 64, true, false, false, true, false,
         false, rv_raytrace{100, 5, 0, RV_WEIGHT_FRESNEL, 0, 0}},
        {"16-bit volume, difference index", 40, 40, 40, true, false, false, false, true, true,
         fresnel(100 * 257)},
        {"no bounces: eq. (1) only", 64, 64, 64, true, false, false, false, false, false,
         fresnel(100, 0)},
        {"principal-axis ties, parallel", 64, 64, 64, false, false, false, false, false, false,
         fresnel(100), true},
    };
    for (const variant& v : variants) {
        SCOPED_TRACE(v.name);
        scene s;
        s.desc = rv_volume_desc{v.nx, v.ny, v.nz, v.u16 ? RV_VOXEL_U16 : RV_VOXEL_U8};
        const std::vector<uint8_t> g = rv::host::glass_ball(v.nx, v.ny, v.nz);
        if (v.u16) {
            for (uint8_t b : g) {
                const uint32_t q = b * 257u;
                s.voxels.push_back(static_cast<uint8_t>(q));
                s.voxels.push_back(static_cast<uint8_t>(q >> 8));
            }
            const auto small = cloud_and_glass_lut();
            s.lut.resize(65536);
            for (size_t i = 0; i < s.lut.size(); ++i) s.lut[i] = small[i / 257];
        } else {
            s.voxels = g;
            s.lut = cloud_and_glass_lut();
        }
        s.mode.raytrace = 1;
        s.mode.opacity_correction = v.opacity_correction ? 1 : 0;
        s.mode.lut_index = v.difference_index ? RV_INDEX_DIFFERENCE : RV_INDEX_VALUE;
        const float c[3] = {v.nx / 2.0f, v.ny / 2.0f, v.nz / 2.0f};
        const float eye[3] = {v.diagonal ? c[0] - 2.2f * v.nx : c[0] + 15, c[1] - 2.2f * v.ny,
                              v.diagonal ? c[2] : c[2] + 20};
        s.view =
            v.perspective ? perspective_view(eye, c, 48, 40) : parallel_view(v.nx, eye, 48, 60);
        if (!v.perspective)
            for (int i = 0; i < 3; ++i) s.view.center[i] = c[i];
        std::vector<rv_plane> cuts;
        if (v.cut) cuts.push_back(rv_plane{{c[0], c[1], c[2]}, {0.3f, 0.2f, 1.0f}});
        const float spacing[3] = {1.0f, 1.25f, 0.8f};
        const traced t = render_both(s, v.rt, cuts, v.anisotropic ? spacing : nullptr);
        ASSERT_EQ(t.vp.size(), t.plain.rgba.size());
        size_t differ = 0;
        for (size_t i = 0; i < t.vp.size(); ++i) differ += t.vp[i] != t.plain.rgba[i];
        EXPECT_EQ(differ, 0u);
        EXPECT_EQ(t.info.rays, t.plain.rays);
        const uint64_t pixels = 48u * 48u;
        if (v.rt.max_bounces == 0)
            EXPECT_EQ(t.info.rays, pixels);
        else
            EXPECT_GT(t.info.rays, pixels) << "some rays hit the glass";
        EXPECT_LE(t.info.rays, pixels * ((2u << v.rt.max_bounces) - 1));
        EXPECT_EQ(t.info.machine_cycle_ps, 640000u) << "3 x 160 + 2 x 80 ns (s.5.3)";
        for (float x : t.vp) ASSERT_TRUE(std::isfinite(x));
        // Deterministic: the same scene again gives the same bits.
        EXPECT_EQ(render_both(s, v.rt, cuts, v.anisotropic ? spacing : nullptr).vp, t.vp);
    }
}

// s.5.2 normals on a ball of radius 40 seen along the z axis, rays through the voxel centres.
// Each hit lies within half a slice of where the ray crosses the voxelised surface; the normal
// is (E - W) x (N - S), the sum of the paper's four products, so each slope is a central
// difference over 2 voxels, off by at most (0.5 + 0.5) / 2 = 0.5 plus the sphere's truncation
// error f''' h^2 / 6 (< 0.01 within 60 degrees of facing, R = 40). A slope error vector of length
// at most e = 0.51 sqrt 2 turns the normal by at most 2 atan(e / 2) = 39.7 degrees.
TEST(RaytraceNormals, BallAlongAnAxisWithinTheQuantisationBound)
{
    const uint32_t n = 128;
    const double c = 64, radius = 40;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = ball(n, c, c, c, radius, 200, false);
    s.lut = glass_lut(100, 1.5f);
    const float eye[3] = {64, 64, 64 + 200};
    s.view = parallel_view(n, eye, n, static_cast<float>(n));
    s.view.up[2] = 0;
    s.view.up[1] = 1;
    s.mode.raytrace = 1;
    auto settings = rv::plain::settings_from(s.view, s.mode);
    rv::plain::set_raytrace(settings, fresnel(100));
    settings.record_surfaces = true;
    const rv::plain::volume_view vol{{n, n, n}, 1, s.voxels.data()};
    const auto f =
        rv::plain::render(vol, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
    const double bound = 2 * std::atan(0.51 * std::sqrt(2.0) / 2) * 180 / 3.14159265358979323846;
    double worst = 0, sum = 0;
    unsigned count = 0;
    for (const auto& p : f.surfaces) {
        if (!p.hit) continue;
        const rv::eq::vec3 analytic = p.surface.point - rv::eq::vec3{c, c, c};
        if (angle_deg(analytic, {0, 0, 1}) > 60) continue;
        const double e = angle_deg(p.surface.normal, analytic);
        worst = std::max(worst, e);
        sum += e;
        ++count;
    }
    std::printf(
        "ball along z: %u hits within 60 deg of facing, mean %.2f, worst %.2f deg (bound %.2f)\n",
        count, sum / count, worst, bound);
    EXPECT_GT(count, 3000u);
    EXPECT_LE(worst, bound);
    // Facing the ray at the centre pixel, the neighbours' hits are level: exact.
    const auto& centre = f.surfaces[n / 2 + n * (n / 2)];
    ASSERT_TRUE(centre.hit);
    EXPECT_LT(angle_deg(centre.surface.normal, {0, 0, 1}), 1e-9);
}

// The normal's fallbacks (docs/design.md, "Ray tracing"): a parallel ray that missed, or hit
// another surface more than 4 slices away, is not used; with no product left the gradient of the
// 5-voxel reads is; with that zero too the normal faces the ray. Never NaN, never zero-length.
TEST(RaytraceNormals, FallbacksAreFiniteUnitVectors)
{
    using rv::rt::hit_record;
    const uint32_t dims[3] = {16, 16, 16};
    const double spacing[3] = {1, 1, 1};
    const rv::eq::ray_geometry ray{{8.3, 7.6, -4}, {0, 0, 1}};
    const rv::eq::slice_range s = rv::eq::sample_slices(ray, dims);
    ASSERT_EQ(s.axis, 2u);
    hit_record h;
    h.main = 5;
    h.v_main[0] = 0;
    h.v_main[1] = 200;
    for (auto& v : h.v_par) {
        v[0] = 0;
        v[1] = 200;
    }
    // All four at the same slice: the plane z = 5 exactly, facing the ray.
    for (int& p : h.par) p = 5;
    auto sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::parallel_rays);
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
    // W met a surface 7 slices further (another surface), E missed: S and N remain, opposite each
    // other, so no product: the gradient, along z here.
    h.par[rv::rt::west] = 12;
    h.par[rv::rt::east] = -1;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::gradient);
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
    // Three neighbours (W missing): two products.
    h.par[rv::rt::east] = 6;
    h.par[rv::rt::west] = -1;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::partial);
    EXPECT_NEAR(glm::length(sf.normal), 1.0, 1e-12);
    EXPECT_LT(sf.normal.z, 0.0);
    EXPECT_GT(sf.normal.x, 0.0)
        << "the surface recedes towards +x, so the normal facing the ray leans to +x";
    // Nothing usable and flat values: the normal faces the ray.
    for (int& p : h.par) p = -1;
    h.v_main[0] = h.v_main[1] = 100;
    for (auto& v : h.v_par) v[0] = v[1] = 100;
    sf = rv::rt::surface_at(ray, s, dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::facing);
    EXPECT_EQ(sf.normal.z, -1.0);
    // A parallel ray outside the volume's side does not count either.
    const rv::eq::ray_geometry edge{{0.2, 7.6, -4}, {0, 0, 1}};
    for (int& p : h.par) p = 5;
    h.v_main[1] = 200;
    sf = rv::rt::surface_at(edge, rv::eq::sample_slices(edge, dims), dims, spacing, h);
    EXPECT_EQ(sf.source, rv::rt::normal_source::partial) << "W lies at x = -0.8";
    EXPECT_NEAR(sf.normal.z, -1.0, 1e-15);
}

// A partial-volume edge: the candidate pair holds a voxel half inside; the hit lies where the
// values cross the level halfway between the media, and the indices are the media's own, not the
// mixed voxel's.
TEST(RaytraceNormals, PartialVolumeEdgeUsesTheMediaOnEitherSide)
{
    const float values[6] = {0, 0, 125, 250, 250, 250};
    const float index[6] = {1.0f, 1.0f, 1.25f, 1.5f, 1.5f, 1.5f};
    uint8_t flags[6] = {0, 0, 1, 1, 0, 0}; // |125 - 0| and |250 - 125| >= delta 100
    const float par[24] = {};
    const rv::rt::hit_record h = rv::rt::select_hits(flags, 6, 0, values, index, par);
    EXPECT_EQ(h.main, 2);
    EXPECT_EQ(h.n_before, 1.0f);
    EXPECT_EQ(h.n_after, 1.5f);
    EXPECT_EQ(h.at_main, 1.0f) << "level 125 is reached at sample 2";
    const float step[4] = {0, 0, 250, 250};
    EXPECT_EQ(rv::rt::crossing(step, 2, 4), 0.5f) << "a step edge: the pair's midpoint";
    const float ramp[4] = {0, 50, 250, 250};
    EXPECT_FLOAT_EQ(rv::rt::crossing(ramp, 2, 4), 75.0f / 200.0f);
}

// Oblique views: the figures docs/design.md quotes (median and 90th percentile of the error), for
// a binary ball and a partial-volume one. Every normal is a finite unit vector facing the ray.
TEST(RaytraceNormals, ObliqueViewFiguresAndUnitNormals)
{
    const uint32_t n = 128;
    const double c = 64, radius = 40;
    for (bool partial_volume : {false, true}) {
        scene s;
        s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
        s.voxels = ball(n, c, c, c, radius, 200, partial_volume);
        s.lut = glass_lut(100, 1.5f);
        const float eye[3] = {64 + 200, 64 - 150, 64 + 90};
        s.view = parallel_view(n, eye, 128, 100);
        s.mode.raytrace = 1;
        auto settings = rv::plain::settings_from(s.view, s.mode);
        rv::plain::set_raytrace(settings, fresnel(100));
        settings.record_surfaces = true;
        const rv::plain::volume_view vol{{n, n, n}, 1, s.voxels.data()};
        const auto f =
            rv::plain::render(vol, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings);
        const rv::eq::vec3 d =
            rv::eq::normalize(rv::eq::vec3{c, c, c} - rv::eq::vec3{eye[0], eye[1], eye[2]});
        std::vector<double> errs;
        unsigned fallback = 0;
        for (const auto& p : f.surfaces) {
            if (!p.hit) continue;
            const rv::eq::vec3& nn = p.surface.normal;
            ASSERT_TRUE(std::isfinite(nn.x) && std::isfinite(nn.y) && std::isfinite(nn.z));
            EXPECT_NEAR(glm::length(nn), 1.0, 1e-12);
            EXPECT_LE(glm::dot(nn, d), 0.0) << "faces the incoming ray";
            fallback += p.surface.source != rv::rt::normal_source::parallel_rays;
            const rv::eq::vec3 analytic = p.surface.point - rv::eq::vec3{c, c, c};
            if (angle_deg(analytic, d * -1.0) <= 60) errs.push_back(angle_deg(nn, analytic));
        }
        std::sort(errs.begin(), errs.end());
        ASSERT_GT(errs.size(), 3000u);
        std::printf("%s ball, oblique view: %zu hits, median %.1f, 90th percentile %.1f deg; %u "
                    "normals from the fallbacks\n",
                    partial_volume ? "partial-volume" : "binary", errs.size(),
                    errs[errs.size() / 2], errs[errs.size() * 9 / 10], fallback);
        // The silhouette's rays have neighbours that miss: the fallbacks are exercised.
        EXPECT_GT(fallback, 0u);
    }
}

// A half-space of value 200 (x >= 32 in a 64^3 volume, the rest 0) and the view from -x tilted
// by `tilt_deg` about z, parallel rays through the middle.
scene slab_scene(float tilt_deg, float glass_index)
{
    const uint32_t n = 64;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(n) * n * n, 0);
    for (uint32_t z = 0; z < n; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 32; x < n; ++x)
                s.voxels[x + n * (y + static_cast<size_t>(n) * z)] = 200;
    s.lut = glass_lut(100, glass_index);
    const double a = tilt_deg * 3.14159265358979323846 / 180;
    const float eye[3] = {static_cast<float>(32 - 200 * std::cos(a)),
                          static_cast<float>(32 - 200 * std::sin(a)), 32};
    s.view = parallel_view(n, eye, 16, 16);
    s.mode.raytrace = 1;
    return s;
}

// A higher-order ray must not find the surface it starts on: at the slab's face the reflected
// ray leaves the volume and the refracted one crosses the slab to the volume's far side, where no
// value changes, so every pixel issues exactly 3 rays, at normal and at oblique incidence.
TEST(RaytraceHardCases, SecondaryRayDoesNotRedetectItsSurface)
{
    for (float tilt : {0.0f, 20.0f, 35.0f}) {
        SCOPED_TRACE(tilt);
        const traced t = render_both(slab_scene(tilt, 1.5f), fresnel(100));
        EXPECT_EQ(t.info.rays, 3u * 16 * 16);
        EXPECT_EQ(t.plain.rays, 3u * 16 * 16);
    }
    // A partial-volume face (the voxels at x = 32 half full, 100 of 200): the level halfway
    // between the media (100) is reached on that voxel's sample, so both children start there,
    // each next to a difference of 100 = delta. Skipping it (skip 1) gives 3 rays a pixel again;
    // without the skip both children find the face again.
    scene s = slab_scene(0, 1.5f);
    for (size_t i = 32; i < s.voxels.size(); i += 64) s.voxels[i] = 100;
    EXPECT_EQ(render_both(s, fresnel(100)).info.rays, 3u * 16 * 16);
    rv_raytrace no_skip = fresnel(100);
    no_skip.skip = 0;
    EXPECT_GT(render_both(s, no_skip).info.rays, 3u * 16 * 16) << "the case needs the skip";
}

// A mirror (fixed shares: reflect 1) in clear space: every pixel is the background exactly, as
// the reflected ray leaves the volume; with transmit 1 the refracted ray (index ratio 1 goes
// straight on) sees the clear slab and then the background.
TEST(RaytraceHardCases, RaysThatLeaveTheVolumeSeeTheBackground)
{
    for (int reflect : {1, 0}) {
        const rv_raytrace rt{
            100, 3, 1, RV_WEIGHT_FIXED, reflect ? 1.0f : 0.0f, reflect ? 0.0f : 1.0f};
        const traced t = render_both(slab_scene(25, 1.0f), rt);
        for (size_t p = 0; p < 16 * 16; ++p) {
            EXPECT_EQ(t.vp[4 * p + 0], 0.1f);
            EXPECT_EQ(t.vp[4 * p + 1], 0.2f);
            EXPECT_EQ(t.vp[4 * p + 2], 0.3f);
            EXPECT_EQ(t.vp[4 * p + 3], 0.0f) << "all of the pixel is background";
        }
        EXPECT_EQ(t.info.rays, 2u * 16 * 16) << "one child each: the other share is 0";
    }
}

TEST(RaytraceHardCases, ScatterAtGrazingUnitRatioAndTotalInternalReflection)
{
    using rv::eq::vec3;
    const vec3 n{0, 0, 1};
    // Index ratio 1: the refracted ray goes straight on (bit for bit), nothing reflects.
    for (double deg : {0.0, 30.0, 60.0, 89.0}) {
        const double a = deg * 3.14159265358979323846 / 180;
        const vec3 d{std::sin(a), 0, -std::cos(a)};
        const auto sc = rv::rt::scatter_at(d, n, 1.33f, 1.33f);
        EXPECT_FALSE(sc.total_internal_reflection);
        EXPECT_EQ(sc.refracted.x, d.x);
        EXPECT_EQ(sc.refracted.y, d.y);
        EXPECT_EQ(sc.refracted.z, d.z);
        EXPECT_EQ(sc.reflectance, 0.0f);
        EXPECT_NEAR(sc.reflected.z, -d.z, 1e-15) << "mirror image";
    }
    // Grazing: cos i = 0; everything reflects and nothing is NaN.
    const auto g = rv::rt::scatter_at({1, 0, 0}, n, 1.0f, 1.5f);
    EXPECT_EQ(g.reflectance, 1.0f);
    EXPECT_TRUE(std::isfinite(g.refracted.x) && std::isfinite(g.reflected.x));
    // With the same index on both sides there is no interface: nothing reflects, even grazing.
    const auto g1 = rv::rt::scatter_at({1, 0, 0}, n, 1.0f, 1.0f);
    EXPECT_EQ(g1.reflectance, 0.0f);
    EXPECT_EQ(g1.refracted.x, 1.0);
    // Glass to air beyond the critical angle asin(1 / 1.5) = 41.8 degrees: reflection only.
    for (double deg : {41.0, 42.5, 70.0}) {
        const double a = deg * 3.14159265358979323846 / 180;
        const auto sc = rv::rt::scatter_at({std::sin(a), 0, -std::cos(a)}, n, 1.5f, 1.0f);
        EXPECT_EQ(sc.total_internal_reflection, deg > 41.81) << deg;
        float kr, kt;
        rv::rt::shares(sc, rv::rt::params{}, kr, kt);
        if (deg > 41.81) {
            EXPECT_EQ(kr, 1.0f);
            EXPECT_EQ(kt, 0.0f);
        } else {
            EXPECT_GT(kt, 0.0f);
            EXPECT_NEAR(kr + kt, 1.0f, 1e-7);
        }
    }
    // Fresnel at normal incidence, air to glass: ((1.5 - 1) / 2.5)^2 = 0.04.
    EXPECT_NEAR(rv::rt::scatter_at({0, 0, -1}, n, 1.0f, 1.5f).reflectance, 0.04, 1e-7);
}

// Inside glass (index 1.5) the rays meet the glass-air face at 60 degrees, beyond the critical
// angle: each pixel issues the primary ray and one reflected ray, which leaves the volume. Below
// it (30 degrees) the refracted ray into the air is issued too.
TEST(RaytraceHardCases, TotalInternalReflectionIssuesOnlyTheReflection)
{
    for (float tilt : {60.0f, 30.0f}) {
        SCOPED_TRACE(tilt);
        scene s = slab_scene(tilt, 1.0f);
        // Swap: glass (200) for x < 32, air beyond; the eye inside the glass.
        for (uint8_t& v : s.voxels) v = v == 200 ? 0 : 200;
        s.lut = glass_lut(100, 1.5f);
        const double a = tilt * 3.14159265358979323846 / 180;
        const float eye[3] = {static_cast<float>(32 - 20 * std::cos(a)),
                              static_cast<float>(32 - 20 * std::sin(a)), 32};
        s.view = parallel_view(64, eye, 8, 4);
        for (int i = 0; i < 3; ++i) s.view.center[i] = 32;
        const traced t = render_both(s, fresnel(100));
        EXPECT_EQ(t.info.rays, (tilt > 45 ? 2u : 3u) * 8 * 8);
        EXPECT_EQ(t.vp, t.plain.rgba);
    }
}

// Rays grazing a surface, and the silhouette of a ball: finite pixels, at most 15 rays a pixel,
// the same bits in both renderers.
TEST(RaytraceHardCases, GrazingRaysAndSilhouettes)
{
    scene s = slab_scene(89.5f, 1.5f);
    s.view.view_height = 64;
    s.view.width = s.view.height = 32;
    traced t = render_both(s, fresnel(100));
    EXPECT_EQ(t.vp, t.plain.rgba);
    EXPECT_LE(t.info.rays, 15u * 32 * 32);
    for (float x : t.vp) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f && x <= 1.0f) << x;
    scene b;
    b.desc = rv_volume_desc{64, 64, 64, RV_VOXEL_U8};
    b.voxels = ball(64, 32, 32, 32, 20, 200, false);
    b.lut = glass_lut(100, 1.5f);
    const float eye[3] = {32 + 100, 32 - 70, 32 + 40};
    b.view = parallel_view(64, eye, 48, 44); // the ball fills the middle, its rim grazes
    b.mode.raytrace = 1;
    t = render_both(b, fresnel(100));
    EXPECT_EQ(t.vp, t.plain.rgba);
    EXPECT_LE(t.info.rays, 15u * 48 * 48);
    for (float x : t.vp) ASSERT_TRUE(std::isfinite(x) && x >= 0.0f && x <= 1.0f) << x;
}

// With the index 1 on both sides and Fresnel shares nothing reflects and the refracted ray goes
// straight on from the hit, so the ray-traced pixel is eq. (1) over the whole ray split at each
// surface: the volume-rendered pixel, up to the rounding of the regrouped sums. Bound: each of the
// (at most 4) pieces is a tree of n = 64 leaves, relative error (n - 1 + 2 log2 n) u each
// (docs/results.md), so 4 x 75 x 2^-24 = 1.8e-5.
TEST(RaytraceHardCases, IndexRatioOneIsVolumeRendering)
{
    scene s;
    s.desc = rv_volume_desc{64, 64, 64, RV_VOXEL_U8};
    s.voxels = rv::host::glass_ball(64, 64, 64);
    s.lut = cloud_and_glass_lut();
    for (auto& e : s.lut) e.refractive_index = 1.0f;
    const float c[3] = {32, 32, 32};
    const float eye[3] = {40, -110, 50};
    s.view = perspective_view(eye, c, 48, 40);
    s.mode.raytrace = 1;
    const traced t = render_both(s, fresnel(100));
    scene v = s;
    v.mode.raytrace = 0;
    rv::test::vp_device d;
    const std::vector<float> volume = rv::test::render_vp(d, v);
    double worst = 0;
    for (size_t i = 0; i < volume.size(); ++i)
        worst = std::max(worst, std::fabs(double(volume[i]) - t.vp[i]));
    std::printf("index ratio 1: ray-traced vs volume-rendered, worst %.3g\n", worst);
    EXPECT_LE(worst, 4 * 75 * std::ldexp(1.0, -24));
    EXPECT_GT(t.info.rays, 48u * 48u) << "the glass was hit";
}

// The nested shells of side n seen from their centre towards `at`, `pixels` square, fov 60:
// shells of index 1, opacity `opacity`.
scene shells_from_inside(uint32_t n, uint32_t pixels, float opacity, const float at[3])
{
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = rv::host::nested_shells(n, n, n);
    s.lut = glass_lut(100, 1.0f, opacity);
    const float c = n / 2.0f;
    const float eye[3] = {c, c, c};
    s.view = perspective_view(eye, at, pixels, 60);
    s.mode.raytrace = 1;
    return s;
}

// The nested shells seen from their centre: every ray of the first 3 generations hits a surface
// (the shells are closed about the eye), so each pixel issues 1 + 2 + 4 + 8 = 15 rays (s.5.3).
// Fixed shares and one refractive index: no total internal reflection cuts a ray tree short.
TEST(RaytraceHardCases, NestedShellsGiveFifteenRaysAPixel)
{
    const float at[3] = {32.3f, 64, 35};
    const scene s = shells_from_inside(64, 24, 0.05f, at);
    const traced t = render_both(s, rv_raytrace{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f});
    EXPECT_EQ(t.info.rays, 15u * 24 * 24);
    EXPECT_EQ(t.plain.rays, 15u * 24 * 24);
    EXPECT_EQ(t.vp, t.plain.rgba);
}

// The higher-order rays come back to the ray generator in the batch the link returns, and each
// generation of a row goes round the pipeline once more.
TEST(RaytraceTrace, ChildrenGoRoundThePipelineAgain)
{
    scene s = slab_scene(20, 1.5f);
    rv::test::vp_device d;
    const rv_raytrace rt = fresnel(100);
    rv::test::check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    rv_frame_info info{};
    rv::test::render_vp(d, s, &info);
    const uint64_t rows = s.view.height;
    const uint64_t children = rows; // one generation of children per row: the slab's face
    EXPECT_EQ(d.machine().link_rays.transactions(), rows + children);
    EXPECT_EQ(d.machine().link_pixels.transactions(), rows + children);
    EXPECT_EQ(d.machine().link_frame.transactions(), rows) << "each row written once";
    EXPECT_EQ(info.rays, 3u * 16 * 16);
}

// Driver and device refuse what ray tracing cannot do, with a clear status, and stay usable.
TEST(RaytraceDriver, BadParametersAndCombinations)
{
    rv::test::vp_device d;
    const rv_raytrace good = fresnel(50);
    rv_raytrace bad = good;
    bad.delta = 0;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad.delta = NAN;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.max_bounces = 8;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.skip = 9;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.weighting = static_cast<rv_weighting>(2);
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = rv_raytrace{50, 3, 1, RV_WEIGHT_FIXED, 0.6f, 0.6f};
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE) << "shares sum above 1";
    EXPECT_EQ(rv_set_raytrace(d.dev(), nullptr), RV_ERR_NULL);
    rv_mode m{};
    m.raytrace = 2;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_BAD_VALUE);
    m.raytrace = 1;
    m.model = RV_CONTINUOUS;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_UNSUPPORTED);
    m.model = RV_DISCRETE;
    m.depth_gradient_shading = 1;
    m.shading_ambient = 0.3f;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_UNSUPPORTED);
    // Ray tracing on but never parameterised: refused before the device is asked.
    // (Statuses, not render_vp's exception: a C++ throw after the SystemC kernel has switched
    // coroutines leaves ASan's stack bookkeeping stale, and it then reports false positives.)
    scene s = slab_scene(0, 1.5f);
    ASSERT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), RV_OK);
    ASSERT_EQ(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), RV_OK);
    ASSERT_EQ(rv_set_view(d.dev(), &s.view), RV_OK);
    ASSERT_EQ(rv_set_mode(d.dev(), &s.mode), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_RAYTRACE);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_RAYTRACE) << "and again: nothing changed";
    // With a cross-section the device refuses the mode.
    ASSERT_EQ(rv_set_raytrace(d.dev(), &good), RV_OK);
    rv_section section{1, 0, {{32, 32, 32}, {1, 0, 0}}};
    ASSERT_EQ(rv_set_section(d.dev(), &section), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_UNSUPPORTED);
    // Everything else intact: without the section it renders.
    section.enabled = 0;
    ASSERT_EQ(rv_set_section(d.dev(), &section), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 0xFFFFFFFFu), RV_OK) << rv_device_error(d.dev());
}

// The paper's ray-tracing row (s.5.3): 512^3 on all 512 nodes, a 512^2 screen, 160 / 80 ns
// DRAM, 3 intersections per pixel: 512^2 x 15 rays of 640 ns = 2516.58 ms (printed: 2520 ms).
TEST(PaperTable, RayTracingFrameTimeWithinOnePercent)
{
    const float at[3] = {256.3f, 512, 270};
    const scene s = shells_from_inside(512, 512, 0.02f, at);
    rv::test::vp_device d;
    const rv_raytrace rt{100, 3, 1, RV_WEIGHT_FIXED, 0.3f, 0.7f};
    rv::test::check(rv_set_raytrace(d.dev(), &rt), "raytrace");
    rv_frame_info info{};
    rv::test::render_vp(d, s, &info);
    const double expected_ns = 512.0 * 512 * 15 * 640;
    EXPECT_EQ(info.rays, 15u * 512 * 512);
    EXPECT_EQ(info.machine_cycle_ps, 640000u);
    EXPECT_NEAR(static_cast<double>(info.simulated_ns), expected_ns, 0.01 * expected_ns)
        << "paper: 2520 ms";
    std::printf("ray tracing 512^3, 512^2: %u rays, %.2f ms simulated\n", info.rays,
                info.simulated_ns / 1e6);
}

} // namespace
