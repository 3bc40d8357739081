// SPDX-License-Identifier: MIT
// The golden sequences kept in the docs (docs/tracing.md): the fenced block after a line
// "<!-- golden: NAME -->", and the recording of a trace in the same format.
#ifndef RV_TESTS_SUPPORT_GOLDEN_BLOCK_H
#define RV_TESTS_SUPPORT_GOLDEN_BLOCK_H

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

// The recorded lines against the golden block NAME of docs/tracing.md, line by line.
inline void expect_golden(const std::vector<std::string>& actual, const std::string& name)
{
    const std::vector<std::string> expected =
        golden_block(std::string(RV_SOURCE_DIR) + "/docs/tracing.md", name);
    ASSERT_FALSE(expected.empty()) << "docs/tracing.md lacks the golden block " << name;
    std::ostringstream got;
    for (const auto& l : actual) got << l << '\n';
    ASSERT_EQ(actual.size(), expected.size()) << "recorded:\n" << got.str();
    for (size_t i = 0; i < actual.size(); ++i) {
        EXPECT_EQ(actual[i], expected[i]) << "transaction " << i;
    }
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
