// SPDX-License-Identifier: MIT
// The VMU beam's inner loop (s.4.2.2): a run of one ray's samples, node k = first + j step
// reading the ray's point on its slice k. The same arithmetic as eq::slice_point and
// eq::slice_sample, in the same order (the bits of every sample are theirs: tests), with what is
// the ray's hoisted out of the loop and the voxel width a template argument, so that a sample
// costs no call and no branch on the format. SystemC-free.
#ifndef RV_MODEL_KERNELS_SLICE_WALK_H
#define RV_MODEL_KERNELS_SLICE_WALK_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/vmu_read.h"
#include "common/volume_view.h"
#include "kernels/ray_batch.h"

namespace rv::kernel::detail {

// One slice of the banks as stored: voxel (u, v) at base + u su + v sv bytes. Banks that can
// give it (Banks::slice(axis, k)) let the unlogged reads skip the per-voxel lookups.
struct slice_ref {
    const uint8_t* base;
    size_t su, sv;
    unsigned bytes;
    uint32_t operator()(int u, int v) const
    {
        return decode_voxel(base + static_cast<size_t>(u) * su + static_cast<size_t>(v) * sv,
                            bytes);
    }
};

// floor(x) for the slice coordinates (|x| far below 2^31): what std::floor gives, without the
// library call the baseline x86-64 target makes of it, except at -0.0 (+0.0 here): harmless,
// since the discrete read only converts it to int and the continuous read's p - 0.5 is never
// -0.0.
inline double floor_small(double x)
{
    const double t = static_cast<double>(static_cast<int64_t>(x));
    return t > x ? t - 1.0 : t;
}

template <unsigned Bytes>
inline float voxel_value(const slice_ref& s, int u, int v)
{
    const uint8_t* p = s.base + static_cast<size_t>(u) * s.su + static_cast<size_t>(v) * s.sv;
    if constexpr (Bytes == 2) {
        return static_cast<float>(static_cast<uint32_t>(p[0] | (p[1] << 8)));
    } else {
        return static_cast<float>(p[0]);
    }
}

// Samples j0 .. j1 - 1 of `ray` into out[j]: eq::slice_point's crossing of slice k, then
// eq::slice_sample's read (discrete: the voxel holding it; continuous: bilinear in the 4 around
// it, the edge values repeated). In chunks of k_walk_chunk samples, each in two loops: first
// the crossings' cells and fractions (arithmetic only, vectorised: two samples per SSE2
// operation, each operation IEEE's as in the scalar form), then the voxel reads.
constexpr int k_walk_chunk = 64;

template <unsigned Bytes, bool Continuous, class Banks>
void walk_slices(const Banks& banks, const ray_record& ray, int j0, int j1, float* out)
{
    const eq::slice_range& s = ray.slices;
    const double oa = ray.geom.origin[s.axis], da = ray.geom.direction[s.axis];
    const double ou = ray.geom.origin[s.u], du = ray.geom.direction[s.u];
    const double ov = ray.geom.origin[s.v], dv = ray.geom.direction[s.v];
    const int nu = static_cast<int>(banks.dim(s.u)), nv = static_cast<int>(banks.dim(s.v));
    const int last_u = nu - 1, last_v = nv - 1;
    const auto clamp = [](int i, int last) { return i < 0 ? 0 : (i > last ? last : i); };
    const int first = s.first, step = s.step;
    alignas(16) int32_t cell_u[k_walk_chunk], cell_v[k_walk_chunk];
    alignas(16) float frac_u[k_walk_chunk], frac_v[k_walk_chunk];
    for (int c0 = j0; c0 < j1; c0 += k_walk_chunk) {
        const int m = std::min(k_walk_chunk, j1 - c0);
        // The crossings: |coordinate| < 2^30 keeps SSE2's 32-bit floor exact (always, for the
        // samples of a ray's slices, which lie inside the volume; checked, else the scalar
        // 64-bit form below).
        bool wide = false;
#if defined(__SSE2__)
        const __m128d v_oa = _mm_set1_pd(oa), v_da = _mm_set1_pd(da), v_half = _mm_set1_pd(0.5);
        const __m128d v_ou = _mm_set1_pd(ou), v_du = _mm_set1_pd(du);
        const __m128d v_ov = _mm_set1_pd(ov), v_dv = _mm_set1_pd(dv);
        const __m128d v_one = _mm_set1_pd(1.0), v_limit = _mm_set1_pd(0x1p30);
        const __m128d v_abs = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
        int out_of_range = 0;
        for (int i = 0; i < m; i += 2) {
            const int k = first + (c0 + i) * step;
            const __m128d kd = _mm_cvtepi32_pd(_mm_set_epi32(0, 0, k + step, k));
            const __m128d t = _mm_div_pd(_mm_sub_pd(_mm_add_pd(kd, v_half), v_oa), v_da);
            __m128d gu = _mm_add_pd(v_ou, _mm_mul_pd(t, v_du));
            __m128d gv = _mm_add_pd(v_ov, _mm_mul_pd(t, v_dv));
            if constexpr (Continuous) {
                gu = _mm_sub_pd(gu, v_half);
                gv = _mm_sub_pd(gv, v_half);
            }
            out_of_range |= _mm_movemask_pd(_mm_cmpnlt_pd(_mm_and_pd(gu, v_abs), v_limit)) |
                            _mm_movemask_pd(_mm_cmpnlt_pd(_mm_and_pd(gv, v_abs), v_limit));
            // floor_small through 32-bit integers, two at a time: t - 1 where t > x.
            const __m128d tu = _mm_cvtepi32_pd(_mm_cvttpd_epi32(gu));
            const __m128d tv = _mm_cvtepi32_pd(_mm_cvttpd_epi32(gv));
            const __m128d fu = _mm_sub_pd(tu, _mm_and_pd(_mm_cmpgt_pd(tu, gu), v_one));
            const __m128d fv = _mm_sub_pd(tv, _mm_and_pd(_mm_cmpgt_pd(tv, gv), v_one));
            _mm_storel_epi64(reinterpret_cast<__m128i*>(cell_u + i), _mm_cvttpd_epi32(fu));
            _mm_storel_epi64(reinterpret_cast<__m128i*>(cell_v + i), _mm_cvttpd_epi32(fv));
            if constexpr (Continuous) {
                _mm_storel_pi(reinterpret_cast<__m64*>(frac_u + i),
                              _mm_cvtpd_ps(_mm_sub_pd(gu, fu)));
                _mm_storel_pi(reinterpret_cast<__m64*>(frac_v + i),
                              _mm_cvtpd_ps(_mm_sub_pd(gv, fv)));
            }
        }
        wide = out_of_range != 0;
#else
        wide = true; // no SSE2: every chunk in the scalar form below
#endif
        if (wide) {
            for (int i = 0; i < m; ++i) {
                const int k = first + (c0 + i) * step;
                const double t = (k + 0.5 - oa) / da;
                const double pu = ou + t * du, pv = ov + t * dv;
                const double gu = Continuous ? pu - 0.5 : pu, gv = Continuous ? pv - 0.5 : pv;
                const double fu_floor = floor_small(gu), fv_floor = floor_small(gv);
                // Beyond 2^30 a cell clamps to an edge: any int beyond it does as well.
                cell_u[i] = static_cast<int32_t>(std::clamp(fu_floor, -2.0, 0x1p30));
                cell_v[i] = static_cast<int32_t>(std::clamp(fv_floor, -2.0, 0x1p30));
                if constexpr (Continuous) {
                    frac_u[i] = static_cast<float>(gu - fu_floor);
                    frac_v[i] = static_cast<float>(gv - fv_floor);
                }
            }
        }
        float* o = out + c0;
        for (int i = 0; i < m; ++i) {
            const int k = first + (c0 + i) * step;
            const slice_ref& slice = banks.slice(s.axis, static_cast<unsigned>(k));
            if constexpr (!Continuous) {
                o[i] =
                    voxel_value<Bytes>(slice, clamp(cell_u[i], last_u), clamp(cell_v[i], last_v));
            } else {
                const int iu = cell_u[i], iv = cell_v[i];
                const int u0 = clamp(iu, last_u), u1 = clamp(iu + 1, last_u);
                const int v0 = clamp(iv, last_v), v1 = clamp(iv + 1, last_v);
                o[i] = eq::bilinear(voxel_value<Bytes>(slice, u0, v0),
                                    voxel_value<Bytes>(slice, u1, v0),
                                    voxel_value<Bytes>(slice, u0, v1),
                                    voxel_value<Bytes>(slice, u1, v1), frac_u[i], frac_v[i]);
            }
        }
    }
}

// walk_slices for the banks' voxel width and the read's model.
template <class Banks>
void walk_slices(const Banks& banks, bool continuous, const ray_record& ray, int j0, int j1,
                 float* out)
{
    if (j1 <= j0) return;
    const int k0 = ray.slices.first + j0 * ray.slices.step;
    const bool wide = banks.slice(ray.slices.axis, static_cast<unsigned>(k0)).bytes == 2;
    if (continuous) {
        wide ? walk_slices<2, true>(banks, ray, j0, j1, out)
             : walk_slices<1, true>(banks, ray, j0, j1, out);
    } else {
        wide ? walk_slices<2, false>(banks, ray, j0, j1, out)
             : walk_slices<1, false>(banks, ray, j0, j1, out);
    }
}

} // namespace rv::kernel::detail

#endif
