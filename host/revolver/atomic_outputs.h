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
    // Checks before anything is computed or written that each path (empty: none) can take an
    // output: not a folder, in a folder that is one (or does not exist yet) and is writable,
    // and not given for two outputs. Throws run_error naming the path and why.
    static void check(const std::vector<std::string>& paths);

    output_set() = default;
    output_set(const output_set&) = delete;
    output_set& operator=(const output_set&) = delete;
    // The name to write `path` under until commit(); empty for an empty path (no output). The
    // path's folder is created if it does not exist.
    std::string temp_for(const std::string& path);
    // Renames every temporary file to its final name, all or none: a file it would replace is
    // set aside first and put back if any rename fails (run_error names the user's path).
    void commit();
    // Removes the temporary files not committed.
    ~output_set();

private:
    std::vector<std::pair<std::string, std::string>> m_files; // temporary, final
};

// The -o of render and reference writes OpenEXR: a path that does not end in .exr is refused
// (a PNG goes to --png), so that no .png file holds EXR data.
void check_exr_path(const std::string& path);

// Removes every temporary file of every live output_set (on Ctrl-C, before the program exits).
void remove_partial_outputs();

} // namespace rv::cli

#endif
