// SPDX-License-Identifier: MIT
// The memory budget (memory_budget.h).
#include "memory_budget.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace rv::host {

namespace {

std::atomic<uint64_t> g_budget{0}; // 0: the default

} // namespace

// A cgroup v2 memory limit (a container's), if there is one.
uint64_t cgroup_memory_limit()
{
    FILE* f = std::fopen("/sys/fs/cgroup/memory.max", "r");
    if (f == nullptr) return UINT64_MAX;
    unsigned long long limit = 0;
    const bool numeric = std::fscanf(f, "%llu", &limit) == 1; // "max": none
    std::fclose(f);
    return numeric && limit > 0 ? limit : UINT64_MAX;
}

uint64_t default_memory_budget()
{
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    uint64_t memory = pages > 0 && page > 0 ? static_cast<uint64_t>(pages) * page : 8ull << 30;
    memory = std::min(memory, cgroup_memory_limit());
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
        memory = std::min<uint64_t>(memory, as.rlim_cur);
    return memory / 4 * 3;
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
    // A decimal number (digits and one point), then nothing or a unit: K, M, G, T, with or
    // without B or iB, in either case (all powers of 1024).
    size_t i = 0, digits = 0, points = 0;
    while (i < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) {
        digits += text[i] != '.';
        points += text[i] == '.';
        ++i;
    }
    std::string unit = text.substr(i);
    for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    double scale = 0;
    const char* units[] = {"", "K", "M", "G", "T"};
    for (int u = 0; u < 5; ++u) {
        const std::string n = units[u];
        if (unit == n || (u > 0 && (unit == n + "B" || unit == n + "IB")))
            scale = std::pow(1024.0, u);
    }
    const double bytes = digits > 0 && points <= 1 ? std::stod(text.substr(0, i)) * scale : 0;
    if (scale == 0 || !(bytes >= 1) || bytes > 1e18) {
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

uint64_t trace_event_limit(uint64_t in_use)
{
    const uint64_t budget = memory_budget();
    const uint64_t left = budget > in_use ? budget - in_use : 0;
    return std::max<uint64_t>(1, left / k_trace_event_bytes);
}

} // namespace rv::host
