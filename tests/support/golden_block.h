// SPDX-License-Identifier: MIT
// The golden sequences kept in the docs (docs/tracing.md): the fenced block after a line
// "<!-- golden: NAME -->", and the recording of a trace in the same format.
#ifndef RV_TESTS_SUPPORT_GOLDEN_BLOCK_H
#define RV_TESTS_SUPPORT_GOLDEN_BLOCK_H

#include <fstream>
#include <string>
#include <vector>

#include "common/trace.h"

namespace rv::test {

// The fenced block after the line "<!-- golden: NAME -->" in a markdown file.
inline std::vector<std::string> golden_block(const std::string& path, const std::string& name)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string line;
    bool found = false, inside = false;
    while (std::getline(in, line)) {
        if (!found) {
            found = line == "<!-- golden: " + name + " -->";
            continue;
        }
        if (line.rfind("```", 0) == 0) {
            if (inside) break;
            inside = true;
            continue;
        }
        if (inside) lines.push_back(line);
    }
    return lines;
}

// One rv::format_event line per recorded transaction, in the order they started.
inline std::vector<std::string> trace_lines(const std::vector<trace_event>& events)
{
    std::vector<std::string> lines;
    for (const trace_event& e : events) lines.push_back(format_event(e));
    return lines;
}

} // namespace rv::test

#endif
