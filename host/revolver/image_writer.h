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
// The PNG preview's bytes, in memory (the viewer sends them).
std::vector<uint8_t> encode_png(const std::vector<float>& rgba, uint32_t width, uint32_t height);
// A JPEG of the same sRGB pixels (libturbojpeg), quality 1..100: the viewer's previews, a
// fraction of the PNG's bytes and encoding time.
std::vector<uint8_t> encode_jpeg(const std::vector<float>& rgba, uint32_t width, uint32_t height,
                                 int quality);
// 8-bit RGB as given (no colour conversion).
void write_png_rgb8(const std::string& path, const std::vector<uint8_t>& pixels, uint32_t width,
                    uint32_t height);

// An animated GIF of equal-sized RGBA float frames (each quantised to its own 256 colours,
// sRGB), looping forever, `delay_ms` between frames.
void write_gif(const std::string& path, const std::vector<std::vector<float>>& frames,
               uint32_t width, uint32_t height, unsigned delay_ms);

struct image {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba;
};
// Reads the R, G, B, A channels of an EXR as float; throws naming the file and the problem.
image read_exr(const std::string& path);

} // namespace rv::host

#endif
