// SPDX-License-Identifier: MIT
// What an rv_vp is (revolver_vp.h's opaque handle), shared by the files of its C API: the HAL
// port (vp_hal.cpp) and the tracing calls (vp_trace.cpp).
#ifndef RV_MODEL_HOST_LINK_VP_INSTANCE_H
#define RV_MODEL_HOST_LINK_VP_INSTANCE_H

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "common/trace.h"
#include "platform.h"
#include "revolver/revolver_vp.h"

namespace rv {

// The recording behind rv_vp_trace_*: trace_recorder's events, only those the filter admits,
// each also handed to the callback when it ends.
class vp_trace : public trace_recorder {
public:
    static constexpr size_t k_dropped = SIZE_MAX;
    size_t begin(const trace_event& event) override;
    void end(size_t id, const sc_core::sc_time& end, tlm::tlm_response_status response) override;
    // The filter (NULL: everything); its strings are copied.
    void set_filter(const rv_vp_trace_filter* filter);
    void set_callback(rv_vp_trace_fn fn, void* user)
    {
        m_callback = fn;
        m_user = user;
    }
    bool admits(const trace_event& event) const;
    // At most `max_events` recorded (0: no limit); past it, events are left out and counted.
    void set_limit(size_t max_events) { m_limit = max_events; }
    bool truncated() const { return m_truncated; }
    // A new recording: nothing kept, nothing left out.
    void restart()
    {
        clear();
        m_truncated = false;
    }
    // A trace event in the C API's form; its strings stay valid while the platform lives.
    rv_vp_trace_event c_event(const trace_event& event) const;

private:
    const char* intern(const std::string& name) const
    {
        return m_names.insert(name).first->c_str();
    }
    mutable std::set<std::string> m_names; // the units' names, for the C events' strings
    size_t m_limit = 0;
    bool m_truncated = false;
    bool m_filtered = false;
    std::string m_target, m_initiator; // "" any; a trailing '*' matches a prefix
    uint64_t m_address_lo = 0, m_address_hi = 0;
    rv_vp_trace_fn m_callback = nullptr;
    void* m_user = nullptr;
};

} // namespace rv

struct rv_vp {
    uintptr_t id = 0;                          // the HAL's context: see vp_hal.cpp
    sc_core::sc_simcontext* context = nullptr; // this platform's SystemC kernel
    std::unique_ptr<rv::platform> machine;
    rv::vp_trace recorder;
    rv_hal hal{};
};

namespace rv::vp_detail {

// The lock every call on a platform holds (the SystemC kernels share globals).
std::recursive_mutex& systemc_lock();
// vp is a platform rv_vp_create made and rv_vp_destroy has not released (under the lock).
bool is_live(const rv_vp* vp);
// The calling code runs inside a simulation (the current SystemC kernel is running).
bool inside_simulation();

} // namespace rv::vp_detail

#endif
