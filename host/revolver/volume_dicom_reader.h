// SPDX-License-Identifier: MIT
// The two halves of reading a DICOM series (load_dicom_series, volume_io.h): the reading itself
// with GDCM (volume_dicom.cpp), and the child process it runs in (volume_dicom_child.cpp), so that
// a malformed file on which Debian's GDCM 3.0.21 asserts or allocates what the file claims ends
// the child, not the program (docs/reliability.md, "DICOM in a child process").
#ifndef RV_HOST_VOLUME_DICOM_READER_H
#define RV_HOST_VOLUME_DICOM_READER_H

#include <cstdint>
#include <functional>
#include <string>
#include <sys/types.h>

#include "volume_io.h"

namespace rv::host::detail {

// Told the name of each file just before it is read: the parent names it if GDCM stops there.
using file_notice = std::function<void(const std::string& file_name)>;

// Reads the series in this process (what the reader process runs). Throws volume_error naming
// the folder and the file.
volume read_dicom_series_here(const std::string& folder, const volume_load_options& options,
                              const file_notice& reading);

// A child process that reads series for this one, one request at a time, under an
// address-space limit of the memory budget (taken when it starts). load_dicom_series starts one
// for its one series; a caller that reads many (the fuzz harness) may keep one: a child that
// GDCM stopped is replaced at the next read.
class dicom_reader_process {
public:
    dicom_reader_process() = default;
    ~dicom_reader_process();
    dicom_reader_process(const dicom_reader_process&) = delete;
    dicom_reader_process& operator=(const dicom_reader_process&) = delete;

    // The series, or a volume_error naming the folder and the file (what GDCM refused, or that
    // it aborted or ran out of the budget on that file).
    volume read(const std::string& folder, const volume_load_options& options);

private:
    // `limited`: under the memory budget's address-space limit.
    void start(bool limited);
    // Closes the connection and reaps the child: its wait status (-1 if unknown).
    int reap();
    void stop(); // reap, and the child's standard error closed
    // The child ended during a request (or sent what it may not: `garbled`): the error naming
    // the folder, the file it was reading and why.
    [[noreturn]] void ended(const std::string& folder, const std::string& file, bool garbled);
    pid_t m_child = -1;
    int m_socket = -1; // the parent's end of a stream socket pair
    int m_errors = -1; // the child's standard error (a memfd)
    uint64_t m_budget = 0;
};

// Whether a child's standard error says it ran out of its memory limit: a sanitizer build's
// allocator reports that (and the child exits 1) where a release build throws std::bad_alloc.
bool ran_out_of_memory(const std::string& child_errors);
// The assertion of GDCM's that stopped a child (glibc's "Assertion `...' failed." line from one
// of GDCM's files), or empty: the one abort that is GDCM refusing a file, not a defect.
std::string gdcm_assertion(const std::string& child_errors);

// What a test or fuzz harness may watch; all null in the product.
struct dicom_child_hooks {
    // In the child, before each request's reading and once it is done, before the answer is
    // sent (the fuzz harness collects the coverage of the child's code there: complete when the
    // parent has the answer).
    void (*before_request)() = nullptr;
    void (*after_request)() = nullptr;
    // In the parent, when a child ended during a request: how (waitpid's status) and what it
    // wrote on its standard error, before the error is thrown.
    void (*ended)(int wait_status, const std::string& child_errors) = nullptr;
};
extern dicom_child_hooks dicom_hooks;

} // namespace rv::host::detail

#endif
