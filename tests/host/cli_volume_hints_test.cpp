// SPDX-License-Identifier: MIT
// Volumes too large for the machine, and the raw-file options (issue 15, defect 8): a raw file
// above 512 gets a resample command line that works as given; resample halves only while a
// side is above 512; --dims on a file with a header of its own is refused.
#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

TEST_F(Cli, TheResampleHintForARawFileWorksAsGiven)
{
    const std::string raw = path("big.raw");
    std::ofstream(raw, std::ios::binary) << std::string(600 * 2 * 2, '\x05');
    json s = small_scene();
    s["volume"] = {{"file", raw}, {"dims", {600, 2, 2}}, {"type", "uint8"}};
    const std::string scene = write_scene("big.json", s.dump());
    EXPECT_EQ(run("render " + scene + " -o " + path("a.exr")), 1);
    const std::string marker = "`revolver resample ";
    const size_t at = m_err.find(marker);
    ASSERT_NE(at, std::string::npos) << "a hint: " << m_err;
    std::string hint = m_err.substr(at + 1, m_err.find('`', at + 1) - at - 1);
    hint.replace(hint.find("OUT.nrrd"), 8, path("half.nrrd"));
    EXPECT_EQ(run(hint.substr(std::string("revolver ").size())), 0) << hint << ": " << m_err;
    ASSERT_EQ(run("info " + path("half.nrrd")), 0) << m_err;
    std::ifstream out(path("stdout.txt"));
    EXPECT_EQ(json::parse(out)["dims"], json({300, 1, 1}));
}

TEST_F(Cli, ResampleLeavesAVolumeThatFitsAsItIs)
{
    const std::string raw = path("v.raw");
    std::ofstream(raw, std::ios::binary) << std::string(8 * 4 * 2, '\x07');
    ASSERT_EQ(run("resample " + raw + " --dims 8 4 2 --type uint8 -o " + path("v.nrrd")), 0)
        << m_err;
    std::ifstream out(path("stdout.txt"));
    const json r = json::parse(out);
    EXPECT_EQ(r["output_dims"], json({8, 4, 2})) << "it was halved to 4 2 1 before";
    EXPECT_EQ(r["halvings"], 0);
}

// A float volume halved keeps its values (written as float data, not as 16-bit codes).
TEST_F(Cli, ResampleKeepsTheUnitsOfAWideVolume)
{
    std::string data;
    for (int i = 0; i < 4 * 2 * 2; ++i) {
        const float v = i < 8 ? -1000.5f : 250.25f; // two x-halves of different values
        data.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    std::ofstream(path("f.nrrd"), std::ios::binary)
        << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 2 2\nencoding: raw\nendian: little\n\n"
        << data;
    ASSERT_EQ(run("resample " + path("f.nrrd") + " -o " + path("h.nrrd")), 0) << m_err;
    ASSERT_EQ(run("info " + path("h.nrrd")), 0) << m_err;
    std::ifstream out(path("stdout.txt"));
    const json info = json::parse(out);
    EXPECT_EQ(info["dims"], json({4, 2, 2})) << "it fits: written as it is";
    EXPECT_NEAR(info["value_range"][0].get<double>(), -1000.5, 0.02);
    EXPECT_NEAR(info["value_range"][1].get<double>(), 250.25, 0.02);
}

TEST_F(Cli, RawOptionsOnAFileWithAHeaderAreRefused)
{
    const std::string raw = path("v.raw");
    std::ofstream(raw, std::ios::binary) << std::string(8, '\x07');
    ASSERT_EQ(run("resample " + raw + " --dims 2 2 2 --type uint8 -o " + path("v.nrrd")), 0);
    EXPECT_EQ(run("info " + path("v.nrrd") + " --dims 2 2 2 --type uint8"), 1);
    EXPECT_NE(m_err.find("is a nrrd file with a header of its own"), std::string::npos) << m_err;
    EXPECT_EQ(run("resample " + path("v.nrrd") + " --dims 2 2 2 --type uint8 -o " + path("w.nrrd")),
              1);
    EXPECT_FALSE(fs::exists(path("w.nrrd")));
}

} // namespace
} // namespace rv_test_cli
