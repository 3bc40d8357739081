// SPDX-License-Identifier: MIT
// Fault injection through the C API (revolver_vp.h, rv_vp_inject_fault; fault_plan.h).
#include <cstdio>
#include <mutex>
#include <string>

#include "host_link/vp_instance.h"

extern "C" {

int rv_vp_inject_fault(rv_vp* vp, uint32_t fault, uint64_t n)
{
    const std::lock_guard<std::recursive_mutex> hold(rv::vp_detail::systemc_lock());
    if (!rv::vp_detail::is_live(vp) || fault >= rv::k_fault_kinds || n == 0) {
        return -1;
    }
    vp->machine->faults.arm(static_cast<rv::fault_kind>(fault), n);
    return 0;
}

int rv_vp_fault_fired(const rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(rv::vp_detail::systemc_lock());
    if (!rv::vp_detail::is_live(vp)) {
        return -1;
    }
    return vp->machine->faults.fired() ? 1 : 0;
}

int rv_vp_fault_parse(const char* spec, uint32_t* fault, uint64_t* n, char* error,
                      size_t error_size)
{
    std::string message;
    rv::fault_kind kind = rv::fault_kind::none;
    uint64_t count = 1;
    try {
        if (spec == nullptr || fault == nullptr || n == nullptr) {
            message = "a NULL argument";
        } else if (rv::parse_fault(spec, kind, count, message)) {
            *fault = static_cast<uint32_t>(kind);
            *n = count;
            return 0;
        }
    } catch (...) {
        message = "out of memory";
    }
    if (error != nullptr && error_size > 0) {
        std::snprintf(error, error_size, "%s", message.c_str());
    }
    return -1;
}

} // extern "C"
