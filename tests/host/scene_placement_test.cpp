// SPDX-License-Identifier: MIT
// Camera helpers (issue 15): "fit" frames the volume, named views look from the patient's
// sides, azimuth and elevation turn about the centre; every corner of the volume projects into
// the image, and the framing is tight (the sphere nearly fills the narrower side).
#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scene.h"

namespace {

using namespace rv::host;
using nlohmann::json;

json with_camera(const json& camera)
{
    json d = json::parse(R"({
        "volume": {"phantom": "shepp-logan", "dims": [64, 32, 16]},
        "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 1, 1, 1]]}
    })");
    d["volume"]["spacing"] = {1.0, 1.0, 2.0};
    d["camera"] = camera;
    return d;
}

scene placed(const json& camera)
{
    scene s = parse_scene(with_camera(camera), ".", "s.json");
    place_camera(s, {64, 32, 16});
    return s;
}

glm::dvec3 vec(const float v[3])
{
    return {v[0], v[1], v[2]};
}

// The largest |screen coordinate| of the volume's corners, as a fraction of the image's half
// width or height (whichever is reached first): <= 1 when every corner is in the image.
double corner_extent(const scene& s)
{
    const rv_view& v = s.view;
    const glm::dvec3 eye = vec(v.eye), f = glm::normalize(vec(v.center) - eye);
    const glm::dvec3 r = glm::normalize(glm::cross(f, vec(v.up))), u = glm::cross(r, f);
    const double aspect = static_cast<double>(v.width) / v.height;
    const double t = std::tan(v.fov_deg * 3.14159265358979323846 / 360);
    double worst = 0;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p((c & 1) ? 64 : 0, (c & 2) ? 32 : 0, (c & 4) ? 32 : 0); // z: 16 x 2
        const glm::dvec3 q = p - eye;
        double x, y;
        if (v.projection == RV_PERSPECTIVE) {
            EXPECT_GT(glm::dot(q, f), 0) << "the corner is in front of the eye";
            x = glm::dot(q, r) / glm::dot(q, f) / (t * aspect);
            y = glm::dot(q, u) / glm::dot(q, f) / t;
        } else {
            x = glm::dot(q - glm::dot(q, f) * f, r) / (0.5 * v.view_height * aspect);
            y = glm::dot(q, u) / (0.5 * v.view_height);
        }
        worst = std::max({worst, std::fabs(x), std::fabs(y)});
    }
    return worst;
}

TEST(CameraPlacement, FitFramesTheVolumeInBothProjectionsAndAspects)
{
    for (const char* projection : {"perspective", "parallel"}) {
        for (const auto& [w, h] : {std::pair{64, 48}, std::pair{48, 96}}) {
            const scene s = placed({{"projection", projection},
                                    {"eye", {200, -100, 80}},
                                    {"center", {0, 0, 0}},
                                    {"up", {0, 0, 1}},
                                    {"fov_deg", 30},
                                    {"width", w},
                                    {"height", h},
                                    {"fit", true}});
            const double e = corner_extent(s);
            EXPECT_LE(e, 1.0) << projection << " " << w << "x" << h << ": a corner is outside";
            EXPECT_GT(e, 0.5) << projection << " " << w << "x" << h << ": framed too loosely";
            // The volume's centre (64, 32, 32) / 2, and the scene's direction kept.
            EXPECT_EQ(vec(s.view.center), glm::dvec3(32, 16, 16));
            const glm::dvec3 d = glm::normalize(vec(s.view.eye) - vec(s.view.center));
            EXPECT_NEAR(glm::dot(d, glm::normalize(glm::dvec3(200, -100, 80))), 1.0, 1e-6);
        }
    }
}

TEST(CameraPlacement, NamedViewsLookFromThePatientsSides)
{
    struct expected {
        const char* view;
        glm::dvec3 from, up;
    };
    for (const expected& x :
         {expected{"anterior", {0, -1, 0}, {0, 0, 1}}, expected{"posterior", {0, 1, 0}, {0, 0, 1}},
          expected{"left", {1, 0, 0}, {0, 0, 1}}, expected{"right", {-1, 0, 0}, {0, 0, 1}},
          expected{"superior", {0, 0, 1}, {0, -1, 0}},
          expected{"inferior", {0, 0, -1}, {0, -1, 0}}}) {
        const scene s = placed({{"view", x.view}, {"fov_deg", 40}, {"width", 32}, {"height", 32}});
        const glm::dvec3 d = glm::normalize(vec(s.view.eye) - vec(s.view.center));
        EXPECT_NEAR(glm::length(d - x.from), 0, 1e-6) << x.view;
        EXPECT_NEAR(glm::length(vec(s.view.up) - x.up), 0, 1e-6) << x.view;
        EXPECT_LE(corner_extent(s), 1.0) << x.view << ": without a distance it frames the volume";
    }
}

