// SPDX-License-Identifier: MIT
#include "plain/plain_renderer.h"

#include <stdexcept>

namespace rv::plain {

settings settings_from(const rv_view& view, const rv_mode& mode, const float spacing[3])
{
    settings s;
    for (int i = 0; i < 3 && spacing != nullptr; ++i) s.spacing[i] = spacing[i];
    s.camera.perspective = view.projection == RV_PERSPECTIVE;
    s.camera.eye = {view.eye[0], view.eye[1], view.eye[2]};
    s.camera.center = {view.center[0], view.center[1], view.center[2]};
    s.camera.up = {view.up[0], view.up[1], view.up[2]};
    s.camera.fov_deg = view.fov_deg;
    s.camera.view_height = view.view_height;
    s.camera.width = view.width;
    s.camera.height = view.height;
    s.continuous = mode.model == RV_CONTINUOUS;
    s.by_difference = mode.lut_index == RV_INDEX_DIFFERENCE;
    s.depth_gradient = mode.depth_gradient_shading != 0;
    s.equal_step = mode.sampling == RV_SAMPLING_EQUAL_STEP;
    s.opacity_correct = mode.opacity_correction != 0;
    static const unsigned bits[4] = {0, 8, 12, 16};
    s.fixed_bits = bits[static_cast<unsigned>(mode.precision) & 3u];
    s.ambient = mode.shading_ambient;
    s.diffuse = mode.shading_diffuse;
    s.raytrace = mode.raytrace != 0;
    for (int i = 0; i < 3; ++i) s.background[i] = view.background[i];
    return s;
}

void set_section(settings& s, const rv_section& section)
{
    s.section_on = section.enabled != 0;
    s.section_over = section.over_volume != 0;
    s.section = planes_from(&section.plane, 1)[0];
}

void set_raytrace(settings& s, const rv_raytrace& r)
{
    s.rt.delta = r.delta;
    s.rt.max_bounces = r.max_bounces;
    s.rt.skip = r.skip;
    s.rt.weights = r.weighting == RV_WEIGHT_FIXED ? rt::weighting::fixed : rt::weighting::fresnel;
    s.rt.reflect = r.reflect;
    s.rt.transmit = r.transmit;
}

std::vector<eq::plane> planes_from(const rv_plane* planes, size_t count)
{
    std::vector<eq::plane> out;
    for (size_t i = 0; i < count; ++i) {
        const rv_plane& p = planes[i];
        out.push_back(eq::plane{{p.point[0], p.point[1], p.point[2]},
                                {p.normal[0], p.normal[1], p.normal[2]}});
    }
    return out;
}

std::vector<eq::lut_entry> hardware_table(const rv_lut_entry* entries, size_t count)
{
    std::vector<eq::lut_entry> table(count);
    for (size_t i = 0; i < count; ++i) {
        const rv_lut_entry& e = entries[i];
        table[i] = eq::lut_entry{e.r, e.g, e.b, 1.0f - e.opacity, e.refractive_index};
    }
    return table;
}

namespace {

uint32_t voxel_of(const volume_view& volume, size_t index)
{
    const uint8_t* p = volume.data + index * volume.voxel_bytes;
    return volume.voxel_bytes == 2 ? static_cast<uint32_t>(p[0] | (p[1] << 8)) : p[0];
}

// The camera's image, every pixel 0.
frame blank_frame(const eq::camera& cam)
{
    frame out;
    out.width = cam.width;
    out.height = cam.height;
    out.rgba.assign(4 * static_cast<size_t>(cam.width) * cam.height, 0.0f);
    return out;
}

// Ray tracing (s.5), the machine's algorithm pixel by pixel: each pixel's rays generation by
// generation, in the order the ray generator issues them. Unlike the VMU model it reads all 5
// rays' samples in full, so comparing the two shows that what the model skips cannot matter.
frame render_traced(const volume_view& volume, const std::vector<eq::lut_entry>& table,
                    const settings& s)
{
    const uint32_t* dims = volume.dims;
    const eq::camera& cam = s.camera;
    frame out = blank_frame(cam);
    if (s.record_surfaces) out.surfaces.resize(static_cast<size_t>(cam.width) * cam.height);
    struct pending {
        eq::ray_geometry geom;
        unsigned generation;
        float weight;
    };
    std::vector<pending> current, next;
    std::vector<float> main, par, refraction;
    std::vector<uint8_t> flags;
    std::vector<eq::ka> leaves, scratch;
    const bool by_difference = s.by_difference;
    for (uint32_t w = 0; w < cam.height; ++w) {
        for (uint32_t c = 0; c < cam.width; ++c) {
            const size_t pixel = c + static_cast<size_t>(cam.width) * w;
            rt::pixel_sum sum;
            current.assign(1, pending{eq::index_ray(eq::camera_ray(cam, c, w), s.spacing), 0, 1.0f});
            while (!current.empty()) {
                next.clear();
                for (const pending& ray : current) {
                    eq::slice_range sl = eq::sample_slices(ray.geom, dims);
                    eq::clip_samples(sl, ray.geom, s.spacing, s.cut_planes.data(),
                                     static_cast<unsigned>(s.cut_planes.size()));
                    const bool spawns = ray.generation < s.rt.max_bounces;
                    const int from = rt::first_candidate(ray.generation, s.rt.skip);
                    ++out.rays;
                    out.samples += static_cast<uint64_t>(sl.count);
                    const size_t n = static_cast<size_t>(sl.count);
                    main.resize(n);
                    par.resize(4 * n);
                    leaves.resize(n);
                    refraction.resize(n);
                    flags.assign(n, 0);
                    for (int j = 0; j < sl.count; ++j) {
                        const int k = sl.first + j * sl.step;
                        double pu, pv;
                        eq::slice_point(ray.geom, sl, k, pu, pv);
                        auto fetch = [&](int iu, int iv) {
                            uint32_t at[3];
                            at[sl.axis] = static_cast<uint32_t>(k);
                            at[sl.u] = static_cast<uint32_t>(iu);
                            at[sl.v] = static_cast<uint32_t>(iv);
                            return voxel_of(volume, at[0] + static_cast<size_t>(dims[0]) *
                                                               (at[1] + static_cast<size_t>(dims[1]) * at[2]));
                        };
                        rt::cross_read(fetch, pu, pv, static_cast<int>(dims[sl.u]),
                                       static_cast<int>(dims[sl.v]), main[j], par.data() + 4 * j);
                    }
                    const double step = eq::sample_step(ray.geom, sl);
                    for (int j = 0; j < sl.count; ++j) {
                        const eq::lut_entry e = eq::lut_lookup(table.data(), table.size(),
                                                               eq::lut_index(by_difference, main.data(), j));
                        leaves[j] = s.opacity_correct ? eq::leaf_of(e, step) : eq::leaf_of(e);
                        refraction[j] = by_difference
                                            ? eq::lut_lookup(table.data(), table.size(), main[j]).refractive_index
                                            : e.refractive_index;
                        if (rt::is_candidate(main.data(), j, from, s.rt.delta)) flags[j] |= 1u;
                        for (unsigned p = 0; p < 4; ++p) {
                            if (rt::is_candidate(par.data() + p, j, from, s.rt.delta, 4)) {
                                flags[j] |= static_cast<uint8_t>(2u << p);
                            }
                        }
                    }
                    const rt::hit_record h =
                        rt::select_hits(flags.data(), sl.count, spawns ? sl.count : 0, main.data(),
                                        refraction.data(), par.data());
                    eq::slice_range composite = sl;
                    if (h.main >= 0) composite.count = h.main;
                    const int leaves_n = eq::tree_span(composite, static_cast<int>(dims[sl.axis]));
                    const eq::ka k = eq::tree_composite(leaves.data(), composite, leaves_n,
                                                        eq::clear_leaf, scratch);
                    // At the bounce limit a hit ends the ray: beyond it is background.
                    const bool hit = spawns && h.main >= 0;
                    rt::add_ray(sum, ray.weight, k, !hit);
                    if (!hit) continue;
                    rt::child_ray kids[2];
                    rt::surface surf;
                    const unsigned nk = rt::children_of(ray.geom, sl, dims, s.spacing, h, ray.weight,
                                                        k.alpha, s.rt, kids, &surf);
                    if (s.record_surfaces && ray.generation == 0) {
                        out.surfaces[pixel] = primary_surface{true, surf};
                    }
                    for (unsigned i = 0; i < nk; ++i) {
                        next.push_back(pending{rt::child_geometry(kids[i], s.spacing),
                                               ray.generation + 1, kids[i].weight});
                    }
                }
                current.swap(next);
            }
            eq::pixel_of(rt::as_leaf(sum), 1.0f, s.background, out.rgba.data() + 4 * pixel);
        }
    }
    return out;
}

} // namespace

frame render(const volume_view& volume, const std::vector<eq::lut_entry>& table,
             const settings& s)
{
    if (table.empty()) throw std::invalid_argument("plain renderer: empty LUT");
    if (s.raytrace) return render_traced(volume, table, s);
    const uint32_t* dims = volume.dims;
    const eq::camera& cam = s.camera;
    frame out = blank_frame(cam);
    const size_t pixels = static_cast<size_t>(cam.width) * cam.height;
    std::vector<eq::kad> composited(pixels);
    std::vector<eq::surface_point> points(s.depth_gradient ? pixels : 0);
    std::vector<float> values;
    std::vector<eq::ka> leaves;
    std::vector<eq::kad> depth_leaves;
    std::vector<eq::ka> scratch;
    std::vector<eq::kad> depth_scratch;
    std::vector<eq::ka_fixed> fixed_scratch;
    auto voxel_at = [&](size_t index) -> uint32_t {
        const uint8_t* p = volume.data + index * volume.voxel_bytes;
        return volume.voxel_bytes == 2 ? static_cast<uint32_t>(p[0] | (p[1] << 8)) : p[0];
    };
    for (uint32_t w = 0; w < cam.height; ++w) {
        for (uint32_t c = 0; c < cam.width; ++c) {
            const size_t pixel = c + static_cast<size_t>(cam.width) * w;
            const eq::ray_geometry ray = eq::index_ray(eq::camera_ray(cam, c, w), s.spacing);
            eq::slice_range sl = s.equal_step ? eq::equal_step_samples(ray, dims)
                                              : eq::sample_slices(ray, dims);
            eq::clip_samples(sl, ray, s.spacing, s.cut_planes.data(),
                             static_cast<unsigned>(s.cut_planes.size()));
            double section_t = 0;
            eq::vec3 section_point{0, 0, 0};
            const bool section = s.section_on &&
                                 eq::section_hit(ray, s.spacing, s.section, dims, section_t, section_point);
            if (s.section_on) {
                if (!s.section_over) sl.count = 0;
                else eq::clip_to_behind(sl, ray, s.spacing, s.section);
            }
            ++out.rays;
            out.samples += static_cast<uint64_t>(sl.count) + (section ? 1 : 0);
            values.resize(static_cast<size_t>(sl.count));
            leaves.resize(values.size());
            auto fetch3 = [&](int k, int iu, int iv) {
                uint32_t at[3];
                at[sl.axis] = static_cast<uint32_t>(k);
                at[sl.u] = static_cast<uint32_t>(iu);
                at[sl.v] = static_cast<uint32_t>(iv);
                return voxel_at(at[0] + static_cast<size_t>(dims[0]) *
                                            (at[1] + static_cast<size_t>(dims[1]) * at[2]));
            };
            for (int j = 0; j < sl.count; ++j) {
                if (sl.equal_step) {
                    values[j] = eq::point_sample(fetch3, eq::sample_point(ray, sl, j), sl, dims,
                                                 s.continuous);
                    continue;
                }
                const int k = sl.first + j * sl.step;
                double pu, pv;
                eq::slice_point(ray, sl, k, pu, pv);
                values[j] = eq::slice_sample([&](int iu, int iv) { return fetch3(k, iu, iv); },
                                             pu, pv, static_cast<int>(dims[sl.u]),
                                             static_cast<int>(dims[sl.v]), s.continuous);
            }
            const double step = eq::sample_step(ray, sl);
            for (int j = 0; j < sl.count; ++j) {
                const eq::lut_entry e = eq::lut_lookup(table.data(), table.size(),
                                                       eq::lut_index(s.by_difference, values.data(), j));
                leaves[j] = s.opacity_correct ? eq::leaf_of(e, step) : eq::leaf_of(e);
            }
            const int n = eq::tree_span(sl, static_cast<int>(dims[sl.axis]));
            eq::ka colour{};
            if (s.fixed_bits != 0) {
                colour = eq::tree_composite_fixed(leaves.data(), sl, n, s.fixed_bits, fixed_scratch);
            } else if (!s.depth_gradient) {
                colour = eq::tree_composite(leaves.data(), sl, n, eq::clear_leaf, scratch);
            }
            eq::ka front{};
            if (section) {
                front = eq::section_leaf(
                    eq::lut_lookup(table.data(), table.size(),
                                   eq::point_sample(fetch3, section_point, sl, dims, s.continuous)),
                    s.section_over);
            }
            if (!s.depth_gradient) {
                composited[pixel] = eq::kad{section ? eq::combine(front, colour) : colour, 0.0f};
                continue;
            }
            depth_leaves.resize(leaves.size());
            for (int j = 0; j < sl.count; ++j) {
                depth_leaves[j] = eq::depth_leaf(leaves[j], ray, sl, j);
            }
            composited[pixel] = eq::tree_composite(depth_leaves.data(), sl, n,
                                                   eq::clear_depth_leaf, depth_scratch);
            if (s.fixed_bits != 0) composited[pixel].c = colour; // the depth channel stays float
            if (section) {
                eq::kad& k = composited[pixel];
                k.d = static_cast<float>(section_t) * (1.0f - front.alpha) + front.alpha * k.d;
                k.c = eq::combine(front, k.c);
            }
            points[pixel] = eq::surface_of(ray, composited[pixel], s.spacing);
        }
    }
    for (uint32_t w = 0; w < cam.height; ++w) {
        for (uint32_t c = 0; c < cam.width; ++c) {
            const size_t pixel = c + static_cast<size_t>(cam.width) * w;
            float factor = 1.0f;
            if (s.depth_gradient) {
                const eq::surface_point* window[3][3];
                for (int r = 0; r < 3; ++r) {
                    for (int k = 0; k < 3; ++k) {
                        const int64_t row = static_cast<int64_t>(w) + r - 1;
                        const int64_t col = static_cast<int64_t>(c) + k - 1;
                        const bool inside = row >= 0 && row < cam.height && col >= 0 &&
                                            col < cam.width;
                        window[r][k] = inside ? &points[col + cam.width * row] : nullptr;
                    }
                }
                factor = eq::shade_factor(window, s.ambient, s.diffuse);
            }
            eq::pixel_of(composited[pixel].c, factor, s.background, out.rgba.data() + 4 * pixel);
        }
    }
    return out;
}

} // namespace rv::plain
