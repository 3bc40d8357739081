// SPDX-License-Identifier: MIT
// The paper's equations as pure functions, shared by the model's units and the plain renderer.
// SystemC-free.
#ifndef RV_MODEL_COMMON_EQUATIONS_H
#define RV_MODEL_COMMON_EQUATIONS_H

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rv::eq {

struct vec3 {
    double x, y, z;
    double operator[](unsigned i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

// Principal axis (s.4.2.1): the axis of the largest |component|. Ties go to the lower axis
// index (x before y before z), so the choice is deterministic.
inline unsigned principal_axis(const vec3& d)
{
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    if (ax >= ay && ax >= az) return 0;
    return ay >= az ? 1 : 2;
}

// One (K, alpha) pair: K is colour already weighted by opacity (K_i = c_i (1 - alpha_i)), alpha
// is transparency (1 = clear).
struct ka {
    float r, g, b, alpha;
};

constexpr ka clear_leaf{0.0f, 0.0f, 0.0f, 1.0f};

// eq. (4), s.4.3: a tree node joins the nearer segment `front` and the farther `back`.
inline ka combine(const ka& front, const ka& back)
{
    return ka{front.r + front.alpha * back.r, front.g + front.alpha * back.g,
              front.b + front.alpha * back.b, front.alpha * back.alpha};
}

// Bilinear weights of the 4 slice values around (fx, fy) in [0, 1)^2 (corrected form of s.4.2.3,
// whose first weight the paper misprints): v0 = (0,0), v1 = (1,0), v2 = (0,1), v3 = (1,1).
inline float bilinear(float v0, float v1, float v2, float v3, float fx, float fy)
{
    return (1 - fx) * (1 - fy) * v0 + fx * (1 - fy) * v1 + (1 - fx) * fy * v2 + fx * fy * v3;
}

// ---------------------------------------------------------------------------------------------
// Camera (docs/design.md, "Coordinates"): world = voxel index space, gluLookAt conventions.
// ---------------------------------------------------------------------------------------------
struct camera {
    bool perspective;
    vec3 eye, center, up;
    double fov_deg, view_height;
    uint32_t width, height;
};

inline vec3 sub(const vec3& a, const vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 add(const vec3& a, const vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 scale(const vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 cross(const vec3& a, const vec3& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline vec3 normalize(const vec3& a)
{
    const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    return n > 0 ? scale(a, 1.0 / n) : a;
}

struct ray_geometry {
    vec3 origin, direction; // direction has unit length
};

// The ray through pixel (column c, row w); row 0 is the top.
inline ray_geometry camera_ray(const camera& cam, uint32_t c, uint32_t w)
{
    const vec3 f = normalize(sub(cam.center, cam.eye));
    const vec3 r = normalize(cross(f, cam.up));
    const vec3 u = cross(r, f);
    const double sx = 2.0 * (c + 0.5) / cam.width - 1.0;
    const double sy = 1.0 - 2.0 * (w + 0.5) / cam.height;
    const double aspect = static_cast<double>(cam.width) / cam.height;
    if (cam.perspective) {
        const double t = std::tan(cam.fov_deg * 0.5 * 3.14159265358979323846 / 180.0);
        return {cam.eye, normalize(add(f, add(scale(r, sx * t * aspect), scale(u, sy * t))))};
    }
    const double h = cam.view_height * 0.5;
    return {add(cam.eye, add(scale(r, sx * h * aspect), scale(u, sy * h))), f};
}

// ---------------------------------------------------------------------------------------------
// Principal-axis sampling (s.4.2.1): slice k of axis a is the plane at k + 0.5 through the voxel
// centres. A ray is sampled on every slice whose crossing lies inside the volume's extent in the
// other two axes, at t >= 0, nearest the origin first.
// ---------------------------------------------------------------------------------------------
struct slice_range {
    unsigned axis;     // principal axis
    unsigned u, v;     // the other two axes, lower index first
    int first;         // first slice in depth order
    int step;          // +1 or -1
    int count;         // samples (0: the ray misses the volume)
};

inline double slice_t(const ray_geometry& ray, unsigned axis, int k)
{
    return (k + 0.5 - ray.origin[axis]) / ray.direction[axis];
}

// The sample point's coordinates along u and v on slice k.
inline void slice_point(const ray_geometry& ray, const slice_range& s, int k, double& pu,
                        double& pv)
{
    const double t = slice_t(ray, s.axis, k);
    pu = ray.origin[s.u] + t * ray.direction[s.u];
    pv = ray.origin[s.v] + t * ray.direction[s.v];
}

inline bool slice_sampled(const ray_geometry& ray, const slice_range& s, int k,
                          const uint32_t dims[3])
{
    if (k < 0 || k >= static_cast<int>(dims[s.axis]) || slice_t(ray, s.axis, k) < 0.0) {
        return false;
    }
    double pu, pv;
    slice_point(ray, s, k, pu, pv);
    return pu >= 0.0 && pu <= dims[s.u] && pv >= 0.0 && pv <= dims[s.v];
}

inline slice_range sample_slices(const ray_geometry& ray, const uint32_t dims[3])
{
    slice_range s{};
    s.axis = principal_axis(ray.direction);
    s.u = s.axis == 0 ? 1 : 0;
    s.v = s.axis == 2 ? 1 : 2;
    s.step = ray.direction[s.axis] > 0 ? 1 : -1;
    // The t interval inside the slab of each other axis, and t >= 0.
    double t_lo = 0.0, t_hi = INFINITY;
    for (unsigned a : {s.u, s.v}) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < 0.0 || o > dims[a]) return s; // count 0
            continue;
        }
        double t0 = (0.0 - o) / d, t1 = (dims[a] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        t_lo = std::max(t_lo, t0);
        t_hi = std::min(t_hi, t1);
    }
    if (!(t_lo <= t_hi)) return s;
    // The slice positions those t give, then exact checks at the ends (rounding at the edges).
    const double o = ray.origin[s.axis], d = ray.direction[s.axis];
    const double ka = o - 0.5 + t_lo * d;
    const double kb = std::isinf(t_hi) ? (d > 0 ? 1e9 : -1e9) : o - 0.5 + t_hi * d;
    const int n = static_cast<int>(dims[s.axis]);
    int k_lo = static_cast<int>(std::clamp(std::ceil(std::min(ka, kb)), -1.0, n + 0.0));
    int k_hi = static_cast<int>(std::clamp(std::floor(std::max(ka, kb)), -1.0, n + 0.0));
    k_lo = std::max(k_lo, 0);
    k_hi = std::min(k_hi, n - 1);
    while (k_lo <= k_hi && !slice_sampled(ray, s, k_lo, dims)) ++k_lo;
    while (k_hi >= k_lo && !slice_sampled(ray, s, k_hi, dims)) --k_hi;
    while (k_lo > 0 && slice_sampled(ray, s, k_lo - 1, dims)) --k_lo;
    while (k_hi < n - 1 && slice_sampled(ray, s, k_hi + 1, dims)) ++k_hi;
    if (k_lo > k_hi) return s;
    s.count = k_hi - k_lo + 1;
    s.first = s.step > 0 ? k_lo : k_hi;
    return s;
}

} // namespace rv::eq

#endif
