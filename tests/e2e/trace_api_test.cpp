// SPDX-License-Identifier: MIT
// The C tracing API (revolver_vp.h, docs/tracing.md): an upload and a small render recorded in
// memory, read event by event, through a filter by unit, initiator and address range, and
// through a callback; stopping; a destroyed platform's calls fail.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using rv::test::vp_device;

std::vector<rv_vp_trace_event> recorded(rv_vp* vp)
{
    std::vector<rv_vp_trace_event> out(rv_vp_trace_count(vp));
    for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(rv_vp_trace_get(vp, i, &out[i]), 0);
    return out;
}

void upload_4x4x4(vp_device& d)
{
    const rv_volume_desc desc{4, 4, 4, RV_VOXEL_U16};
    std::vector<uint8_t> voxels(128);
    for (size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<uint8_t>(i);
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, voxels.data(), voxels.size()), RV_OK);
}

TEST(TraceApi, AnUploadInMemoryAsTheCppRecorderHasIt)
{
    vp_device d;
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    const std::vector<rv_vp_trace_event> events = recorded(d.vp());
    const std::vector<rv::trace_event>& cpp = d.recorder().events();
    ASSERT_EQ(events.size(), cpp.size());
    ASSERT_GT(events.size(), 40u);
    for (size_t i = 0; i < events.size(); ++i) {
        EXPECT_EQ(events[i].target, cpp[i].target);
        EXPECT_EQ(events[i].initiator, cpp[i].initiator);
        EXPECT_EQ(events[i].address, cpp[i].address);
        EXPECT_EQ(events[i].length, cpp[i].length);
        EXPECT_EQ(events[i].is_write, cpp[i].command == tlm::TLM_WRITE_COMMAND ? 1 : 0);
        EXPECT_EQ(events[i].ok, 1);
        EXPECT_EQ(events[i].start_ps,
                  static_cast<uint64_t>(cpp[i].begin.to_seconds() * 1e12 + 0.5));
    }
    // The first event: the driver reads NODES, 60.6 ns from 303.03 ns (docs/tracing.md).
    EXPECT_STREQ(events[0].initiator, "host");
    EXPECT_STREQ(events[0].target, "scu");
    EXPECT_EQ(events[0].address, static_cast<uint64_t>(RV_SCU_NODES));
    EXPECT_EQ(events[0].is_write, 0);
    EXPECT_EQ(events[0].start_ps, 303030u);
    EXPECT_EQ(events[0].duration_ps, 60606u);
    rv_vp_trace_event past{};
    EXPECT_EQ(rv_vp_trace_get(d.vp(), events.size(), &past), -1);
}

TEST(TraceApi, FiltersByUnitInitiatorAndAddress)
{
    vp_device d;
    const rv_vp_trace_filter nodes{"vmu*", nullptr, 0, 0};
    ASSERT_EQ(rv_vp_trace_set_filter(d.vp(), &nodes), 0);
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    std::vector<rv_vp_trace_event> events = recorded(d.vp());
    // 4 geometry bursts, then per plane 4 X, 4 Y and 1 Z bank writes.
    EXPECT_EQ(events.size(), 4u + 4u * 9u);
    for (const rv_vp_trace_event& e : events) {
        EXPECT_EQ(std::string(e.target).rfind("vmu", 0), 0u) << e.target;
        EXPECT_STREQ(e.initiator, "scu");
    }
    // Node 2's Z bank only: one unit and its address window.
    const rv_vp_trace_filter z_bank{"vmu2", "scu", 0x80b00000u, 0x80c00000u};
    ASSERT_EQ(rv_vp_trace_set_filter(d.vp(), &z_bank), 0);
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    events = recorded(d.vp());
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].address, 0x80b00000u);
    EXPECT_EQ(events[0].length, 32u);
    // The host's accesses only, and everything again.
    const rv_vp_trace_filter host{nullptr, "host", 0, 0};
    ASSERT_EQ(rv_vp_trace_set_filter(d.vp(), &host), 0);
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    for (const rv_vp_trace_event& e : recorded(d.vp())) EXPECT_STREQ(e.initiator, "host");
    ASSERT_EQ(rv_vp_trace_set_filter(d.vp(), nullptr), 0);
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    EXPECT_EQ(rv_vp_trace_count(d.vp()), d.recorder().events().size());
}

struct seen {
    std::vector<std::string> targets;
    uint64_t last_end_ps = 0;
};

