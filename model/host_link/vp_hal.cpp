// SPDX-License-Identifier: MIT
// The virtual platform's HAL port. No C++ exception crosses into C: every entry point catches.
#include "host_link/vp_hal.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "host_link/vp_instance.h"

#if defined(__has_include)
#if __has_include(<sanitizer/common_interface_defs.h>)
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif
#endif

namespace rv::vp_detail {

// SystemC keeps one current kernel per process (sc_curr_simcontext), and sc_start,
// sc_time_stamp and sc_time's resolution all use it: a call on a platform must run in that
// platform's kernel, or it simulates (and times) another one. The guard makes vp's kernel
// current for the call and puts the previous one back after it. The lock serialises calls on
// different platforms from different threads (the kernels share that global): they are safe,
// one at a time.
std::recursive_mutex& systemc_lock()
{
    static std::recursive_mutex lock;
    return lock;
}

} // namespace rv::vp_detail

namespace {

using rv::vp_detail::is_live;
using rv::vp_detail::systemc_lock;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RV_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RV_ADDRESS_SANITIZER 1
#endif

// SystemC's coroutines switch stacks without telling AddressSanitizer, and back on the caller's
// stack ASan may hold no bounds for it ("ignoring requested __asan_handle_no_return ... False
// positive error reports may follow"): a C++ exception the caller throws later (the viewer's
// bad request, a parser's error) is then reported as a stack use after scope. Telling ASan the
// thread's own stack, as a switch onto it, restores the bounds. Nothing in other builds.
void restore_sanitizer_stack()
{
#ifdef RV_ADDRESS_SANITIZER
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
    void* bottom = nullptr;
    size_t size = 0;
    const int got = pthread_attr_getstack(&attr, &bottom, &size);
    pthread_attr_destroy(&attr);
    if (got != 0) return;
    void* fake_stack = nullptr;
    __sanitizer_start_switch_fiber(&fake_stack, bottom, size);
    __sanitizer_finish_switch_fiber(fake_stack, nullptr, nullptr);
#endif
}

class in_context {
public:
    explicit in_context(const rv_vp* vp)
        : m_hold(systemc_lock()), m_current(sc_core::sc_curr_simcontext),
          m_default(sc_core::sc_default_global_context)
    {
        sc_core::sc_curr_simcontext = vp->context;
        sc_core::sc_default_global_context = vp->context;
    }
    ~in_context()
    {
        sc_core::sc_curr_simcontext = m_current;
        sc_core::sc_default_global_context = m_default;
        restore_sanitizer_stack();
    }
    in_context(const in_context&) = delete;
    in_context& operator=(const in_context&) = delete;

private:
    std::lock_guard<std::recursive_mutex> m_hold;
    sc_core::sc_simcontext* m_current;
    sc_core::sc_simcontext* m_default;
};

// The platforms not yet destroyed, by id. The HAL's context is the id, not the platform's
// address: a driver handle that outlives its platform (rv_vp_destroy before rv_close) then
// reaches nothing and gets a bus error, and ids are never reused. Guarded by systemc_lock.
std::map<uintptr_t, rv_vp*>& live_platforms()
{
    static std::map<uintptr_t, rv_vp*> live;
    return live;
}

} // namespace

bool rv::vp_detail::inside_simulation()
{
    sc_core::sc_simcontext* now = sc_core::sc_curr_simcontext;
    return now != nullptr && now->get_status() == sc_core::SC_RUNNING;
}

bool rv::vp_detail::is_live(const rv_vp* vp)
{
    if (vp == nullptr) return false;
    for (const auto& entry : live_platforms())
        if (entry.second == vp) return true;
    return false;
}

namespace {

// Runs op(bridge) in the platform of HAL context ctx; a bus error if it was destroyed, or if
// the model throws (no exception crosses into C).
template <class Op>
int on_platform(void* ctx, int failure, const Op& op)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    // From inside a running simulation (a SystemC process of the caller's own, or of a
    // platform) the call would start a second scheduler on top of the running one: refused.
    if (rv::vp_detail::inside_simulation()) return RV_HAL_BUS_ERROR;
    const auto found = live_platforms().find(reinterpret_cast<uintptr_t>(ctx));
    if (found == live_platforms().end()) return RV_HAL_BUS_ERROR;
    const in_context in(found->second);
    try {
        return op(found->second->machine->host) ? RV_HAL_OK : failure;
    } catch (...) {
        return RV_HAL_BUS_ERROR;
    }
}

int hal_read32(void* ctx, uint32_t addr, uint32_t* value)
{
    return on_platform(ctx, RV_HAL_BUS_ERROR,
                       [&](rv::host_bridge& b) { return b.read32(addr, *value); });
}

int hal_write32(void* ctx, uint32_t addr, uint32_t value)
{
    return on_platform(ctx, RV_HAL_BUS_ERROR,
                       [&](rv::host_bridge& b) { return b.write32(addr, value); });
}

int hal_write_block(void* ctx, uint32_t addr, const void* data, size_t len)
{
    return on_platform(ctx, RV_HAL_BUS_ERROR,
                       [&](rv::host_bridge& b) { return b.write_block(addr, data, len); });
}

int hal_read_block(void* ctx, uint32_t addr, void* data, size_t len)
{
    return on_platform(ctx, RV_HAL_BUS_ERROR,
                       [&](rv::host_bridge& b) { return b.read_block(addr, data, len); });
}

