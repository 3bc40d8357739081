// SPDX-License-Identifier: MIT
// Determinism across processes (issue 18, item 6; in one process: tests/e2e/determinism_test.cpp):
// `revolver render` run again, and on 1 or 2 simulator threads, writes the same bytes to every
// output (EXR, PNG, trace) and the same figures to the report, but for the wall times and the
// thread count it says it used.
#include "cli_fixture.h"

namespace rv_test_cli {
namespace {

class CliDeterminism : public Cli {
protected:
    struct outputs {
        std::string exr, png, trace;
        json report;
    };
    outputs render(const std::string& scene, const std::string& tag, const std::string& threads)
    {
        const std::string exr = path(tag + ".exr"), png = path(tag + ".png"),
                          trace = path(tag + ".trace.json"), rep = path(tag + ".json");
        EXPECT_EQ(run("render " + scene + " -o " + exr + " --png " + png + " --trace " + trace +
                      " --report " + rep + " --threads " + threads),
                  0)
            << m_err;
        outputs o{read_text(exr), read_text(png), read_text(trace), json::parse(read_text(rep))};
        return o;
    }
    // The report without what may differ between runs: wall-clock times, the threads used.
    static json figures(json report)
    {
        json out;
        for (auto& [key, value] : report.items()) {
            if (key.find("wall") == std::string::npos) out[key] = value;
        }
        if (out.contains("simulator")) out["simulator"].erase("threads");
        return out;
    }
};

TEST_F(CliDeterminism, EveryOutputIsTheSameBytesOnEveryRunAndThreadCount)
{
    json s = small_scene();
    s["datapath"] = {{"opacity_correction", true}};
    s["shading"] = {{"depth_gradient", true}};
    const std::string scene = write_scene("s.json", s.dump());
    const outputs a = render(scene, "a", "1");
    const outputs b = render(scene, "b", "1");
    const outputs c = render(scene, "c", "2");
    ASSERT_GT(a.exr.size(), 100u);
    ASSERT_GT(a.trace.size(), 100u);
    for (const outputs* o : {&b, &c}) {
        EXPECT_TRUE(o->exr == a.exr) << "the EXR's bytes differ";
        EXPECT_TRUE(o->png == a.png) << "the PNG's bytes differ";
        EXPECT_TRUE(o->trace == a.trace) << "the trace differs";
        EXPECT_EQ(figures(o->report), figures(a.report));
    }
    EXPECT_EQ(a.report["simulator"].value("threads", 0), 1);
    EXPECT_EQ(c.report["simulator"].value("threads", 0), 2);
    EXPECT_GT(figures(a.report).size(), 5u) << "the figures compared: " << a.report.dump();
}

} // namespace
} // namespace rv_test_cli
