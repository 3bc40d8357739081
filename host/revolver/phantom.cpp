// SPDX-License-Identifier: MIT
// Generated test volumes but Shepp-Logan (phantom_shepp_logan.cpp): balls, shells, the glass
// ball (phantom.h).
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

} // namespace rv::host
