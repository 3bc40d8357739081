// SPDX-License-Identifier: MIT
// libFuzzer harness of the EXR reader of `revolver compare` (read_exr, with Debian's OpenEXR):
// a file is refused with an error naming it, or read as an image whose pixel count is its size.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "fuzz_support.h"
#include "image_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    try {
        const rv::host::image img = rv::host::read_exr(rv::fuzz::write_file("in.exr", data, size));
        if (img.rgba.size() != 4ull * img.width * img.height || img.width == 0 || img.height == 0) {
            std::fprintf(stderr, "fuzz: an EXR read as %u x %u with %zu values\n", img.width,
                         img.height, img.rgba.size());
            std::abort();
        }
    } catch (const std::runtime_error&) {
        // Refused: "cannot read PATH: why".
    }
    return 0;
}
