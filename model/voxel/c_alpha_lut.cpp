// SPDX-License-Identifier: MIT
// The c/alpha-LUT unit (s.4.2.3): its table memory, mode registers and latency (c_alpha_lut.h).
#include "voxel/c_alpha_lut.h"

#include <cmath>

#include "common/ray_link.h"
#include "revolver/revolver_regs.h"

namespace rv {

c_alpha_lut::c_alpha_lut(sc_core::sc_module_name name)
    : mmio_unit(name, "LUT", RV_LUT_SIZE), values_in("values_in"), leaves_out("leaves_out"),
      m_index(RV_REG_FIELD(uint32_t, m_regs, RV_LUT_MODE, MODE_INDEX)),
      m_opacity_correct(RV_REG_FIELD(bool, m_regs, RV_LUT_MODE, MODE_OPACITY_CORRECT)),
      m_raytrace(RV_REG_FIELD(bool, m_regs, RV_LUT_MODE, MODE_RAYTRACE)),
      m_gradient(RV_REG_FIELD(bool, m_regs, RV_LUT_MODE, MODE_GRADIENT)),
      m_mode(m_regs, RV_LUT_MODE), m_cycle_ps(m_regs, RV_LUT_CYCLE_PS),
      m_latency(m_regs, RV_LUT_LATENCY), m_rt_delta(m_regs, RV_LUT_RT_DELTA)
{
    values_in.register_b_transport(this, &c_alpha_lut::link_transport);
    m_regs.on_write(RV_LUT_ENTRIES, [this](uint32_t entries) {
        m_table.assign(entries <= RV_LUT_ENTRIES_16BIT ? entries : 0, lut_entry{});
        ++m_table_version;
        publish();
    });
    m_regs.on_write(RV_LUT_MODE, [this](uint32_t) { publish(); });
}

lut_entry c_alpha_lut::lookup(float index) const
{
    return eq::lut_lookup(m_table.data(), m_table.size(), index);
}

void c_alpha_lut::publish()
{
    m_sim->occupancy().set_table(m_table.data(), m_table.size(), m_table_version, indexing());
}

eq::lut_indexing c_alpha_lut::indexing() const
{
    // The field's values are the enumerators' (RV_MODE_INDEX_*); the SCU refuses 3.
    return m_index == RV_MODE_INDEX_PAIR         ? eq::lut_indexing::pair
           : m_index == RV_MODE_INDEX_DIFFERENCE ? eq::lut_indexing::difference
                                                 : eq::lut_indexing::value;
}

kernel::lut_config c_alpha_lut::config() const
{
    kernel::lut_config c;
    c.indexing = indexing();
    c.opacity_correct = m_opacity_correct;
    c.section_over = (m_mode & RV_LUT_MODE_SECTION_OVER) != 0;
    c.raytrace = m_raytrace;
    c.rt_delta = m_rt_delta;
    c.gradient = m_gradient;
    if (c.gradient) {
        auto f = [this](uint32_t offset) { return bits_to_float(m_regs.get(offset)); };
        c.light.ambient = f(RV_LUT_SHADE_AMBIENT);
        c.light.diffuse = f(RV_LUT_SHADE_DIFFUSE);
        c.light.specular = f(RV_LUT_SHADE_SPECULAR);
        c.light.shininess = f(RV_LUT_SHADE_SHININESS);
        for (unsigned i = 0; i < 3; ++i) {
            c.light.light[i] = f(RV_LUT_LIGHT_X + 4 * i);
            c.light.spacing[i] = f(RV_LUT_SPACING_X + 4 * i);
        }
    }
    return c;
}

// s.4.2.3: index by the sample's value, or by |v_i - v_(i-1)| along the ray (0 for the first).
void c_alpha_lut::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch* batch = batch_of(gp);
    if (batch == nullptr) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    kernel::lut_config c = config();
    // A pair table must have its 65536 entries (the SCU checks it before a frame; LUT_MODE may
    // still be written past it, through the debug port).
    if (c.indexing == eq::lut_indexing::pair && m_table.size() != eq::k_pair_entries) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    // Dropping exactly clear leaves is exact for a clean table (kernel::table_summary).
    c.compact = !m_sim->config().exhaustive && m_sim->occupancy().table().clean();
    kernel::lut_classify(c, kernel::lut_table{m_table.data(), m_table.size()}, *batch,
                         m_sim->executor());
    delay += cycles(m_latency, m_cycle_ps);
    gp.set_response_status(send_batch(leaves_out, *batch, delay));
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
            ++m_table_version;
        } else {
            store_le32(data + 4 * i, float_to_bits(*field));
        }
    }
    if (is_write) publish();
    return tlm::TLM_OK_RESPONSE;
}

} // namespace rv
