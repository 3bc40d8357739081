// SPDX-License-Identifier: MIT
// `revolver render --inject FAULT[@N]` (issue 18, item 3; docs/reliability.md, "Faults"): a run
// a fault breaks ends with exit status 1, a message naming the driver's status and the fault,
// and no output written; nothing hangs. The upload faults need --verify-upload to be caught:
// without it the run ends well, the report says the fault struck, and the picture differs.
#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

TEST_F(Cli, EachInjectedFaultEndsTheRunNamingItsStatus)
{
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"bus-error", "upload: a bus access failed [injected fault bus-error struck]"},
        {"bus-error@2000",
         "a bus access failed [injected fault bus-error@2000 struck]"}, // later: the LUT's
        {"no-answer", "render: the device did not finish the frame in "},
        {"lost-irq", "upload: the device finished but its interrupt never arrived (lost "
                     "interrupt) [injected fault lost-irq struck]"},
        {"lost-irq@3", "render: the device finished but its interrupt never arrived"},
        {"bank-flip --verify-upload", "upload: upload verification: a VMU bank does not hold the "
                                      "volume written to it [injected fault bank-flip struck]"},
        {"bad-burst --verify-upload",
         "upload: upload verification: the volume the device received differs from the one sent "
         "[injected fault bad-burst struck]"},
    };
    std::ofstream(path("keep.exr")) << "earlier";
    for (const auto& c : cases) {
        SCOPED_TRACE(c.args);
        EXPECT_EQ(run(std::string("render --size 32 -o ") + path("keep.exr") + " --report " +
                      path("r.json") + " --inject " + c.args),
                  1);
        EXPECT_NE(m_err.find(c.message), std::string::npos) << m_err;
        EXPECT_EQ(read_text(path("keep.exr")), "earlier") << "no output replaced";
        EXPECT_FALSE(fs::exists(path("r.json")));
    }
}

TEST_F(Cli, AnUnverifiedUploadFaultReachesThePictureAndTheReportSaysSo)
{
    // A small volume the image samples densely, seen mostly along x: the rays read the X banks,
    // where the flipped bit is (the other copies are intact, and other views do not show it).
    json small = small_scene();
    small["camera"]["eye"] = {60, 6, 12};
    small["camera"]["width"] = 96;
    small["camera"]["height"] = 80;
    const std::string scene = write_scene("s.json", small.dump()) + " ";
    ASSERT_EQ(run("render " + scene + "-o " + path("clean.exr")), 0) << m_err;
    ASSERT_EQ(run("render " + scene + "--verify-upload -o " + path("verified.exr") + " --report " +
                  path("verified.json")),
              0)
        << m_err;
    EXPECT_TRUE(read_text(path("clean.exr")) == read_text(path("verified.exr")))
        << "verification moves no pixel";
    EXPECT_EQ(json::parse(read_text(path("verified.json")))["upload_verified"], true);
    for (const char* fault : {"bank-flip", "bad-burst"}) {
        SCOPED_TRACE(fault);
        ASSERT_EQ(run("render " + scene + "-o " + path("hit.exr") + " --report " +
                      path("hit.json") + " --inject " + fault),
                  0)
            << m_err;
        const json report = json::parse(read_text(path("hit.json")));
        EXPECT_EQ(report["fault"]["injected"], fault);
        EXPECT_EQ(report["fault"]["struck"], true);
        EXPECT_FALSE(read_text(path("clean.exr")) == read_text(path("hit.exr")))
            << "the flipped bit shows in the picture";
    }
}

TEST_F(Cli, AMalformedFaultIsRefusedBeforeAnythingRuns)
{
    for (const char* bad : {"nonsense", "bus-error@0", "lost-irq@x", "bank-flip@99999999999"}) {
        SCOPED_TRACE(bad);
        EXPECT_EQ(run(std::string("render --size 32 -o ") + path("o.exr") + " --inject " + bad), 2);
        EXPECT_NE(m_err.find("--inject"), std::string::npos) << m_err;
        EXPECT_FALSE(fs::exists(path("o.exr")));
    }
}

} // namespace
} // namespace rv_test_cli
