// SPDX-License-Identifier: MIT
// Generated test volumes but Shepp-Logan (phantom_shepp_logan.cpp): balls, shells, the glass
// ball, blobs in a shell, the empty volume (phantom.h).
#include "phantom.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace rv::host {

namespace {

using point = glm::dvec3;

// |a - b|: the squares summed x, y, z as glm::length does.
double distance(const point& a, const point& b)
{
    return glm::length(a - b);
}

// std::lround for v in [0, 255] (every generator's range), inline: the libm call was a tenth of
// a generator's time. Both round halves up; v - trunc(v) is exact.
inline uint8_t round_byte(double v)
{
    const int t = static_cast<int>(v);
    return static_cast<uint8_t>(t + (v - t >= 0.5 ? 1 : 0));
}

// nx x ny x nz voxels, x fastest, each `value_at` its centre p = (i + 0.5, j + 0.5, k + 0.5)
// (also given as indices, for values tabulated per axis), rounded to 8 bits.
template <class Value>
std::vector<uint8_t> generate(uint32_t nx, uint32_t ny, uint32_t nz, const Value& value_at)
{
    std::vector<uint8_t> v(static_cast<size_t>(nx) * ny * nz);
    for (uint32_t k = 0; k < nz; ++k) {
        for (uint32_t j = 0; j < ny; ++j) {
            uint8_t* row = &v[static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)];
            for (uint32_t i = 0; i < nx; ++i)
                row[i] = round_byte(value_at(point{i + 0.5, j + 0.5, k + 0.5}, i, k));
        }
    }
    return v;
}

// fmod(d, period) >= period / 2 for d >= 0. fmod is exact but slow (a division loop); the
// remainder from the quotient's integer part is within 1e-12 of it, so it decides wherever it is
// more than 1e-9 from an edge of the half period, and fmod decides the rest.
bool in_second_half(double d, double period)
{
    const double half = period / 2;
    const double rem = d - static_cast<double>(static_cast<int64_t>(d / period)) * period;
    if (rem > 1e-9 && rem < period - 1e-9 && std::abs(rem - half) > 1e-9) return rem >= half;
    return std::fmod(d, period) >= half;
}

} // namespace

// A ball whose value falls linearly with the distance from the volume's centre: 255 at the
// centre, 128 at radius 0.4 of the smallest side (voxel centres at i + 0.5). Its iso-surfaces
// are concentric spheres, which makes it a test object for shading and sampling.
std::vector<uint8_t> radial_ball(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double radius = 0.4 * std::min({nx, ny, nz});
    const point centre{nx / 2.0, ny / 2.0, nz / 2.0};
    return generate(nx, ny, nz, [&](const point& p, uint32_t, uint32_t) {
        return std::clamp(255.0 - 127.0 * distance(p, centre) / radius, 0.0, 255.0);
    });
}

std::vector<uint8_t> nested_shells(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double period = std::max(8.0, std::min({nx, ny, nz}) / 16.0);
    const point centre{nx / 2.0, ny / 2.0, nz / 2.0};
    return generate(nx, ny, nz, [&](const point& p, uint32_t, uint32_t) {
        return in_second_half(distance(p, centre), period) ? 200.0 : 0.0;
    });
}

std::vector<uint8_t> glass_ball(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double n = std::min({nx, ny, nz});
    const double pi = 3.14159265358979323846;
    const double period = n / 8.0, edge = std::max(2.0, n / 32.0);
    const point glass_centre{0.5 * nx, 0.28 * ny, 0.5 * nz},
        cloud_centre{0.5 * nx, 0.64 * ny, 0.5 * nz};
    // The cloud's pattern, a sine along x times one along z, tabulated per axis (the same values
    // as computed per voxel).
    auto wave = [&](uint32_t n_side) {
        std::vector<double> w(n_side);
        for (uint32_t i = 0; i < n_side; ++i) w[i] = std::sin(2 * pi * (i + 0.5) / period);
        return w;
    };
    const std::vector<double> wave_x = wave(nx), wave_z = wave(nz);
    return generate(nx, ny, nz, [&](const point& p, uint32_t i, uint32_t k) {
        // The glass's edge voxels hold their share inside (partial volume, as a scanner sees an
        // edge), which lets the hits lie between samples (rt::crossing).
        const double glass = std::clamp(0.17 * n - distance(p, glass_centre) + 0.5, 0.0, 1.0);
        if (glass > 0) return 250 * glass;
        // The cloud: a checker of soft lumps, fading in over `edge` voxels.
        const double fade = std::clamp((0.3 * n - distance(p, cloud_centre)) / edge, 0.0, 1.0);
        const double pattern = wave_x[i] * wave_z[k];
        return fade * (60.0 + 40.0 * pattern);
    });
}

