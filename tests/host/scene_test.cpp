// SPDX-License-Identifier: MIT
// Scene files: defaults, relative paths, the LUT's sampling, and every error naming its key.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "mode_names.h"
#include "scene.h"

namespace {

using namespace rv::host;
using nlohmann::json;

json minimal()
{
    return json::parse(R"({
        "volume": {"file": "ct.raw", "dims": [4, 5, 6], "type": "uint8"},
        "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 1, 1, 1]]},
        "camera": {"eye": [2, 2, -20], "center": [2, 2.5, 3], "up": [0, 1, 0],
                   "fov_deg": 30, "width": 64, "height": 48}
    })");
}

// Expects parse_scene to fail with a message holding every needle.
void expect_error(const json& doc, std::initializer_list<const char*> needles)
{
    try {
        parse_scene(doc, "/data", "s.json");
        ADD_FAILURE() << "accepted: " << doc.dump();
    } catch (const scene_error& e) {
        for (const char* n : needles) {
            EXPECT_NE(std::string(e.what()).find(n), std::string::npos)
                << "message \"" << e.what() << "\" lacks \"" << n << "\"";
        }
    }
}

TEST(Scene, DefaultsAndRelativePaths)
{
    const scene s = parse_scene(minimal(), "/data/scans", "s.json");
    EXPECT_EQ(s.volume_source, scene::source::raw);
    EXPECT_EQ(s.volume_path, "/data/scans/ct.raw");
    EXPECT_EQ(s.model_name, "discrete");
    EXPECT_EQ(s.mode.model, RV_DISCRETE);
    EXPECT_EQ(s.mode.lut_index, RV_INDEX_VALUE);
    EXPECT_EQ(s.mode.depth_gradient_shading, 0);
    EXPECT_EQ(s.view.projection, RV_PERSPECTIVE);
    EXPECT_EQ(s.view.background[0], 0.0f);
    EXPECT_EQ(s.view.width, 64u);
    EXPECT_EQ(s.view.height, 48u);
    EXPECT_EQ(s.timing.dram_access_ps, 160000u);
    EXPECT_EQ(s.timing.dram_page_ps, 80000u);
    EXPECT_EQ(s.timing.layout, RV_LAYOUT_PAGE_PAIRS);
    json abs = minimal();
    abs["volume"]["file"] = "/elsewhere/v.nrrd";
    abs["volume"].erase("dims");
    abs["volume"].erase("type");
    EXPECT_EQ(parse_scene(abs, "/data", "s.json").volume_source, scene::source::nrrd);
    EXPECT_EQ(parse_scene(abs, "/data", "s.json").volume_path, "/elsewhere/v.nrrd");
}

TEST(Scene, EveryKeyIsRead)
{
    json d = minimal();
    d["name"] = "knee";
    d["model"] = "continuous";
    d["mode"] = "volume";
    d["lut"]["index"] = "interpolated";
    d["camera"]["projection"] = "parallel";
    d["camera"]["view_height"] = 12.5;
    d["shading"] = {{"depth_gradient", true}, {"ambient", 0.2}, {"diffuse", 0.6}};
    d["background"] = {0.1, 0.2, 0.3};
    d["timing"] = {{"dram_access_ns", 100}, {"dram_page_ns", 30.5}, {"layout", "page-row"}};
    d["vmu"] = {{"memory", "skewed"}, {"sampling", "equal-step"}, {"count_bank_loads", true}};
    d["datapath"] = {{"precision", "fixed12"}, {"opacity_correction", true}};
    const scene s = parse_scene(d, "/", "s.json");
    EXPECT_EQ(s.mode.precision, RV_PRECISION_FIXED12);
    EXPECT_EQ(s.mode.opacity_correction, 1);
    EXPECT_EQ(s.mode.memory, RV_MEMORY_SKEWED);
    EXPECT_EQ(s.mode.sampling, RV_SAMPLING_EQUAL_STEP);
    EXPECT_EQ(s.mode.count_bank_loads, 1);
    EXPECT_EQ(s.timing.dram_access_ps, 100000u);
    EXPECT_EQ(s.timing.dram_page_ps, 30500u);
    EXPECT_EQ(s.timing.layout, RV_LAYOUT_PAGE_ROW);
    EXPECT_EQ(s.name, "knee");
    EXPECT_EQ(s.mode.model, RV_CONTINUOUS);
    EXPECT_EQ(s.mode.lut_index, RV_INDEX_VALUE) << "interpolated is the value mode, continuous";
    EXPECT_EQ(s.view.projection, RV_PARALLEL);
    EXPECT_EQ(s.view.view_height, 12.5f);
    EXPECT_EQ(s.mode.depth_gradient_shading, 1);
    EXPECT_EQ(s.mode.shading_ambient, 0.2f);
    EXPECT_EQ(s.view.background[2], 0.3f);
    d["lut"]["index"] = "difference";
    EXPECT_EQ(parse_scene(d, "/", "s.json").mode.lut_index, RV_INDEX_DIFFERENCE);
}

