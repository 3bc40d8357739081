// SPDX-License-Identifier: MIT
// Volume ray tracing (s.5): surface candidates, the normal from the four parallel rays, the
// reflected and refracted rays and how they weigh into the pixel, as pure functions shared by
// the model's units and the plain renderer. SystemC-free. docs/design.md, "Ray tracing", gives
// the choices the paper leaves open.
#ifndef RV_MODEL_COMMON_RAYTRACE_H
#define RV_MODEL_COMMON_RAYTRACE_H

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/camera.h"
#include "common/compositing.h"
#include "common/sampling.h"
#include "common/vec3.h"

namespace rv::rt {

using eq::vec3;

// The 4 parallel rays of s.4.2.2 (3), offset by one voxel along the two non-principal axes
// (u, v): W = -u, E = +u, S = -v, N = +v.
enum parallel : unsigned { west = 0, east = 1, south = 2, north = 3 };
constexpr int k_offset[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

// A parallel ray's hit counts for the normal only within this many slices of the main ray's
// hit; further away it has met another surface (docs/design.md, "Ray tracing").
constexpr int k_neighbour_slices = 4;

// How higher-order rays weigh into the pixel (not in the paper: docs/design.md, "Ray tracing").
enum class weighting : uint32_t { fresnel = 0, fixed = 1 };

// Where a hit's normal comes from: the paper's 4 parallel rays (s.5.2), or the what-if of the
// volume's gradient at the hit, read by the nodes around it (docs/design.md, "Ray-tracing
// what-ifs").
enum class normals : uint32_t { parallel_rays = 0, gradient = 1 };

struct params {
    float delta = 0.0f;       // surface threshold on adjacent sample values (s.5.1)
    unsigned max_bounces = 3; // intersections traced per pixel (s.5.3)
    unsigned skip = 1;        // a higher-order ray ignores its first `skip` differences
    weighting weights = weighting::fresnel;
    float reflect = 0.0f, transmit = 0.0f; // weighting::fixed coefficients
    normals normal_source = normals::parallel_rays;
    unsigned supersample = 1; // primary rays per pixel side (k x k a pixel)
};

// The first sample that may be a candidate: sample 0 has no predecessor on the ray; a
// higher-order ray also ignores the differences next to its origin, where it would find the
// surface it starts on.
inline int first_candidate(unsigned generation, unsigned skip)
{
    return generation == 0 ? 1 : 1 + static_cast<int>(skip);
}

// s.5.1: a surface candidate where adjacent sample values differ by at least delta. `stride`
// steps over interleaved rays (the parallel rays' values are stored 4 per sample).
inline bool is_candidate(const float* values, int j, int first, float delta, int stride = 1)
{
    return j >= first && std::fabs(values[j * stride] - values[(j - 1) * stride]) >= delta;
}

// The 5-voxel read of a node for one ray (s.4.2.2 (3)): the voxel the ray crosses on slice k and
// its 4 neighbours in the slice, i.e. the samples of the main ray and of the 4 parallel rays.
// At the volume's side the nearest voxel repeats, as in the other read modes.
template <class Fetch>
inline void cross_read(const Fetch& voxel, double pu, double pv, int nu, int nv, float& main,
                       float par[4])
{
    const int iu = std::clamp(static_cast<int>(std::floor(pu)), 0, nu - 1);
    const int iv = std::clamp(static_cast<int>(std::floor(pv)), 0, nv - 1);
    main = static_cast<float>(voxel(iu, iv));
    for (unsigned p = 0; p < 4; ++p) {
        const int u = std::clamp(iu + k_offset[p][0], 0, nu - 1);
        const int v = std::clamp(iv + k_offset[p][1], 0, nv - 1);
        par[p] = static_cast<float>(voxel(u, v));
    }
}

// What the VCP tree hands the shading stage about a traced ray's surface.
struct hit_record {
    int main = -1;                         // sample index of the main ray's hit (-1: none)
    int par[4] = {-1, -1, -1, -1};         // the parallel rays' hits
    float n_before = 1.0f, n_after = 1.0f; // refractive indices before and after the surface
    float v_main[2] = {0, 0};              // values of samples main-1, main (the gradient fallback)
    float v_par[4][2] = {};                // the parallel rays' values there
    // Where between samples hit-1 and hit each ray's surface lies (0: at hit-1, 1: at hit).
    float at_main = 0.5f, at_par[4] = {0.5f, 0.5f, 0.5f, 0.5f};
};

// Where the surface lies between samples j-1 and j of a ray (values v, `count` of them, `stride`
// apart): the crossing of the level halfway between the samples on either side of the pair
// (j-2 and j+1, clamped to the ray), by linear interpolation between v_(j-1) and v_j, clamped to
// the pair. On a step edge (v_(j-2) = v_(j-1), v_j = v_(j+1)) that is the pair's midpoint; on
// partial-volume data it follows the voxels' shares. The paper leaves the hit's position open.
inline float crossing(const float* v, int j, int count, int stride = 1)
{
    const float before = v[std::max(j - 2, 0) * stride],
                after = v[std::min(j + 1, count - 1) * stride];
    const float a = v[(j - 1) * stride], b = v[j * stride];
    const float level = 0.5f * (before + after);
    return std::clamp((level - a) / (b - a), 0.0f, 1.0f); // b != a: j is a candidate
}

// Whether parallel ray p's hit is near enough the main one to be the same surface.
inline bool near_main_hit(const hit_record& h, unsigned p)
{
    return h.par[p] >= 1 && std::abs(h.par[p] - h.main) <= k_neighbour_slices;
}

// The VCP tree's selection (s.5.1): each of the 5 rays' candidate nearest the eye, among the
// main ray's `main_count` samples and the parallel rays' `parallel_count`; then what the shading
// stage needs about the main hit. `par` holds the parallel rays' values, 4 per sample. A parallel
// hit further than k_neighbour_slices from the main one is not used, so it is not located.
inline hit_record select_hits(const uint8_t* flags, int main_count, int parallel_count,
                              const float* values, const float* refraction, const float* par)
{
    hit_record h;
    for (int j = 0; j < main_count && h.main < 0; ++j) {
        if (flags[j] & 1u) h.main = j;
    }
    if (h.main < 0) return h;
    const int j = h.main;
    h.at_main = crossing(values, j, main_count);
    // The media on either side: the samples beyond the candidate pair (j-2 and j+1, clamped to
    // the ray), past a partial-volume voxel that mixes the two.
    h.n_before = refraction[std::max(j - 2, 0)];
    h.n_after = refraction[std::min(j + 1, main_count - 1)];
    h.v_main[0] = values[j - 1];
    h.v_main[1] = values[j];
    if (j >= parallel_count) return h; // the parallel rays were not read: no normal needed
    for (unsigned p = 0; p < 4; ++p) {
        for (int k = 0; k < parallel_count && h.par[p] < 0; ++k) {
            if (flags[k] & (2u << p)) h.par[p] = k;
        }
        if (near_main_hit(h, p)) h.at_par[p] = crossing(par + p, h.par[p], parallel_count, 4);
        h.v_par[p][0] = par[4 * (j - 1) + p];
        h.v_par[p][1] = par[4 * j + p];
    }
    return h;
}

// The point of a hit at sample j of the ray offset by (du, dv): the fraction `at` of the way
// from sample j-1 to sample j (crossing), in voxel-index space.
inline vec3 hit_point(const eq::ray_geometry& ray, const eq::slice_range& s, int j, int du, int dv,
                      float at)
{
    const double ta = eq::sample_t(ray, s, j - 1), tb = eq::sample_t(ray, s, j);
    vec3 p = ray.origin + ray.direction * (ta + at * (tb - ta));
    p[s.u] += du;
    p[s.v] += dv;
    return p;
}

inline vec3 to_world(const vec3& p, const double spacing[3])
{
    return {p.x * spacing[0], p.y * spacing[1], p.z * spacing[2]};
}

// How the normal was found (for tests and the report): the paper's 4 rays, some of them, the
// fallback gradient of the 5-voxel reads, facing the ray; or the gradient what-if's.
enum class normal_source { parallel_rays, partial, gradient, facing, hit_gradient };

// The gradient what-if's reading at a hit (vmu_traced_read.h): the volume's gradient (x, y, z, per
// voxel index) at the hit point of the main ray's hit at sample `at_sample`.
struct hit_gradient {
    int at_sample = -1; // -1: not read
    float g[3] = {0, 0, 0};
};

// The gradient in world units (per world unit of distance).
inline vec3 gradient_at_hit(const hit_gradient& hg, const double spacing[3])
{
    return {hg.g[0] / spacing[0], hg.g[1] / spacing[1], hg.g[2] / spacing[2]};
}

struct surface {
    vec3 point;  // the hit A, voxel-index space
    vec3 normal; // world space, unit, facing the incoming ray
    normal_source source;
};

// s.5.2, Fig. 10: N = (AN x AW + AW x AS + AS x AE + AE x AN) / 4 from the world points of the
// hits. A parallel ray counts only if it hit within k_neighbour_slices of the main hit and
// inside the volume's sides; the terms whose two rays count are summed (three valid neighbours
// give two terms, two adjacent ones give one). With no term, the central-difference gradient of
// the 5-voxel reads at the two samples around the hit; should even that vanish, the normal
// faces the ray. The result is never zero-length or NaN for a finite ray.
//
// With `gradient` (the what-if, read for this hit) the normal is the volume's gradient at the
// hit instead, turned to face the ray; should it vanish, the paper's normal is taken.
inline surface surface_at(const eq::ray_geometry& ray, const eq::slice_range& s,
                          const uint32_t dims[3], const double spacing[3], const hit_record& h,
                          const hit_gradient* gradient = nullptr)
{
    surface out;
    out.point = hit_point(ray, s, h.main, 0, 0, h.at_main);
    const vec3 d_world = eq::normalize(to_world(ray.direction, spacing));
    if (gradient != nullptr && gradient->at_sample == h.main) {
        const vec3 g = gradient_at_hit(*gradient, spacing);
        const double glen = glm::length(g);
        if (glen > 0.0 && std::isfinite(glen)) {
            vec3 n = g * (1.0 / glen);
            if (glm::dot(n, d_world) > 0.0) n = n * -1.0;
            out.normal = n;
            out.source = normal_source::hit_gradient;
            return out;
        }
    }
    const vec3 a = to_world(out.point, spacing);
    bool valid[4];
    vec3 arm[4]; // A -> W, E, S, N in world space
    for (unsigned p = 0; p < 4; ++p) {
        valid[p] = near_main_hit(h, p);
        if (!valid[p]) continue;
        const vec3 q = hit_point(ray, s, h.par[p], k_offset[p][0], k_offset[p][1], h.at_par[p]);
        valid[p] = q[s.u] >= 0.0 && q[s.u] <= dims[s.u] && q[s.v] >= 0.0 && q[s.v] <= dims[s.v];
        arm[p] = to_world(q, spacing) - a;
    }
    // The formula's terms in its order: AN x AW, AW x AS, AS x AE, AE x AN.
    static const unsigned pairs[4][2] = {
        {north, west}, {west, south}, {south, east}, {east, north}};
    vec3 sum{0, 0, 0};
    unsigned terms = 0;
    for (const auto& pr : pairs) {
        if (!valid[pr[0]] || !valid[pr[1]]) continue;
        sum += glm::cross(arm[pr[0]], arm[pr[1]]);
        ++terms;
    }
    double len = glm::length(sum);
    out.source = terms == 4 ? normal_source::parallel_rays : normal_source::partial;
    if (terms == 0 || !(len > 0.0) || !std::isfinite(len)) {
        // Central differences of the values the node read at samples main-1 and main.
        double g[3];
        g[s.u] = ((h.v_par[east][0] + h.v_par[east][1]) - (h.v_par[west][0] + h.v_par[west][1])) /
                 4.0 / spacing[s.u];
        g[s.v] =
            ((h.v_par[north][0] + h.v_par[north][1]) - (h.v_par[south][0] + h.v_par[south][1])) /
            4.0 / spacing[s.v];
        g[s.axis] = (static_cast<double>(h.v_main[1]) - h.v_main[0]) * s.step / spacing[s.axis];
        sum = {g[0], g[1], g[2]};
        len = glm::length(sum);
        out.source = normal_source::gradient;
        if (!(len > 0.0) || !std::isfinite(len)) {
            sum = d_world * -1.0;
            len = 1.0;
            out.source = normal_source::facing;
        }
    }
    vec3 n = sum * (1.0 / len);
    if (glm::dot(n, d_world) > 0.0) n = n * -1.0; // facing the incoming ray
    out.normal = n;
    return out;
}

// The higher-order rays at a surface (s.5.2): reflection, and refraction by Snell's law with the
// indices on both sides. `d` and `n` are unit world vectors, n facing the ray (d . n <= 0).
struct scatter {
    vec3 reflected{0, 0, 0}, refracted{0, 0, 0};
    bool total_internal_reflection = false;
    float reflectance = 1.0f; // the Fresnel reflectance (1 under total internal reflection)
};

inline scatter scatter_at(const vec3& d, const vec3& n, float n_before, float n_after)
{
    scatter out;
    const double cos_i = std::clamp(-glm::dot(d, n), 0.0, 1.0);
    out.reflected = eq::normalize(d + n * (2.0 * cos_i));
    if (n_before == n_after) {
        // No interface: the ray goes straight on, exactly, and nothing reflects.
        out.refracted = d;
        out.reflectance = 0.0f;
        return out;
    }
    const double eta = static_cast<double>(n_before) / n_after;
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) {
        out.total_internal_reflection = true;
        return out;
    }
    const double cos_t = std::sqrt(k);
    out.refracted = eq::normalize(d * eta + n * (eta * cos_i - cos_t));
    // Fresnel's equations for unpolarised light; at grazing incidence everything reflects.
    const double n1 = n_before, n2 = n_after;
    const double s_den = n1 * cos_i + n2 * cos_t, p_den = n1 * cos_t + n2 * cos_i;
    if (!(s_den > 0.0) || !(p_den > 0.0)) {
        out.reflectance = 1.0f;
        return out;
    }
    const double rs = (n1 * cos_i - n2 * cos_t) / s_den, rp = (n1 * cos_t - n2 * cos_i) / p_den;
    out.reflectance = static_cast<float>(std::clamp(0.5 * (rs * rs + rp * rp), 0.0, 1.0));
    return out;
}

// The shares of the reflected and the refracted ray (docs/design.md, "Ray tracing").
inline void shares(const scatter& sc, const params& p, float& reflected, float& refracted)
{
    if (p.weights == weighting::fixed) {
        reflected = sc.total_internal_reflection ? p.reflect + p.transmit : p.reflect;
        refracted = sc.total_internal_reflection ? 0.0f : p.transmit;
        return;
    }
    reflected = sc.reflectance;
    refracted = sc.total_internal_reflection ? 0.0f : 1.0f - sc.reflectance;
}

// A pixel's running sum over its rays: colour, and the share of the background it shows.
struct pixel_sum {
    float r = 0, g = 0, b = 0, background = 0;
};

// A ray of weight w adds w K (eq. (1) up to its hit, or to its end); a ray that ends (no hit,
// or not traced) also shows w A of the background.
inline void add_ray(pixel_sum& sum, float weight, const eq::ka& composited, bool ends)
{
    sum.r += weight * composited.r;
    sum.g += weight * composited.g;
    sum.b += weight * composited.b;
    if (ends) sum.background += weight * composited.alpha;
}

// The pixel's (K, A): its background share saturates at 1, which rounding can pass by an ulp
// (the shares sum to 1 in exact arithmetic).
inline eq::ka as_leaf(const pixel_sum& s)
{
    return eq::ka{s.r, s.g, s.b, std::min(s.background, 1.0f)};
}

// A higher-order ray as the shading stage hands it back to the ray generator.
struct child_ray {
    vec3 origin;    // voxel-index space: the hit A
    vec3 direction; // world space, unit
    float weight;
};

// The children of a traced ray with a hit: reflected first, then refracted; a ray whose weight
// would be 0 is not issued (it cannot change the pixel). Returns how many were written.
inline unsigned children_of(const eq::ray_geometry& ray, const eq::slice_range& s,
                            const uint32_t dims[3], const double spacing[3], const hit_record& h,
                            float weight, float transparency_before, const params& p,
                            child_ray out[2], surface* surf = nullptr,
                            const hit_gradient* gradient = nullptr)
{
    const surface sf = surface_at(ray, s, dims, spacing, h,
                                  p.normal_source == normals::gradient ? gradient : nullptr);
    if (surf != nullptr) *surf = sf;
    const vec3 d = eq::normalize(to_world(ray.direction, spacing));
    const scatter sc = scatter_at(d, sf.normal, h.n_before, h.n_after);
    float kr, kt;
    shares(sc, p, kr, kt);
    const float reach = weight * transparency_before;
    unsigned n = 0;
    const float wr = reach * kr, wt = reach * kt;
    if (wr > 0.0f && std::isfinite(wr)) out[n++] = child_ray{sf.point, sc.reflected, wr};
    if (wt > 0.0f && std::isfinite(wt))
        out[n++] = child_ray{sf.point, sc.refracted, wt}; // 0 under TIR
    return n;
}

// A child's ray in voxel-index space (as eq::index_ray: t stays the world distance).
inline eq::ray_geometry child_geometry(const child_ray& c, const double spacing[3])
{
    return eq::ray_geometry{
        c.origin,
        {c.direction.x / spacing[0], c.direction.y / spacing[1], c.direction.z / spacing[2]}};
}

} // namespace rv::rt

#endif
