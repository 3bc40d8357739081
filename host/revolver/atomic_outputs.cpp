// SPDX-License-Identifier: MIT
// Rename-on-success outputs (atomic_outputs.h).
#include "atomic_outputs.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

#include <unistd.h>

#include "session.h"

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

void output_set::check(const std::vector<std::string>& paths)
{
    namespace fs = std::filesystem;
    std::set<fs::path> seen;
    for (const std::string& path : paths) {
        if (path.empty()) continue;
        std::error_code ec;
        const fs::path p = fs::absolute(path, ec).lexically_normal();
        if (!seen.insert(p).second) throw run_error(path + " is given for two outputs");
        if (fs::is_directory(p, ec)) throw run_error("cannot write " + path + ": it is a folder");
        // The nearest folder that exists must be a folder, and writable (the rest is created).
        fs::path folder = p.parent_path();
        while (!folder.empty() && !fs::exists(folder, ec) && folder != folder.parent_path())
            folder = folder.parent_path();
        if (!fs::is_directory(folder, ec))
            throw run_error("cannot write " + path + ": " + folder.string() + " is not a folder");
        if (access(folder.c_str(), W_OK) != 0)
            throw run_error("cannot write " + path + ": the folder " + folder.string() +
                            " is not writable");
    }
}

std::string output_set::temp_for(const std::string& path)
{
    if (path.empty()) return {};
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::exists(folder, ec) &&
        !std::filesystem::create_directories(folder, ec))
        throw run_error("cannot write " + path + ": cannot make the folder " + folder.string());
    const std::string temp = path + ".partial";
    m_files.emplace_back(temp, path);
    partial_files().push_back(temp);
    return temp;
}

void output_set::commit()
{
    // A Ctrl-C that came while the outputs were written (after the last check in the render)
    // still stops the program here: nothing is renamed into place.
    check_interrupt();
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const auto& [temp, final_path] : m_files)
        if (fs::is_directory(final_path, ec))
            throw run_error("cannot write " + final_path + ": it is a folder");
    // Each rename replaces its file at once. With several outputs, a hard link keeps each file a
    // rename replaces, so that a failed rename can put the earlier ones back: all or none.
    std::vector<std::pair<std::string, std::string>> kept; // link to the earlier file, final
    auto drop_kept = [&] {
        for (const auto& [backup, final_path] : kept) fs::remove(backup, ec);
    };
    if (m_files.size() > 1) {
        for (const auto& [temp, final_path] : m_files) {
            if (!fs::exists(final_path, ec)) continue;
            std::string backup = final_path + ".replaced";
            for (int n = 1; fs::exists(backup, ec); ++n)
                backup = final_path + ".replaced." + std::to_string(n);
            if (::link(final_path.c_str(), backup.c_str()) != 0) {
                const std::string why = std::strerror(errno);
                drop_kept();
                throw run_error("cannot keep " + final_path + " while replacing it: " + why);
            }
            kept.emplace_back(backup, final_path);
        }
    }
    for (size_t i = 0; i < m_files.size(); ++i) {
        fs::rename(m_files[i].first, m_files[i].second, ec);
        if (!ec) continue;
        const std::string why = ec.message();
        for (size_t j = 0; j < i; ++j) { // the renamed ones back to what they were
            const std::string& final_path = m_files[j].second;
            const auto earlier = std::find_if(
                kept.begin(), kept.end(), [&](const auto& k) { return k.second == final_path; });
            if (earlier != kept.end())
                fs::rename(earlier->first, final_path, ec);
            else
                fs::remove(final_path, ec);
        }
        drop_kept();
        throw run_error("cannot write " + m_files[i].second + ": " + why);
    }
    drop_kept();
    for (const auto& [temp, final_path] : m_files) forget(temp);
    m_files.clear();
}

output_set::~output_set()
{
    for (const auto& [temp, final_path] : m_files) {
        std::remove(temp.c_str());
        forget(temp);
    }
}

void check_exr_path(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".exr")
        throw run_error("-o " + path +
                        ": the image is OpenEXR, so its name must end in .exr (a PNG "
                        "preview goes to --png)");
}

void remove_partial_outputs()
{
    for (const std::string& f : partial_files()) std::remove(f.c_str());
}

} // namespace rv::cli
