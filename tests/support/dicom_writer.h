// SPDX-License-Identifier: MIT
// Writes DICOM slices with GDCM, the library the loader reads them with: the tests make their own
// small series (CT image storage, one slice per file), as a scanner would export them.
#ifndef RV_TESTS_SUPPORT_DICOM_WRITER_H
#define RV_TESTS_SUPPORT_DICOM_WRITER_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rv::test {

struct dicom_slice {
    uint32_t columns = 4, rows = 3;
    std::vector<int16_t> pixels;                         // row by row, columns x rows stored values
    std::array<double, 3> position{0, 0, 0};             // Image Position (Patient), mm
    std::array<double, 6> orientation{1, 0, 0, 0, 1, 0}; // row, column directions
    std::array<double, 2> pixel_spacing{1.0, 1.0};       // between rows, between columns
    double slope = 1.0, intercept = 0.0;                 // Rescale Slope, Intercept
    std::string series_uid = "1.2.826.0.1.3680043.2.1125.1";
    std::string modality = "CT";
    std::string sop_class = "1.2.840.10008.5.1.4.1.1.2"; // CT Image Storage (MR: ...1.1.4)
    bool unsigned_pixels = false; // uint16 instead of int16 (values must be >= 0)
    // Compressed with JPEG lossless (GDCM's codec) instead of explicit little endian.
    bool jpeg_lossless = false;
    // Written as MPEG-2 video (a transfer syntax GDCM has no codec for) with junk fragments.
    bool undecodable = false;
};

// Writes one slice; throws std::runtime_error if GDCM cannot.
void write_dicom_slice(const std::string& path, const dicom_slice& slice);

} // namespace rv::test

#endif
