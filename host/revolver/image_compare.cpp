// SPDX-License-Identifier: MIT
// Error metrics between two images and the difference image (image_compare.h).
#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rv::host {

static void check_sizes(const image& a, const image& b)
{
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("the images differ in size: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) +
                                    "x" + std::to_string(b.height));
    }
}

nlohmann::json compare_images(const image& a, const image& b)
{
    check_sizes(a, b);
    const size_t pixels = static_cast<size_t>(a.width) * a.height;
    double sum[4] = {0, 0, 0, 0}, worst[4] = {0, 0, 0, 0};
    for (size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < 4; ++c) {
            const double d = static_cast<double>(a.rgba[4 * p + c]) - b.rgba[4 * p + c];
            sum[c] += d * d;
            worst[c] = std::max(worst[c], std::fabs(d));
        }
    }
    auto entry = [&](double squares, double count, double max_abs) {
        const double rmse = count > 0 ? std::sqrt(squares / count) : 0.0;
        nlohmann::json j = {{"rmse", rmse}, {"max_abs", max_abs}};
        j["psnr_db"] = rmse > 0 ? nlohmann::json(20.0 * std::log10(1.0 / rmse)) : nlohmann::json();
        return j;
    };
    nlohmann::json out = {{"width", a.width}, {"height", a.height}};
    const char* names[4] = {"R", "G", "B", "A"};
    double all = 0, all_max = 0;
    for (int c = 0; c < 4; ++c) {
        out["channels"][names[c]] = entry(sum[c], static_cast<double>(pixels), worst[c]);
        all += sum[c];
        all_max = std::max(all_max, worst[c]);
    }
    out["overall"] = entry(all, 4.0 * static_cast<double>(pixels), all_max);
    out["identical"] = all_max == 0.0;
    return out;
}

void write_difference_png(const std::string& path, const image& a, const image& b,
                          double full_scale)
{
    check_sizes(a, b);
    const size_t pixels = static_cast<size_t>(a.width) * a.height;
    std::vector<double> err(pixels, 0.0);
    double top = 0;
    for (size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < 4; ++c) {
            err[p] = std::max(
                err[p], std::fabs(static_cast<double>(a.rgba[4 * p + c]) - b.rgba[4 * p + c]));
        }
        top = std::max(top, err[p]);
    }
    const double scale = full_scale > 0 ? full_scale : top;
    // The ramp's stops, 8-bit sRGB.
    static const double stops[5][3] = {
        {0, 0, 0}, {30, 60, 200}, {220, 40, 40}, {250, 220, 40}, {255, 255, 255}};
    std::vector<uint8_t> rgb(3 * pixels);
    for (size_t p = 0; p < pixels; ++p) {
        const double x = scale > 0 ? std::clamp(err[p] / scale, 0.0, 1.0) * 4.0 : 0.0;
        const int i = std::min(static_cast<int>(x), 3);
        const double f = x - i;
        for (int c = 0; c < 3; ++c) {
            rgb[3 * p + c] = static_cast<uint8_t>(
                std::lround(stops[i][c] + f * (stops[i + 1][c] - stops[i][c])));
        }
    }
    write_png_rgb8(path, rgb, a.width, a.height);
}

} // namespace rv::host
