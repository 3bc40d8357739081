// SPDX-License-Identifier: MIT
// What the shading unit's frame-done wire tells the SCU (s.4.1): when the frame's last pixel was
// written and the frame's figures. It is an sc_signal value, not a bus transaction, so it adds
// nothing to the transaction counts; `frame` changes every frame so that every report is an event.
#ifndef RV_MODEL_COMMON_FRAME_REPORT_H
#define RV_MODEL_COMMON_FRAME_REPORT_H

#include <cstdint>
#include <ostream>
#include <string>

#include <systemc>

namespace rv {

struct frame_report {
    uint64_t frame = 0;                               // frames finished so far, this one included
    sc_core::sc_time done_at = sc_core::SC_ZERO_TIME; // the last pixel's write
    uint64_t rays = 0, samples = 0, conflicts = 0, stall_cycles = 0;

    bool operator==(const frame_report& o) const
    {
        return frame == o.frame && done_at == o.done_at && rays == o.rays && samples == o.samples &&
               conflicts == o.conflicts && stall_cycles == o.stall_cycles;
    }
};

inline std::ostream& operator<<(std::ostream& os, const frame_report& r)
{
    return os << "frame " << r.frame << " done at " << r.done_at << ": " << r.rays << " rays, "
              << r.samples << " samples";
}

// sc_signal<frame_report> needs a trace hook; the frame count is what a waveform shows.
inline void sc_trace(sc_core::sc_trace_file* file, const frame_report& r, const std::string& name)
{
    sc_core::sc_trace(file, r.frame, name + ".frame");
}

} // namespace rv

#endif
