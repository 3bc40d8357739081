// SPDX-License-Identifier: MIT
// Principal-axis sampling (s.4.2.1) for a block of rays at once: eq::sample_slices's ranges,
// computed so that the rays' divisions overlap. SystemC-free.
#ifndef RV_MODEL_COMMON_SLICE_RANGES_H
#define RV_MODEL_COMMON_SLICE_RANGES_H

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/sampling.h"

namespace rv::eq {

namespace detail {

#if defined(__SSE2__)
// mask ? a : b, lane by lane.
inline __m128d select(__m128d mask, __m128d a, __m128d b)
{
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}

// sample_slices's first step for two rays (the lanes; each lane's operations are its, in its
// order): the t interval [t_lo, t_hi] inside the slabs of u and v, from t >= 0; `empty` where
// it returns count 0 there (a slab missed, or a ray parallel to a slab lies outside it).
inline void slab_pair(__m128d ou, __m128d du, __m128d nu, __m128d ov, __m128d dv, __m128d nv,
                      __m128d& t_lo, __m128d& t_hi, __m128d& empty)
{
    const __m128d zero = _mm_setzero_pd();
    __m128d outside = zero;
    t_lo = zero;
    t_hi = _mm_set1_pd(INFINITY);
    auto slab = [&](__m128d o, __m128d d, __m128d top) {
        const __m128d a0 = _mm_div_pd(_mm_sub_pd(zero, o), d);
        const __m128d a1 = _mm_div_pd(_mm_sub_pd(top, o), d);
        // minpd(x, y) is x < y ? x : y and maxpd(x, y) x > y ? x : y, NaN and signed zeros
        // included: each std::min and std::max below, its operands ordered to match.
        const __m128d flat = _mm_cmpeq_pd(d, zero); // no bound from this slab
        outside = _mm_or_pd(
            outside, _mm_and_pd(flat, _mm_or_pd(_mm_cmplt_pd(o, zero), _mm_cmpgt_pd(o, top))));
        const __m128d t0 = select(flat, _mm_set1_pd(-INFINITY), _mm_min_pd(a1, a0));
        const __m128d t1 = select(flat, _mm_set1_pd(INFINITY), _mm_max_pd(a0, a1));
        t_lo = _mm_max_pd(t0, t_lo); // std::max(t_lo, t0)
        t_hi = _mm_min_pd(t1, t_hi); // std::min(t_hi, t1)
    };
    slab(ou, du, nu);
    slab(ov, dv, nv);
    empty = _mm_or_pd(outside, _mm_cmpnle_pd(t_lo, t_hi)); // !(t_lo <= t_hi)
}

// Its second: the slices those t give, rounded inwards and kept within 0 .. n - 1: its k_lo
// and k_hi (integers, as doubles); `finite` where the values were (else it goes its own way).
inline void round_pair(__m128d oa, __m128d da, __m128d na, __m128d t_lo, __m128d t_hi, __m128d& lo,
                       __m128d& hi, __m128d& finite_out)
{
    const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), inf = _mm_set1_pd(INFINITY);
    const __m128d half = _mm_set1_pd(0.5);
    const __m128d ka = _mm_add_pd(_mm_sub_pd(oa, half), _mm_mul_pd(t_lo, da));
    const __m128d far = select(_mm_cmpgt_pd(da, zero), _mm_set1_pd(1e9), _mm_set1_pd(-1e9));
    const __m128d kb = select(_mm_cmpeq_pd(t_hi, inf), far,
                              _mm_add_pd(_mm_sub_pd(oa, half), _mm_mul_pd(t_hi, da)));
    const __m128d sign = _mm_set1_pd(-0.0);
    const __m128d finite = _mm_and_pd(_mm_cmplt_pd(_mm_andnot_pd(sign, ka), inf),
                                      _mm_cmplt_pd(_mm_andnot_pd(sign, kb), inf));
    const __m128d k_min = _mm_min_pd(kb, ka); // std::min(ka, kb)
    const __m128d k_max = _mm_max_pd(kb, ka); // std::max(ka, kb)
    // ceil and floor of values clamped to [-1, n]: rounding is monotonic and the bounds are
    // integers, so this is sample_slices's clamp after rounding. A value that is not finite
    // is left to sample_slices (zero here, to keep the conversion defined).
    const __m128d minus_one = _mm_set1_pd(-1.0);
    auto clamp = [&](__m128d k) {
        return _mm_and_pd(finite, _mm_max_pd(minus_one, _mm_min_pd(na, k)));
    };
    const __m128d c_min = clamp(k_min), c_max = clamp(k_max);
    const __m128d r_min = _mm_cvtepi32_pd(_mm_cvttpd_epi32(c_min)); // towards zero
    const __m128d r_max = _mm_cvtepi32_pd(_mm_cvttpd_epi32(c_max));
    const __m128d ceil_min = _mm_add_pd(r_min, _mm_and_pd(_mm_cmplt_pd(r_min, c_min), one));
    const __m128d floor_max = _mm_sub_pd(r_max, _mm_and_pd(_mm_cmpgt_pd(r_max, c_max), one));
    const __m128d last = _mm_sub_pd(na, one);
    lo = _mm_max_pd(zero, ceil_min);
    hi = _mm_min_pd(last, floor_max);
    finite_out = finite;
}

// slices_sampled's check of slice k (as a double) for two rays.
inline __m128d sampled_pair(__m128d k, __m128d oa, __m128d da, __m128d na, __m128d ou, __m128d du,
                            __m128d nu, __m128d ov, __m128d dv, __m128d nv)
{
    const __m128d zero = _mm_setzero_pd();
    const __m128d t = _mm_div_pd(_mm_sub_pd(_mm_add_pd(k, _mm_set1_pd(0.5)), oa), da);
    const __m128d pu = _mm_add_pd(ou, _mm_mul_pd(t, du));
    const __m128d pv = _mm_add_pd(ov, _mm_mul_pd(t, dv));
    __m128d ok = _mm_cmpnlt_pd(t, zero); // t >= 0, or NaN (as slice_sampled)
    ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(pu, zero), _mm_cmple_pd(pu, nu)));
    ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(pv, zero), _mm_cmple_pd(pv, nv)));
    return _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(k, zero), _mm_cmplt_pd(k, na)));
}
#endif

} // namespace detail

