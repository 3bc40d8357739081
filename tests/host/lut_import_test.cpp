// SPDX-License-Identifier: MIT
// Transfer functions from ParaView and 3D Slicer (issue 15): a ParaView JSON export written by hand from its format
// (a list of presets; "RGBPoints" x, r, g, b; "Points" x, opacity, midpoint, sharpness) gives a
// point at every x of either list with the other interpolated; "rescale" spreads a 0..1 map over
// the data's range; problems name the file.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_folder.h"

#include "scene.h"

namespace {

using namespace rv::host;
using nlohmann::json;

class LutImport : public rv::test::temp_folder_test {
protected:
    scene parse(const json& lut, const std::string& file_text)
    {
        std::ofstream(m_dir / "tf.json") << file_text;
        json d = json::parse(R"({
            "volume": {"phantom": "radial-ball", "dims": [8, 8, 8]},
            "camera": {"eye": [4, 4, -20], "center": [4, 4, 4], "up": [0, 1, 0],
                       "fov_deg": 30, "width": 8, "height": 8}
        })");
        d["lut"] = lut;
        return parse_scene(d, m_dir.string(), "s.json");
    }
    // The scene with this lut and file is refused, naming the lut's key and the needle.
    void expect_refused(const json& lut, const std::string& file_text, const std::string& key,
                        const std::string& needle)
    {
        try {
            parse(lut, file_text);
            ADD_FAILURE() << "accepted: " << file_text;
        } catch (const scene_error& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
};

// The tests' data: written by hand from ParaView's format (a list of presets; "RGBPoints"
// x, r, g, b; "Points" x, opacity, midpoint, sharpness) and from Slicer's developer guide (its
// example, the CT-AAA preset).
std::string data_file(const char* name)
{
    std::ifstream in(std::string(RV_SOURCE_DIR) + "/tests/data/transfer_functions/" + name);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
const std::string k_bone = data_file("bone-hu.paraview.json");

TEST_F(LutImport, EveryXOfEitherListWithTheOtherInterpolated)
{
    const scene s = parse({{"paraview", "tf.json"}}, k_bone);
    ASSERT_EQ(s.lut_points.size(), 5u) << "x = -1000, 250, 300, 400, 2000";
    const lut_point& p250 = s.lut_points[1];
    EXPECT_DOUBLE_EQ(p250.value, 250);
    EXPECT_NEAR(p250.r, 0.9 * 1250 / 1300, 1e-12) << "colour between -1000 and 300";
    EXPECT_DOUBLE_EQ(p250.opacity, 0);
    const lut_point& p300 = s.lut_points[2];
    EXPECT_DOUBLE_EQ(p300.g, 0.8);
    EXPECT_NEAR(p300.opacity, 0.6 * 50 / 150, 1e-12) << "opacity between 250 and 400";
    EXPECT_DOUBLE_EQ(s.lut_points.back().opacity, 0.9);
}

TEST_F(LutImport, ANamedPresetAndAMapWithoutOpacityRescaledToTheData)
{
    scene s = parse({{"paraview", "tf.json"}, {"name", "Second"}, {"rescale", true}}, k_bone);
    ASSERT_EQ(s.lut_points.size(), 2u);
    EXPECT_DOUBLE_EQ(s.lut_points[1].opacity, 0.2) << "no Points: a ramp to 0.2";
    // Spread over the phantom's values: its lowest index red, its highest blue.
    const volume v = load_volume(s);
    const std::vector<rv_lut_entry> lut = build_lut(s, v);
    uint8_t lo = 255, hi = 0;
    for (uint8_t x : v.voxels) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    ASSERT_LT(lo, hi);
    EXPECT_FLOAT_EQ(lut[lo].r, 1.0f);
    EXPECT_FLOAT_EQ(lut[hi].b, 1.0f);
    EXPECT_FLOAT_EQ(lut[hi].r, 0.0f);
}

TEST_F(LutImport, ProblemsNameTheFileAndTheKey)
{
    auto fails = [&](const json& lut, const std::string& text, const std::string& needle) {
        expect_refused(lut, text, "lut.paraview", needle);
    };
    const json pv = {{"paraview", "tf.json"}};
    fails({{"paraview", "missing.json"}}, "[]", "cannot open");
    fails(pv, "[{\"Name\": \"x\", \"RGBPoints\": [0, 1, 1]}]", "4 numbers per point");
    fails(pv, "[{\"Name\": \"x\", \"RGBPoints\": [1, 0, 0, 0, 0, 1, 1, 1]}]", "must not decrease");
    fails(pv, "[{\"Name\": \"x\", \"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 2, 0.5, 0]}]",
          "outside [0, 1]");
    fails({{"paraview", "tf.json"}, {"name", "Nope"}}, k_bone, "no preset named \"Nope\"");
    fails(pv, "{not json", "not valid JSON");
}

const std::string k_slicer = data_file("ct-aaa.vp");

TEST_F(LutImport, ASlicerVolumePropertyFile)
{
    const scene s = parse({{"slicer", "tf.json"}}, k_slicer);
    ASSERT_EQ(s.lut_points.size(), 7u) << "the same 7 x in both lists";
    const lut_point& p = s.lut_points[3];
    EXPECT_DOUBLE_EQ(p.value, 139.919);
    EXPECT_DOUBLE_EQ(p.opacity, 0.589286);
    EXPECT_DOUBLE_EQ(p.r, 1);
    EXPECT_DOUBLE_EQ(p.g, 0.894893);
    EXPECT_DOUBLE_EQ(s.lut_points.front().value, -3024);
    auto fails = [&](const std::string& text, const std::string& needle) {
        expect_refused({{"slicer", "tf.json"}}, text, "lut.slicer", needle);
    };
    fails("1\n1\n0.9\n0.1\n0.2\n10\n4 0 0 1 1\n4 0 1 255 1\n", "has 9 lines");
    fails("1\n1\n0.9\n0.1\n0.2\n10\n6 0 0 1 1\n4 0 1 255 1\n8 0 0 0 0 1 1 1 1\n",
          "fewer numbers than its count");
    fails("1\n1\n0.9\n0.1\n0.2\n10\n3 0 0 1\n4 0 1 255 1\n8 0 0 0 0 1 1 1 1\n",
          "a positive multiple of 2");
}

} // namespace
