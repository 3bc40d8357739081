// SPDX-License-Identifier: MIT
// rv_check_mode: every value range and every ray-tracing exclusion is named by its field with a
// reason; rv_set_mode gives the same answer; the exclusions are the RENDER_MODE fields of
// RV_MODE_RAYTRACE_EXCLUDES, the mask the SCU checks too.
#include <functional>
#include <limits>
#include <string>

#include "driver/sequence.h"

namespace {

using namespace rv::test::seq;
using mode_check = on_fake;

struct change {
    const char* field;
    std::function<void(rv_mode&)> apply;
};

// Ray tracing with each of these fails on that field (docs/design.md, "Ray tracing").
const change k_excluded[] = {
    {"model", [](rv_mode& m) { m.model = RV_CONTINUOUS; }},
    {"depth_gradient_shading",
     [](rv_mode& m) { m.depth_gradient_shading = 1, m.shading_ambient = 0.3f; }},
    {"sampling", [](rv_mode& m) { m.sampling = RV_SAMPLING_EQUAL_STEP; }},
    {"memory", [](rv_mode& m) { m.memory = RV_MEMORY_SKEWED; }},
    {"memory", [](rv_mode& m) { m.memory = RV_MEMORY_SLICES; }},
    {"count_bank_loads", [](rv_mode& m) { m.count_bank_loads = 1; }},
    {"precision", [](rv_mode& m) { m.precision = RV_PRECISION_FIXED8; }},
    {"precision", [](rv_mode& m) { m.precision = RV_PRECISION_FIXED16; }},
    {"gradient_shading", [](rv_mode& m) { m.gradient_shading = 1, m.shading_shininess = 20.0f; }},
};

// Out-of-range values: RV_ERR_BAD_VALUE on that field.
const change k_out_of_range[] = {
    {"model", [](rv_mode& m) { m.model = static_cast<rv_model>(2); }},
    {"lut_index", [](rv_mode& m) { m.lut_index = static_cast<rv_lut_index>(3); }},
    {"depth_gradient_shading", [](rv_mode& m) { m.depth_gradient_shading = 2; }},
    {"sampling", [](rv_mode& m) { m.sampling = static_cast<rv_sampling>(2); }},
    {"memory", [](rv_mode& m) { m.memory = static_cast<rv_memory>(3); }},
    {"count_bank_loads", [](rv_mode& m) { m.count_bank_loads = -1; }},
    {"opacity_correction", [](rv_mode& m) { m.opacity_correction = 2; }},
    {"precision", [](rv_mode& m) { m.precision = static_cast<rv_precision>(4); }},
    {"raytrace", [](rv_mode& m) { m.raytrace = 2; }},
    {"shading_ambient",
     [](rv_mode& m) {
         m.depth_gradient_shading = 1;
         m.shading_ambient = std::numeric_limits<float>::quiet_NaN();
     }},
    {"shading_diffuse",
     [](rv_mode& m) { m.depth_gradient_shading = 1, m.shading_diffuse = -0.5f; }},
};

rv_status check(const rv_mode& m, const rv_section* s, std::string& field, std::string& reason)
{
    const char* f = "unset";
    const char* r = "unset";
    const rv_status st = rv_check_mode(&m, s, &f, &r);
    field = f == nullptr ? "(null)" : f;
    reason = r == nullptr ? "(null)" : r;
    return st;
}

TEST_F(mode_check, TheDefaultModeAndRayTracingAloneAreValid)
{
    rv_mode m{};
    std::string field, reason;
    EXPECT_EQ(check(m, nullptr, field, reason), RV_OK);
    EXPECT_EQ(field, "(null)");
    EXPECT_EQ(reason, "(null)");
    m.raytrace = 1;
    EXPECT_EQ(check(m, nullptr, field, reason), RV_OK);
    // What ray tracing keeps: the LUT's difference index and opacity correction.
    m.lut_index = RV_INDEX_DIFFERENCE;
    m.opacity_correction = 1;
    EXPECT_EQ(check(m, nullptr, field, reason), RV_OK);
    // A NaN shading term does not matter while shading is off.
    m.shading_ambient = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(rv_check_mode(&m, nullptr, nullptr, nullptr), RV_OK) << "NULL out-pointers are fine";
}

TEST_F(mode_check, ANullModeIsNamed)
{
    const char* field = nullptr;
    EXPECT_EQ(rv_check_mode(nullptr, nullptr, &field, nullptr), RV_ERR_NULL);
    EXPECT_STREQ(field, "mode");
}

TEST_F(mode_check, EachOutOfRangeValueIsNamedAndRvSetModeAgrees)
{
    for (const change& c : k_out_of_range) {
        rv_mode m{};
        c.apply(m);
        std::string field, reason;
        EXPECT_EQ(check(m, nullptr, field, reason), RV_ERR_BAD_VALUE) << c.field;
        EXPECT_EQ(field, c.field);
        EXPECT_NE(reason, "(null)");
        EXPECT_EQ(rv_set_mode(dev, &m), RV_ERR_BAD_VALUE) << c.field;
    }
    EXPECT_EQ(take(), lines{}) << "a refused mode touches no register";
}

TEST_F(mode_check, EachRayTracingExclusionIsNamedWithItsReason)
{
    for (const change& c : k_excluded) {
        rv_mode m{};
        m.raytrace = 1;
        c.apply(m);
        std::string field, reason;
        EXPECT_EQ(check(m, nullptr, field, reason), RV_ERR_UNSUPPORTED) << c.field;
        EXPECT_EQ(field, c.field);
        EXPECT_EQ(reason.rfind("ray tracing ", 0), 0u) << reason;
        EXPECT_EQ(rv_set_mode(dev, &m), RV_ERR_UNSUPPORTED) << c.field;
        // Without ray tracing the same change is a valid mode.
        m.raytrace = 0;
        EXPECT_EQ(check(m, nullptr, field, reason), RV_OK) << c.field;
    }
    // Exclusions come before the shading terms' values (as the driver always answered).
    rv_mode m{};
    m.raytrace = 1;
    m.depth_gradient_shading = 1;
    m.shading_ambient = -1;
    std::string field, reason;
    EXPECT_EQ(check(m, nullptr, field, reason), RV_ERR_UNSUPPORTED);
    EXPECT_EQ(field, "depth_gradient_shading");
}

TEST_F(mode_check, TheCrossSectionExcludesRayTracingOnly)
{
    rv_section s{1, 0, {{1, 1, 1}, {0, 0, 1}}};
    rv_mode m{};
    std::string field, reason;
    EXPECT_EQ(check(m, &s, field, reason), RV_OK) << "a section without ray tracing";
    m.raytrace = 1;
    EXPECT_EQ(check(m, &s, field, reason), RV_ERR_UNSUPPORTED);
    EXPECT_EQ(field, "section");
    EXPECT_EQ(reason, "ray tracing has no cross-section");
    s.enabled = 0;
    EXPECT_EQ(check(m, &s, field, reason), RV_OK) << "a section that is off";
    // A mode exclusion is reported before the section.
    m.model = RV_CONTINUOUS;
    s.enabled = 1;
    EXPECT_EQ(check(m, &s, field, reason), RV_ERR_UNSUPPORTED);
    EXPECT_EQ(field, "model");
}

// Each excluded field, set without ray tracing, puts bits of RV_MODE_RAYTRACE_EXCLUDES into the
// RENDER_MODE word the driver writes, and together they cover the mask: the driver's names and
// the SCU's mask are the same rule. The fields ray tracing keeps stay outside it.
TEST_F(mode_check, TheExclusionsAreTheMasksFields)
{
    auto word_of = [&](const rv_mode& m) {
        take();
        EXPECT_EQ(rv_set_mode(dev, &m), RV_OK);
        const lines log = take();
        EXPECT_FALSE(log.empty());
        const std::string prefix = W(RV_SCU_RENDER_MODE, 0).substr(0, 7);
        const std::string& last = log.back();
        EXPECT_EQ(last.rfind(prefix, 0), 0u) << last;
        return static_cast<uint32_t>(std::stoul(last.substr(last.find('=') + 2), nullptr, 16));
    };
    uint32_t covered = 0;
    for (const change& c : k_excluded) {
        rv_mode m{};
        c.apply(m);
        const uint32_t bits_set = word_of(m);
        EXPECT_NE(bits_set & RV_MODE_RAYTRACE_EXCLUDES, 0u) << c.field;
        EXPECT_EQ(bits_set & ~RV_MODE_RAYTRACE_EXCLUDES, 0u) << c.field << ": only its field";
        covered |= bits_set;
    }
    EXPECT_EQ(covered, RV_MODE_RAYTRACE_EXCLUDES);
    rv_mode kept{};
    kept.lut_index = RV_INDEX_DIFFERENCE;
    kept.opacity_correction = 1;
    kept.raytrace = 1;
    EXPECT_EQ(word_of(kept) & RV_MODE_RAYTRACE_EXCLUDES, 0u);
}

} // namespace
