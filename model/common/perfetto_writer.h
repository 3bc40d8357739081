// SPDX-License-Identifier: MIT
// Writes recorded transactions as Chrome/Perfetto trace-event JSON (docs/tracing.md).
#ifndef RV_MODEL_COMMON_PERFETTO_WRITER_H
#define RV_MODEL_COMMON_PERFETTO_WRITER_H

#include <ostream>
#include <vector>

#include "common/trace.h"

namespace rv {

// One track (thread) per serving unit; each transaction is a complete ("X") event whose
// timestamps are simulated microseconds.
void write_perfetto_json(std::ostream& out, const std::vector<trace_event>& events);

} // namespace rv

#endif
