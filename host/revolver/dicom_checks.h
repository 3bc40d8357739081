// SPDX-License-Identifier: MIT
// Checks of a DICOM file before GDCM reads it (volume_dicom.cpp), for what the fuzz harness found
// (docs/reliability.md): GDCM 3.0 allocates an element's claimed length before it reads the
// value (a 300-byte file made it allocate 4 GB), and asserts, aborting the process, on values no
// file can have (an unknown VR in the meta group, 7 samples a pixel).
#ifndef RV_HOST_DICOM_CHECKS_H
#define RV_HOST_DICOM_CHECKS_H

#include <cstdint>
#include <string>
#include <vector>

namespace rv::host::detail {

// Whether every element, item and sequence of the file's data sets (the file meta group in
// explicit VR little endian, then the transfer syntax's encoding: implicit or explicit VR, little
// or big endian) fits inside what encloses it, down to the file's end. A deflated data set or
// one of a private transfer syntax is not walked (GDCM's to read). False also for bytes that
// are not DICOM at all, and for a meta group that is not explicit VR (GDCM reads some such
// old files, and asserts on others: they are refused).
bool dicom_lengths_fit(const std::vector<uint8_t>& file);

// What is wrong with an image pixel module (PS3.3 C.7.6.3; 0: the attribute is absent) that no
// image can have, or empty: bits stored and the high bit within bits allocated (at most 64),
// pixel representation 0 or 1.
std::string pixel_module_problem(uint32_t bits_allocated, uint32_t bits_stored, uint32_t high_bit,
                                 uint32_t representation);

} // namespace rv::host::detail

#endif