// sample_slices(rays[i], dims) into out[i] for i < n (at most k_ray_block rays): the same ranges
// (SliceRanges.* tests). One ray at a time, sample_slices waits on each of its divisions in
// turn; here two rays go through each instruction and the block's divisions overlap. The
// estimate and its end checks are sample_slices's operations in its order, lane by lane (IEEE
// arithmetic is exact per operation: the same values); a ray for which sample_slices would go
// on past its checks (an end check fails, the estimate is empty or not finite) is computed by
// sample_slices itself, so every result is its result. Returns how many rays it so left to
// sample_slices (for tests: few, on ordinary views).
inline uint32_t sample_slices_block(const ray_geometry* rays, uint32_t n, const uint32_t dims[3],
                                    slice_range* out)
{
#if defined(__SSE2__)
    constexpr uint32_t cap = k_ray_block;
    const uint32_t m = n < cap ? n : cap;
    // The rays by their principal axis a and its other two u, v (an odd block's last lane
    // repeats its last ray).
    alignas(16) double oa[cap], da[cap], na[cap], ou[cap], du[cap], nu[cap], ov[cap], dv[cap],
        nv[cap];
    unsigned axis[cap];
    for (uint32_t i = 0; i < m + (m & 1); ++i) {
        const ray_geometry& r = rays[i < m ? i : m - 1];
        const unsigned a = principal_axis(r.direction), u = slice_u(a), v = slice_v(a);
        axis[i] = a;
        oa[i] = r.origin[a];
        da[i] = r.direction[a];
        na[i] = dims[a];
        ou[i] = r.origin[u];
        du[i] = r.direction[u];
        nu[i] = dims[u];
        ov[i] = r.origin[v];
        dv[i] = r.direction[v];
        nv[i] = dims[v];
    }
    // Each step a loop over the block, so that the rays' divisions overlap (one long step per
    // ray would wait on them).
    alignas(16) double t_lo[cap], t_hi[cap], empty[cap], lo[cap], hi[cap], finite[cap];
    for (uint32_t i = 0; i < m; i += 2) {
        __m128d a, b, e;
        detail::slab_pair(_mm_load_pd(ou + i), _mm_load_pd(du + i), _mm_load_pd(nu + i),
                          _mm_load_pd(ov + i), _mm_load_pd(dv + i), _mm_load_pd(nv + i), a, b, e);
        _mm_store_pd(t_lo + i, a);
        _mm_store_pd(t_hi + i, b);
        _mm_store_pd(empty + i, e);
    }
    for (uint32_t i = 0; i < m; i += 2) {
        __m128d a, b, ok;
        detail::round_pair(_mm_load_pd(oa + i), _mm_load_pd(da + i), _mm_load_pd(na + i),
                           _mm_load_pd(t_lo + i), _mm_load_pd(t_hi + i), a, b, ok);
        _mm_store_pd(lo + i, a);
        _mm_store_pd(hi + i, b);
        _mm_store_pd(finite + i, ok);
    }
    // The end checks. An estimate lo <= hi with slices lo and hi sampled and lo - 1 and hi + 1
    // not is sample_slices's answer; an empty one (lo > hi) with lo - 1 and hi + 1 not sampled
    // is count 0 there (its loops widen it from those two only). 0: count 0; 1: the range
    // [lo, hi]; 2: sample_slices decides.
    int verdict[cap];
    for (uint32_t i = 0; i < m; i += 2) {
        const __m128d oa2 = _mm_load_pd(oa + i), da2 = _mm_load_pd(da + i);
        const __m128d na2 = _mm_load_pd(na + i), ou2 = _mm_load_pd(ou + i);
        const __m128d du2 = _mm_load_pd(du + i), nu2 = _mm_load_pd(nu + i);
        const __m128d ov2 = _mm_load_pd(ov + i), dv2 = _mm_load_pd(dv + i);
        const __m128d nv2 = _mm_load_pd(nv + i);
        auto sampled = [&](__m128d k) {
            return detail::sampled_pair(k, oa2, da2, na2, ou2, du2, nu2, ov2, dv2, nv2);
        };
        const __m128d one = _mm_set1_pd(1.0);
        const __m128d lo2 = _mm_load_pd(lo + i), hi2 = _mm_load_pd(hi + i);
        const __m128d outside_clear =
            _mm_andnot_pd(sampled(_mm_sub_pd(lo2, one)),
                          _mm_andnot_pd(sampled(_mm_add_pd(hi2, one)), _mm_load_pd(finite + i)));
        const __m128d ordered = _mm_cmple_pd(lo2, hi2);
        const __m128d range =
            _mm_and_pd(_mm_and_pd(outside_clear, ordered), _mm_and_pd(sampled(lo2), sampled(hi2)));
        const __m128d miss = _mm_andnot_pd(ordered, outside_clear);
        const __m128d missed = _mm_load_pd(empty + i); // before any estimate
        const int e = _mm_movemask_pd(_mm_or_pd(missed, miss));
        const int r = _mm_movemask_pd(_mm_andnot_pd(missed, range));
        for (uint32_t l = 0; l < 2; ++l) verdict[i + l] = (r >> l) & 1 ? 1 : (e >> l) & 1 ? 0 : 2;
    }
    uint32_t left = 0;
    for (uint32_t i = 0; i < m; ++i) {
        if (verdict[i] == 2) {
            out[i] = sample_slices(rays[i], dims);
            ++left;
            continue;
        }
        slice_range s{};
        s.axis = axis[i];
        s.u = slice_u(s.axis);
        s.v = slice_v(s.axis);
        s.step = da[i] > 0 ? 1 : -1;
        if (verdict[i] == 1) {
            const int k_lo = static_cast<int>(lo[i]), k_hi = static_cast<int>(hi[i]);
            s.count = k_hi - k_lo + 1;
            s.first = s.step > 0 ? k_lo : k_hi;
        }
        out[i] = s;
    }
    return left;
#else
    const uint32_t m = n < k_ray_block ? n : k_ray_block;
    for (uint32_t i = 0; i < m; ++i) out[i] = sample_slices(rays[i], dims);
    return m;
#endif
}

} // namespace rv::eq

#endif