TEST(Scene, RaytraceKeysAreRead)
{
    json d = minimal();
    d["mode"] = "raytrace";
    d["raytrace"] = {{"delta", 40},          {"max_bounces", 5}, {"skip", 2},
                     {"weighting", "fixed"}, {"reflect", 0.25},  {"transmit", 0.5}};
    d["volume"] = {{"phantom", "glass-ball"}, {"dims", {8, 8, 8}}};
    const scene s = parse_scene(d, "/", "s.json");
    EXPECT_EQ(s.mode.raytrace, 1);
    EXPECT_EQ(s.raytrace.delta, 40.0f);
    EXPECT_EQ(s.raytrace.max_bounces, 5u);
    EXPECT_EQ(s.raytrace.skip, 2u);
    EXPECT_EQ(s.raytrace.weighting, RV_WEIGHT_FIXED);
    EXPECT_EQ(s.raytrace.reflect, 0.25f);
    EXPECT_EQ(s.raytrace.transmit, 0.5f);
    EXPECT_EQ(s.phantom, "glass-ball");
    d["raytrace"] = {{"delta", 40}};
    const scene t = parse_scene(d, "/", "s.json");
    EXPECT_EQ(t.raytrace.max_bounces, 3u) << "the paper's 3 intersections by default";
    EXPECT_EQ(t.raytrace.skip, 1u);
    EXPECT_EQ(t.raytrace.weighting, RV_WEIGHT_FRESNEL);
    EXPECT_EQ(t.raytrace.normals, RV_NORMALS_PARALLEL_RAYS) << "the paper's normals by default";
    EXPECT_EQ(t.raytrace.supersample, 1u);
    d["raytrace"] = {{"delta", 40}, {"normals", "gradient"}, {"supersample", 3}};
    const scene u = parse_scene(d, "/", "s.json");
    EXPECT_EQ(u.raytrace.normals, RV_NORMALS_GRADIENT);
    EXPECT_EQ(u.raytrace.supersample, 3u);
}

TEST(Scene, MissingRequiredKeysAreNamed)
{
    for (const char* key : {"volume", "lut", "camera"}) {
        json d = minimal();
        d.erase(key);
        expect_error(d, {key, "missing"});
    }
    for (const char* key : {"eye", "center", "up", "width", "height", "fov_deg"}) {
        json d = minimal();
        d["camera"].erase(key);
        expect_error(d, {(std::string("camera.") + key).c_str(), "missing"});
    }
    json d = minimal();
    d["camera"]["projection"] = "parallel";
    expect_error(d, {"camera.view_height", "missing"});
    d = minimal();
    d["lut"].erase("points");
    expect_error(d, {"lut.points", "missing"});
    d = minimal();
    d["volume"].erase("dims");
    expect_error(d, {"volume.dims", "missing"});
}

TEST(Scene, UnknownKeysAreErrors)
{
    json d = minimal();
    d["colour"] = 1;
    expect_error(d, {"colour", "unknown key"});
    d = minimal();
    d["camera"]["fov"] = 30;
    expect_error(d, {"camera.fov", "unknown key", "fov_deg"});
    d = minimal();
    d["shading"] = {{"phong", true}};
    expect_error(d, {"shading.phong", "unknown key"});
}

