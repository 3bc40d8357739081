// SPDX-License-Identifier: MIT
// The high-accuracy reference: double, small equal steps, trilinear (reference_renderer.h).
#include "reference/reference_renderer.h"

#include <algorithm>
#include <cmath>

#include "common/view.h"

namespace rv::reference {

settings settings_from(const rv_view& view, const rv_mode& mode, double step,
                       const float spacing[3])
{
    if (mode.depth_gradient_shading) {
        throw std::invalid_argument(
            "the reference has no depth-gradient shading: compare with shading off");
    }
    if (mode.lut_index == RV_INDEX_DIFFERENCE) {
        throw std::invalid_argument(
            "the reference has no difference index mode (it depends on the machine's sample "
            "spacing): compare in the value mode");
    }
    if (!(step > 0.0 && step <= 1.0)) {
        throw std::invalid_argument("the reference step must be in (0, 1] voxels");
    }
    settings s;
    s.camera = eq::camera_of(view);
    s.continuous = mode.model == RV_CONTINUOUS;
    s.step = step;
    for (int i = 0; i < 3; ++i) s.background[i] = view.background[i];
    for (int i = 0; i < 3 && spacing != nullptr; ++i) s.spacing[i] = spacing[i];
    s.gradient = mode.gradient_shading != 0;
    s.light.ambient = mode.shading_ambient;
    s.light.diffuse = mode.shading_diffuse;
    s.light.specular = mode.shading_specular;
    s.light.shininess = mode.shading_shininess;
    for (int i = 0; i < 3; ++i) {
        s.light.light[i] = mode.light[i];
        s.light.spacing[i] = s.spacing[i];
    }
    return s;
}

namespace {

struct lut_double {
    double r, g, b, opacity;
};

// The LUT at a fractional value: linear between entries, clamped (the machine's semantics).
lut_double lookup(const std::vector<rv_lut_entry>& lut, double value)
{
    const double top = static_cast<double>(lut.size() - 1);
    const double x = std::clamp(value, 0.0, top);
    const size_t i0 = static_cast<size_t>(std::floor(x));
    const size_t i1 = std::min(i0 + 1, lut.size() - 1);
    const double f = x - static_cast<double>(i0);
    const rv_lut_entry& a = lut[i0];
    const rv_lut_entry& b = lut[i1];
    auto mix = [f](double p, double q) { return p + f * (q - p); };
    return lut_double{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.opacity, b.opacity)};
}

} // namespace