int hal_wait_irq(void* ctx, uint32_t timeout_us)
{
    return on_platform(ctx, RV_HAL_TIMEOUT, [&](rv::host_bridge& b) {
        return b.wait_irq(sc_core::sc_time(timeout_us, sc_core::SC_US));
    });
}

void set_error(char* error, size_t size, const char* text)
{
    if (error != nullptr && size > 0) {
        std::snprintf(error, size, "%s", text);
    }
}

} // namespace

namespace rv {

platform& vp_platform(rv_vp* vp)
{
    return *vp->machine;
}

trace_recorder& vp_recorder(rv_vp* vp)
{
    return vp->recorder;
}

} // namespace rv

extern "C" {

void rv_vp_config_default(rv_vp_config* config)
{
    if (config == nullptr) {
        return;
    }
    const rv::platform_config d;
    config->nodes = d.nodes;
    config->host_bus_width = d.host_bus.width_bytes;
    config->host_bus_mhz = d.host_bus.clock_hz / 1e6;
    config->internal_bus_width = d.internal_bus.width_bytes;
    config->internal_bus_mhz = d.internal_bus.clock_hz / 1e6;
    config->threads = d.simulation.threads;
    config->exhaustive = d.simulation.exhaustive ? 1 : 0;
    config->early_termination = d.simulation.early_termination;
    config->parallel_samples = d.simulation.parallel_samples;
}

rv_vp* rv_vp_create(const rv_vp_config* config, char* error, size_t error_size)
{
    try {
        rv_vp_config c;
        rv_vp_config_default(&c);
        if (config != nullptr) {
            c = *config;
        }
        rv::platform_config pc;
        pc.nodes = c.nodes;
        pc.host_bus.width_bytes = c.host_bus_width;
        pc.host_bus.clock_hz = c.host_bus_mhz * 1e6;
        pc.internal_bus.width_bytes = c.internal_bus_width;
        pc.internal_bus.clock_hz = c.internal_bus_mhz * 1e6;
        pc.simulation.threads = c.threads;
        pc.simulation.exhaustive = c.exhaustive != 0;
        pc.simulation.early_termination = c.early_termination;
        pc.simulation.parallel_samples = c.parallel_samples;
        pc.validate();

        // One elaboration per SystemC kernel: every platform gets a fresh one. The previous
        // context is left allocated on purpose: deleting a context crashes SystemC 2.3 at exit.
        setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);
        const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
        auto vp = std::make_unique<rv_vp>();
        vp->context = new sc_core::sc_simcontext();
        // Elaborated in its own kernel, which stays the current one afterwards (as a user's
        // own SystemC code next to a single platform expects); every later call switches to it.
        sc_core::sc_curr_simcontext = vp->context;
        sc_core::sc_default_global_context = vp->context;
        // Elaborating a model with nothing to run yet is expected, not worth a warning.
        sc_core::sc_report_handler::set_actions(sc_core::SC_ID_NO_SC_START_ACTIVITY_,
                                                sc_core::SC_DO_NOTHING);

        vp->machine = std::make_unique<rv::platform>("revolver", pc);
        sc_core::sc_start(sc_core::SC_ZERO_TIME); // finish elaboration, run initialisation
        static uintptr_t next_id = 0;
        vp->id = ++next_id;
        vp->hal = rv_hal{reinterpret_cast<void*>(vp->id),
                         hal_read32,
                         hal_write32,
                         hal_write_block,
                         hal_read_block,
                         hal_wait_irq};
        live_platforms()[vp->id] = vp.get();
        return vp.release();
    } catch (const std::exception& e) {
        set_error(error, error_size, e.what());
    } catch (...) {
        set_error(error, error_size, "unknown error building the virtual platform");
    }
    return nullptr;
}

const rv_hal* rv_vp_hal(rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    return is_live(vp) ? &vp->hal : nullptr;
}

int rv_vp_stats_get(const rv_vp* vp, rv_vp_stats* stats)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp) || stats == nullptr) {
        return -1;
    }
    const rv::simulation& sim = vp->machine->simulation;
    stats->threads = sim.executor().threads();
    stats->computed_samples = sim.computed_samples;
    return 0;
}

uint64_t rv_vp_time_ps(const rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp) || rv::vp_detail::inside_simulation()) {
        return 0;
    }
    const in_context in(vp);
    return static_cast<uint64_t>(vp->machine->host.now().to_seconds() * 1e12 + 0.5);
}

char* rv_vp_transaction_counts(rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) {
        return nullptr;
    }
    try {
        std::ostringstream s;
        for (const auto& [unit, n] : vp->machine->transaction_counts()) {
            s << unit << '=' << n << '\n';
        }
        return strdup(s.str().c_str());
    } catch (...) {
        return nullptr;
    }
}

void rv_vp_destroy(rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) { // NULL, or destroyed already
        return;
    }
    live_platforms().erase(vp->id); // its HAL reaches nothing from now on
    const in_context in(vp);
    try {
        vp->machine->set_trace(nullptr);
    } catch (...) {
    }
    // The modules stay with their kernel (destroying a SystemC module tree after simulation
    // is unsafe in 2.3); only the host-side state is released. The handle itself is kept (a
    // few bytes): a new platform never takes a destroyed one's address, so an old pointer
    // cannot name it.
    vp->machine.release();
    vp->recorder.clear();
    vp->recorder.set_callback(nullptr, nullptr);
}

} // extern "C"
