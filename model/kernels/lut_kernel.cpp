// SPDX-License-Identifier: MIT
// The c/alpha-LUT kernel (s.4.2.3, s.5.1): leaves, opacity correction, candidates (lut_kernel.h).
#include "kernels/lut_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rv::kernel {

namespace {

constexpr size_t k_rays_per_task = 8;

// Ray tracing: the leaves and refractive indices of the main ray's samples, and the surface
// candidates of all 5 rays (s.5.1): |v_j - v_(j-1)| >= delta. The refractive index is the entry
// of the sample's value.
void mark_candidates(const lut_config& c, const lut_table& table, ray_batch& batch,
                     const ray_record& ray)
{
    const float* v = batch.values.data() + ray.first_value;
    eq::ka* leaf = batch.leaves.data() + ray.first_value;
    float* index = batch.refraction.data() + ray.first_value;
    uint8_t* flag = batch.candidates.data() + ray.first_value;
    const double step = c.opacity_correct ? eq::sample_step(ray.geom, ray.slices) : 1.0;
    for (uint32_t j = 0; j < ray.read_main; ++j) {
        const eq::lut_entry e = table.sample(c.indexing, v, static_cast<int>(j));
        leaf[j] = c.opacity_correct ? eq::leaf_of(e, step) : eq::leaf_of(e);
        index[j] = c.indexing == eq::lut_indexing::value ? e.refractive_index
                                                         : table.lookup(v[j]).refractive_index;
        if (rt::is_candidate(v, static_cast<int>(j), ray.candidates_from, c.rt_delta)) {
            flag[j] |= 1u;
        }
    }
    const float* par = batch.parallel_values.data() + ray.first_parallel;
    for (uint32_t j = 0; j < ray.read_parallel; ++j) {
        for (unsigned p = 0; p < 4; ++p) {
            if (rt::is_candidate(par + p, static_cast<int>(j), ray.candidates_from, c.rt_delta,
                                 4)) {
                flag[j] |= static_cast<uint8_t>(2u << p);
            }
        }
    }
}

// Pre-integrated classification's leaf j of a ray of `count` samples (docs/design.md,
// "Pre-integrated classification"). Per sample, each of the ray's samples stands for the step
// around it; here the segments between neighbouring samples stand for a step each, the first
// sample for the half step before it (at its own value: the pair (v0, v0)) and the last also for
// the half step after it (its segment in front of (v, v) for half a step, joined as eq. (4)
// joins two leaves), so that the ray covers the same extent. `unit` is the step a sample stands
// for: the ray's step with the opacity correction, else 1 (the paper's LUT).
eq::ka pair_leaf(const lut_table& t, const float* v, int j, int count, double unit)
{
    const double half = 0.5 * unit;
    if (j == 0) {
        const eq::lut_entry e = eq::pair_lookup(t.entries, {v[0], v[0]});
        return eq::leaf_of(e, count == 1 ? unit : half);
    }
    const eq::ka segment = eq::leaf_of(eq::pair_lookup(t.entries, eq::pair_of(v, j)), unit);
    if (j + 1 < count) return segment;
    return eq::combine(segment, eq::leaf_of(eq::pair_lookup(t.entries, {v[j], v[j]}), half));
}

// The step a sample stands for, as pair_leaf takes it.
double unit_of(const lut_config& c, const ray_record& ray)
{
    return c.opacity_correct ? eq::sample_step(ray.geom, ray.slices) : 1.0;
}

// Every sample's leaf in depth order (what the hardware's LUT outputs).
void classify_dense(const lut_config& c, const lut_table& table, ray_batch& batch,
                    const ray_record& ray)
{
    const float* v = batch.values.data() + ray.first_value;
    eq::ka* leaf = batch.leaves.data() + ray.first_value;
    if (c.indexing == eq::lut_indexing::pair) {
        const double unit = unit_of(c, ray);
        for (int j = 0; j < ray.slices.count; ++j)
            leaf[j] = pair_leaf(table, v, j, ray.slices.count, unit);
        return;
    }
    if (c.opacity_correct) {
        // One exponent per ray: the step its samples stand for (s.4.2.1 sampling).
        const double step = eq::sample_step(ray.geom, ray.slices);
        for (int j = 0; j < ray.slices.count; ++j) {
            leaf[j] = eq::leaf_of(table.sample(c.indexing, v, j), step);
        }
        return;
    }
    for (int j = 0; j < ray.slices.count; ++j) {
        leaf[j] = eq::leaf_of(table.sample(c.indexing, v, j));
    }
}

// The gradient-shading what-if: every leaf shaded by its sample's gradient (after the opacity
// correction, which changes only the transparency the highlight is weighted by).
void shade_leaves(const lut_config& c, ray_batch& batch, const ray_record& ray)
{
    eq::ka* leaf = batch.leaves.data() + ray.first_value;
    const std::array<float, 3>* g = batch.gradients.data() + ray.first_value;
    for (int j = 0; j < ray.slices.count; ++j)
        leaf[j] = eq::gradient_shade(c.light, g[j].data(), ray.geom.direction, leaf[j]);
}

// A pair table's entry, its transparency as eq::pair_lookup interpolates it first: false, with
// nothing else computed, when it is exactly 1.
inline bool pair_visible(const lut_table& t, eq::value_pair p, eq::lut_entry& e)
{
    if (eq::pair_alpha(t.entries, p) == 1.0f) return false;
    e = eq::pair_lookup(t.entries, p);
    return true;
}

bool is_clear(const eq::ka& k)
{
    return std::memcmp(&k, &eq::clear_leaf, sizeof k) == 0;
}

// The leaves of a 1-D table's samples in `spans` that are not exactly clear, at leaf[] with their
// sample numbers at at[]; returns how many. With the clean table compact mode requires, a leaf
// is clear exactly when its (corrected) transparency is 1: then K = c (1 - 1) = +0 for c >= +0,
// and a transparency below 1 is never clear. `step`: the opacity correction's exponent.
template <bool ByDifference, bool Correct>
uint32_t classify_spans(const lut_table& table, const float* v, const sample_span* spans,
                        uint32_t span_count, double step, eq::ka* leaf, uint32_t* at)
{
    // First every sample's entry, eq::lut_lookup without its branches: with the clean table's
    // finite components, mixing at f = 0 gives the first entry's bits (a + 0 (b - a) = a), so
    // both neighbours are always mixed; each is written at the next free place, which only a
    // sample that is not clear (transparency below 1) takes. (K is still the colour where the
    // transparency is corrected below.)
    const eq::lut_entry* entries = table.entries;
    const size_t top = table.count - 1;
    const float top_index = static_cast<float>(top);
    uint32_t kept = 0;
    for (uint32_t k = 0; k < span_count; ++k) {
        const uint32_t end = spans[k].first + spans[k].count;
        for (uint32_t j = spans[k].first; j < end; ++j) {
            // eq::lut_position_of: the index clamped to the table, its floor (a truncation
            // of a value >= 0) and the next entry.
            const float x =
                std::clamp(eq::lut_index(ByDifference, v, static_cast<int>(j)), 0.0f, top_index);
            const size_t i0 = static_cast<size_t>(x);
            const size_t i1 = std::min(i0 + 1, top);
            const float f = x - static_cast<float>(i0);
            const eq::lut_entry& a = entries[i0];
            const eq::lut_entry& b = entries[i1];
            const float alpha = eq::lut_mix(a.alpha, b.alpha, f);
            const float r = eq::lut_mix(a.r, b.r, f), g = eq::lut_mix(a.g, b.g, f);
            const float bl = eq::lut_mix(a.b, b.b, f);
            if constexpr (Correct) {
                leaf[kept] = eq::ka{r, g, bl, alpha};
            } else {
                const float opacity = 1.0f - alpha; // eq::leaf_of
                leaf[kept] = eq::ka{r * opacity, g * opacity, bl * opacity, alpha};
            }
            at[kept] = j;
            kept += alpha != 1.0f ? 1u : 0u;
        }
    }
    if constexpr (!Correct) return kept;
    // ... then their corrected transparencies, eq::leaf_of(e, step), and the leaves whose
    // power is exactly 1 dropped.
    uint32_t out = 0;
    // The last transparency and its power: neighbouring samples often share a value.
    float last_alpha = 1.0f, last_power = 1.0f;
    for (uint32_t i = 0; i < kept; ++i) {
        const eq::ka& e = leaf[i];
        if (e.alpha != last_alpha) {
            last_alpha = e.alpha;
            last_power = static_cast<float>(std::pow(static_cast<double>(e.alpha), step));
        }
        const float power = last_power;
        if (power == 1.0f) continue;
        const float opacity = 1.0f - power;
        const uint32_t sample = at[i];
        leaf[out] = eq::ka{e.r * opacity, e.g * opacity, e.b * opacity, power};
        at[out] = sample;
        ++out;
    }
    return out;
}

// The leaves of the samples the VMU computed that are not exactly clear, with their sample
// numbers (ray_batch::compact). A dropped leaf is (+0, +0, +0, 1) bit for bit: an entry of
// transparency 1 gives K = c 0 = +0 for the clean table's c >= +0, and its corrected
// transparency 1^step is 1.
void classify_compact(const lut_config& c, const lut_table& table, ray_batch& batch,
                      ray_record& ray)
{
    if (batch.spans_valid && ray.span_count == 0) { // the VMU computed none of its samples
        ray.leaf_count = 0;
        return;
    }
    const float* v = batch.values.data() + ray.first_value;
    eq::ka* leaf = batch.leaves.data() + ray.first_value;
    uint32_t* at = batch.leaf_at.data() + ray.first_value;
    const double step = c.opacity_correct ? eq::sample_step(ray.geom, ray.slices) : 1.0;
    const int count = ray.slices.count;
    const sample_span whole{0, static_cast<uint32_t>(ray.slices.count)};
    const sample_span* spans = batch.spans_valid ? batch.spans.data() + ray.first_value : &whole;
    const uint32_t span_count = batch.spans_valid ? ray.span_count : 1;
    if (c.indexing != eq::lut_indexing::pair) {
        const bool diff = c.indexing == eq::lut_indexing::difference;
        const auto run =
            diff ? (c.opacity_correct ? classify_spans<true, true> : classify_spans<true, false>)
                 : (c.opacity_correct ? classify_spans<false, true> : classify_spans<false, false>);
        ray.leaf_count = run(table, v, spans, span_count, step, leaf, at);
        return;
    }
    // A pre-integrated table: each sample's leaf as pair_leaf gives it (the ray's ends
    // joined with their half steps), clear ones dropped.
    uint32_t kept = 0;
    // The last transparency corrected and its power: neighbouring samples often share a value.
    float last_alpha = 1.0f, last_power = 1.0f;
    for (uint32_t k = 0; k < span_count; ++k) {
        const uint32_t end = spans[k].first + spans[k].count;
        for (uint32_t j = spans[k].first; j < end; ++j) {
            const int at_j = static_cast<int>(j);
            eq::ka l;
            if (at_j == 0 || at_j + 1 == count) { // the ray's ends: pair_leaf
                l = pair_leaf(table, v, at_j, count, step);
            } else {
                eq::lut_entry e;
                if (!pair_visible(table, eq::pair_of(v, at_j), e)) continue;
                if (c.opacity_correct) { // eq::leaf_of(e, step), a repeated power reused
                    if (e.alpha != last_alpha) {
                        last_alpha = e.alpha;
                        last_power =
                            static_cast<float>(std::pow(static_cast<double>(e.alpha), step));
                    }
                    e.alpha = last_power;
                }
                l = eq::leaf_of(e);
            }
            if (is_clear(l)) continue;
            leaf[kept] = l;
            at[kept] = j;
            ++kept;
        }
    }
    ray.leaf_count = kept;
}

} // namespace

