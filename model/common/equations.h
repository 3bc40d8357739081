// SPDX-License-Identifier: MIT
// The paper's equations as pure functions, shared by the model's units and the plain renderer.
// SystemC-free.
#ifndef RV_MODEL_COMMON_EQUATIONS_H
#define RV_MODEL_COMMON_EQUATIONS_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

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
    vec3 origin, direction; // direction has unit length in world space
};

// A world ray in voxel-index space, for voxels of `spacing` world units (docs/coordinates.md):
// origin and direction divided by the spacing. The direction is not renormalised, so the ray
// parameter t stays the world distance; principal axis and slices are the voxel grid's.
inline ray_geometry index_ray(const ray_geometry& world, const double spacing[3])
{
    return ray_geometry{{world.origin.x / spacing[0], world.origin.y / spacing[1],
                         world.origin.z / spacing[2]},
                        {world.direction.x / spacing[0], world.direction.y / spacing[1],
                         world.direction.z / spacing[2]}};
}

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
    // Equal-step sampling (the what-if of s.6.1, not the machine's): sample j is at
    // t0 + j, one voxel apart along the ray; first = 0, step = +1.
    bool equal_step = false;
    double t0 = 0.0;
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

// The t interval of the ray inside the box [0, n]^3 (closed), from t >= 0; false if it misses.
inline bool box_interval(const ray_geometry& ray, const uint32_t dims[3], double& t_in,
                         double& t_out)
{
    t_in = 0.0;
    t_out = INFINITY;
    for (unsigned a = 0; a < 3; ++a) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < 0.0 || o > dims[a]) return false;
            continue;
        }
        double t0 = (0.0 - o) / d, t1 = (dims[a] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        t_in = std::max(t_in, t0);
        t_out = std::min(t_out, t1);
    }
    return t_in <= t_out;
}

// Equal steps along the ray (the usual method the paper argues against, Fig. 3): samples at
// t_in + 0.5, t_in + 1.5, ... inside the volume.
inline slice_range equal_step_samples(const ray_geometry& ray, const uint32_t dims[3])
{
    slice_range s{};
    s.axis = principal_axis(ray.direction);
    s.u = s.axis == 0 ? 1 : 0;
    s.v = s.axis == 2 ? 1 : 2;
    s.step = 1;
    s.equal_step = true;
    double t_in, t_out;
    if (!box_interval(ray, dims, t_in, t_out)) return s;
    s.t0 = t_in + 0.5;
    s.count = t_out > s.t0 ? static_cast<int>(std::ceil(t_out - s.t0)) : 0;
    return s;
}

// ---------------------------------------------------------------------------------------------
// Cut planes (docs/design.md, "Cut planes"): a plane (point q, normal n, world coordinates)
// removes the side its normal points to, keeping (p - q) . n <= 0. The ray generator clips each
// ray's samples to the t interval all planes keep; the samples stay contiguous along the ray.
// ---------------------------------------------------------------------------------------------
struct plane {
    vec3 point, normal;
};

// Clips `s` (of the index-space ray `ray`, voxels of `spacing`) to the planes.
inline void clip_samples(slice_range& s, const ray_geometry& ray, const double spacing[3],
                         const plane* planes, unsigned count);

// The ray parameter of sample j.
inline double sample_t(const ray_geometry& ray, const slice_range& s, int j)
{
    return s.equal_step ? s.t0 + j : slice_t(ray, s.axis, s.first + j * s.step);
}

// The volume point of sample j.
inline vec3 sample_point(const ray_geometry& ray, const slice_range& s, int j)
{
    return add(ray.origin, scale(ray.direction, sample_t(ray, s, j)));
}

inline void clip_samples(slice_range& s, const ray_geometry& ray, const double spacing[3],
                         const plane* planes, unsigned count)
{
    if (count == 0 || s.count == 0) return;
    // Each plane keeps a + b t <= 0 along the ray (world point = index point x spacing).
    auto kept = [&](double t) {
        for (unsigned i = 0; i < count; ++i) {
            const plane& pl = planes[i];
            double v = 0;
            for (unsigned ax = 0; ax < 3; ++ax) {
                v += ((ray.origin[ax] + t * ray.direction[ax]) * spacing[ax] - pl.point[ax]) *
                     pl.normal[ax];
            }
            if (v > 0) return false;
        }
        return true;
    };
    // The kept set of t is an interval (an intersection of half-lines), so the kept samples are
    // a contiguous run: find it by testing each sample in order, as the generator's comparators
    // would, and keep the first run.
    int first = -1, last = -1;
    for (int j = 0; j < s.count; ++j) {
        double t;
        if (s.equal_step) t = s.t0 + j;
        else t = (s.first + j * s.step + 0.5 - ray.origin[s.axis]) / ray.direction[s.axis];
        if (kept(t)) {
            if (first < 0) first = j;
            last = j;
        } else if (first >= 0) {
            break;
        }
    }
    if (first < 0) {
        s.count = 0;
        return;
    }
    if (s.equal_step) s.t0 += first;
    else s.first += first * s.step;
    s.count = last - first + 1;
}