TEST(CameraPlacement, AzimuthElevationAndDistanceAboutTheCentre)
{
    const scene s = placed({{"azimuth", 90},
                            {"elevation", 30},
                            {"distance", 100},
                            {"center", {10, 10, 10}},
                            {"fov_deg", 40},
                            {"width", 32},
                            {"height", 32}});
    const glm::dvec3 c = vec(s.view.center);
    EXPECT_EQ(c, glm::dvec3(10, 10, 10)) << "a centre of its own is kept without fit";
    const glm::dvec3 e = vec(s.view.eye) - c;
    EXPECT_NEAR(glm::length(e), 100, 1e-4);
    EXPECT_NEAR(e.x, 100 * std::cos(30 * 3.14159265358979323846 / 180), 1e-4) << "the left side";
    EXPECT_NEAR(e.y, 0, 1e-4);
    EXPECT_NEAR(e.z, 50, 1e-4) << "30 degrees up";
    EXPECT_NEAR(glm::dot(glm::normalize(e), vec(s.view.up)), 0, 1e-6) << "up is on the screen";
    // Azimuth 0, elevation 0 is the anterior view.
    const scene a = placed({{"azimuth", 0}, {"fov_deg", 40}, {"width", 32}, {"height", 32}});
    const scene b = placed({{"view", "anterior"}, {"fov_deg", 40}, {"width", 32}, {"height", 32}});
    EXPECT_NEAR(glm::length(vec(a.view.eye) - vec(b.view.eye)), 0, 1e-3);
}

TEST(CameraPlacement, ConflictsAreNamed)
{
    auto fails = [](const json& camera, const std::string& needle) {
        try {
            parse_scene(with_camera(camera), ".", "s.json");
            ADD_FAILURE() << "accepted: " << camera.dump();
        } catch (const scene_error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    const json base = {{"fov_deg", 40}, {"width", 32}, {"height", 32}};
    json c = base;
    c["view"] = "sideways";
    fails(c, "camera.view: \"sideways\" is not one of \"anterior\"");
    c = base;
    c["view"] = "left";
    c["eye"] = {1, 2, 3};
    fails(c, "camera.eye: remove it");
    c = base;
    c["view"] = "left";
    c["azimuth"] = 10;
    fails(c, "not both");
    c = base;
    c["azimuth"] = 10;
    c["distance"] = -1;
    fails(c, "camera.distance: must be > 0");
    c = base;
    c["elevation"] = 90;
    fails(c, "camera.elevation");
    c = base;
    c["distance"] = 5;
    fails(c, "needs \"view\" or \"azimuth\"");
}

// A spacing within float's range can still put a placed eye beyond it (issue 18, item 5): the
// placement refuses it, naming the volume and what to change, before anything is uploaded (the
// driver's own refusal, after the upload, named neither). Every kind of placement, both
// projections; within range the same volume places a finite camera.
TEST(CameraPlacement, AnEyeThePlacementWouldPutBeyondFloatIsRefused)
{
    const std::vector<json> cameras = {
        {{"fit", true}, {"eye", {0, -1, 0}}, {"center", {0, 0, 0}}, {"up", {0, 0, 1}}},
        {{"view", "left"}},
        {{"azimuth", 30}, {"elevation", 10}},
        {{"view", "superior"}, {"projection", "parallel"}, {"view_height", 1}},
    };
    for (const json& placement : cameras) {
        SCOPED_TRACE(placement.dump());
        json camera = placement;
        camera["fov_deg"] = 30;
        camera["width"] = camera["height"] = 16;
        json d = with_camera(camera);
        d["volume"]["spacing"] = {1.0, 3e38, 1.0};
        scene s = parse_scene(d, ".", "s.json");
        try {
            place_camera(s, {64, 32, 16});
            ADD_FAILURE() << "placed an eye at " << s.view.eye[0] << ", " << s.view.eye[1];
        } catch (const scene_error& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("camera: placed about the volume (64 x 32 x 16 voxels of spacing 1, "
                             "3e+38, 1)"),
                      std::string::npos)
                << m;
            EXPECT_NE(m.find("beyond float's range"), std::string::npos) << m;
        }
        d["volume"]["spacing"] = {1.0, 1e30, 1.0};
        scene ok = parse_scene(d, ".", "s.json");
        place_camera(ok, {64, 32, 16});
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(std::isfinite(ok.view.eye[i]) && std::isfinite(ok.view.center[i]));
        }
    }
}

} // namespace
