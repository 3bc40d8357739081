// SPDX-License-Identifier: MIT
// What one pipeline-link transaction carries between the stages (s.4.1, Fig. 2): a batch of rays
// (one image row, or one generation of a row's higher-order rays) and what each stage has
// computed for them so far. Nothing frame-wide travels here: every unit takes its modes from its
// own registers (docs/design.md, "Who owns which setting"). The hardware takes one ray per
// machine cycle with all of its voxels in parallel, so the model moves rays, never single voxels.
// SystemC-free: the stage kernels (model/kernels/) and the plain renderer use it too.
#ifndef RV_MODEL_KERNELS_RAY_BATCH_H
#define RV_MODEL_KERNELS_RAY_BATCH_H

#include <array>
#include <cstdint>
#include <vector>

#include "common/equations.h"
#include "common/raytrace.h"

namespace rv {

// One ray, as the ray generator makes it.
struct ray_record {
    uint32_t pixel;        // x + width * y
    eq::ray_geometry geom; // voxel-index space
    eq::slice_range slices;
    int tree_span = 0;    // the VCP tree's leaves for this ray's principal axis (eq::tree_span)
    uint32_t first_value; // offset of this ray's samples in ray_batch::values / leaves
    // The cross-section's sample on this ray (docs/design.md, "Cross-sections").
    bool section = false;
    eq::vec3 section_point{0, 0, 0}; // voxel-index space
    double section_t = 0;
    // Ray tracing (s.5, docs/design.md "Ray tracing"):
    uint8_t generation = 0;  // 0 primary, k: after k intersections
    bool spawns = false;     // a hit issues higher-order rays (generation < max bounces)
    int candidates_from = 1; // the first sample that may be a candidate
    float weight = 1.0f;     // its share of the pixel
    // Set by the VMU: the samples it read of the main ray (from first_value) and of each
    // parallel ray (4 per sample, from first_parallel in ray_batch::parallel_values).
    uint32_t read_main = 0, read_parallel = 0, first_parallel = 0;
    // Set by the VMU under the gradient-normal what-if: the gradient at the main ray's hit.
    rt::hit_gradient gradient;
    // The simulator's own figures (docs/design.md, "Simulation speed"), not the machine's: the
    // runs of samples the VMU computed (at ray_batch::spans[first_value ..]), the samples it
    // computed, and the leaves the LUT kept (at ray_batch::leaves[first_value ..]).
    uint32_t span_count = 0, computed = 0, leaf_count = 0;
};

// Samples first .. first + count - 1 of a ray, in depth order.
struct sample_span {
    uint32_t first, count;
};

struct ray_batch {
    std::vector<ray_record> rays;
    bool last = false; // the frame's last batch: the end-of-frame mark of the link
    // VMU: bank-conflicting reads and the stall cycles they cost (this batch).
    uint64_t conflicts = 0, stall_cycles = 0;
    // VMU: one value per sample, in depth order; ray tracing: the parallel rays' samples; the
    // cross-section: one value per ray (empty when no ray of the batch meets a section).
    std::vector<float> values;
    std::vector<float> parallel_values;
    std::vector<float> section_values;
    // VMU, gradient shading: each sample's gradient (x, y, z per voxel index), as values.
    std::vector<std::array<float, 3>> gradients;
    // The simulator's acceleration (not the machine's): with `spans` the VMU computed only the
    // samples of each ray's spans; the others cannot change the image (their leaves are clear).
    bool spans_valid = false;
    std::vector<sample_span> spans;
    // LUT: (K, alpha) per sample; ray tracing: per main-ray sample, the refractive index and the
    // surface-candidate flags (bit 0 the main ray, bit 1 + p parallel ray p); the section's leaf.
    std::vector<eq::ka> leaves;
    std::vector<float> refraction;
    std::vector<uint8_t> candidates;
    std::vector<eq::ka> section_leaves;
    // With `compact` the LUT kept only the leaves that are not exactly clear: ray r's leaf i is
    // sample leaf_at[first_value + i] (ascending), at leaves[first_value + i].
    bool compact = false;
    std::vector<uint32_t> leaf_at;
    // VCP tree: the composited (K, alpha) of each ray; its opacity-weighted depth D (when the
    // tree composites depth); ray tracing: each ray's hits.
    std::vector<eq::ka> composited;
    std::vector<float> depth;
    std::vector<rt::hit_record> hits;
    // Shading unit, ray tracing: the reflected and refracted rays it returns to the ray
    // generator (s.4.1), which issues them as the row's next generation.
    std::vector<ray_record> children;
};

// One per-ray count summed over the batch (`field` is e.g. &ray_record::computed): what a
// stage has to work on, for its executor.
inline uint64_t batch_total(const ray_batch& batch, uint32_t ray_record::*field)
{
    uint64_t n = 0;
    for (const ray_record& ray : batch.rays) n += ray.*field;
    return n;
}

} // namespace rv

#endif
