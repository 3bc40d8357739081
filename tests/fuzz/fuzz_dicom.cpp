// SPDX-License-Identifier: MIT
// libFuzzer harness of the DICOM series reader (volume_dicom.cpp, with Debian's GDCM): the input
// is the one file of a folder read as a series. Refused with a volume_error naming the folder,
// or a volume the machine takes (the checks of fuzz_volume.cpp).
//
// The series is read in a reader process (volume_dicom_child.cpp), as the product reads it, one
// kept for the whole run (a fork for every input would cost more than the reading): GDCM
// aborting there, or running out of the child's memory limit, is a refused file, and the next
// input starts a new child. The child's coverage reaches the fuzzer through a shared copy of the
// instrumented code's counters; a child that ended any other way (a sanitizer's report: exit
// status 1, a fault) is a finding.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "fuzz_support.h"
#include "memory_budget.h"
#include "volume_dicom_reader.h"
#include "volume_io.h"

// The inline 8-bit counters of -fsanitize=fuzzer, one section for the whole program.
extern "C" uint8_t __start___sancov_cntrs[] __attribute__((weak));
extern "C" uint8_t __stop___sancov_cntrs[] __attribute__((weak));

// The child's malloc beyond its limit returns null (as in a release build) instead of a
// sanitizer's out-of-memory report (operator new still reports: check_child_end), and freed
// memory held for use-after-free checks stays well inside the child's limit. No symbols in
// reports: the child's refusals of an allocation are reports too, and naming their frames took
// a third of the run (a finding's input, run again with ASAN_OPTIONS=symbolize=1, names them).
extern "C" const char* __asan_default_options()
{
    return "allocator_may_return_null=1:quarantine_size_mb=32:symbolize=0";
}

namespace {

uint8_t* g_child_counters = nullptr; // shared with the child
size_t g_counter_bytes = 0;

// In the child: its counters from zero for each request, and what they reached for the parent.
void clear_own_counters()
{
    if (g_child_counters != nullptr) std::memset(__start___sancov_cntrs, 0, g_counter_bytes);
}
void copy_child_counters()
{
    if (g_child_counters != nullptr)
        std::memcpy(g_child_counters, __start___sancov_cntrs, g_counter_bytes);
}

// Allowed: GDCM's assertion (glibc's abort naming one of GDCM's files) and AddressSanitizer's
// refusal of an allocation beyond the child's limit (a release build's std::bad_alloc). A
// child that ended otherwise during a request (any other abort: a check of glibc's, a
// terminate; a sanitizer's report; a fault; an exit) is a finding.
std::string g_bad_end; // what the child said, if it ended otherwise than allowed
int g_bad_status = 0;

void check_child_end(int status, const std::string& errors)
{
    const bool refused_by_gdcm = WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT &&
                                 !rv::host::detail::gdcm_assertion(errors).empty();
    const bool out_of_memory = WIFEXITED(status) && rv::host::detail::ran_out_of_memory(errors);
    if (refused_by_gdcm || out_of_memory) return;
    g_bad_status = status;
    g_bad_end = errors.empty() ? std::string("(nothing)") : errors;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    if (__start___sancov_cntrs != nullptr && __stop___sancov_cntrs > __start___sancov_cntrs) {
        g_counter_bytes = static_cast<size_t>(__stop___sancov_cntrs - __start___sancov_cntrs);
        void* shared = mmap(nullptr, g_counter_bytes, PROT_READ | PROT_WRITE,
                            MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        if (shared == MAP_FAILED) std::abort();
        g_child_counters = static_cast<uint8_t*>(shared);
    }
    rv::host::detail::dicom_hooks.before_request = clear_own_counters;
    rv::host::detail::dicom_hooks.after_request = copy_child_counters;
    rv::host::detail::dicom_hooks.ended = check_child_end;
    // The child's address space: its share of this process, this much and the reader's
    // overhead (volumes of a few kilobytes of input need no more; the claims beyond it are
    // refused the same way, without touching the pages a larger budget would let GDCM zero).
    rv::host::set_memory_budget(uint64_t{64} << 20);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const std::string folder = [] {
        const std::string f = rv::fuzz::scratch() + "/series";
        if (mkdir(f.c_str(), 0700) != 0) std::abort();
        return f;
    }();
    rv::fuzz::write_file("series/slice.dcm", data, size);
    if (g_child_counters != nullptr) std::memset(g_child_counters, 0, g_counter_bytes);
    g_bad_end.clear();
    try {
        static rv::host::detail::dicom_reader_process reader;
        const rv::host::volume v = reader.read(folder, {});
        const uint64_t count = static_cast<uint64_t>(v.dims[0]) * v.dims[1] * v.dims[2];
        bool ok = count > 0 && v.voxels.size() == count * v.voxel_bytes;
        for (unsigned a = 0; a < 3; ++a) ok = ok && std::isfinite(v.spacing[a]) && v.spacing[a] > 0;
        if (!ok) {
            std::fprintf(stderr, "fuzz: a DICOM volume that is not what the machine takes\n");
            std::abort();
        }
    } catch (const rv::host::volume_error&) {
        // Refused, naming the folder.
    }
    if (!g_bad_end.empty()) {
        std::fprintf(stderr,
                     "fuzz: the DICOM reader's child ended with wait status %d, saying (run the "
                     "input again with ASAN_OPTIONS=symbolize=1 for the frames' names):\n%s\n",
                     g_bad_status, g_bad_end.c_str());
        std::abort();
    }
    // What the child's code reached, as if it had run here.
    for (size_t i = 0; i < g_counter_bytes; ++i)
        __start___sancov_cntrs[i] = std::max(__start___sancov_cntrs[i], g_child_counters[i]);
    return 0;
}
