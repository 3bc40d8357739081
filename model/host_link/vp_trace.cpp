// SPDX-License-Identifier: MIT
// The tracing calls of the C API (revolver_vp.h; docs/tracing.md): start and stop, a filter by
// unit, initiator and address range, the recording read event by event, a callback per event,
// the Perfetto file. No C++ exception crosses into C.
#include <fstream>

#include "common/perfetto_writer.h"
#include "host_link/vp_instance.h"

namespace rv {

namespace {

// name matches a filter's pattern: "" any, "x*" a prefix, else the whole name.
bool matches(const std::string& pattern, const std::string& name)
{
    if (pattern.empty()) return true;
    if (pattern.back() == '*')
        return name.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
    return name == pattern;
}

uint64_t to_ps(const sc_core::sc_time& t)
{
    return static_cast<uint64_t>(t.to_seconds() * 1e12 + 0.5);
}

} // namespace

bool vp_trace::admits(const trace_event& e) const
{
    if (!m_filtered) return true;
    if (!matches(m_target, e.target) || !matches(m_initiator, e.initiator)) return false;
    return m_address_hi <= m_address_lo || (e.address >= m_address_lo && e.address < m_address_hi);
}

size_t vp_trace::begin(const trace_event& event)
{
    if (!admits(event)) return k_dropped;
    if (m_limit != 0 && events().size() >= m_limit) {
        m_truncated = true; // nothing allocated for it: the limit bounds the recording's memory
        return k_dropped;
    }
    return trace_recorder::begin(event);
}

void vp_trace::end(size_t id, const sc_core::sc_time& end, tlm::tlm_response_status response)
{
    if (id == k_dropped) return;
    trace_recorder::end(id, end, response);
    if (m_callback != nullptr) {
        const rv_vp_trace_event e = c_event(events()[id]);
        m_callback(&e, m_user);
    }
}

void vp_trace::set_filter(const rv_vp_trace_filter* f)
{
    m_filtered = f != nullptr;
    m_target = f != nullptr && f->target != nullptr ? f->target : "";
    m_initiator = f != nullptr && f->initiator != nullptr ? f->initiator : "";
    m_address_lo = f != nullptr ? f->address_lo : 0;
    m_address_hi = f != nullptr ? f->address_hi : 0;
}

rv_vp_trace_event vp_trace::c_event(const trace_event& e) const
{
    rv_vp_trace_event out{};
    out.target = intern(e.target);
    out.initiator = intern(e.initiator);
    out.is_write = e.command == tlm::TLM_WRITE_COMMAND ? 1 : 0;
    out.address = e.address;
    out.length = e.length;
    out.ok = e.response == tlm::TLM_OK_RESPONSE ? 1 : 0;
    out.start_ps = to_ps(e.begin);
    out.duration_ps = e.end > e.begin ? to_ps(e.end) - to_ps(e.begin) : 0;
    return out;
}

} // namespace rv

using rv::vp_detail::is_live;
using rv::vp_detail::systemc_lock;

extern "C" {

void rv_vp_trace_start(rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return;
    vp->recorder.restart();
    vp->machine->set_trace(&vp->recorder);
}

void rv_vp_trace_stop(rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return;
    vp->machine->set_trace(nullptr);
}

int rv_vp_trace_set_filter(rv_vp* vp, const rv_vp_trace_filter* filter)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return -1;
    try {
        vp->recorder.set_filter(filter);
        return 0;
    } catch (...) {
        return -1;
    }
}

int rv_vp_trace_set_callback(rv_vp* vp, rv_vp_trace_fn fn, void* user)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return -1;
    vp->recorder.set_callback(fn, user);
    return 0;
}

int rv_vp_trace_set_limit(rv_vp* vp, size_t max_events)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return -1;
    vp->recorder.set_limit(max_events);
    return 0;
}

int rv_vp_trace_truncated(const rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp)) return -1;
    return vp->recorder.truncated() ? 1 : 0;
}

size_t rv_vp_trace_count(const rv_vp* vp)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    return is_live(vp) ? vp->recorder.events().size() : 0;
}

int rv_vp_trace_get(const rv_vp* vp, size_t index, rv_vp_trace_event* event)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp) || event == nullptr || index >= vp->recorder.events().size()) return -1;
    *event = vp->recorder.c_event(vp->recorder.events()[index]);
    return 0;
}

int rv_vp_trace_write(rv_vp* vp, const char* path)
{
    const std::lock_guard<std::recursive_mutex> hold(systemc_lock());
    if (!is_live(vp) || path == nullptr) return -1;
    try {
        std::ofstream out(path, std::ios::binary);
        if (!out) return -1;
        rv::write_perfetto_json(out, vp->recorder.events());
        return out.good() ? 0 : -1;
    } catch (...) {
        return -1;
    }
}

} // extern "C"