// ---------------------------------------------------------------------------------------------
// Cross-section (docs/design.md, "Cross-sections"): the plane's sample on a ray is where the ray
// meets it, at t >= 0, inside the volume's extent.
// ---------------------------------------------------------------------------------------------
inline bool section_hit(const ray_geometry& ray, const double spacing[3], const plane& pl,
                        const uint32_t dims[3], double& t, vec3& point)
{
    double a = 0, b = 0;
    for (unsigned ax = 0; ax < 3; ++ax) {
        a += (ray.origin[ax] * spacing[ax] - pl.point[ax]) * pl.normal[ax];
        b += ray.direction[ax] * spacing[ax] * pl.normal[ax];
    }
    if (b == 0.0) return false;
    t = -a / b;
    if (!(t >= 0.0)) return false;
    point = add(ray.origin, scale(ray.direction, t));
    for (unsigned ax = 0; ax < 3; ++ax) {
        if (!(point[ax] >= 0.0 && point[ax] <= dims[ax])) return false;
    }
    return true;
}

// Over the volume: the samples on the ray's own side of the section are removed.
inline void clip_to_behind(slice_range& s, const ray_geometry& ray, const double spacing[3],
                           const plane& pl)
{
    double a = 0;
    for (unsigned ax = 0; ax < 3; ++ax) a += (ray.origin[ax] * spacing[ax] - pl.point[ax]) * pl.normal[ax];
    const plane facing{pl.point, a > 0 ? pl.normal : scale(pl.normal, -1.0)};
    clip_samples(s, ray, spacing, &facing, 1);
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

// ---------------------------------------------------------------------------------------------
// VMU node read (s.4.2.2): the sample of a ray on one slice, from that slice's voxels.
// `voxel(iu, iv)` returns the slice's value at (iu, iv); nu, nv are the slice's sides.
// ---------------------------------------------------------------------------------------------
template <class Fetch>
inline float slice_sample(const Fetch& voxel, double pu, double pv, int nu, int nv,
                          bool continuous)
{
    if (!continuous) {
        // The voxel whose cell [i, i+1) holds the point; the far face belongs to the last cell.
        const int iu = std::clamp(static_cast<int>(std::floor(pu)), 0, nu - 1);
        const int iv = std::clamp(static_cast<int>(std::floor(pv)), 0, nv - 1);
        return static_cast<float>(voxel(iu, iv));
    }
    // Grid value (i, j) sits at (i + 0.5, j + 0.5); at the edge the nearest grid values repeat.
    const double gu = pu - 0.5, gv = pv - 0.5;
    const double fu_floor = std::floor(gu), fv_floor = std::floor(gv);
    const float fu = static_cast<float>(gu - fu_floor), fv = static_cast<float>(gv - fv_floor);
    const int u0 = std::clamp(static_cast<int>(fu_floor), 0, nu - 1);
    const int u1 = std::clamp(static_cast<int>(fu_floor) + 1, 0, nu - 1);
    const int v0 = std::clamp(static_cast<int>(fv_floor), 0, nv - 1);
    const int v1 = std::clamp(static_cast<int>(fv_floor) + 1, 0, nv - 1);
    return bilinear(static_cast<float>(voxel(u0, v0)), static_cast<float>(voxel(u1, v0)),
                    static_cast<float>(voxel(u0, v1)), static_cast<float>(voxel(u1, v1)), fu, fv);
}

// An equal-step sample at point p (not on a slice plane): discrete, the voxel whose cell holds p;
// continuous, trilinear between the two slices of the principal axis around p, each bilinear as
// in slice_sample. `voxel(k, iu, iv)` reads slice k of the principal axis.
template <class Fetch3>
inline float point_sample(const Fetch3& voxel, const vec3& p, const slice_range& s,
                          const uint32_t dims[3], bool continuous)
{
    const int n = static_cast<int>(dims[s.axis]);
    const double pa = p[s.axis], pu = p[s.u], pv = p[s.v];
    const int nu = static_cast<int>(dims[s.u]), nv = static_cast<int>(dims[s.v]);
    if (!continuous) {
        const int k = std::clamp(static_cast<int>(std::floor(pa)), 0, n - 1);
        return slice_sample([&](int iu, int iv) { return voxel(k, iu, iv); }, pu, pv, nu, nv, false);
    }
    const double ga = pa - 0.5, ga_floor = std::floor(ga);
    const float fa = static_cast<float>(ga - ga_floor);
    const int k0 = std::clamp(static_cast<int>(ga_floor), 0, n - 1);
    const int k1 = std::clamp(static_cast<int>(ga_floor) + 1, 0, n - 1);
    const float v0 = slice_sample([&](int iu, int iv) { return voxel(k0, iu, iv); }, pu, pv, nu, nv, true);
    const float v1 = slice_sample([&](int iu, int iv) { return voxel(k1, iu, iv); }, pu, pv, nu, nv, true);
    return (1 - fa) * v0 + fa * v1;
}

// ---------------------------------------------------------------------------------------------
// c/alpha-LUT (s.4.2.3)
// ---------------------------------------------------------------------------------------------
// One table entry as the hardware holds it (alpha is transparency, 1 = clear).
struct lut_entry {
    float r, g, b, alpha, refractive_index;
};

// The table index of sample j: its value, or |v_j - v_(j-1)| along the ray (0 for the first).
inline float lut_index(bool by_difference, const float* values, int j)
{
    if (!by_difference) return values[j];
    return j == 0 ? 0.0f : std::fabs(values[j] - values[j - 1]);
}

// The entry at a fractional index: linear between the two neighbours, clamped to the table.
inline lut_entry lut_lookup(const lut_entry* table, size_t entries, float index)
{
    const float top = static_cast<float>(entries - 1);
    const float x = std::clamp(index, 0.0f, top);
    const size_t i0 = static_cast<size_t>(std::floor(x));
    const size_t i1 = std::min(i0 + 1, entries - 1);
    const float f = x - static_cast<float>(i0);
    const lut_entry& a = table[i0];
    const lut_entry& b = table[i1];
    if (f == 0.0f) return a;
    auto mix = [f](float p, float q) { return p + f * (q - p); };
    return lut_entry{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.alpha, b.alpha),
                     mix(a.refractive_index, b.refractive_index)};
}

