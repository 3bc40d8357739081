// SPDX-License-Identifier: MIT
// The SCU's stream commands (s.4.1, s.4.2.2): UPLOAD_VOLUME fans each z-plane out to the
// nodes' X, Y and Z banks (the triple storage); LOAD_LUT forwards whole table entries.
#include "control/scu.h"

#include <algorithm>
#include <cstring>

#include "common/volume_view.h"
#include "revolver/revolver_regs.h"

namespace rv {

using sc_core::sc_time;
using sc_core::sc_time_stamp;

void scu::start_upload()
{
    const uint32_t dims[3] = {m_regs.get(RV_SCU_VOL_DIM_X), m_regs.get(RV_SCU_VOL_DIM_Y),
                              m_regs.get(RV_SCU_VOL_DIM_Z)};
    for (uint32_t d : dims) {
        if (d == 0 || d > m_nodes) {
            fail(RV_SCU_ERR_BAD_DIMS);
            return;
        }
    }
    const uint32_t format = m_regs.get(RV_SCU_VOL_FORMAT);
    if (format != RV_VOL_FORMAT_U8 && format != RV_VOL_FORMAT_U16) {
        fail(RV_SCU_ERR_BAD_FORMAT);
        return;
    }
    m_volume_valid = false;
    std::copy(dims, dims + 3, m_dims);
    m_voxel_bytes = format == RV_VOL_FORMAT_U16 ? 2u : 1u;
    // Tell every node that holds (or held) a slice the new geometry; each allocates its banks.
    const unsigned used = std::max({dims[0], dims[1], dims[2]});
    const unsigned touch = std::max(used, m_configured_nodes);
    for (unsigned i = 0; i < touch; ++i) {
        if (!internal_write32s(RV_VMU_NODE_BASE(i) + RV_VMU_DIM_X,
                               {dims[0], dims[1], dims[2], format, RV_VMU_BANK_CTRL_CONFIGURE})) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    m_configured_nodes = used;
    m_verify = (m_regs.get(RV_SCU_CTRL) & RV_SCU_CTRL_VERIFY) != 0;
    m_stream_sum = 0;
    for (uint32_t r :
         {RV_SCU_STREAM_SUM_LO, RV_SCU_BANK_SUM_X_LO, RV_SCU_BANK_SUM_Y_LO, RV_SCU_BANK_SUM_Z_LO}) {
        set_sum(r, 0);
    }
    m_plane.assign(static_cast<size_t>(dims[0]) * dims[1] * m_voxel_bytes, 0);
    m_gather.assign(static_cast<size_t>(dims[1]) * m_voxel_bytes, 0);
    m_plane_fill = 0;
    m_plane_z = 0;
    m_stream_left = m_plane.size() * dims[2];
    m_activity = activity::volume_stream;
}

void scu::start_lut_load()
{
    const uint32_t entries = m_regs.get(RV_SCU_LUT_ENTRIES);
    if (entries != RV_LUT_ENTRIES_8BIT && entries != RV_LUT_ENTRIES_16BIT) {
        fail(RV_SCU_ERR_BAD_LUT_SIZE);
        return;
    }
    m_lut_valid = false;
    if (!internal_write32s(RV_LUT_BASE + RV_LUT_ENTRIES, {entries})) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_lut_entries = entries;
    m_lut_offset = 0;
    m_lut_carry.clear();
    m_stream_left = static_cast<uint64_t>(entries) * RV_LUT_ENTRY_BYTES;
    m_activity = activity::lut_stream;
}

tlm::tlm_response_status scu::stream_in(const unsigned char* data, unsigned len, sc_time& delay)
{
    if (m_activity != activity::volume_stream && m_activity != activity::lut_stream) {
        fail(RV_SCU_ERR_STRAY_DATA);
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    if (len > m_stream_left) {
        fail(RV_SCU_ERR_STRAY_DATA); // more data than the command announced
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    m_stream_left -= len;
    if (m_activity == activity::volume_stream) {
        // The burst's beats arrive one per host-bus cycle and its last beat at m_now; a plane
        // is complete when the beat holding its last byte has arrived.
        const uint64_t width = m_host_bus.width_bytes;
        const uint64_t beats = (len + width - 1) / width;
        const sc_time period(static_cast<double>(m_host_bus.period_ps()), sc_core::SC_PS);
        const sc_time data_end = m_now;
        sc_time stall = sc_core::SC_ZERO_TIME;
        unsigned consumed = 0;
        while (consumed < len) {
            const size_t take = std::min<size_t>(len - consumed, m_plane.size() - m_plane_fill);
            std::memcpy(m_plane.data() + m_plane_fill, data + consumed, take);
            m_plane_fill += take;
            consumed += static_cast<unsigned>(take);
            if (m_plane_fill == m_plane.size()) {
                const uint64_t beat = (consumed + width - 1) / width;
                const sc_time arrival =
                    data_end - period * static_cast<double>(beats - beat) + stall;
                // Two plane buffers: the host waits only while the engine still drains the
                // plane before this one.
                if (m_engine_time > arrival) {
                    stall += m_engine_time - arrival;
                } else {
                    m_engine_time = arrival;
                }
                fan_out_plane();
                m_plane_fill = 0;
                ++m_plane_z;
            }
        }
        delay += stall;
        m_now += stall;
        if (m_stream_left == 0 && m_activity == activity::volume_stream && m_verify) {
            set_sum(RV_SCU_STREAM_SUM_LO, m_stream_sum);
            if (!read_back_sums()) {
                fail(RV_SCU_ERR_INTERNAL_BUS);
                return tlm::TLM_OK_RESPONSE; // the data was taken; the command failed
            }
        }
        if (m_stream_left == 0 && m_activity == activity::volume_stream) {
            m_volume_valid = true;
            m_activity = activity::draining;
            complete_at(m_engine_time);
        }
    } else {
        m_lut_carry.insert(m_lut_carry.end(), data, data + len);
        m_engine_time = std::max(m_engine_time, m_now);
        forward_lut_entries();
        if (m_stream_left == 0 && m_activity == activity::lut_stream) {
            m_lut_valid = true;
            m_activity = activity::draining;
            complete_at(m_engine_time);
        }
    }
    return tlm::TLM_OK_RESPONSE;
}

// Plane z holds voxels (x, y, z) with x fastest. Node x's X bank takes column x (y + ny z),
// node y's Y bank takes row y (x + nx z), node z's Z bank takes the whole plane (x + nx y).
void scu::fan_out_plane()
{
    const uint32_t nx = m_dims[0], ny = m_dims[1], z = m_plane_z;
    const unsigned vb = m_voxel_bytes;
    if (m_verify) { // the stream's sum, each voxel at its index in the host's order
        const uint64_t first = static_cast<uint64_t>(nx) * ny * z;
        const size_t voxels = m_plane.size() / vb;
        for (size_t i = 0; i < voxels; ++i) {
            m_stream_sum += rv_voxel_sum_term(first + i, decode_voxel(&m_plane[i * vb], vb));
        }
    }
    for (uint32_t x = 0; x < nx; ++x) {
        for (uint32_t y = 0; y < ny; ++y) {
            std::memcpy(&m_gather[y * vb], &m_plane[(x + static_cast<size_t>(nx) * y) * vb], vb);
        }
        if (!internal(tlm::TLM_WRITE_COMMAND,
                      RV_VMU_NODE_BASE(x) + RV_VMU_BANK_X_OFFSET +
                          static_cast<uint64_t>(ny) * z * vb,
                      m_gather.data(), ny * vb)) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    for (uint32_t y = 0; y < ny; ++y) {
        if (!internal(tlm::TLM_WRITE_COMMAND,
                      RV_VMU_NODE_BASE(y) + RV_VMU_BANK_Y_OFFSET +
                          static_cast<uint64_t>(nx) * z * vb,
                      &m_plane[static_cast<size_t>(nx) * y * vb], nx * vb)) {
            fail(RV_SCU_ERR_INTERNAL_BUS);
            return;
        }
    }
    if (!internal(tlm::TLM_WRITE_COMMAND, RV_VMU_NODE_BASE(z) + RV_VMU_BANK_Z_OFFSET,
                  m_plane.data(), static_cast<unsigned>(m_plane.size()))) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
    }
}

void scu::set_sum(uint32_t lo_register, uint64_t sum)
{
    m_regs.set(lo_register, static_cast<uint32_t>(sum));
    m_regs.set(lo_register + 4, static_cast<uint32_t>(sum >> 32));
}

bool scu::read_back_sums()
{
    // Every node reads its banks back at once, one fast-page-mode cycle a voxel; the SCU then
    // collects the sums, one burst of SUM_X_LO .. SUM_Z_HI per node.
    const uint64_t nx = m_dims[0], ny = m_dims[1], nz = m_dims[2];
    const double page_ps = static_cast<double>(m_regs.get(RV_SCU_DRAM_PAGE_PS));
    m_engine_time +=
        sc_time(page_ps * static_cast<double>(ny * nz + nx * nz + nx * ny), sc_core::SC_PS);
    uint64_t sums[3] = {0, 0, 0};
    for (unsigned i = 0; i < m_configured_nodes; ++i) {
        unsigned char words[24];
        if (!internal(tlm::TLM_READ_COMMAND, RV_VMU_NODE_BASE(i) + RV_VMU_SUM_X_LO, words,
                      sizeof words)) {
            return false;
        }
        for (unsigned a = 0; a < 3; ++a) {
            sums[a] += load_le32(words + 8 * a) |
                       (static_cast<uint64_t>(load_le32(words + 8 * a + 4)) << 32);
        }
    }
    set_sum(RV_SCU_BANK_SUM_X_LO, sums[0]);
    set_sum(RV_SCU_BANK_SUM_Y_LO, sums[1]);
    set_sum(RV_SCU_BANK_SUM_Z_LO, sums[2]);
    return true;
}

void scu::forward_lut_entries()
{
    const size_t whole = m_lut_carry.size() / RV_LUT_ENTRY_BYTES * RV_LUT_ENTRY_BYTES;
    if (whole == 0) {
        return;
    }
    if (!internal(tlm::TLM_WRITE_COMMAND, RV_LUT_TABLE_BASE + m_lut_offset, m_lut_carry.data(),
                  static_cast<unsigned>(whole))) {
        fail(RV_SCU_ERR_INTERNAL_BUS);
        return;
    }
    m_lut_offset += whole;
    m_lut_carry.erase(m_lut_carry.begin(), m_lut_carry.begin() + static_cast<long>(whole));
}

} // namespace rv
