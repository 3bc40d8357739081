// SPDX-License-Identifier: MIT
// Error metrics between two images (RMSE, PSNR, max absolute error, per channel and overall) and
// a false-colour difference image.
#ifndef RV_HOST_IMAGE_COMPARE_H
#define RV_HOST_IMAGE_COMPARE_H

#include <string>

#include <nlohmann/json.hpp>

#include "image_writer.h"

namespace rv::host {

// Throws std::invalid_argument when the sizes differ. PSNR is for a peak of 1 (linear values);
// identical channels give a PSNR of null and "identical": true.
nlohmann::json compare_images(const image& a, const image& b);

// Per pixel the largest |difference| over R, G, B, A, scaled so that `full_scale` (or, if 0, the
// image's largest difference) is the top of the ramp black - blue - red - yellow - white.
void write_difference_png(const std::string& path, const image& a, const image& b,
                          double full_scale);

} // namespace rv::host

#endif