// The leaf of eq. (1): K_i = c_i (1 - alpha_i), alpha_i.
inline ka leaf_of(const lut_entry& e)
{
    const float opacity = 1.0f - e.alpha;
    return ka{e.r * opacity, e.g * opacity, e.b * opacity, e.alpha};
}

// The section sample's leaf: alone, the LUT's colour, opaque (a slice image); over the volume,
// the LUT's colour and opacity, in front of what lies behind.
inline ka section_leaf(const lut_entry& e, bool over_volume)
{
    return over_volume ? leaf_of(e) : ka{e.r, e.g, e.b, 0.0f};
}

// The step length a sample of this ray stands for, in voxels: 1 / |d_major| for principal-axis
// sampling (1 .. sqrt 3), 1 for equal steps.
inline double sample_step(const ray_geometry& ray, const slice_range& s)
{
    // In voxel-index units (anisotropic voxels count as one each), as the LUT's opacity is.
    const double len = std::sqrt(ray.direction.x * ray.direction.x +
                                 ray.direction.y * ray.direction.y +
                                 ray.direction.z * ray.direction.z);
    return s.equal_step ? len : len / std::fabs(ray.direction[s.axis]);
}

// The opt-in opacity correction (docs/design.md, "Opacity correction"): the LUT's transparency
// is per voxel of distance, so a sample standing for `step` voxels gets alpha^step.
inline ka leaf_of(const lut_entry& e, double step)
{
    lut_entry c = e;
    c.alpha = static_cast<float>(std::pow(static_cast<double>(e.alpha), step));
    return leaf_of(c);
}


// ---------------------------------------------------------------------------------------------
// VCP tree (s.4.3): eq. (4) pairwise, level by level. With depth-gradient shading each node also
// carries the opacity-weighted depth D, which eq. (4) joins exactly as it joins colour:
// D = D_front + alpha_front D_back, with the leaf D_i = t_i (1 - alpha_i).
// ---------------------------------------------------------------------------------------------
struct kad {
    ka c;
    float d;
};
inline kad combine(const kad& front, const kad& back)
{
    return kad{combine(front.c, back.c), front.d + front.c.alpha * back.d};
}
constexpr kad clear_depth_leaf{clear_leaf, 0.0f};

