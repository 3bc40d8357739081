// SPDX-License-Identifier: MIT
#include "voxel/c_alpha_lut.h"

#include <cmath>

#include "revolver/revolver_regs.h"

namespace rv {

c_alpha_lut::c_alpha_lut(sc_core::sc_module_name name)
    : mmio_unit(name, "LUT", RV_LUT_SIZE), values_in("values_in"), leaves_out("leaves_out")
{
    values_in.register_b_transport(this, &c_alpha_lut::link_transport);
    m_regs.on_write(RV_LUT_ENTRIES, [this](uint32_t entries) {
        m_table.assign(entries <= RV_LUT_ENTRIES_16BIT ? entries : 0, lut_entry{});
    });
}

lut_entry c_alpha_lut::lookup(float index) const
{
    return eq::lut_lookup(m_table.data(), m_table.size(), index);
}

// s.4.2.3: index by the sample's value, or by |v_i - v_(i-1)| along the ray (0 for the first).
// Each entry becomes the leaf of eq. (1): K_i = c_i (1 - alpha_i), alpha_i.
void c_alpha_lut::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch& batch = *batch_of(gp.get_data_ptr());
    const bool by_difference = ((m_regs.get(RV_LUT_INDEX_MODE) & RV_MODE_INDEX_MASK) >>
                                RV_MODE_INDEX_SHIFT) == RV_MODE_INDEX_DIFFERENCE;
    batch.leaves.resize(batch.values.size());
    batch.section_leaves.resize(batch.section_values.size());
    for (size_t r = 0; r < batch.section_values.size(); ++r) {
        batch.section_leaves[r] = eq::section_leaf(lookup(batch.section_values[r]),
                                                   (batch.section_ctrl & RV_SECTION_OVER_VOLUME) != 0);
    }
    if (batch.raytrace) {
        mark_candidates(batch, by_difference);
        delay += cycles(m_regs.get(RV_LUT_LATENCY), batch.cycle_ps);
        leaves_out->b_transport(gp, delay);
        return;
    }
    for (const ray_record& ray : batch.rays) {
        const float* v = batch.values.data() + ray.first_value;
        eq::ka* leaf = batch.leaves.data() + ray.first_value;
        if (batch.opacity_correct) {
            // One exponent per ray: the step its samples stand for (s.4.2.1 sampling).
            const double step = eq::sample_step(ray.geom, ray.slices);
            for (int j = 0; j < ray.slices.count; ++j) {
                leaf[j] = eq::leaf_of(lookup(eq::lut_index(by_difference, v, j)), step);
            }
            continue;
        }
        for (int j = 0; j < ray.slices.count; ++j) {
            leaf[j] = eq::leaf_of(lookup(eq::lut_index(by_difference, v, j)));
        }
    }
    delay += cycles(m_regs.get(RV_LUT_LATENCY), batch.cycle_ps);
    leaves_out->b_transport(gp, delay);
}

// Ray tracing: the leaves and refractive indices of the main ray's samples, and the surface
// candidates of all 5 rays (s.5.1): |v_j - v_(j-1)| >= delta, compared with the threshold the
// SCU set in RT_DELTA. The refractive index is the entry of the sample's value.
void c_alpha_lut::mark_candidates(ray_batch& batch, bool by_difference)
{
    const float delta = bits_to_float(m_regs.get(RV_LUT_RT_DELTA));
    batch.leaves.resize(batch.values.size());
    batch.refraction.resize(batch.values.size());
    batch.candidates.assign(batch.values.size(), 0);
    for (const ray_record& ray : batch.rays) {
        const float* v = batch.values.data() + ray.first_value;
        eq::ka* leaf = batch.leaves.data() + ray.first_value;
        float* index = batch.refraction.data() + ray.first_value;
        uint8_t* flag = batch.candidates.data() + ray.first_value;
        const double step = batch.opacity_correct ? eq::sample_step(ray.geom, ray.slices) : 1.0;
        for (uint32_t j = 0; j < ray.read_main; ++j) {
            const lut_entry e = lookup(eq::lut_index(by_difference, v, static_cast<int>(j)));
            leaf[j] = batch.opacity_correct ? eq::leaf_of(e, step) : eq::leaf_of(e);
            index[j] = by_difference ? lookup(v[j]).refractive_index : e.refractive_index;
            if (rt::is_candidate(v, static_cast<int>(j), ray.candidates_from, delta)) {
                flag[j] |= 1u;
            }
        }
        const float* par = batch.parallel_values.data() + ray.first_parallel;
        for (uint32_t j = 0; j < ray.read_parallel; ++j) {
            for (unsigned p = 0; p < 4; ++p) {
                if (rt::is_candidate(par + p, static_cast<int>(j), ray.candidates_from, delta, 4)) {
                    flag[j] |= static_cast<uint8_t>(2u << p);
                }
            }
        }
    }
}

// The table memory is streamed as RV_LUT_ENTRY_BYTES per entry, little-endian float32 words;
// accesses must be word-aligned.
tlm::tlm_response_status c_alpha_lut::serve_memory(bool is_write, uint64_t addr,
                                                   unsigned char* data, unsigned len, bool)
{
    const uint64_t table_offset = RV_LUT_TABLE_BASE - RV_LUT_BASE;
    if (addr < table_offset || addr % 4 != 0 || len % 4 != 0) {
        return addr < table_offset ? tlm::TLM_ADDRESS_ERROR_RESPONSE
                                   : tlm::TLM_BURST_ERROR_RESPONSE;
    }
    const uint64_t word0 = (addr - table_offset) / 4;
    const uint64_t words_per_entry = RV_LUT_ENTRY_BYTES / 4;
    if (word0 + len / 4 > m_table.size() * words_per_entry) {
        return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    }
    for (unsigned i = 0; i < len / 4; ++i) {
        const uint64_t w = word0 + i;
        float* field = &m_table[w / words_per_entry].r + w % words_per_entry;
        if (is_write) {
            *field = bits_to_float(load_le32(data + 4 * i));
        } else {
            store_le32(data + 4 * i, float_to_bits(*field));
        }
    }
    return tlm::TLM_OK_RESPONSE;
}

} // namespace rv
