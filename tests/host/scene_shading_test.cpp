// SPDX-License-Identifier: MIT
// The scene's "shading" section with gradient shading (issue 15): its terms and light into the
// driver's mode, the defaults, and each misuse named by its key.
#include <string>

#include <gtest/gtest.h>

#include "scene.h"

namespace {

using namespace rv::host;
using nlohmann::json;

json with_shading(const json& shading)
{
    json d = json::parse(R"({
        "volume": {"phantom": "radial-ball", "dims": [16, 16, 16]},
        "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 1, 1, 1]]},
        "camera": {"eye": [8, 8, -30], "center": [8, 8, 8], "up": [0, 1, 0],
                   "fov_deg": 30, "width": 16, "height": 16}
    })");
    d["shading"] = shading;
    return d;
}

std::string error_of(const json& d)
{
    try {
        parse_scene(d, "/", "s.json");
    } catch (const scene_error& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(SceneShading, GradientTermsAndLightReachTheMode)
{
    const scene s = parse_scene(with_shading({{"gradient", true},
                                              {"ambient", 0.1},
                                              {"diffuse", 0.6},
                                              {"specular", 0.5},
                                              {"shininess", 40},
                                              {"light", {1, 2, 3}}}),
                                "/", "s.json");
    EXPECT_EQ(s.mode.gradient_shading, 1);
    EXPECT_EQ(s.mode.depth_gradient_shading, 0);
    EXPECT_FLOAT_EQ(s.mode.shading_ambient, 0.1f);
    EXPECT_FLOAT_EQ(s.mode.shading_specular, 0.5f);
    EXPECT_FLOAT_EQ(s.mode.shading_shininess, 40.0f);
    EXPECT_FLOAT_EQ(s.mode.light[2], 3.0f);
    const scene d =
        parse_scene(with_shading({{"gradient", true}, {"light", "headlight"}}), "/", "s.json");
    EXPECT_FLOAT_EQ(d.mode.shading_specular, 0.2f);
    EXPECT_FLOAT_EQ(d.mode.shading_shininess, 20.0f);
    EXPECT_EQ(d.mode.light[0], 0.0f);
    EXPECT_EQ(d.mode.light[1], 0.0f);
    EXPECT_EQ(d.mode.light[2], 0.0f);
}

TEST(SceneShading, MisusesAreNamedByTheirKey)
{
    EXPECT_NE(error_of(with_shading({{"specular", 0.3}})).find("shading.specular"),
              std::string::npos);
    EXPECT_NE(error_of(with_shading({{"specular", 0.3}})).find("\"gradient\": true"),
              std::string::npos);
    EXPECT_NE(
        error_of(with_shading({{"gradient", true}, {"light", {0, 0, 0}}})).find("shading.light"),
        std::string::npos);
    EXPECT_NE(
        error_of(with_shading({{"gradient", true}, {"shininess", 0.5}})).find("shading.shininess"),
        std::string::npos);
    EXPECT_NE(error_of(with_shading({{"gradient", true}, {"specular", -1}})).find("must be >= 0"),
              std::string::npos);
    const std::string both = error_of(with_shading({{"gradient", true}, {"depth_gradient", true}}));
    EXPECT_NE(both.find("shading.gradient"), std::string::npos) << both;
    EXPECT_NE(both.find("one shading at a time"), std::string::npos) << both;
    json equal_step = with_shading({{"gradient", true}});
    equal_step["vmu"] = {{"sampling", "equal-step"}};
    EXPECT_NE(error_of(equal_step).find("principal-axis sampling only"), std::string::npos)
        << error_of(equal_step);
}

} // namespace