frame render(const volume_view& volume, const std::vector<rv_lut_entry>& lut, const settings& s)
{
    if (lut.empty()) throw std::invalid_argument("reference: empty LUT");
    const uint32_t* dims = volume.dims;
    const int n[3] = {static_cast<int>(dims[0]), static_cast<int>(dims[1]),
                      static_cast<int>(dims[2])};
    auto voxel = [&](int x, int y, int z) -> double {
        return voxel_at(volume, static_cast<uint32_t>(x), static_cast<uint32_t>(y),
                        static_cast<uint32_t>(z));
    };
    // The continuous model's value at p: trilinear between grid values at voxel centres, edge
    // values repeated outside them; the discrete model's: the voxel whose cell holds p.
    auto value_at = [&](const eq::vec3& p) -> double {
        if (!s.continuous) {
            int c[3];
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(static_cast<int>(std::floor(p[a])), 0, n[a] - 1);
            return voxel(c[0], c[1], c[2]);
        }
        int lo[3], hi[3];
        double f[3];
        for (int a = 0; a < 3; ++a) {
            const double g = p[a] - 0.5, gf = std::floor(g);
            f[a] = g - gf;
            lo[a] = std::clamp(static_cast<int>(gf), 0, n[a] - 1);
            hi[a] = std::clamp(static_cast<int>(gf) + 1, 0, n[a] - 1);
        }
        double v = 0.0;
        for (int k = 0; k < 8; ++k) {
            const int x = k & 1 ? hi[0] : lo[0], y = k & 2 ? hi[1] : lo[1],
                      z = k & 4 ? hi[2] : lo[2];
            const double w =
                (k & 1 ? f[0] : 1 - f[0]) * (k & 2 ? f[1] : 1 - f[1]) * (k & 4 ? f[2] : 1 - f[2]);
            v += w * voxel(x, y, z);
        }
        return v;
    };
    // Gradient shading, as eq::gradient_shade but in double: K (ambient + diffuse |n.l|) plus the
    // highlight times the opacity a; the gradient per voxel index, central over one voxel.
    eq::ray_geometry current{};
    auto shade = [&](const eq::vec3& p, double a, double rgb[3]) {
        eq::vec3 n;
        for (int axis = 0; axis < 3; ++axis) {
            eq::vec3 step{0, 0, 0};
            step[axis] = 1.0;
            n[axis] = 0.5 * (value_at(p + step) - value_at(p - step)) / s.spacing[axis];
        }
        const double n_len = glm::length(n);
        const eq::gradient_light& L = s.light;
        if (!(n_len > 0.0)) {
            for (int k = 0; k < 3; ++k) rgb[k] *= L.ambient + L.diffuse;
            return;
        }
        const eq::vec3 to_eye = -glm::normalize(eq::vec3{current.direction.x * s.spacing[0],
                                                         current.direction.y * s.spacing[1],
                                                         current.direction.z * s.spacing[2]});
        const eq::vec3 light{L.light[0], L.light[1], L.light[2]};
        const bool headlight = light.x == 0.0 && light.y == 0.0 && light.z == 0.0;
        const eq::vec3 to_light = headlight ? to_eye : glm::normalize(light);
        const eq::vec3 unit_n = n / n_len;
        const eq::vec3 half = to_light + to_eye;
        const double half_len = glm::length(half);
        const double facing = half_len > 0.0 ? std::fabs(glm::dot(unit_n, half)) / half_len : 0.0;
        const double f = L.ambient + L.diffuse * std::fabs(glm::dot(unit_n, to_light));
        const double highlight =
            L.specular * std::pow(facing, static_cast<double>(L.shininess)) * a;
        for (int k = 0; k < 3; ++k) rgb[k] = rgb[k] * f + highlight;
    };
    const eq::camera& cam = s.camera;
    frame out;
    out.width = cam.width;
    out.height = cam.height;
    out.rgba.assign(4 * static_cast<size_t>(cam.width) * cam.height, 0.0f);
    const eq::camera_basis basis = eq::basis_of(cam);
    for (uint32_t w = 0; w < cam.height; ++w) {
        for (uint32_t c = 0; c < cam.width; ++c) {
            // In voxel-index space with a unit direction there: t is index distance, the unit
            // the LUT's opacity is per.
            const eq::ray_geometry ray = [&] {
                eq::ray_geometry r = eq::index_ray(eq::camera_ray(cam, basis, c, w), s.spacing);
                r.direction = eq::normalize(r.direction);
                return r;
            }();
            current = ray;
            ++out.rays;
            double col[3] = {0, 0, 0}, transparency = 1.0;
            double t_in, t_out;
            bool inside = eq::box_interval(ray, dims, t_in, t_out);
            // The cut planes: (p - q) . n <= 0 with p = (o + t d) x spacing, i.e. a + b t <= 0.
            for (const eq::plane& pl : s.cut_planes) {
                if (!inside) break;
                const eq::vec3 spacing{s.spacing[0], s.spacing[1], s.spacing[2]};
                const double a = glm::dot(ray.origin * spacing - pl.point, pl.normal);
                const double b = glm::dot(ray.direction * spacing, pl.normal);
                if (b > 0)
                    t_out = std::min(t_out, -a / b);
                else if (b < 0)
                    t_in = std::max(t_in, -a / b);
                else if (a > 0)
                    inside = false;
            }
            if (inside && t_out > t_in) {
                // Equal segments of at most `step`, sampled at their midpoints; a segment of
                // length h with opacity a per voxel has opacity 1 - (1 - a)^h.
                const double length = t_out - t_in;
                const uint64_t segments =
                    std::max<uint64_t>(1, static_cast<uint64_t>(std::ceil(length / s.step)));
                const double h = length / static_cast<double>(segments);
                out.samples += segments;
                for (uint64_t i = 0; i < segments && transparency > 0.0; ++i) {
                    const double t = t_in + (static_cast<double>(i) + 0.5) * h;
                    const eq::vec3 p = ray.origin + ray.direction * t;
                    const lut_double e = lookup(lut, value_at(p));
                    const double a = e.opacity >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - e.opacity, h);
                    double rgb[3] = {a * e.r, a * e.g, a * e.b}; // K of the segment
                    if (s.gradient && a > 0.0) shade(p, a, rgb);
                    col[0] += transparency * rgb[0];
                    col[1] += transparency * rgb[1];
                    col[2] += transparency * rgb[2];
                    transparency *= 1.0 - a;
                }
            }
            float* px = out.rgba.data() + 4 * (c + static_cast<size_t>(cam.width) * w);
            for (int k = 0; k < 3; ++k)
                px[k] = static_cast<float>(col[k] + transparency * s.background[k]);
            px[3] = static_cast<float>(1.0 - transparency);
        }
    }
    return out;
}

} // namespace rv::reference