// The depth-channel leaf of sample j: its ray parameter weighted by its opacity.
inline kad depth_leaf(const ka& leaf, const ray_geometry& ray, const slice_range& s, int j)
{
    const double t = sample_t(ray, s, j);
    return kad{leaf, static_cast<float>(t) * (1.0f - leaf.alpha)};
}

// Leaves of the tree for a principal axis with n slices: the next power of two >= n.
inline size_t tree_leaves(int n)
{
    size_t leaves = 1;
    while (leaves < static_cast<size_t>(n)) leaves *= 2;
    return leaves;
}

// The tree over `level` (a power of two of leaves), in place: pairs (2l, 2l+1) join, nearer first.
template <class Leaf>
inline Leaf tree_reduce(std::vector<Leaf>& level)
{
    for (size_t width = level.size(); width > 1; width /= 2) {
        for (size_t l = 0; l < width / 2; ++l) {
            level[l] = combine(level[2 * l], level[2 * l + 1]);
        }
    }
    return level[0];
}

// Leaf position of a ray's first sample among all n slices in depth order.
inline int first_leaf(const slice_range& s, int n)
{
    return s.step > 0 ? s.first : n - 1 - s.first;
}

// The tree's leaf count for a ray: the slices of its principal axis (the volume's side `n`);
// equal-step samples fill the leaves from 0.
inline int tree_span(const slice_range& s, int n)
{
    return s.equal_step ? std::max(s.count, 1) : n;
}

// One ray through the tree: its `count` samples at leaves first_leaf.., the rest clear.
template <class Leaf>
inline Leaf tree_composite(const Leaf* samples, const slice_range& s, int n, const Leaf& clear,
                           std::vector<Leaf>& scratch)
{
    if (s.count == 0) return clear;
    scratch.assign(tree_leaves(n), clear);
    const int first = first_leaf(s, n);
    for (int j = 0; j < s.count; ++j) scratch[static_cast<size_t>(first + j)] = samples[j];
    return tree_reduce(scratch);
}

// ---------------------------------------------------------------------------------------------
// Fixed-point datapath (docs/design.md, "Datapath precision"): the LUT's outputs and the tree's
// arithmetic in unsigned fractions of `bits` bits, `one` = 2^bits - 1 standing for 1.0. A value
// is rounded to the nearest step and saturated to [0, 1]; a node rounds each product to the
// nearest step (ties up) and saturates K at 1. Nothing can wrap.
// ---------------------------------------------------------------------------------------------
struct ka_fixed {
    uint32_t r, g, b, alpha;
};

inline uint32_t to_fixed(float x, uint32_t one)
{
    const double v = std::clamp(static_cast<double>(x), 0.0, 1.0) * one;
    return static_cast<uint32_t>(std::lround(v));
}

inline uint32_t mul_fixed(uint32_t a, uint32_t b, uint32_t one)
{
    return static_cast<uint32_t>((static_cast<uint64_t>(a) * b + one / 2) / one);
}

inline ka_fixed combine_fixed(const ka_fixed& f, const ka_fixed& b, uint32_t one)
{
    auto add_sat = [one](uint32_t x, uint32_t y) { return std::min<uint32_t>(one, x + y); };
    return ka_fixed{add_sat(f.r, mul_fixed(f.alpha, b.r, one)),
                    add_sat(f.g, mul_fixed(f.alpha, b.g, one)),
                    add_sat(f.b, mul_fixed(f.alpha, b.b, one)), mul_fixed(f.alpha, b.alpha, one)};
}

// One ray through a fixed-point tree of `bits` bits: leaves quantised, eq. (4) pairwise.
inline ka tree_composite_fixed(const ka* samples, const slice_range& s, int n, unsigned bits,
                               std::vector<ka_fixed>& scratch)
{
    if (s.count == 0) return clear_leaf;
    const uint32_t one = (1u << bits) - 1;
    scratch.assign(tree_leaves(n), ka_fixed{0, 0, 0, one});
    const int first = first_leaf(s, n);
    for (int j = 0; j < s.count; ++j) {
        const ka& k = samples[j];
        scratch[static_cast<size_t>(first + j)] =
            ka_fixed{to_fixed(k.r, one), to_fixed(k.g, one), to_fixed(k.b, one), to_fixed(k.alpha, one)};
    }
    for (size_t width = scratch.size(); width > 1; width /= 2) {
        for (size_t l = 0; l < width / 2; ++l) {
            scratch[l] = combine_fixed(scratch[2 * l], scratch[2 * l + 1], one);
        }
    }
    const float scale = 1.0f / static_cast<float>(one);
    const ka_fixed& r = scratch[0];
    return ka{r.r * scale, r.g * scale, r.b * scale, r.alpha * scale};
}

