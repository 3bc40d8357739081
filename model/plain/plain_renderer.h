// SPDX-License-Identifier: MIT
// The plain renderer: the machine's algorithm (same sampling, same LUT, same tree order, same
// shading) as one C++ loop over the units' own kernels (model/kernels/), with no SystemC. It is the functional oracle the virtual platform is
// tested against and the speed baseline the model is measured against (docs/results.md). It is
// not a high-accuracy reference: it reproduces the hardware's approximations on purpose.
#ifndef RV_MODEL_PLAIN_PLAIN_RENDERER_H
#define RV_MODEL_PLAIN_PLAIN_RENDERER_H

#include <cstdint>
#include <vector>

#include "common/equations.h"
#include "common/raytrace.h"
#include "common/shading.h"
#include "common/simulation.h"
#include "common/volume_view.h"
#include "revolver/revolver.h"

namespace rv::plain {

using rv::volume_view; // the host-order volume (common/volume_view.h)

struct settings {
    eq::camera camera;
    bool continuous = false;
    eq::lut_indexing indexing = eq::lut_indexing::value; // pair: an 8-bit volume, 65536 entries
    bool depth_gradient = false;
    bool equal_step = false; // the what-if sampling (docs/design.md, "Bank conflicts")
    bool opacity_correct = false;
    double spacing[3] = {1.0, 1.0, 1.0};           // world units per voxel
    std::vector<eq::plane> cut_planes;             // as rv_set_cut_planes
    bool section_on = false, section_over = false; // as rv_set_section
    eq::plane section{{0, 0, 0}, {0, 0, 1}};
    unsigned fixed_bits = 0; // 0: float
    float ambient = 0.0f, diffuse = 0.0f;
    // The gradient-shading what-if (rv_mode.gradient_shading): its terms and light; the
    // spacing is the settings' own.
    bool gradient = false;
    float specular = 0.0f, shininess = 1.0f, light[3] = {0.0f, 0.0f, 0.0f};
    float background[3] = {0.0f, 0.0f, 0.0f};
    bool raytrace = false; // as rv_mode.raytrace, with the parameters of rv_set_raytrace
    rt::params rt;
    bool record_surfaces = false; // keep each pixel's primary hit (frame::surfaces), for tests
    // The simulator's threads, acceleration and approximations (docs/design.md, "Simulation
    // speed"); null: a fresh one with the defaults (every core, exact). One that is reused keeps
    // what it learnt of the volume between renders: give it only renders of the same volume
    // (the same data at the same address, unchanged).
    simulation* sim = nullptr;
};

// A pixel's primary ray's surface, when it had one.
struct primary_surface {
    bool hit = false;
    rt::surface surface{};
};

struct frame {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba; // row 0 at the top
    uint64_t rays = 0, samples = 0;
    uint64_t computed_samples = 0; // what the simulator computed of them (and the sections')
    uint64_t stall_cycles = 0;     // the what-ifs' extra cycles (bank loads, gradients' reads)
    // With settings::record_surfaces: each pixel's primary surface (supersampled: that of its
    // first primary ray that hit).
    std::vector<primary_surface> surfaces;
};

// The settings the device would run with after rv_set_view and rv_set_mode (its registers hold
// float32, so the camera is taken from the same floats).
settings settings_from(const rv_view& view, const rv_mode& mode, const float spacing[3] = nullptr);

// The cross-section of rv_set_section into the settings.
void set_section(settings& s, const rv_section& section);

// The ray-tracing parameters of rv_set_raytrace into the settings.
void set_raytrace(settings& s, const rv_raytrace& raytrace);

// Cut planes as rv_set_cut_planes takes them.
std::vector<eq::plane> planes_from(const rv_plane* planes, size_t count);

// The table the LUT holds after rv_load_lut: transparency = 1 - opacity, as the driver stores it.
std::vector<eq::lut_entry> hardware_table(const rv_lut_entry* entries, size_t count);

frame render(const volume_view& volume, const std::vector<eq::lut_entry>& table, const settings& s);

} // namespace rv::plain

#endif
