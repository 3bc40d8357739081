// SPDX-License-Identifier: MIT
// The commands' outputs (issue 15, defects 1, 4, 7 and 9): every output path is checked before
// anything is written, so a bad one (a folder, a file given twice, an EXR named .png) fails with
// the user's path in the message and leaves every earlier file as it was; a missing folder is
// created.
#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

class CliOutputs : public Cli {
protected:
    // No file other than `keep` and the scene is left in the folder, and old.exr is unchanged.
    void expect_untouched(const std::string& keep)
    {
        EXPECT_EQ(read_text(path("old.exr")), "old") << "an earlier file was replaced";
        for (const auto& entry : fs::directory_iterator(m_dir)) {
            const std::string name = entry.path().filename().string();
            const bool known = name == "old.exr" || name == "s.json" || name == keep ||
                               name == "stdout.txt" || name == "stderr.txt";
            EXPECT_TRUE(known) << "left behind: " << name;
        }
    }
};

TEST_F(CliOutputs, AnOutputThatIsAFolderReplacesNothing)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    std::ofstream(path("old.exr")) << "old";
    fs::create_directories(path("outdir"));
    for (const std::string flag : {"--png", "--report", "--trace"}) {
        EXPECT_EQ(
            run("render " + scene + " -o " + path("old.exr") + " " + flag + " " + path("outdir")),
            1)
            << flag;
        EXPECT_NE(m_err.find("cannot write " + path("outdir") + ": it is a folder"),
                  std::string::npos)
            << flag << ": " << m_err;
        EXPECT_EQ(m_err.find(".partial"), std::string::npos) << "names the user's path: " << m_err;
        expect_untouched("outdir");
    }
}

TEST_F(CliOutputs, OneFileForTwoOutputsAndAnExrNamedPngAreRefused)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    std::ofstream(path("old.exr")) << "old";
    EXPECT_EQ(run("render " + scene + " -o " + path("a.exr") + " --report " + path("x.json") +
                  " --trace " + path("x.json")),
              1);
    EXPECT_NE(m_err.find("is given for two outputs"), std::string::npos) << m_err;
    expect_untouched("");
    EXPECT_EQ(run("render " + scene + " -o " + path("a.png")), 1);
    EXPECT_NE(m_err.find("must end in .exr"), std::string::npos) << m_err;
    expect_untouched("");
    EXPECT_EQ(run("reference " + scene + " -o " + path("old.exr") + " --png " + path("outdir")), 0)
        << "a PNG path need not exist yet: " << m_err;
}

// Replacing several outputs keeps links to the earlier files until every rename is done; a file
// of the user's own with the link's name is not touched.
TEST_F(CliOutputs, ReplacingSeveralOutputsLeavesTheUsersOtherFilesAlone)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    std::ofstream(path("old.exr")) << "old";
    std::ofstream(path("old.exr.replaced")) << "mine";
    ASSERT_EQ(run("render " + scene + " -o " + path("old.exr") + " --png " + path("old.png")), 0)
        << m_err;
    EXPECT_NE(read_text(path("old.exr")), "old") << "replaced by the render";
    EXPECT_EQ(read_text(path("old.exr.replaced")), "mine");
    EXPECT_FALSE(fs::exists(path("old.exr.replaced.1"))) << "the link is gone after the commit";
}

TEST_F(CliOutputs, AMissingOutputFolderIsCreated)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    // The default -o (out/default.exr) from a folder without out/: made, not refused.
    const std::string cmd = "cd " + m_dir.string() + " && " + RV_REVOLVER_EXE + " render " + scene +
                            " --png only.png > /dev/null 2> err.txt";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << read_text(m_dir / "err.txt");
    EXPECT_TRUE(fs::exists(m_dir / "out" / "default.exr"));
    EXPECT_TRUE(fs::exists(m_dir / "only.png"));
    EXPECT_EQ(run("render " + scene + " -o " + path("a/b/c.exr")), 0) << m_err;
    EXPECT_TRUE(fs::exists(path("a/b/c.exr")));
    // A folder that cannot be made (a file in the way) is refused before the render.
    std::ofstream(path("file")) << "x";
    EXPECT_EQ(run("render " + scene + " -o " + path("file/c.exr")), 1);
    EXPECT_NE(m_err.find("is not a folder"), std::string::npos) << m_err;
}

// Defect 9: the default output is the pair out/default.exr and out/default.png, so an earlier
// run's preview is never left beside a new EXR (it was: the PNG showed another picture).
TEST_F(CliOutputs, TheDefaultOutputReplacesThePreviewToo)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    fs::create_directories(m_dir / "out");
    std::ofstream(m_dir / "out" / "default.png") << "an earlier run's preview";
    const std::string cmd = "cd " + m_dir.string() + " && " + RV_REVOLVER_EXE + " render " + scene +
                            " > /dev/null 2> err.txt";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(m_dir / "err.txt");
    const std::string png = read_text(m_dir / "out" / "default.png");
    EXPECT_EQ(png.substr(1, 3), "PNG") << "the preview of this render";
    // An output of the user's own keeps its meaning: -o alone writes the EXR alone.
    std::ofstream(path("mine.png")) << "mine";
    EXPECT_EQ(run("render " + scene + " -o " + path("mine.exr")), 0) << m_err;
    EXPECT_EQ(read_text(path("mine.png")), "mine");
}

} // namespace
} // namespace rv_test_cli