// ---------------------------------------------------------------------------------------------
// Shading stage (s.4.1): depth-gradient shading (docs/design.md, "Depth-gradient shading").
// A pixel's depth is its opacity-weighted mean ray parameter t = D / (1 - A); its surface point
// is origin + t direction. The normal is the cross product of the surface's tangents along the
// image row and column, taken from the neighbouring pixels' points, and the diffuse term uses a
// light at the eye: factor = ambient + diffuse |n . d|.
// ---------------------------------------------------------------------------------------------
constexpr float k_depth_min_opacity = 1.0f / 256.0f; // below this a pixel has no depth

struct surface_point {
    bool valid;
    vec3 p, dir;
};

// `ray` in voxel-index space (index_ray); the point and direction come back in world space.
inline surface_point surface_of(const ray_geometry& ray, const kad& composited,
                                const double spacing[3])
{
    const vec3 dir{ray.direction.x * spacing[0], ray.direction.y * spacing[1],
                   ray.direction.z * spacing[2]};
    const float opacity = 1.0f - composited.c.alpha;
    if (!(opacity >= k_depth_min_opacity)) return surface_point{false, ray.origin, dir};
    const double t = static_cast<double>(composited.d) / opacity;
    const vec3 p = add(ray.origin, scale(ray.direction, t));
    return surface_point{true, {p.x * spacing[0], p.y * spacing[1], p.z * spacing[2]}, dir};
}

// The difference across a row or column of three pixels, per pixel of distance: central where
// both ends have a depth, one-sided where only one end and the centre have.
inline bool tangent(const surface_point* before, const surface_point* centre,
                    const surface_point* after, vec3& out)
{
    auto ok = [](const surface_point* p) { return p != nullptr && p->valid; };
    if (ok(before) && ok(after)) out = scale(sub(after->p, before->p), 0.5);
    else if (ok(centre) && ok(after)) out = sub(after->p, centre->p);
    else if (ok(before) && ok(centre)) out = sub(centre->p, before->p);
    else return false;
    return true;
}

// The factor the pixel's colour K is multiplied by. window[r][c] is the pixel at row w - 1 + r,
// column c - 1 + c around the shaded pixel window[1][1] (null outside the image). The tangents
// are Sobel-weighted (1, 2, 1) over the three rows and the three columns, which averages out the
// slice-to-slice noise of the depth image.
inline float shade_factor(const surface_point* const window[3][3], float ambient, float diffuse)
{
    const surface_point* centre = window[1][1];
    if (!centre->valid) return 1.0f; // nothing opaque: the pixel is background, left untouched
    vec3 du{0, 0, 0}, dv{0, 0, 0};
    bool have_u = false, have_v = false;
    for (int k = 0; k < 3; ++k) {
        const double weight = k == 1 ? 2.0 : 1.0;
        vec3 t;
        if (tangent(window[k][0], window[k][1], window[k][2], t)) {
            du = add(du, scale(t, weight));
            have_u = true;
        }
        if (tangent(window[0][k], window[1][k], window[2][k], t)) {
            dv = add(dv, scale(t, weight));
            have_v = true;
        }
    }
    if (!have_u || !have_v) return ambient + diffuse; // an isolated pixel: facing the viewer
    const vec3 n = cross(du, dv);
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(len > 0.0)) return ambient + diffuse;
    const double cos_angle =
        std::fabs(n.x * centre->dir.x + n.y * centre->dir.y + n.z * centre->dir.z) / len;
    return ambient + diffuse * static_cast<float>(cos_angle);
}

// The pixel (s.4.1, docs/design.md): RGB = factor K + A background, alpha = 1 - A.
inline void pixel_of(const ka& p, float factor, const float background[3], float out[4])
{
    out[0] = factor * p.r + p.alpha * background[0];
    out[1] = factor * p.g + p.alpha * background[1];
    out[2] = factor * p.b + p.alpha * background[2];
    out[3] = 1.0f - p.alpha;
}

} // namespace rv::eq

#endif
