// SPDX-License-Identifier: MIT
// Rename-on-success outputs (atomic_outputs.h).
#include "atomic_outputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace rv::cli {

namespace {

// The temporary files of all live output_sets, for remove_partial_outputs().
std::vector<std::string>& partial_files()
{
    static std::vector<std::string> files;
    return files;
}

void forget(const std::string& temp)
{
    auto& all = partial_files();
    all.erase(std::remove(all.begin(), all.end(), temp), all.end());
}

} // namespace

std::string output_set::temp_for(const std::string& path)
{
    if (path.empty()) return {};
    const std::string temp = path + ".partial";
    m_files.emplace_back(temp, path);
    partial_files().push_back(temp);
    return temp;
}

void output_set::commit()
{
    for (const auto& [temp, final_path] : m_files) {
        std::filesystem::rename(temp, final_path);
        forget(temp);
    }
    m_files.clear();
}

output_set::~output_set()
{
    for (const auto& [temp, final_path] : m_files) {
        std::remove(temp.c_str());
        forget(temp);
    }
}

void remove_partial_outputs()
{
    for (const std::string& f : partial_files()) std::remove(f.c_str());
}

} // namespace rv::cli