namespace {

// The voxel indices [lo, hi) of a row whose centres (i + 0.5) lie within `radius` of a point at
// x = cx, rho2 being the squared distance of the row from the point: the chord.
void chord(double cx, double radius, double rho2, uint32_t nx, uint32_t& lo, uint32_t& hi)
{
    lo = hi = 0;
    if (rho2 >= radius * radius) return;
    const double h = std::sqrt(radius * radius - rho2);
    lo = static_cast<uint32_t>(std::clamp(std::ceil(cx - h - 0.5), 0.0, double(nx)));
    hi = static_cast<uint32_t>(std::clamp(std::floor(cx + h - 0.5) + 1, double(lo), double(nx)));
}

struct blob {
    double x, y, z; // centre, from the volume's centre, in units of the smallest side n
    double radius;  // in units of n
    double value;
};

// Six balls inside the shell (each within 0.39 n of the centre; no two overlap), one value each.
constexpr blob k_blobs[] = {
    {-0.17, -0.09, 0.06, 0.14, 200}, {0.17, -0.11, -0.07, 0.13, 160},
    {0.03, 0.19, 0.10, 0.12, 120},   {-0.09, 0.13, -0.19, 0.11, 90},
    {0.16, 0.05, 0.24, 0.09, 180},   {0.02, -0.06, -0.27, 0.10, 60},
};

} // namespace

std::vector<uint8_t> blobs_in_shell(uint32_t nx, uint32_t ny, uint32_t nz)
{
    const double n = std::min({nx, ny, nz});
    const double cx = nx / 2.0, cy = ny / 2.0, cz = nz / 2.0;
    const double shell_radius = 0.42 * n, half_thickness = n / 80.0, shell_value = 140.0;
    const double soft = std::max(2.0, n / 16.0);
    std::vector<uint8_t> v(static_cast<size_t>(nx) * ny * nz, 0);
    // Row by row, each object only over its chord of the row: 90 % of the volume stays 0.
    for (uint32_t k = 0; k < nz; ++k) {
        for (uint32_t j = 0; j < ny; ++j) {
            uint8_t* row = &v[static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k)];
            const double dy = j + 0.5 - cy, dz = k + 0.5 - cz;
            uint32_t lo = 0, hi = 0;
            // The shell's edge voxels hold their share inside it (a one-voxel partial-volume
            // ramp), so it has no terraces.
            chord(cx, shell_radius + half_thickness + 0.5, dy * dy + dz * dz, nx, lo, hi);
            for (uint32_t i = lo; i < hi; ++i) {
                const double dx = i + 0.5 - cx;
                const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
                const double share =
                    std::clamp(half_thickness + 0.5 - std::abs(d - shell_radius), 0.0, 1.0);
                row[i] = round_byte(shell_value * share);
            }
            // The blobs: full value inside, falling linearly to 0 over `soft` voxels at the rim.
            for (const blob& b : k_blobs) {
                const double bx = cx + b.x * n, by = dy - b.y * n, bz = dz - b.z * n;
                const double radius = b.radius * n;
                chord(bx, radius, by * by + bz * bz, nx, lo, hi);
                for (uint32_t i = lo; i < hi; ++i) {
                    const double dx = i + 0.5 - bx;
                    const double d = std::sqrt(dx * dx + by * by + bz * bz);
                    const double f = std::clamp((radius - d) / soft, 0.0, 1.0);
                    row[i] = std::max(row[i], round_byte(b.value * f));
                }
            }
        }
    }
    return v;
}

std::vector<uint8_t> empty_volume(uint32_t nx, uint32_t ny, uint32_t nz)
{
    return std::vector<uint8_t>(static_cast<size_t>(nx) * ny * nz, 0);
}

} // namespace rv::host
