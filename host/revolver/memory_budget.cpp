// SPDX-License-Identifier: MIT
// The memory budget (memory_budget.h).
#include "memory_budget.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

namespace rv::host {

namespace {

std::atomic<uint64_t> g_budget{0}; // 0: the default

} // namespace

uint64_t default_memory_budget()
{
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    uint64_t budget = pages > 0 && page > 0 ? static_cast<uint64_t>(pages) * page / 2 : 4ull << 30;
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
        budget = std::min<uint64_t>(budget, as.rlim_cur / 4 * 3);
    return budget;
}

uint64_t memory_budget()
{
    const uint64_t b = g_budget.load();
    return b != 0 ? b : default_memory_budget();
}

void set_memory_budget(uint64_t bytes)
{
    g_budget.store(bytes);
}

uint64_t parse_memory_size(const std::string& text)
{
    size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    double unit = 1;
    const std::string rest = text.substr(used);
    if (rest == "K" || rest == "k") unit = 1024.0;
    if (rest == "M" || rest == "m") unit = 1024.0 * 1024;
    if (rest == "G" || rest == "g") unit = 1024.0 * 1024 * 1024;
    if (rest == "T" || rest == "t") unit = 1024.0 * 1024 * 1024 * 1024;
    const double bytes = value * unit;
    if (used == 0 || (unit == 1 && !rest.empty()) || !std::isfinite(bytes) || bytes < 1 ||
        bytes > 1e18) {
        throw std::invalid_argument("\"" + text +
                                    "\" is not a memory size (bytes, or a number with K, M, G or "
                                    "T: 512M, 4G)");
    }
    return static_cast<uint64_t>(bytes);
}

std::string memory_size_text(uint64_t bytes)
{
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    double v = static_cast<double>(bytes);
    int u = 0;
    while (v >= 1024.0 && u < 4) {
        v /= 1024.0;
        ++u;
    }
    char text[32];
    std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", v, units[u]);
    return text;
}

void check_memory(const std::string& what, uint64_t bytes)
{
    const uint64_t budget = memory_budget();
    if (bytes <= budget) return;
    throw budget_error(what + " needs about " + memory_size_text(bytes) +
                       ", more than the memory budget of " + memory_size_text(budget) +
                       " (--max-memory)");
}

} // namespace rv::host
