// SPDX-License-Identifier: MIT
// The faults' names and the --inject form "NAME[@N]" (fault_plan.h).
#include "common/fault_plan.h"

#include <cerrno>
#include <cstdlib>

namespace rv {

namespace {
constexpr const char* k_names[k_fault_kinds] = {"none",     "bus-error", "no-answer",
                                                "lost-irq", "bank-flip", "bad-burst"};
} // namespace

const char* fault_name(fault_kind kind)
{
    const auto i = static_cast<uint32_t>(kind);
    return i < k_fault_kinds ? k_names[i] : "unknown";
}

bool parse_fault(const std::string& spec, fault_kind& kind, uint64_t& n, std::string& error)
{
    const size_t at = spec.find('@');
    const std::string name = spec.substr(0, at);
    kind = fault_kind::none;
    for (uint32_t i = 1; i < k_fault_kinds; ++i) {
        if (name == k_names[i]) kind = static_cast<fault_kind>(i);
    }
    if (kind == fault_kind::none) {
        error = "unknown fault '" + name +
                "' (bus-error, no-answer, lost-irq, bank-flip or bad-burst, each optionally @N)";
        return false;
    }
    n = 1;
    if (at == std::string::npos) return true;
    const std::string count = spec.substr(at + 1);
    const bool digits = !count.empty() && count.size() <= 10 &&
                        count.find_first_not_of("0123456789") == std::string::npos;
    const unsigned long long value = digits ? std::strtoull(count.c_str(), nullptr, 10) : 0;
    if (!digits || value == 0 || value > UINT32_MAX) {
        error = "'" + spec + "': N in NAME@N must be a whole number 1..4294967295";
        return false;
    }
    n = value;
    return true;
}

} // namespace rv