void lut_classify(const lut_config& c, const lut_table& table, ray_batch& batch,
                  const executor& exec)
{
    batch.leaves.resize(batch.values.size());
    batch.section_leaves.resize(batch.section_values.size());
    for (size_t r = 0; r < batch.section_values.size(); ++r) {
        if (!batch.rays[r].section) continue;
        batch.section_leaves[r] =
            eq::section_leaf(table.single(c.indexing, batch.section_values[r]), c.section_over);
    }
    const bool shaded = c.gradient && !c.raytrace && batch.gradients.size() == batch.values.size();
    batch.compact = c.compact && !c.raytrace && !c.gradient;
    if (c.raytrace) {
        batch.refraction.resize(batch.values.size());
        batch.candidates.assign(batch.values.size(), 0);
    }
    if (batch.compact) batch.leaf_at.resize(batch.values.size());
    // The samples to classify: those the VMU computed when it read spans, else every one.
    const uint64_t work = batch.spans_valid && !c.raytrace
                              ? batch_total(batch, &ray_record::computed)
                              : batch.values.size();
    exec.for_each(batch.rays.size(), k_rays_per_task, work, [&](size_t r0, size_t r1) {
        for (size_t r = r0; r < r1; ++r) {
            ray_record& ray = batch.rays[r];
            if (c.raytrace)
                mark_candidates(c, table, batch, ray);
            else if (batch.compact)
                classify_compact(c, table, batch, ray);
            else
                classify_dense(c, table, batch, ray);
            if (shaded) shade_leaves(c, batch, ray);
        }
    });
}

} // namespace rv::kernel
