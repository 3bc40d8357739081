// SPDX-License-Identifier: MIT
// Image metrics: RMSE, PSNR and max error against values worked out by hand.
#include <cmath>

#include <gtest/gtest.h>

#include "image_compare.h"

namespace {

using rv::host::image;

image flat(uint32_t w, uint32_t h, float v)
{
    return image{w, h, std::vector<float>(4 * static_cast<size_t>(w) * h, v)};
}

TEST(Compare, MetricsMatchHandComputedValues)
{
    image a = flat(2, 2, 0.5f), b = flat(2, 2, 0.5f);
    // R of pixel 0 off by 0.25, A of pixel 3 off by 0.5.
    b.rgba[0] = 0.75f;
    b.rgba[4 * 3 + 3] = 0.0f;
    const nlohmann::json m = rv::host::compare_images(a, b);
    EXPECT_DOUBLE_EQ(m["channels"]["R"]["rmse"].get<double>(), std::sqrt(0.25 * 0.25 / 4));
    EXPECT_DOUBLE_EQ(m["channels"]["R"]["max_abs"].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(m["channels"]["A"]["rmse"].get<double>(), std::sqrt(0.25 / 4));
    EXPECT_TRUE(m["channels"]["G"]["psnr_db"].is_null()) << "identical channel";
    EXPECT_DOUBLE_EQ(m["channels"]["G"]["rmse"].get<double>(), 0.0);
    const double overall = std::sqrt((0.0625 + 0.25) / 16);
    EXPECT_DOUBLE_EQ(m["overall"]["rmse"].get<double>(), overall);
    EXPECT_NEAR(m["overall"]["psnr_db"].get<double>(), 20 * std::log10(1 / overall), 1e-12);
    EXPECT_DOUBLE_EQ(m["overall"]["max_abs"].get<double>(), 0.5);
    EXPECT_FALSE(m["identical"].get<bool>());
    EXPECT_TRUE(rv::host::compare_images(a, a)["identical"].get<bool>());
}

TEST(Compare, DifferentSizesAreAnError)
{
    EXPECT_THROW(rv::host::compare_images(flat(2, 2, 0), flat(2, 3, 0)), std::invalid_argument);
}

} // namespace
