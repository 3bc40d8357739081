// SPDX-License-Identifier: MIT
// The command line's own help (issue 15, defect 10): --version, `revolver help [SUBCOMMAND]`,
// each option's default in its help, a hint for a mistyped subcommand, --quiet.
#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

TEST_F(Cli, VersionHelpAndAMistypedSubcommand)
{
    ASSERT_EQ(run("--version"), 0) << m_err;
    EXPECT_EQ(stdout_text().rfind("revolver 0.", 0), 0u) << stdout_text();
    EXPECT_EQ(run("rendr"), 2);
    EXPECT_NE(m_err.find("did you mean 'render'?"), std::string::npos) << m_err;
    EXPECT_EQ(run("frobnicate"), 2);
    EXPECT_NE(m_err.find("unknown subcommand 'frobnicate'"), std::string::npos) << m_err;
    ASSERT_EQ(run("help render"), 0) << m_err;
    const std::string help = stdout_text();
    EXPECT_NE(help.find("--png"), std::string::npos) << help;
    EXPECT_NE(help.find("out/default.exr"), std::string::npos) << "the default of -o: " << help;
    EXPECT_EQ(run("help nosuch"), 2);
    EXPECT_NE(m_err.find("no subcommand 'nosuch'"), std::string::npos) << m_err;
    ASSERT_EQ(run("help"), 0);
    EXPECT_NE(stdout_text().find("vp"), std::string::npos);
}

TEST_F(Cli, QuietPrintsNothingOnStandardOutput)
{
    const std::string scene = write_scene("s.json", small_scene().dump());
    ASSERT_EQ(run("render " + scene + " -o " + path("a.exr")), 0) << m_err;
    EXPECT_FALSE(stdout_text().empty()) << "the report, without --quiet";
    ASSERT_EQ(run("render " + scene + " -o " + path("b.exr") + " --quiet"), 0) << m_err;
    EXPECT_EQ(stdout_text(), "");
    EXPECT_TRUE(fs::exists(path("b.exr")));
    ASSERT_EQ(run("-q render " + scene + " -o " + path("c.exr")), 0) << m_err;
    EXPECT_EQ(stdout_text(), "");
    // Where standard output is the output, --quiet is refused instead of printing nothing.
    for (const char* cmd : {"default-scene -q", "paper-table -q", "vp --listen unix:x -q"}) {
        EXPECT_EQ(run(cmd), 2) << cmd;
        EXPECT_NE(m_err.find("is standard output"), std::string::npos) << cmd << ": " << m_err;
    }
}

// Smaller defects (9): a JSON syntax error gets the NaN hint only when the file has a NaN or an
// Infinity; --csv replaces standard output instead of copying to it.
TEST_F(Cli, TheJsonHintOnlyWhereItAppliesAndTheCsvReplacesStdout)
{
    EXPECT_EQ(run("render " + write_scene("comma.json", "{\"model\": \"discrete\",}")), 1);
    EXPECT_NE(m_err.find("not valid JSON"), std::string::npos) << m_err;
    EXPECT_EQ(m_err.find("NaN"), std::string::npos) << "no NaN in the file: " << m_err;
    EXPECT_EQ(run("render " + write_scene("nan.json", "{\"lut\": NaN}")), 1);
    EXPECT_NE(m_err.find("NaN and Infinity are not JSON numbers"), std::string::npos) << m_err;
    ASSERT_EQ(run("bench conflicts --sizes 8 --step 45 --image 8 --csv " + path("c.csv")), 0)
        << m_err;
    EXPECT_EQ(stdout_text(), "") << "the CSV went to its file only";
    EXPECT_EQ(run("orbit --frames 2 --delay-ms 15 -o " + path("orbit")), 2);
    EXPECT_NE(m_err.find("steps of 10 ms"), std::string::npos) << "not rounded silently: " << m_err;
    std::ifstream csv(path("c.csv"));
    std::string header;
    EXPECT_TRUE(std::getline(csv, header) && !header.empty());
}

} // namespace
} // namespace rv_test_cli
