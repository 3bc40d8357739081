// SPDX-License-Identifier: MIT
// Limits before allocation (issue 18, item 4): an image or a volume over the memory budget is
// refused with a message that says what it would need, before anything is allocated for it and
// before any output is written: with --max-memory, and by the default under an address-space
// limit (RLIMIT_AS), where the allocation itself would have failed.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

TEST_F(Cli, AnImageOverTheBudgetIsRefusedSayingWhatItNeeds)
{
    std::ofstream(path("keep.exr")) << "earlier";
    EXPECT_EQ(run("render --size 8192 --max-memory 100M -o " + path("keep.exr")), 1);
    EXPECT_NE(m_err.find("the image of 8192 x 8192 pixels needs about 2.2 GiB, more than the "
                         "memory budget of 100.0 MiB (--max-memory)"),
              std::string::npos)
        << m_err;
    std::ifstream keep(path("keep.exr"));
    std::string content;
    keep >> content;
    EXPECT_EQ(content, "earlier");
    // The same image within a budget that holds it is not refused for its size.
    EXPECT_EQ(run("render --size 64 --max-memory 100M -o " + path("small.exr")), 0) << m_err;
    // The unit's other spellings.
    for (const char* size : {"100MB", "100mib", "0.1G", "104857600"})
        EXPECT_EQ(
            run(std::string("render --size 64 --max-memory ") + size + " -o " + path("small.exr")),
            0)
            << size << ": " << m_err;
}

TEST_F(Cli, ATraceOverWhatTheBudgetLeavesIsRefusedAndNothingIsWritten)
{
    // The small scene needs about 41 KB; its trace with the upload about 1000 events of 384
    // bytes: 100 KB leave room for about 150 of them.
    const std::string scene = write_scene("s.json", small_scene().dump());
    std::ofstream(path("keep.exr")) << "earlier";
    const std::string outputs =
        " -o " + path("keep.exr") + " --trace " + path("t.json") + " --report " + path("r.json");
    EXPECT_EQ(run("render " + scene + outputs + " --trace-upload --max-memory 100K"), 1);
    EXPECT_NE(m_err.find("the trace " + path("t.json") + " needs more than "), std::string::npos)
        << m_err;
    EXPECT_NE(m_err.find("leaves beside the volume and the image (--max-memory"), std::string::npos)
        << m_err;
    EXPECT_EQ(read_text(path("keep.exr")), "earlier") << "no output replaced";
    EXPECT_FALSE(fs::exists(path("t.json")));
    EXPECT_FALSE(fs::exists(path("r.json")));
    // With room for it, the same trace is written whole (the frame's alone is smaller still).
    EXPECT_EQ(run("render " + scene + outputs + " --trace-upload --max-memory 2M"), 0) << m_err;
    const json trace = json::parse(read_text(path("t.json")));
    EXPECT_GT(trace["traceEvents"].size(), 300u);
}

TEST_F(Cli, AVolumeHeaderClaimingMoreThanTheBudgetIsRefusedBeforeReading)
{
    // A 512^3 header over 10 bytes of data: refused for the budget, naming the file, not read.
    std::ofstream(path("v.nrrd"), std::ios::binary)
        << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 512 512 512\nencoding: raw\n\n"
        << std::string(10, 'x');
    json d = small_scene();
    d["volume"] = {{"file", "v.nrrd"}};
    const std::string scene = write_scene("big.json", d.dump());
    EXPECT_EQ(run("render " + scene + " --max-memory 64M -o " + path("a.exr")), 1);
    EXPECT_NE(m_err.find("v.nrrd: a volume of 512 x 512 x 512 voxels needs about 640.0 MiB"),
              std::string::npos)
        << m_err;
    // Within the budget the same file is refused for what it is: too short.
    EXPECT_EQ(run("render " + scene + " --max-memory 2G -o " + path("a.exr")), 1);
    EXPECT_NE(m_err.find("truncated"), std::string::npos) << m_err;
    EXPECT_FALSE(fs::exists(path("a.exr")));
}

TEST_F(Cli, AMemorySizeThatIsNotOneIsAUsageError)
{
    for (const char* bad : {"12X", "-1G", "0", "G", "1e30G", "0x10G", "4GG", "1.2.3M"}) {
        EXPECT_EQ(run(std::string("render --max-memory ") + bad), 2) << bad;
        EXPECT_NE(m_err.find("is not a memory size"), std::string::npos) << bad << ": " << m_err;
    }
}

#if defined(__SANITIZE_ADDRESS__)
#define RV_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RV_UNDER_ASAN 1
#endif
#endif

TEST_F(Cli, UnderAnAddressSpaceLimitTheDefaultBudgetRefusesWhatWouldNotFit)
{
#ifdef RV_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS here";
#else
    // 1.5 GiB of address space: the 8192^2 image (2.2 GiB) cannot be allocated, and the default
    // budget (3/4 of the limit) says so before trying.
    const std::string err = path("err.txt");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        rlimit as{1536ull << 20, 1536ull << 20};
        setrlimit(RLIMIT_AS, &as);
        FILE* e = std::freopen(err.c_str(), "w", stderr);
        (void)e;
        execl(RV_REVOLVER_EXE, RV_REVOLVER_EXE, "render", "--size", "8192", "-o",
              path("big.exr").c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    const std::string text = read_text(err);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << ": " << text;
    EXPECT_EQ(WEXITSTATUS(status), 1) << text;
    EXPECT_NE(text.find("the image of 8192 x 8192 pixels needs about 2.2 GiB, more than the memory "
                        "budget of 1.1 GiB (--max-memory)"),
              std::string::npos)
        << text;
    EXPECT_FALSE(fs::exists(path("big.exr")));
#endif
}

} // namespace
} // namespace rv_test_cli
