// SPDX-License-Identifier: MIT
// A DICOM folder is a volume wherever a file is (issue 15): a scene's "file", `info` and
// `resample`; the series by "series" or --series; the raw-file options refused on a folder.
#include "support/dicom_writer.h"

#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

// A 24 x 20 x 16 CT of a bone ball (700 HU) in soft tissue (40 HU), air (-1000 HU) outside a
// cylinder, as int16 with the usual intercept of -1024; 0.8 mm pixels, 1.25 mm slices.
void write_ct_ball(const fs::path& dir, const std::string& uid)
{
    fs::create_directories(dir);
    for (uint32_t z = 0; z < 16; ++z) {
        rv::test::dicom_slice d;
        d.columns = 24;
        d.rows = 20;
        d.pixel_spacing = {0.8, 0.8};
        d.position = {-9.6, -8.0, 100.0 + 1.25 * z};
        d.intercept = -1024;
        d.series_uid = uid;
        for (uint32_t y = 0; y < 20; ++y)
            for (uint32_t x = 0; x < 24; ++x) {
                const double dx = (x - 11.5) * 0.8, dy = (y - 9.5) * 0.8, dz = (z - 7.5) * 1.25;
                const double hu = dx * dx + dy * dy + dz * dz < 36 ? 700
                                  : dx * dx + dy * dy < 64         ? 40
                                                                   : -1000;
                d.pixels.push_back(static_cast<int16_t>(hu + 1024));
            }
        rv::test::write_dicom_slice((dir / ("slice" + std::to_string(15 - z) + ".dcm")).string(),
                                    d);
    }
}

json scene_of(const std::string& file)
{
    json s = json::parse(
        R"({"model": "continuous", "camera": {"eye": [60, -30, 30], "center": [12, 10, 8],
        "up": [0, 0, 1], "fov_deg": 40, "width": 24, "height": 20}})");
    s["volume"] = {{"file", file}, {"window", {-1000, 1000}}};
    s["lut"] = "ct-bone";
    return s;
}

TEST_F(Cli, ADicomFolderIsAVolumeInScenesInfoAndResample)
{
    write_ct_ball(m_dir / "ct", "1.2.826.0.1.3680043.2.1125.21");
    ASSERT_EQ(run("info " + path("ct")), 0) << m_err;
    const json info = json::parse(stdout_text());
    EXPECT_EQ(info["format"], "dicom");
    EXPECT_EQ(info["dims"], json({24, 20, 16}));
    EXPECT_EQ(info["spacing"], json({0.8, 0.8, 1.25}));
    EXPECT_EQ(info["value_range"], json({-1000.0, 700.0}));
    EXPECT_EQ(info["series"], "1.2.826.0.1.3680043.2.1125.21");

    // Rendered from the folder, and from the NRRD resample writes of it: the same picture.
    ASSERT_EQ(run("resample " + path("ct") + " -o " + path("ct.nrrd")), 0) << m_err;
    const std::string from_folder = write_scene("dicom.json", scene_of("ct").dump());
    const std::string from_nrrd = write_scene("nrrd.json", scene_of("ct.nrrd").dump());
    ASSERT_EQ(run("render " + from_folder + " -o " + path("a.exr")), 0) << m_err;
    ASSERT_EQ(run("render " + from_nrrd + " -o " + path("b.exr")), 0) << m_err;
    ASSERT_EQ(run("compare " + path("a.exr") + " " + path("b.exr")), 0) << m_err;
    EXPECT_EQ(json::parse(stdout_text())["overall"]["max_abs"], 0.0) << stdout_text();
    // ... and not an empty one: the bone ball shows.
    json empty = scene_of("ct");
    empty["volume"]["window"] = {1000, 2000};
    ASSERT_EQ(run("render " + write_scene("e.json", empty.dump()) + " -o " + path("e.exr")), 0)
        << m_err;
    ASSERT_EQ(run("compare " + path("a.exr") + " " + path("e.exr")), 0) << m_err;
    EXPECT_GT(json::parse(stdout_text())["overall"]["max_abs"], 0.1) << stdout_text();
}

TEST_F(Cli, ADicomFolderWithTwoSeriesIsChosenByUid)
{
    write_ct_ball(m_dir / "two", "1.2.826.0.1.3680043.2.1125.31");
    write_ct_ball(m_dir / "two" / "x", "unused"); // a sub-folder: not searched
    rv::test::dicom_slice other;
    other.pixels.assign(12, 0);
    other.series_uid = "1.2.826.0.1.3680043.2.1125.32";
    rv::test::write_dicom_slice(path("two/scout.dcm"), other);
    EXPECT_EQ(run("info " + path("two")), 1);
    EXPECT_NE(m_err.find("holds 2 series"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("--series"), std::string::npos) << m_err;
    ASSERT_EQ(run("info " + path("two") + " --series 1.2.826.0.1.3680043.2.1125.32"), 0) << m_err;
    EXPECT_EQ(json::parse(stdout_text())["dims"], json({4, 3, 1}));

    json s = scene_of("two");
    const std::string no_uid = write_scene("s.json", s.dump());
    expect_failure(no_uid, "holds 2 series");
    s["volume"]["series"] = "1.2.826.0.1.3680043.2.1125.31";
    ASSERT_EQ(run("render " + write_scene("s2.json", s.dump()) + " -o " + path("a.exr")), 0)
        << m_err;
}

TEST_F(Cli, RawFileOptionsAndSeriesAreRefusedWhereTheyDoNotApply)
{
    write_ct_ball(m_dir / "ct", "1.2.826.0.1.3680043.2.1125.41");
    EXPECT_EQ(run("info " + path("ct") + " --dims 24 20 16 --type int16"), 1);
    EXPECT_NE(m_err.find("is a folder (a DICOM series)"), std::string::npos) << m_err;
    ASSERT_EQ(run("resample " + path("ct") + " -o " + path("ct.nrrd")), 0) << m_err;
    EXPECT_EQ(run("info " + path("ct.nrrd") + " --series 1.2"), 1);
    EXPECT_NE(m_err.find("--series chooses a DICOM series in a folder"), std::string::npos)
        << m_err;
    json s = scene_of("ct.nrrd");
    s["volume"]["series"] = "1.2";
    expect_failure(write_scene("s.json", s.dump()), "not a folder");
    s = scene_of("ct");
    s["volume"]["dims"] = {24, 20, 16};
    expect_failure(write_scene("d.json", s.dump()), "files give dims and type");
    fs::create_directories(m_dir / "empty");
    EXPECT_EQ(run("info " + path("empty")), 1);
    EXPECT_NE(m_err.find("none of its 0 files is a DICOM image"), std::string::npos) << m_err;
}

} // namespace
} // namespace rv_test_cli
