// SPDX-License-Identifier: MIT
// Rename-on-success outputs: every output file is written under a temporary name (PATH.partial)
// and renamed into place only when every one of the set succeeded, so that a failure leaves no
// partial output and no earlier file is clobbered.
#ifndef RV_CLI_ATOMIC_OUTPUTS_H
#define RV_CLI_ATOMIC_OUTPUTS_H

#include <string>
#include <utility>
#include <vector>

namespace rv::cli {

class output_set {
public:
    output_set() = default;
    output_set(const output_set&) = delete;
    output_set& operator=(const output_set&) = delete;
    // The name to write `path` under until commit(); empty for an empty path (no output).
    std::string temp_for(const std::string& path);
    // Renames every temporary file to its final name.
    void commit();
    // Removes the temporary files not committed.
    ~output_set();

private:
    std::vector<std::pair<std::string, std::string>> m_files; // temporary, final
};

// Removes every temporary file of every live output_set (on Ctrl-C, before the program exits).
void remove_partial_outputs();

} // namespace rv::cli

#endif
