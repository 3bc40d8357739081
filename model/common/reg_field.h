// SPDX-License-Identifier: MIT
// Typed views of a unit's registers by their datasheet names (in the manner of VCML's reg<u32>):
// a unit declares the registers and fields it reads as members, so no use site decodes offsets,
// masks or float bits.
#ifndef RV_MODEL_COMMON_REG_FIELD_H
#define RV_MODEL_COMMON_REG_FIELD_H

#include <cstdint>
#include <type_traits>

#include "common/reg.h"

namespace rv {

// One 32-bit register read as T: uint32_t as stored, float from its IEEE-754 bits, bool non-zero.
template <class T>
class reg_value {
public:
    reg_value(const reg_bank& bank, uint32_t offset) : m_bank(bank), m_offset(offset)
    {
        (void)m_bank.get(m_offset); // the register must exist: fail at elaboration, not at use
    }
    T get() const
    {
        const uint32_t raw = m_bank.get(m_offset);
        if constexpr (std::is_same_v<T, float>) {
            return bits_to_float(raw);
        } else {
            return static_cast<T>(raw);
        }
    }
    operator T() const { return get(); }

private:
    const reg_bank& m_bank;
    const uint32_t m_offset;
};

// A field of a register: (value & mask) >> shift, read as T (bool: the field is non-zero).
template <class T>
class reg_field {
public:
    reg_field(const reg_bank& bank, uint32_t offset, uint32_t mask, uint32_t shift)
        : m_reg(bank, offset), m_mask(mask), m_shift(shift)
    {
    }
    T get() const { return static_cast<T>((m_reg.get() & m_mask) >> m_shift); }
    operator T() const { return get(); }

private:
    reg_value<uint32_t> m_reg;
    const uint32_t m_mask, m_shift;
};

// A field defined by the shared header's RV_<NAME>_MASK and RV_<NAME>_SHIFT pair.
#define RV_REG_FIELD(T, bank, offset, name)                                                        \
    reg_field<T>((bank), (offset), RV_##name##_MASK, RV_##name##_SHIFT)

} // namespace rv

#endif
