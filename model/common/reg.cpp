// SPDX-License-Identifier: MIT
// Register banks from the shared register list, with VCML's access rules (reg.h).
#include "common/reg.h"

#include <cstring>
#include <stdexcept>

#include "revolver/revolver_regs.h"

namespace rv {

const char* reg_access_name(reg_access access)
{
    switch (access) {
    case reg_access::ro: return "RO";
    case reg_access::rw: return "RW";
    case reg_access::wo: return "WO";
    case reg_access::w1c: return "W1C";
    }
    return "?";
}

const std::vector<reg_def>& register_list()
{
#define RV_REG_DEF(unit, name, offset, access, reset, desc)                                        \
    reg_def{#unit,                                                                                 \
            #name,                                                                                 \
            RV_##unit##_##name,                                                                    \
            static_cast<reg_access>(RV_ACCESS_##access),                                           \
            static_cast<uint32_t>(reset),                                                          \
            desc},
    static const std::vector<reg_def> list = {RV_REGISTER_LIST(RV_REG_DEF)};
#undef RV_REG_DEF
    return list;
}

reg_bank::reg_bank(const std::string& unit) : m_unit(unit)
{
    for (const reg_def& d : register_list()) {
        if (unit == d.unit) {
            m_regs.emplace(d.offset, reg{d, d.reset, nullptr, nullptr});
        }
    }
    if (m_regs.empty()) {
        throw std::invalid_argument("reg_bank: no registers for unit " + unit);
    }
}

reg_bank::reg& reg_bank::find(uint32_t offset)
{
    auto it = m_regs.find(offset);
    if (it == m_regs.end()) {
        throw std::out_of_range(m_unit + ": no register at offset " + std::to_string(offset));
    }
    return it->second;
}

const reg_bank::reg& reg_bank::find(uint32_t offset) const
{
    return const_cast<reg_bank*>(this)->find(offset);
}

uint32_t reg_bank::get(uint32_t offset) const
{
    return find(offset).value;
}

void reg_bank::set(uint32_t offset, uint32_t value)
{
    find(offset).value = value;
}

void reg_bank::on_read(uint32_t offset, read_hook hook)
{
    find(offset).on_read = std::move(hook);
}

void reg_bank::on_write(uint32_t offset, write_hook hook)
{
    find(offset).on_write = std::move(hook);
}

void reg_bank::reset()
{
    for (auto& [offset, r] : m_regs) {
        r.value = r.def.reset;
    }
}

tlm::tlm_response_status reg_bank::access(bool is_write, uint32_t offset, unsigned char* data,
                                          unsigned len, bool debug)
{
    if (len == 0 || len % 4 != 0 || offset % 4 != 0) {
        return tlm::TLM_BURST_ERROR_RESPONSE;
    }
    // Check the whole burst first so a failing access changes nothing.
    for (unsigned i = 0; i < len; i += 4) {
        auto it = m_regs.find(offset + i);
        if (it == m_regs.end()) {
            return tlm::TLM_ADDRESS_ERROR_RESPONSE;
        }
        reg_access acc = it->second.def.access;
        if (!debug && is_write && acc == reg_access::ro) {
            return tlm::TLM_COMMAND_ERROR_RESPONSE;
        }
        if (!debug && !is_write && acc == reg_access::wo) {
            return tlm::TLM_COMMAND_ERROR_RESPONSE;
        }
    }
    for (unsigned i = 0; i < len; i += 4) {
        reg& r = m_regs.at(offset + i);
        if (is_write) {
            uint32_t v = load_le32(data + i);
            if (debug) {
                r.value = v; // debug writes set the stored value, no hooks, no W1C
                continue;
            }
            r.value = r.def.access == reg_access::w1c ? (r.value & ~v) : v;
            if (r.on_write) {
                r.on_write(v);
            }
        } else {
            store_le32(data + i, r.on_read ? r.on_read() : r.value);
        }
    }
    return tlm::TLM_OK_RESPONSE;
}

tlm::tlm_response_status check_plain_payload(const tlm::tlm_generic_payload& gp)
{
    if (gp.get_byte_enable_ptr() != nullptr) {
        return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
    }
    if (gp.get_streaming_width() < gp.get_data_length()) {
        return tlm::TLM_BURST_ERROR_RESPONSE;
    }
    if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
        return tlm::TLM_COMMAND_ERROR_RESPONSE;
    }
    return tlm::TLM_OK_RESPONSE;
}

uint32_t load_le32(const unsigned char* p)
{
    return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
           (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

void store_le32(unsigned char* p, uint32_t v)
{
    p[0] = static_cast<unsigned char>(v);
    p[1] = static_cast<unsigned char>(v >> 8);
    p[2] = static_cast<unsigned char>(v >> 16);
    p[3] = static_cast<unsigned char>(v >> 24);
}

float bits_to_float(uint32_t bits)
{
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

uint32_t float_to_bits(float value)
{
    uint32_t b;
    std::memcpy(&b, &value, sizeof b);
    return b;
}

} // namespace rv