TEST(Scene, NonFiniteNumbersAreErrors)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    json d = minimal();
    d["camera"]["eye"][1] = nan;
    expect_error(d, {"camera.eye[1]", "finite"});
    d = minimal();
    d["camera"]["fov_deg"] = inf;
    expect_error(d, {"camera.fov_deg", "finite"});
    d = minimal();
    d["lut"]["points"][1][4] = nan;
    expect_error(d, {"lut.points[1][4]", "finite"});
    d = minimal();
    d["background"] = {0, nan, 0};
    expect_error(d, {"background[1]", "finite"});
}

// Finite in double but not in the float32 the machine takes: refused where read, with the key
// and the value (it used to reach the driver as infinity, refused after the upload unnamed).
TEST(Scene, NumbersBeyondFloatAreErrorsNamingKeyAndValue)
{
    json d = minimal();
    d["lut"]["points"][1][1] = 1e300;
    expect_error(d, {"lut.points[1][1]", "float's range", "1e+300"});
    d = minimal();
    d["camera"]["eye"][0] = -1e39;
    expect_error(d, {"camera.eye[0]", "float's range"});
    d = minimal();
    d["volume"]["spacing"] = {1, 1e308, 1.5};
    expect_error(d, {"volume.spacing[1]", "float's range"});
    d = minimal();
    d["volume"]["spacing"] = {1, 1e-50, 1.5}; // 0 as float32
    expect_error(d, {"volume.spacing", "> 0 (as float32)"});
    d = minimal();
    d["lut"]["points"][1][1] = 3e38; // the largest floats stay numbers
    EXPECT_NO_THROW(rv::host::parse_scene(d, ".", "scene"));
}

