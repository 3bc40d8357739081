// SPDX-License-Identifier: MIT
// Generated test volumes: Shepp-Logan, balls, shells, the glass skull (phantom.h).
#include "phantom.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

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

using point = glm::dvec3;

// |a - b|: the squares summed x, y, z as glm::length does.
double distance(const point& a, const point& b)
{
    return glm::length(a - b);
}

// nx x ny x nz voxels, x fastest, each `value_at` its centre (i + 0.5, j + 0.5, k + 0.5),
// rounded to 8 bits.
template <class Value>
std::vector<uint8_t> generate(uint32_t nx, uint32_t ny, uint32_t nz, const Value& value_at)
{
    std::vector<uint8_t> v(static_cast<size_t>(nx) * ny * nz);
    for (uint32_t k = 0; k < nz; ++k) {
        for (uint32_t j = 0; j < ny; ++j) {
            for (uint32_t i = 0; i < nx; ++i) {
                v[i + static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)] =
                    static_cast<uint8_t>(std::lround(value_at(point{i + 0.5, j + 0.5, k + 0.5})));
            }
        }
    }
    return v;
}

} // namespace

std::vector<uint8_t> shepp_logan(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double pi = std::acos(-1.0);
    return generate(nx, ny, nz, [&](const point& p) {
        // Voxel centres mapped onto [-1, 1].
        const double x = 2.0 * p.x / nx - 1.0, y = 2.0 * p.y / ny - 1.0, z = 2.0 * p.z / nz - 1.0;
        double value = 0.0;
        for (const ellipsoid& e : k_table) {
            const double phi = e.phi_deg * pi / 180.0;
            const double dx = x - e.x0, dy = y - e.y0, dz = z - e.z0;
            const double u = std::cos(phi) * dx + std::sin(phi) * dy;
            const double w = -std::sin(phi) * dx + std::cos(phi) * dy;
            const double r =
                (u * u) / (e.a * e.a) + (w * w) / (e.b * e.b) + (dz * dz) / (e.c * e.c);
            if (r <= 1.0) value += e.intensity;
        }
        return std::clamp(value, 0.0, 1.0) * 255.0;
    });
}

// A ball whose value falls linearly with the distance from the volume's centre: 255 at the
// centre, 128 at radius 0.4 of the smallest side (voxel centres at i + 0.5). Its iso-surfaces
// are concentric spheres, which makes it a test object for shading and sampling.
std::vector<uint8_t> radial_ball(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double radius = 0.4 * std::min({nx, ny, nz});
    const point centre{nx / 2.0, ny / 2.0, nz / 2.0};
    return generate(nx, ny, nz, [&](const point& p) {
        return std::clamp(255.0 - 127.0 * distance(p, centre) / radius, 0.0, 255.0);
    });
}

std::vector<uint8_t> nested_shells(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double period = std::max(8.0, std::min({nx, ny, nz}) / 16.0);
    const point centre{nx / 2.0, ny / 2.0, nz / 2.0};
    return generate(nx, ny, nz, [&](const point& p) {
        return std::fmod(distance(p, centre), period) >= period / 2 ? 200.0 : 0.0;
    });
}

std::vector<uint8_t> glass_ball(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double n = std::min({nx, ny, nz});
    const double pi = 3.14159265358979323846;
    const double period = n / 8.0, edge = std::max(2.0, n / 32.0);
    const point glass_centre{0.5 * nx, 0.28 * ny, 0.5 * nz},
        cloud_centre{0.5 * nx, 0.64 * ny, 0.5 * nz};
    return generate(nx, ny, nz, [&](const point& p) {
        // The glass's edge voxels hold their share inside (partial volume, as a scanner sees an
        // edge), which lets the hits lie between samples (rt::crossing).
        const double glass = std::clamp(0.17 * n - distance(p, glass_centre) + 0.5, 0.0, 1.0);
        if (glass > 0) return 250 * glass;
        // The cloud: a checker of soft lumps, fading in over `edge` voxels.
        const double fade = std::clamp((0.3 * n - distance(p, cloud_centre)) / edge, 0.0, 1.0);
        const double pattern = std::sin(2 * pi * p.x / period) * std::sin(2 * pi * p.z / period);
        return fade * (60.0 + 40.0 * pattern);
    });
}

} // namespace rv::host
