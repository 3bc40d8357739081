// SPDX-License-Identifier: MIT
// Frame output: OpenEXR (32-bit float R, G, B, A) and an 8-bit sRGB PNG preview.
#ifndef RV_HOST_IMAGE_WRITER_H
#define RV_HOST_IMAGE_WRITER_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rv::host {

// Throws std::runtime_error naming the file on failure.
void write_exr(const std::string& path, const std::vector<float>& rgba, uint32_t width,
               uint32_t height, const std::map<std::string, std::string>& attributes);
void write_png(const std::string& path, const std::vector<float>& rgba, uint32_t width,
               uint32_t height);

} // namespace rv::host

#endif