TEST(Scene, NaNInTheFileTextIsAParseErrorWithItsPosition)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::string path =
        (dir / ("rv_scene_nan_" + std::to_string(::getpid()) + ".json")).string();
    std::string text = minimal().dump(1);
    text.replace(text.find("30"), 2, "NaN");
    std::ofstream(path) << text;
    try {
        load_scene(path);
        ADD_FAILURE() << "NaN accepted";
    } catch (const scene_error& e) {
        EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

TEST(Scene, CameraProblemsAreNamed)
{
    json d = minimal();
    d["camera"]["up"] = {0, 0.5, 23}; // parallel to center - eye = (0, 0.5, 23)
    expect_error(d, {"camera.up", "parallel"});
    d["camera"]["up"] = {0, 1.0, 46.0000001}; // nearly
    expect_error(d, {"camera.up", "parallel"});
    d = minimal();
    d["camera"]["up"] = {0, 0, 0};
    expect_error(d, {"camera.up", "zero"});
    d = minimal();
    d["camera"]["center"] = {2, 2, -20};
    expect_error(d, {"camera.center", "same point"});
    for (double fov : {0.0, 180.0, -5.0, 200.0}) {
        d = minimal();
        d["camera"]["fov_deg"] = fov;
        expect_error(d, {"camera.fov_deg", "(0, 180)"});
    }
    d = minimal();
    d["camera"]["width"] = 8193;
    expect_error(d, {"camera.width", "1..8192"});
    d = minimal();
    d["camera"]["height"] = 0;
    expect_error(d, {"camera.height", "1..8192"});
    d = minimal();
    d["camera"]["width"] = 64.5;
    expect_error(d, {"camera.width", "integer"});
    d = minimal();
    d["camera"]["projection"] = "fisheye";
    expect_error(d, {"camera.projection", "fisheye"});
    d = minimal();
    d["camera"]["projection"] = "parallel";
    d["camera"]["view_height"] = 0;
    expect_error(d, {"camera.view_height", "> 0"});
}

TEST(Scene, OtherProblemsAreNamed)
{
    json d = minimal();
    d["lut"]["index"] = "interpolated"; // the default model is discrete
    expect_error(d, {"lut.index", "continuous"});
    d = minimal();
    d["mode"] = "raytrace";
    expect_error(d, {"raytrace", "delta"});
    d["raytrace"] = {{"delta", 0}};
    expect_error(d, {"raytrace.delta", "> 0"});
    d["raytrace"] = {{"delta", 50}, {"max_bounces", 8}};
    expect_error(d, {"raytrace.max_bounces"});
    d["raytrace"] = {{"delta", 50}, {"reflect", 0.5}};
    expect_error(d, {"raytrace.reflect", "fixed"});
    d["raytrace"] = {{"delta", 50}, {"weighting", "fixed"}, {"reflect", 0.5}, {"transmit", 0.7}};
    expect_error(d, {"raytrace.transmit", "<= 1"});
    d["raytrace"] = {{"delta", 50}, {"weighting", "phong"}};
    expect_error(d, {"raytrace.weighting", "phong"});
    d["raytrace"] = {{"delta", 50}, {"bounce", 2}};
    expect_error(d, {"raytrace", "bounce"});
    d["raytrace"] = {{"delta", 50}, {"normals", "phong"}};
    expect_error(d, {"raytrace.normals", "phong"});
    d["raytrace"] = {{"delta", 50}, {"supersample", 5}};
    expect_error(d, {"raytrace.supersample"});
    d["raytrace"] = {{"delta", 50}, {"supersample", 0}};
    expect_error(d, {"raytrace.supersample"});
    d["raytrace"] = {{"delta", 50}, {"supersample", 4}};
    d["camera"]["width"] = 1024;
    expect_error(d, {"raytrace.supersample 4", "16384 primary rays a row", "8192"});
    d["camera"]["width"] = 512;
    EXPECT_NO_THROW(parse_scene(d, "/", "s.json")) << "512 x 16 = 8192: the widest row";
    d["raytrace"] = {{"delta", 50}};
    d["model"] = "continuous";
    expect_error(d, {"model", "discrete"});
    d.erase("model");
    d["shading"] = {{"depth_gradient", true}};
    expect_error(d, {"shading.depth_gradient", "no shading"});
    d = minimal();
    d["raytrace"] = {{"delta", 50}};
    expect_error(d, {"raytrace", "mode"});
    d = minimal();
    d["model"] = "voxel";
    expect_error(d, {"model", "voxel"});
    d = minimal();
    d["volume"]["type"] = "float32";
    expect_error(d, {"volume.type", "float32"});
    d = minimal();
    d["volume"]["dims"] = {4, 5, 513};
    expect_error(d, {"volume.dims", "512 nodes", "--dims 4 5 513 --type uint8"});
    d = minimal();
    d["volume"]["phantom"] = "shepp-logan";
    expect_error(d, {"volume", "either"});
    d = minimal();
    d["lut"]["points"] = {{0, 0, 0, 0, 0}, {0, 1, 1, 1, 1}};
    expect_error(d, {"lut.points[1]", "increase"});
    d = minimal();
    d["lut"]["points"] = {{0, 0, 0, 0, 1.5}};
    expect_error(d, {"lut.points[0]", "opacity"});
    d = minimal();
    d["lut"]["points"] = {{0, 0, 0}};
    expect_error(d, {"lut.points[0]", "[value, r, g, b, opacity]"});
    d = minimal();
    d["lut"]["points"] = json::array();
    expect_error(d, {"lut.points", "non-empty"});
    d = minimal();
    d["shading"] = {{"depth_gradient", "yes"}};
    expect_error(d, {"shading.depth_gradient", "true or false"});
    d = minimal();
    d["background"] = {0, 1};
    expect_error(d, {"background", "3 numbers"});
    expect_error(json::array(), {"must be an object"});
    d = minimal();
    d["timing"] = {{"dram_access_ns", 0}};
    expect_error(d, {"timing.dram_access_ns", "ns"});
    d = minimal();
    d["timing"] = {{"layout", "burst"}};
    expect_error(d, {"timing.layout", "burst"});
    d = minimal();
    d["timing"] = {{"cas_ns", 20}};
    expect_error(d, {"timing.cas_ns", "unknown key"});
    d = minimal();
    d["vmu"] = {{"memory", "interleaved"}};
    expect_error(d, {"vmu.memory", "interleaved"});
}

// What ray tracing cannot be combined with: the driver's rv_check_mode decides and gives the
// reason, the scene names its own key for the field.
TEST(Scene, RayTracingExclusionsNameTheSceneKeyWithTheDriversReason)
{
    json d = minimal();
    d["mode"] = "raytrace";
    d["raytrace"] = {{"delta", 50}};
    const std::pair<const char*, json> cases[] = {
        {"vmu.sampling", {{"vmu", {{"sampling", "equal-step"}}}}},
        {"vmu.memory", {{"vmu", {{"memory", "skewed"}}}}},
        {"vmu.count_bank_loads", {{"vmu", {{"count_bank_loads", true}}}}},
        {"datapath.precision", {{"datapath", {{"precision", "fixed16"}}}}},
        {"cross_section", {{"cross_section", {{"point", {1, 1, 1}}, {"normal", {0, 0, 1}}}}}}};
    for (const auto& [key, extra] : cases) {
        json e = d;
        e.update(extra);
        rv_mode mode{};
        rv_section section{};
        const char* field = nullptr;
        const char* reason = nullptr;
        mode.raytrace = 1;
        if (extra.contains("vmu")) {
            const json& v = extra["vmu"];
            if (v.contains("sampling")) mode.sampling = RV_SAMPLING_EQUAL_STEP;
            if (v.contains("memory")) mode.memory = RV_MEMORY_SKEWED;
            if (v.contains("count_bank_loads")) mode.count_bank_loads = 1;
        }
        if (extra.contains("datapath")) mode.precision = RV_PRECISION_FIXED16;
        section.enabled = extra.contains("cross_section") ? 1 : 0;
        ASSERT_EQ(rv_check_mode(&mode, &section, &field, &reason), RV_ERR_UNSUPPORTED) << key;
        expect_error(e, {(std::string("s.json: ") + key + ": ").c_str(), reason});
    }
    // Without ray tracing each of them is a valid scene.
    for (const auto& [key, extra] : cases) {
        json e = minimal();
        e.update(extra);
        EXPECT_NO_THROW(parse_scene(e, "/data", "s.json")) << key;
    }
}

TEST(Scene, LutPointsAreSampledAtEveryIntegerValue)
{
    json d = minimal();
    d["lut"]["points"] = {
        {10, 0, 0, 0, 0, 1.0}, {20, 1, 0.5, 0, 1, 2.0}, {30, 1, 0.5, 0, 0.5, 1.0}};
    const scene s = parse_scene(d, "/", "s.json");
    volume v8;
    v8.voxel_bytes = 1;
    const auto lut = build_lut(s, v8);
    ASSERT_EQ(lut.size(), 256u);
    EXPECT_EQ(lut[0].opacity, 0.0f); // clamped below the first point
    EXPECT_EQ(lut[10].opacity, 0.0f);
    EXPECT_FLOAT_EQ(lut[15].opacity, 0.5f);
    EXPECT_FLOAT_EQ(lut[15].g, 0.25f);
    EXPECT_FLOAT_EQ(lut[15].refractive_index, 1.5f);
    EXPECT_EQ(lut[20].opacity, 1.0f);
    EXPECT_FLOAT_EQ(lut[25].opacity, 0.75f);
    EXPECT_EQ(lut[255].opacity, 0.5f); // clamped above the last point
    // int16 data: the file's value v sits at index v + 32768.
    json d16 = minimal();
    d16["lut"]["points"] = {{-1000, 0, 0, 0, 0}, {1000, 1, 1, 1, 1}};
    volume v16;
    v16.voxel_bytes = 2;
    v16.value_offset = 32768;
    const auto lut16 = build_lut(parse_scene(d16, "/", "s.json"), v16);
    ASSERT_EQ(lut16.size(), 65536u);
    EXPECT_EQ(lut16[32768 - 1000].opacity, 0.0f);
    EXPECT_FLOAT_EQ(lut16[32768].opacity, 0.5f);
    EXPECT_EQ(lut16[32768 + 1000].opacity, 1.0f);
}

TEST(Scene, WindowedLutPointsStayInTheDataUnits)
{
    json d = minimal();
    d["volume"]["window"] = {-1000, 1000};
    d["lut"]["points"] = {{-1000, 0, 0, 0, 0}, {1000, 1, 1, 1, 1}};
    const scene s = parse_scene(d, "/", "s.json");
    EXPECT_EQ(s.window, scene::window_mode::given);
    volume w; // what apply_window gives: 256 indices spanning -1000..1000
    w.voxel_bytes = 1;
    w.slope = 2000.0 / 255;
    w.intercept = -1000;
    const auto lut = build_lut(s, w);
    ASSERT_EQ(lut.size(), 256u);
    EXPECT_FLOAT_EQ(lut[0].opacity, 0.0f);
    EXPECT_FLOAT_EQ(lut[255].opacity, 1.0f);
    EXPECT_NEAR(lut[128].opacity, (128 * 2000.0 / 255) / 2000.0, 1e-6);
    d["volume"]["window"] = "auto";
    EXPECT_EQ(parse_scene(d, "/", "s.json").window, scene::window_mode::automatic);
    d["volume"]["window"] = {10, 10};
    expect_error(d, {"volume.window", "above"});
    d["volume"]["window"] = "wide";
    expect_error(d, {"volume.window", "auto"});
}

TEST(Scene, TheDefaultSceneIsValid)
{
    const scene s = parse_scene(default_scene_json(), ".", "default");
    EXPECT_EQ(s.mode.model, RV_CONTINUOUS);
    EXPECT_EQ(s.view.projection, RV_PERSPECTIVE);
    EXPECT_EQ(s.view.width, 512u);
    EXPECT_EQ(s.dims, (std::array<uint32_t, 3>{256, 256, 256}));
}

// Each mode's names: one table, read both ways; every name parses to its value and every value
// is reported under its first name.
TEST(Scene, ModeNamesReadBothWays)
{
    auto round_trip = [](const auto& table) {
        for (const auto& entry : table) {
            ASSERT_TRUE(value_of(table, entry.name).has_value()) << entry.name;
            EXPECT_EQ(*value_of(table, entry.name), entry.value) << entry.name;
            EXPECT_EQ(value_of(table, name_of(table, entry.value)), entry.value) << entry.name;
        }
        EXPECT_FALSE(value_of(table, "no-such-name").has_value());
    };
    round_trip(k_model_names);
    round_trip(k_projection_names);
    round_trip(k_lut_index_names);
    round_trip(k_precision_names);
    round_trip(k_memory_names);
    round_trip(k_sampling_names);
    round_trip(k_layout_names);
    round_trip(k_weighting_names);
    EXPECT_STREQ(name_of(k_lut_index_names, RV_INDEX_VALUE), "value") << "not \"interpolated\"";
    EXPECT_STREQ(name_of(k_layout_names, RV_LAYOUT_PAGE_ROW), "page-row");
    EXPECT_EQ(name_list(k_precision_names), "float, fixed8, fixed12, fixed16");
    json d = minimal();
    d["datapath"] = {{"precision", "fixed12"}};
    d["vmu"] = {{"memory", "slices"}, {"sampling", "equal-step"}};
    d["timing"] = {{"layout", "random"}};
    const scene s = parse_scene(d, "/data", "s.json");
    EXPECT_EQ(s.mode.precision, RV_PRECISION_FIXED12);
    EXPECT_EQ(s.mode.memory, RV_MEMORY_SLICES);
    EXPECT_EQ(s.mode.sampling, RV_SAMPLING_EQUAL_STEP);
    EXPECT_EQ(s.timing.layout, RV_LAYOUT_RANDOM);
    d["vmu"]["memory"] = "quad";
    expect_error(d, {"vmu.memory", "\"quad\" is not one of triple, skewed, slices"});
}

} // namespace
