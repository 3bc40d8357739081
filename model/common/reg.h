// SPDX-License-Identifier: MIT
// Register banks built from the shared register list (revolver_regs.h), with VCML's access rules:
// a wrong access is a COMMAND_ERROR, a hole an ADDRESS_ERROR, debug access has no side effects.
#ifndef RV_MODEL_COMMON_REG_H
#define RV_MODEL_COMMON_REG_H

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <tlm>

namespace rv {

enum class reg_access : int { ro = 0, rw = 1, wo = 2, w1c = 3 };

const char* reg_access_name(reg_access access);

// One entry of RV_REGISTER_LIST.
struct reg_def {
    const char* unit;
    const char* name;
    uint32_t offset;
    reg_access access;
    uint32_t reset;
    const char* description;
};

// Every register of the machine, in the order of the shared list.
const std::vector<reg_def>& register_list();

class reg_bank {
public:
    // A read hook returns the register's value as seen now (no side effects: also used for debug).
    using read_hook = std::function<uint32_t()>;
    // A write hook runs after the stored value has been updated by a (non-debug) write.
    using write_hook = std::function<void(uint32_t written)>;

    // Defines all registers of `unit` from the shared list.
    explicit reg_bank(const std::string& unit);

    uint32_t get(uint32_t offset) const;
    void set(uint32_t offset, uint32_t value);
    void on_read(uint32_t offset, read_hook hook);
    void on_write(uint32_t offset, write_hook hook);
    void reset();

    // Serves a register access of `len` bytes (a multiple of 4, word-aligned) at `offset`.
    tlm::tlm_response_status access(bool is_write, uint32_t offset, unsigned char* data,
                                    unsigned len, bool debug);

private:
    struct reg {
        reg_def def;
        uint32_t value;
        read_hook on_read;
        write_hook on_write;
    };
    reg& find(uint32_t offset);
    const reg& find(uint32_t offset) const;
    std::string m_unit;
    std::map<uint32_t, reg> m_regs;
};

// TLM checks shared by all targets: no byte enables, no streaming width below the length.
tlm::tlm_response_status check_plain_payload(const tlm::tlm_generic_payload& gp);

// Little-endian word helpers for payload data.
uint32_t load_le32(const unsigned char* p);
void store_le32(unsigned char* p, uint32_t v);
float bits_to_float(uint32_t bits);
uint32_t float_to_bits(float value);

} // namespace rv

#endif