TEST(TraceApi, ACallbackSeesEveryKeptTransactionOfARender)
{
    vp_device d;
    rv::test::scene s;
    s.desc = rv_volume_desc{8, 8, 8, RV_VOXEL_U8};
    s.voxels = rv::test::smooth_volume(8, 8, 8, 1);
    s.lut = rv::test::ramp_lut(RV_LUT_ENTRIES_8BIT, 0.3f);
    s.view.projection = RV_PARALLEL;
    const float eye[3] = {4, 4, -20}, center[3] = {4, 4, 4}, up[3] = {0, 1, 0};
    rv::test::aim(s.view, eye, center, up);
    s.view.view_height = 10.0f;
    s.view.width = 6;
    s.view.height = 5;
    ASSERT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), RV_OK);
    ASSERT_EQ(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), RV_OK);
    ASSERT_EQ(rv_set_view(d.dev(), &s.view), RV_OK);
    seen log;
    auto on_event = [](const rv_vp_trace_event* e, void* user) {
        auto& l = *static_cast<seen*>(user);
        l.targets.emplace_back(e->target);
        l.last_end_ps = e->start_ps + e->duration_ps;
    };
    // The shading unit's row writes (the SCU's register writes to the frame buffer left out).
    const rv_vp_trace_filter frame{"frame", "shading", 0, 0};
    ASSERT_EQ(rv_vp_trace_set_filter(d.vp(), &frame), 0);
    ASSERT_EQ(rv_vp_trace_set_callback(d.vp(), on_event, &log), 0);
    rv_vp_trace_start(d.vp());
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    ASSERT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    // One row a transaction from the shading unit to the frame buffer.
    EXPECT_EQ(log.targets, std::vector<std::string>(5, "frame"));
    EXPECT_EQ(rv_vp_trace_count(d.vp()), 5u);
    EXPECT_GT(log.last_end_ps, 0u);
    // Stopped: the next render records nothing, and the recording stays.
    rv_vp_trace_stop(d.vp());
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    ASSERT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    EXPECT_EQ(log.targets.size(), 5u);
    EXPECT_EQ(rv_vp_trace_count(d.vp()), 5u);
}

TEST(TraceApi, ALimitKeepsTheFirstEventsAndSaysItLeftOutTheRest)
{
    vp_device d;
    rv_vp_trace_start(d.vp());
    upload_4x4x4(d);
    const std::vector<rv_vp_trace_event> whole = recorded(d.vp());
    EXPECT_EQ(rv_vp_trace_truncated(d.vp()), 0);
    ASSERT_GT(whole.size(), 40u);

    vp_device limited;
    ASSERT_EQ(rv_vp_trace_set_limit(limited.vp(), 10), 0);
    rv_vp_trace_start(limited.vp());
    upload_4x4x4(limited);
    const std::vector<rv_vp_trace_event> first = recorded(limited.vp());
    ASSERT_EQ(first.size(), 10u);
    EXPECT_EQ(rv_vp_trace_truncated(limited.vp()), 1);
    for (size_t i = 0; i < first.size(); ++i) {
        EXPECT_STREQ(first[i].target, whole[i].target) << i;
        EXPECT_EQ(first[i].start_ps, whole[i].start_ps) << i;
        EXPECT_EQ(first[i].duration_ps, whole[i].duration_ps) << i << ": the ends are recorded";
    }
    // A new recording starts untruncated; a limit the recording stays under leaves nothing out.
    ASSERT_EQ(rv_vp_trace_set_limit(limited.vp(), whole.size()), 0);
    rv_vp_trace_start(limited.vp());
    EXPECT_EQ(rv_vp_trace_truncated(limited.vp()), 0);
    upload_4x4x4(limited);
    EXPECT_EQ(rv_vp_trace_count(limited.vp()), whole.size());
    EXPECT_EQ(rv_vp_trace_truncated(limited.vp()), 0);
    ASSERT_EQ(rv_vp_trace_set_limit(limited.vp(), 0), 0) << "0: no limit";
}

TEST(TraceApi, ADestroyedPlatformsCallsFail)
{
    char error[256] = "";
    rv_vp* vp = rv_vp_create(nullptr, error, sizeof error);
    ASSERT_NE(vp, nullptr) << error;
    rv_vp_destroy(vp);
    EXPECT_EQ(rv_vp_trace_set_filter(vp, nullptr), -1);
    EXPECT_EQ(rv_vp_trace_set_callback(vp, nullptr, nullptr), -1);
    EXPECT_EQ(rv_vp_trace_set_limit(vp, 5), -1);
    EXPECT_EQ(rv_vp_trace_truncated(vp), -1);
    EXPECT_EQ(rv_vp_trace_count(vp), 0u);
    rv_vp_trace_event e;
    EXPECT_EQ(rv_vp_trace_get(vp, 0, &e), -1);
    rv_vp_trace_stop(vp);
}

} // namespace
