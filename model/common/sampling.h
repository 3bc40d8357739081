// SPDX-License-Identifier: MIT
// Principal-axis sampling (s.4.2.1, Fig. 3) and the equal-step what-if (s.6.1): which samples a
// ray takes, and where they lie along it. SystemC-free.
#ifndef RV_MODEL_COMMON_SAMPLING_H
#define RV_MODEL_COMMON_SAMPLING_H

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/camera.h"
#include "common/vec3.h"

namespace rv::eq {

// Principal axis (s.4.2.1): the axis of the largest |component|. Ties go to the lower axis
// index (x before y before z), so the choice is deterministic.
inline unsigned principal_axis(const vec3& d)
{
    const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
    if (ax >= ay && ax >= az) return 0;
    return ay >= az ? 1 : 2;
}

// ---------------------------------------------------------------------------------------------
// Principal-axis sampling (s.4.2.1): slice k of axis a is the plane at k + 0.5 through the voxel
// centres. A ray is sampled on every slice whose crossing lies inside the volume's extent in the
// other two axes, at t >= 0, nearest the origin first.
// ---------------------------------------------------------------------------------------------
// The two axes other than `axis`, lower index first: a slice's (u, v) coordinates, and the
// layout of the VMU banks (voxel (u, v) of slice i of axis a at u + n_u v, s.4.2.2).
inline unsigned slice_u(unsigned axis)
{
    return axis == 0 ? 1 : 0;
}
inline unsigned slice_v(unsigned axis)
{
    return axis == 2 ? 1 : 2;
}

struct slice_range {
    unsigned axis; // principal axis
    unsigned u, v; // the other two axes, lower index first
    int first;     // first slice in depth order
    int step;      // +1 or -1
    int count;     // samples (0: the ray misses the volume)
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

// slice_sampled for slices k0 and k1 at once (the same operations on both, two per SSE2
// instruction: the same bits), into in0 and in1.
inline void slices_sampled(const ray_geometry& ray, const slice_range& s, int k0, int k1,
                           const uint32_t dims[3], bool& in0, bool& in1)
{
#if defined(__SSE2__)
    const int n = static_cast<int>(dims[s.axis]);
    const __m128d k = _mm_cvtepi32_pd(_mm_set_epi32(0, 0, k1, k0));
    // slice_t: (k + 0.5 - origin) / direction along the axis.
    const __m128d t =
        _mm_div_pd(_mm_sub_pd(_mm_add_pd(k, _mm_set1_pd(0.5)), _mm_set1_pd(ray.origin[s.axis])),
                   _mm_set1_pd(ray.direction[s.axis]));
    const __m128d pu =
        _mm_add_pd(_mm_set1_pd(ray.origin[s.u]), _mm_mul_pd(t, _mm_set1_pd(ray.direction[s.u])));
    const __m128d pv =
        _mm_add_pd(_mm_set1_pd(ray.origin[s.v]), _mm_mul_pd(t, _mm_set1_pd(ray.direction[s.v])));
    const __m128d zero = _mm_setzero_pd();
    // t >= 0 (not t < 0: a NaN t passes, as in slice_sampled), 0 <= p <= n along u and v.
    __m128d ok = _mm_cmpnlt_pd(t, zero);
    ok = _mm_and_pd(ok, _mm_cmpge_pd(pu, zero));
    ok = _mm_and_pd(ok, _mm_cmple_pd(pu, _mm_set1_pd(static_cast<double>(dims[s.u]))));
    ok = _mm_and_pd(ok, _mm_cmpge_pd(pv, zero));
    ok = _mm_and_pd(ok, _mm_cmple_pd(pv, _mm_set1_pd(static_cast<double>(dims[s.v]))));
    const int mask = _mm_movemask_pd(ok);
    in0 = (mask & 1) != 0 && k0 >= 0 && k0 < n;
    in1 = (mask & 2) != 0 && k1 >= 0 && k1 < n;
#else
    in0 = slice_sampled(ray, s, k0, dims);
    in1 = slice_sampled(ray, s, k1, dims);
#endif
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
    s.u = slice_u(s.axis);
    s.v = slice_v(s.axis);
    s.step = 1;
    s.equal_step = true;
    double t_in, t_out;
    if (!box_interval(ray, dims, t_in, t_out)) return s;
    s.t0 = t_in + 0.5;
    s.count = t_out > s.t0 ? static_cast<int>(std::ceil(t_out - s.t0)) : 0;
    return s;
}

// The ray parameter of sample j.
inline double sample_t(const ray_geometry& ray, const slice_range& s, int j)
{
    return s.equal_step ? s.t0 + j : slice_t(ray, s.axis, s.first + j * s.step);
}

// The volume point of sample j.
inline vec3 sample_point(const ray_geometry& ray, const slice_range& s, int j)
{
    return ray.origin + ray.direction * sample_t(ray, s, j);
}

// The principal-axis samples of a ray: the slices whose crossing lies inside the volume, in
// depth order (count 0 if none).
inline slice_range sample_slices(const ray_geometry& ray, const uint32_t dims[3])
{
    slice_range s{};
    s.axis = principal_axis(ray.direction);
    s.u = slice_u(s.axis);
    s.v = slice_v(s.axis);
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
    if (k_lo <= k_hi) {
        // Usually the estimate is right: both ends sampled, the slices beyond them not. Then the
        // exact checks below would leave it as it is; the four are made two at a time.
        bool lo_in, before_lo, hi_in, after_hi;
        slices_sampled(ray, s, k_lo, k_lo - 1, dims, lo_in, before_lo);
        slices_sampled(ray, s, k_hi, k_hi + 1, dims, hi_in, after_hi);
        if (lo_in && !before_lo && hi_in && !after_hi) {
            s.count = k_hi - k_lo + 1;
            s.first = s.step > 0 ? k_lo : k_hi;
            return s;
        }
    }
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
