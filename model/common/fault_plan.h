// SPDX-License-Identifier: MIT
// Fault injection (issue 18, item 3; docs/reliability.md, "Faults"): the one fault armed on a
// platform and where it strikes. Not a part of the machine: the units whose misbehaviour it
// models ask it at their fault points (the host bus's fault injector, the host's interrupt
// input, the shading unit's frame-done wire, the VMU nodes' banks). Each fault strikes once, at
// the n-th occurrence of what it acts on counted from arming; with none armed a fault point
// costs one comparison.
#ifndef RV_MODEL_COMMON_FAULT_PLAN_H
#define RV_MODEL_COMMON_FAULT_PLAN_H

#include <array>
#include <cstdint>
#include <string>

namespace rv {

enum class fault_kind : uint32_t {
    none = 0,
    bus_error = 1, // the n-th host-bus transaction is answered with an error, and not served
    no_answer = 2, // the shading unit never reports the n-th frame done
    lost_irq = 3,  // the n-th rising edge of the interrupt line does not reach the host
    bank_flip = 4, // in the n-th volume upload a bit of a stored voxel flips (a soft error)
    bad_burst = 5, // the n-th burst of volume data arrives with a bit flipped (in transit)
};
constexpr uint32_t k_fault_kinds = 6;

// The fault's name as --inject takes it ("bus-error", ...); "none" for none.
const char* fault_name(fault_kind kind);
// "NAME" or "NAME@N" (N 1 .. 2^32 - 1); false (and an explanation in error) if it is neither.
bool parse_fault(const std::string& spec, fault_kind& kind, uint64_t& n, std::string& error);

class fault_plan {
public:
    // Arms `kind` to strike at its n-th occurrence from now (n >= 1); none disarms.
    void arm(fault_kind kind, uint64_t n)
    {
        m_kind = kind;
        m_n = n == 0 ? 1 : n;
        m_seen = 0;
        m_fired = false;
        m_flip = {};
    }
    fault_kind armed() const { return m_kind; }
    uint64_t occurrence() const { return m_n; }
    bool fired() const { return m_fired; }

    // A fault point: true exactly once, at the armed fault's n-th occurrence.
    bool strike(fault_kind kind)
    {
        if (kind != m_kind || m_fired) return false;
        if (++m_seen < m_n) return false;
        m_fired = true;
        return true;
    }

    // bank_flip: node 0's bank configuration starts each upload (the occurrences counted). The
    // n-th upload picks the voxel: the volume's centre, (nx/2, ny/2, nz/2), in its X copy (node nx/2), whose most
    // significant bit flips when the SCU's write has stored it.
    void on_configure(unsigned node, const std::array<uint32_t, 3>& dims, unsigned voxel_bytes)
    {
        if (node != 0) return;
        m_flip.pending = false; // a target an upload that failed early left
        if (m_kind != fault_kind::bank_flip || m_fired || ++m_seen != m_n) return;
        const uint64_t y = dims[1] / 2, z = dims[2] / 2;
        m_flip.pending = true;
        m_flip.node = dims[0] / 2;
        m_flip.byte = (y + static_cast<uint64_t>(dims[1]) * z) * voxel_bytes + voxel_bytes - 1;
    }
    // After a write of [offset, offset + len) into a node's X bank: the byte to flip, if it is
    // the struck one (once).
    bool flip_due(unsigned node, uint64_t offset, uint64_t len, uint64_t& byte)
    {
        if (!m_flip.pending || node != m_flip.node || m_flip.byte < offset ||
            m_flip.byte >= offset + len) {
            return false;
        }
        m_flip.pending = false;
        m_fired = true; // struck when the bit flips, not when its upload begins
        byte = m_flip.byte;
        return true;
    }
    static constexpr unsigned char k_flip_mask = 0x80; // the top bit of the voxel's top byte

private:
    struct flip_target {
        bool pending = false;
        unsigned node = 0;
        uint64_t byte = 0; // in the X bank
    };
    fault_kind m_kind = fault_kind::none;
    uint64_t m_n = 1;
    uint64_t m_seen = 0;
    bool m_fired = false;
    flip_target m_flip;
};

} // namespace rv

#endif
