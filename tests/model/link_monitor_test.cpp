// SPDX-License-Identifier: MIT
// A pipeline link alone (model/common/link_monitor.h): a test initiator on its input, a recording
// target on its output. It passes every transaction on unchanged (the same batch, the same
// delay), returns the next hop's answer, counts, and traces like a bus with the length in rays,
// children or bytes.
#include <gtest/gtest.h>

#include "common/link_monitor.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;
using rv::link_monitor;

class LinkMonitor : public unit_bench {
protected:
    struct bench {
        test_initiator& from;
        link_monitor& link;
        recording_target& to;
    };
    bench build(link_monitor::payload kind)
    {
        bench b{make<test_initiator>("from"), make<link_monitor>("link", "lut", "vcp", kind),
                make<recording_target>("to")};
        b.from.socket.bind(b.link.in);
        b.link.out.bind(b.to.socket);
        elaborate();
        return b;
    }
    static rv::ray_batch rays(size_t n, size_t children = 0)
    {
        rv::ray_batch batch;
        batch.rays.resize(n);
        batch.children.resize(children);
        for (size_t i = 0; i < n; ++i) batch.rays[i].pixel = static_cast<uint32_t>(10 + i);
        return batch;
    }
};

TEST_F(LinkMonitor, PassesTheBatchAndTheDelayOnUnchanged)
{
    bench b = build(link_monitor::payload::rays);
    rv::ray_batch batch = rays(3);
    const rv::ray_batch* seen_there = nullptr;
    b.to.on_transport = [&](tlm::tlm_generic_payload& gp, sc_time&) {
        seen_there = rv::batch_of(gp);
    };
    sc_time delay = ns(7);
    EXPECT_EQ(b.from.send(batch, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(seen_there, &batch) << "the same batch object, not a copy";
    ASSERT_EQ(b.to.seen.size(), 1u);
    EXPECT_EQ(b.to.seen[0].delay, ns(7));
    EXPECT_EQ(b.to.seen[0].batch.rays.size(), 3u);
    EXPECT_EQ(b.to.seen[0].batch.rays[2].pixel, 12u);
    EXPECT_EQ(delay, ns(7)) << "a link adds no time of its own";
}

TEST_F(LinkMonitor, ReturnsTheNextHopsAnswerAndItsDelay)
{
    bench b = build(link_monitor::payload::rays);
    b.to.latency = ns(30);
    rv::ray_batch batch = rays(1);
    sc_time delay = ns(5);
    EXPECT_EQ(b.from.send(batch, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(delay, ns(35));
    b.to.answer = tlm::TLM_GENERIC_ERROR_RESPONSE;
    EXPECT_EQ(b.from.send(batch), tlm::TLM_GENERIC_ERROR_RESPONSE);
    b.to.answer = tlm::TLM_COMMAND_ERROR_RESPONSE;
    EXPECT_EQ(b.from.send_without_batch(), tlm::TLM_COMMAND_ERROR_RESPONSE)
        << "a link does not judge the payload: the stage after it does";
    EXPECT_EQ(b.link.transactions(), 3u);
    EXPECT_EQ(b.link.target(), "vcp");
}

TEST_F(LinkMonitor, TracesBeginEndLengthInRaysAndTheResponse)
{
    bench b = build(link_monitor::payload::rays);
    b.to.latency = ns(30);
    rv::trace_recorder rec;
    rv::ray_batch batch = rays(4, 9);
    run(ns(100));
    b.from.send(batch); // untraced, but counted
    b.link.set_trace(&rec);
    sc_time delay = ns(20);
    b.from.send(batch, delay);
    b.to.answer = tlm::TLM_GENERIC_ERROR_RESPONSE;
    b.from.send(batch);
    b.link.set_trace(nullptr);
    b.from.send(batch);
    ASSERT_EQ(rec.events().size(), 2u);
    const rv::trace_event& e = rec.events()[0];
    EXPECT_EQ(e.initiator, "lut");
    EXPECT_EQ(e.target, "vcp");
    EXPECT_EQ(e.command, tlm::TLM_WRITE_COMMAND);
    EXPECT_EQ(e.address, 0u);
    EXPECT_EQ(e.length, 4u) << "the batch's rays, not its children";
    EXPECT_EQ(e.begin, ns(120)) << "kernel time 100 ns plus the annotated 20 ns";
    EXPECT_EQ(e.end, ns(150)) << "plus the next hop's 30 ns";
    EXPECT_EQ(e.response, tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(rec.events()[1].response, tlm::TLM_GENERIC_ERROR_RESPONSE);
    EXPECT_EQ(rv::format_event(rec.events()[1]), "100.000 130.000 lut -> vcp W 0x00000000 4 ERROR");
    EXPECT_EQ(b.link.transactions(), 4u) << "counted whether traced or not";
}

TEST_F(LinkMonitor, TheFrameLinkCountsBytes)
{
    bench b = build(link_monitor::payload::bytes);
    rv::trace_recorder rec;
    b.link.set_trace(&rec);
    float pixels[8] = {0.5f, 0, 0, 1, 0, 0.25f, 0, 1};
    EXPECT_EQ(b.from.access(tlm::TLM_WRITE_COMMAND, 0x40, pixels, sizeof pixels),
              tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(rec.events().size(), 1u);
    EXPECT_EQ(rec.events()[0].length, 32u);
    EXPECT_EQ(rec.events()[0].address, 0x40u);
    ASSERT_EQ(b.to.seen.size(), 1u);
    EXPECT_EQ(b.to.seen[0].address, 0x40u);
    EXPECT_EQ(floats_of(b.to.seen[0])[5], 0.25f);
}

TEST_F(LinkMonitor, APayloadWithoutABatchIsTracedByItsBytes)
{
    bench b = build(link_monitor::payload::rays);
    rv::trace_recorder rec;
    b.link.set_trace(&rec);
    uint32_t word = 0;
    b.from.access(tlm::TLM_WRITE_COMMAND, 0, &word, 4);
    ASSERT_EQ(rec.events().size(), 1u);
    EXPECT_EQ(rec.events()[0].length, 4u);
}

} // namespace
