// SPDX-License-Identifier: MIT
// What one link transaction carries between the pipeline stages: a batch of rays (one image
// row), each stage filling in its part. The hardware takes one ray per machine cycle with all of
// its voxels in parallel, so the model moves rays, never single voxels.
#ifndef RV_MODEL_COMMON_RAY_PACKET_H
#define RV_MODEL_COMMON_RAY_PACKET_H

#include <cstdint>
#include <vector>

#include "common/equations.h"
#include "common/raytrace.h"

namespace rv {

struct ray_record {
    uint32_t pixel;        // x + width * y
    eq::ray_geometry geom; // voxel-index space
    eq::slice_range slices;
    uint32_t first_value;  // offset of this ray's samples in ray_batch::values / leaves
    // The cross-section's sample on this ray (docs/design.md, "Cross-sections").
    bool section = false;
    eq::vec3 section_point{0, 0, 0}; // voxel-index space
    double section_t = 0;
    // Ray tracing (s.5, docs/design.md "Ray tracing"). Set by the ray generator:
    uint8_t generation = 0;  // 0 primary, k: after k intersections
    bool spawns = false;     // a hit issues higher-order rays (generation < max bounces)
    int candidates_from = 1; // the first sample that may be a candidate
    float weight = 1.0f;     // its share of the pixel
    // Set by the VMU: the samples it read of the main ray (from first_value) and of each
    // parallel ray (4 per sample, from first_parallel in ray_batch::parallel_values).
    uint32_t read_main = 0, read_parallel = 0, first_parallel = 0;
};

struct ray_batch {
    std::vector<ray_record> rays;
    bool continuous = false;
    uint32_t dims[3] = {0, 0, 0};
    // The machine clock: every stage adds its latency in these cycles to the annotated delay.
    uint64_t cycle_ps = 0;
    // World units per voxel along x, y, z: rays travel in voxel-index space (eq::index_ray).
    double spacing[3] = {1.0, 1.0, 1.0};
    // The what-if architecture (RV_MODE_MEMORY_*): which bank each read would hit.
    uint32_t memory = 0;
    bool account = false;  // count bank loads even for triple banks and principal-axis sampling
    bool opacity_correct = false; // the LUT raises each transparency to the sample's step
    unsigned fixed_bits = 0;      // 0: float datapath; else the LUT's and tree's fraction bits
    bool first = false;    // the frame's first batch
    // Ray tracing: on (every ray's surfaces are looked for, s.5.1), and the surface threshold.
    bool raytrace = false;
    float rt_delta = 0.0f;
    // Filled by the VMU: bank-conflicting reads and the stall cycles they cost (this row).
    uint64_t conflicts = 0, stall_cycles = 0;
    // Filled by the VMU nodes: one value per sample, in depth order.
    std::vector<float> values;
    // Ray tracing, filled by the VMU nodes: the parallel rays' samples.
    std::vector<float> parallel_values;
    // Filled by the LUT: (K, alpha) per sample.
    std::vector<eq::ka> leaves;
    // Ray tracing, filled by the LUT: per main-ray sample slot, the refractive index and the
    // surface-candidate flags (bit 0 the main ray, bit 1 + p parallel ray p).
    std::vector<float> refraction;
    std::vector<uint8_t> candidates;
    // The cross-section (RV_SECTION_*), its value per ray (VMU) and leaf per ray (LUT).
    uint32_t section_ctrl = 0;
    std::vector<float> section_values;
    std::vector<eq::ka> section_leaves;
    // Filled by the VCP tree: the composited (K, alpha) of each ray.
    std::vector<eq::ka> composited;
    // Filled by the VCP tree when its DEPTH bit is set: the opacity-weighted depth D of each ray.
    std::vector<float> depth;
    // Ray tracing, filled by the VCP tree: each ray's hits.
    std::vector<rt::hit_record> hits;
    bool last = false;     // the frame's last batch
};

// The payload of a link transaction points at the batch.
inline ray_batch* batch_of(unsigned char* data)
{
    return reinterpret_cast<ray_batch*>(data);
}

} // namespace rv

#endif
