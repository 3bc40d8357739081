// SPDX-License-Identifier: MIT
// The 3D Shepp-Logan head phantom (phantom.h), generated row by row: each ellipsoid's rotation
// once, its extent along each row solved for, and the exact per-voxel test only inside it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "phantom.h"

namespace rv::host {

namespace {

struct ellipsoid {
    double intensity;
    double a, b, c;    // semi-axes along x, y, z (the phantom fills [-1, 1]^3)
    double x0, y0, z0; // centre
    double phi_deg;    // rotation about z
};

// Intensity, semi-axes, centre, rotation: the 3D Shepp-Logan table (Kak & Slaney, "Principles of
// Computerized Tomographic Imaging", 1988, Table 3.1 extended to 3D), modified intensities.
constexpr ellipsoid k_table[] = {
    {1.0, 0.6900, 0.920, 0.810, 0.00, 0.0000, 0.00, 0.0},
    {-0.8, 0.6624, 0.874, 0.780, 0.00, -0.0184, 0.00, 0.0},
    {-0.2, 0.1100, 0.310, 0.220, 0.22, 0.0000, 0.00, -18.0},
    {-0.2, 0.1600, 0.410, 0.280, -0.22, 0.0000, 0.00, 18.0},
    {0.1, 0.2100, 0.250, 0.410, 0.00, 0.3500, -0.15, 0.0},
    {0.1, 0.0460, 0.046, 0.050, 0.00, 0.1000, 0.25, 0.0},
    {0.1, 0.0460, 0.046, 0.050, 0.00, -0.1000, 0.25, 0.0},
    {0.1, 0.0460, 0.023, 0.050, -0.08, -0.6050, 0.00, 0.0},
    {0.1, 0.0230, 0.023, 0.020, 0.00, -0.6060, 0.00, 0.0},
    {0.1, 0.0230, 0.046, 0.020, 0.06, -0.6050, 0.00, 0.0},
};
constexpr size_t k_count = std::size(k_table);

// Voxel centres (i + 0.5) mapped onto [-1, 1] along a side of n voxels.
std::vector<double> centres(uint32_t n)
{
    std::vector<double> c(n);
    for (uint32_t i = 0; i < n; ++i) c[i] = 2.0 * (i + 0.5) / n - 1.0;
    return c;
}

// An ellipsoid's rotation and the quadratic its row extent solves.
struct prepared {
    double cos_phi, sin_phi, a2, b2, c2;
    double qa, qb_per_dy, qc_per_dy2; // r - dz^2/c^2 = qa dx^2 + qb_per_dy dy dx + qc_per_dy2 dy^2
};

prepared prepare(const ellipsoid& e)
{
    const double pi = std::acos(-1.0);
    const double phi = e.phi_deg * pi / 180.0;
    prepared p{std::cos(phi), std::sin(phi), e.a * e.a, e.b * e.b, e.c * e.c, 0, 0, 0};
    const double cc = p.cos_phi * p.cos_phi, ss = p.sin_phi * p.sin_phi;
    p.qa = cc / p.a2 + ss / p.b2;
    p.qb_per_dy = 2 * p.cos_phi * p.sin_phi * (1 / p.a2 - 1 / p.b2);
    p.qc_per_dy2 = ss / p.a2 + cc / p.b2;
    return p;
}

// The voxel indices [lo, hi) of a row that can lie inside the ellipsoid: the row's chord solved
// with a margin, widened by a voxel each way. Only a superset matters: the exact test decides.
void row_extent(const prepared& p, double x0, double dy, double rest, uint32_t nx, int64_t& lo,
                int64_t& hi)
{
    const double slack = 1e-9;
    const double qb = p.qb_per_dy * dy, qc = p.qc_per_dy2 * dy * dy - (rest + slack);
    const double disc = qb * qb - 4 * p.qa * qc;
    lo = hi = 0;
    if (disc < 0) return;
    const double root = std::sqrt(disc);
    const double x_lo = x0 + (-qb - root) / (2 * p.qa), x_hi = x0 + (-qb + root) / (2 * p.qa);
    // x = 2 (i + 0.5) / nx - 1  <=>  i = (x + 1) nx / 2 - 0.5
    lo = std::max<int64_t>(0, static_cast<int64_t>(std::floor((x_lo + 1) * nx / 2 - 0.5)) - 1);
    hi = std::min<int64_t>(nx, static_cast<int64_t>(std::ceil((x_hi + 1) * nx / 2 - 0.5)) + 2);
}

} // namespace

std::vector<uint8_t> shepp_logan(uint32_t nx, uint32_t ny, uint32_t nz)
{
    std::array<prepared, k_count> prep;
    for (size_t e = 0; e < k_count; ++e) prep[e] = prepare(k_table[e]);
    // A voxel's value depends only on which ellipsoids hold it. The intensities are summed in
    // table order, as a per-voxel sum would (a float sum depends on its order), then clamped,
    // scaled and rounded: one byte per subset.
    std::array<uint8_t, 1u << k_count> value_of{};
    for (uint32_t mask = 0; mask < value_of.size(); ++mask) {
        double value = 0.0;
        for (size_t e = 0; e < k_count; ++e)
            if (mask >> e & 1) value += k_table[e].intensity;
        value_of[mask] = static_cast<uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
    }
    const std::vector<double> xs = centres(nx), ys = centres(ny), zs = centres(nz);
    std::vector<uint8_t> v(static_cast<size_t>(nx) * ny * nz);
    std::vector<uint16_t> inside(nx);
    for (uint32_t k = 0; k < nz; ++k) {
        for (uint32_t j = 0; j < ny; ++j) {
            std::fill(inside.begin(), inside.end(), 0);
            for (size_t e = 0; e < k_count; ++e) {
                const ellipsoid& el = k_table[e];
                const prepared& p = prep[e];
                const double dy = ys[j] - el.y0, dz = zs[k] - el.z0;
                const double tz = (dz * dz) / p.c2;
                if (tz > 1.0) continue; // r >= tz: no voxel of the row is inside
                int64_t lo = 0, hi = 0;
                row_extent(p, el.x0, dy, 1.0 - tz, nx, lo, hi);
                const double sin_dy = p.sin_phi * dy, cos_dy = p.cos_phi * dy;
                for (int64_t i = lo; i < hi; ++i) {
                    // The original per-voxel expression, term for term, so the rounding (and so
                    // which boundary voxels are inside) stays the same.
                    const double dx = xs[i] - el.x0;
                    const double u = p.cos_phi * dx + sin_dy;
                    const double w = -p.sin_phi * dx + cos_dy;
                    const double r = (u * u) / p.a2 + (w * w) / p.b2 + tz;
                    if (r <= 1.0) inside[i] |= static_cast<uint16_t>(1u << e);
                }
            }
            uint8_t* row = &v[static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)];
            for (uint32_t i = 0; i < nx; ++i) row[i] = value_of[inside[i]];
        }
    }
    return v;
}

} // namespace rv::host
