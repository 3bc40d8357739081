// SPDX-License-Identifier: MIT
// The shading unit alone (s.4.1): its registers on the internal-bus socket, composited rows on its
// link, the row writes it makes to a recording target standing for the frame buffer, the
// frame-done wire (a signal, recorded by a probe standing for the SCU), and ray tracing's children
// returned in the batch.
//
// A pixel is RGB = factor K + A background, alpha = 1 - A (eq::pixel_of); the factor is 1 without
// shading, ambient + diffuse |n . d| with it (docs/design.md, "Depth-gradient shading").
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver_regs.h"
#include "shading/shading_unit.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;
using rv::eq::ka;

constexpr uint32_t k_cycle_ps = 160000;
constexpr float k_bg[3] = {0.2f, 0.4f, 0.6f};
constexpr float k_ambient = 0.25f, k_diffuse = 0.75f;

// Row `w` of `width` rays along +z from (c, w, 0), each composited to `c` with depth D.
rv::ray_batch row(uint32_t w, uint32_t width, const std::vector<ka>& composited,
                  const std::vector<float>& depth = {}, bool last = false)
{
    rv::ray_batch b;
    for (uint32_t c = 0; c < width; ++c) {
        rv::ray_record r;
        r.pixel = c + width * w;
        r.geom = {{double(c), double(w), 0.0}, {0, 0, 1}};
        r.slices = rv::eq::slice_range{};
        r.slices.axis = 2;
        r.slices.step = 1;
        r.slices.count = 2;
        r.first_value = 2 * c;
        b.rays.push_back(r);
    }
    b.composited = composited;
    b.depth = depth;
    b.last = last;
    return b;
}

// The expected pixel of (K, A) with `factor`.
std::vector<float> pixel(const ka& p, float factor)
{
    return {factor * p.r + p.alpha * k_bg[0], factor * p.g + p.alpha * k_bg[1],
            factor * p.b + p.alpha * k_bg[2], 1.0f - p.alpha};
}

void expect_pixels(const seen_transaction& write, const std::vector<std::vector<float>>& want)
{
    const std::vector<float> got = floats_of(write);
    ASSERT_EQ(got.size(), 4 * want.size());
    for (size_t p = 0; p < want.size(); ++p) {
        for (size_t i = 0; i < 4; ++i) {
            EXPECT_FLOAT_EQ(got[4 * p + i], want[p][i]) << "pixel " << p << "." << i;
        }
    }
}

class ShadingUnit : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        shading = &make<rv::shading_unit>("shading");
        bus = &make<test_initiator>("scu");
        vcp = &make<test_initiator>("vcp");
        frame = &make<recording_target>("frame");
        done_line = &make<sc_core::sc_signal<rv::frame_report>>("frame_done_line");
        done_probe = &make<signal_probe<rv::frame_report>>("scu");
        bus->socket.bind(shading->in);
        vcp->socket.bind(shading->pixels_in);
        shading->frame_out.bind(frame->socket);
        shading->frame_done.bind(*done_line);
        done_probe->in.bind(*done_line);
        elaborate();
    }
    // CTRL .. SPACING_Z, one burst as the SCU writes it.
    void program(uint32_t ctrl)
    {
        auto f = [](float v) { return rv::float_to_bits(v); };
        ASSERT_EQ(
            bus->write32s(RV_SHADE_CTRL, {ctrl, f(k_bg[0]), f(k_bg[1]), f(k_bg[2]), f(k_ambient),
                                          f(k_diffuse), k_cycle_ps, f(1), f(1), f(1)}),
            tlm::TLM_OK_RESPONSE);
    }

    rv::shading_unit* shading = nullptr;
    test_initiator* bus = nullptr;
    test_initiator* vcp = nullptr;
    recording_target* frame = nullptr;
    sc_core::sc_signal<rv::frame_report>* done_line = nullptr;
    signal_probe<rv::frame_report>* done_probe = nullptr;
    // The frame-done wire's reports so far (settled: it is a signal), and their times.
    const std::vector<rv::frame_report>& figures()
    {
        settle();
        return done_probe->values;
    }
    std::vector<sc_time> done_at()
    {
        std::vector<sc_time> at;
        for (const rv::frame_report& r : figures()) at.push_back(r.done_at);
        return at;
    }
};

TEST_F(ShadingUnit, RegistersAndTheirDecoding)
{
    EXPECT_EQ(bus->read32(RV_SHADE_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->read32(RV_SHADE_LATENCY), RV_SHADE_LATENCY_CYCLES);
    EXPECT_EQ(bus->write32(RV_SHADE_LATENCY, 2), tlm::TLM_COMMAND_ERROR_RESPONSE);
    program(RV_SHADE_CTRL_DEPTH_GRADIENT);
    auto f = [](float v) { return rv::float_to_bits(v); };
    ASSERT_EQ(
        bus->write32s(RV_SHADE_RT_WEIGHTING, {RV_RT_WEIGHT_FIXED, f(0.25f), f(0.5f), 3, 4, 5}),
        tlm::TLM_OK_RESPONSE);
    const rv::kernel::shading_config c = shading->config();
    EXPECT_TRUE(c.depth_gradient);
    EXPECT_FALSE(c.raytrace);
    EXPECT_EQ(c.background[2], 0.6f);
    EXPECT_EQ(c.ambient, k_ambient);
    EXPECT_EQ(c.diffuse, k_diffuse);
    EXPECT_EQ(c.rt.weights, rv::rt::weighting::fixed);
    EXPECT_EQ(c.rt.reflect, 0.25f);
    EXPECT_EQ(c.rt.transmit, 0.5f);
    EXPECT_EQ(c.dims[2], 5u);
    EXPECT_EQ(c.spacing[1], 1.0);
}

TEST_F(ShadingUnit, WithoutShadingARowIsWrittenAsItArrives)
{
    program(0);
    const ka front{0.4f, 0.2f, 0.1f, 0.5f};
    rv::ray_batch b = row(1, 2, {front, rv::eq::clear_leaf});
    sc_time delay = ns(5);
    ASSERT_EQ(vcp->send(b, delay), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(frame->seen.size(), 1u);
    const seen_transaction& w = frame->seen[0];
    EXPECT_EQ(w.command, tlm::TLM_WRITE_COMMAND);
    EXPECT_EQ(w.address, 2u * RV_FB_PIXEL_BYTES) << "row 1 starts at pixel 2";
    EXPECT_EQ(w.data.size(), 2u * RV_FB_PIXEL_BYTES);
    // (0.4, 0.2, 0.1) + 0.5 (0.2, 0.4, 0.6), opacity 0.5; the clear ray shows the background.
    expect_pixels(w, {{0.5f, 0.4f, 0.4f, 0.5f}, {0.2f, 0.4f, 0.6f, 0.0f}});
    EXPECT_EQ(w.delay, ns(5) + ps(k_cycle_ps)) << "LATENCY (1) cycles before the write";
    EXPECT_TRUE(done_at().empty()) << "not the frame's last row";
}

TEST_F(ShadingUnit, FrameDoneReportsTheFiguresWhenTheLastPixelIsWritten)
{
    program(0);
    frame->latency = ns(10);
    rv::ray_batch r0 = row(0, 2, {rv::eq::clear_leaf, rv::eq::clear_leaf});
    r0.conflicts = 2;
    r0.stall_cycles = 3;
    rv::ray_batch r1 = row(1, 2, {rv::eq::clear_leaf, rv::eq::clear_leaf}, {}, true);
    r1.rays[1].section = true; // the section's sample counts as one more
    r1.stall_cycles = 1;
    ASSERT_EQ(vcp->send(r0), tlm::TLM_OK_RESPONSE);
    sc_time delay = ns(100);
    ASSERT_EQ(vcp->send(r1, delay), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(done_at().size(), 1u);
    EXPECT_EQ(done_at()[0], ns(100) + ps(k_cycle_ps) + ns(10)) << "after the last row's write";
    EXPECT_EQ(figures()[0].rays, 4u);
    EXPECT_EQ(figures()[0].samples, 4u * 2 + 1);
    EXPECT_EQ(figures()[0].conflicts, 2u);
    EXPECT_EQ(figures()[0].stall_cycles, 4u);
    // The next frame counts from zero.
    rv::ray_batch only = row(0, 1, {rv::eq::clear_leaf}, {}, true);
    ASSERT_EQ(vcp->send(only), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(figures().size(), 2u);
    EXPECT_EQ(figures()[1].rays, 1u);
    EXPECT_EQ(figures()[1].stall_cycles, 0u);
}

TEST_F(ShadingUnit, TheLineBufferShadesARowWhenItsLowerNeighbourHasArrived)
{
    program(RV_SHADE_CTRL_DEPTH_GRADIENT);
    // A tilted plane: pixel (c, w) at depth t = 2 + c, so its surface point is (c, w, 2 + c).
    // Tangents: along the row (1, 0, 1), along the column (0, 1, 0); n = (-1, 0, 1), and with the
    // ray along +z, |n . d| / |n| = 1 / sqrt 2 for every pixel (one-sided at the edges, the same
    // plane). Opacity 0.5, so D = t x 0.5.
    const ka k{0.4f, 0.2f, 0.1f, 0.5f};
    const float factor = k_ambient + k_diffuse * static_cast<float>(1.0 / std::sqrt(2.0));
    for (uint32_t w = 0; w < 3; ++w) {
        rv::ray_batch b = row(w, 3, {k, k, k}, {1.0f, 1.5f, 2.0f}, w == 2);
        ASSERT_EQ(vcp->send(b), tlm::TLM_OK_RESPONSE);
        // Row 0 waits for row 1; the last row comes with the one before it.
        EXPECT_EQ(frame->seen.size(), w == 0 ? 0u : w == 1 ? 1u : 3u) << "after row " << w;
    }
    ASSERT_EQ(frame->seen.size(), 3u);
    for (uint32_t w = 0; w < 3; ++w) {
        EXPECT_EQ(frame->seen[w].address, 3u * w * RV_FB_PIXEL_BYTES) << "rows in order";
        expect_pixels(frame->seen[w], {pixel(k, factor), pixel(k, factor), pixel(k, factor)});
    }
    EXPECT_EQ(done_at().size(), 1u);
}

TEST_F(ShadingUnit, AnIsolatedRowFacesTheViewer)
{
    program(RV_SHADE_CTRL_DEPTH_GRADIENT);
    // One row: no tangent along the column, so factor = ambient + diffuse.
    const ka k{0.4f, 0.2f, 0.1f, 0.5f};
    rv::ray_batch b = row(0, 2, {k, rv::eq::clear_leaf}, {1.0f, 0.0f}, true);
    ASSERT_EQ(vcp->send(b), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(frame->seen.size(), 1u);
    expect_pixels(frame->seen[0],
                  {pixel(k, k_ambient + k_diffuse), pixel(rv::eq::clear_leaf, 1.0f)});
}

TEST_F(ShadingUnit, AFailedRowWriteIsAnErrorAndAPayloadWithoutABatchIsRefused)
{
    program(0);
    frame->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    rv::ray_batch b = row(0, 1, {rv::eq::clear_leaf});
    EXPECT_NE(vcp->send(b), tlm::TLM_OK_RESPONSE) << "the frame buffer refused the row";
    frame->answer = tlm::TLM_OK_RESPONSE;
    EXPECT_EQ(vcp->send_without_batch(), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(frame->seen.size(), 1u) << "nothing written for the wrong payload";
}

TEST_F(ShadingUnit, AFrameWhoseLastRowWasNotWrittenIsNotDone)
{
    // The ray generator ends a frame on an error answer, and the SCU must then see no frame-done
    // (ray_generator.cpp): a refused last row must not report the frame done either.
    program(0);
    frame->answer = tlm::TLM_ADDRESS_ERROR_RESPONSE;
    rv::ray_batch last = row(0, 1, {rv::eq::clear_leaf}, {}, true);
    EXPECT_NE(vcp->send(last), tlm::TLM_OK_RESPONSE);
    EXPECT_TRUE(done_at().empty());
    // The next frame is reported, with its own figures only.
    frame->answer = tlm::TLM_OK_RESPONSE;
    ASSERT_EQ(vcp->send(last), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(figures().size(), 1u);
    EXPECT_EQ(figures()[0].rays, 1u);
}

// A frame a stage's error ended leaves rows in the line buffer and figures behind; the SCU's
// CTRL write at the next RENDER starts the new frame without them.
TEST_F(ShadingUnit, ACtrlWriteStartsAFrameWithNothingOfTheAbortedOne)
{
    program(RV_SHADE_CTRL_DEPTH_GRADIENT);
    const ka k{0.4f, 0.2f, 0.1f, 0.5f};
    rv::ray_batch row0 = row(0, 2, {k, k}, {1.0f, 1.0f});
    ASSERT_EQ(vcp->send(row0), tlm::TLM_OK_RESPONSE);
    EXPECT_TRUE(frame->seen.empty()) << "held until its lower neighbour arrives";
    program(RV_SHADE_CTRL_DEPTH_GRADIENT); // the next frame's RENDER
    rv::ray_batch only = row(2, 2, {k, rv::eq::clear_leaf}, {1.0f, 0.0f}, true);
    ASSERT_EQ(vcp->send(only), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(frame->seen.size(), 1u) << "the aborted frame's row is not written";
    EXPECT_EQ(frame->seen[0].address, 4u * RV_FB_PIXEL_BYTES);
    expect_pixels(frame->seen[0],
                  {pixel(k, k_ambient + k_diffuse), pixel(rv::eq::clear_leaf, 1.0f)});
    ASSERT_EQ(figures().size(), 1u);
    EXPECT_EQ(figures()[0].rays, 2u) << "only the new frame's rays";
}

TEST_F(ShadingUnit, RayTracingReturnsChildrenThenWritesTheWeightedSum)
{
    program(RV_MODE_RAYTRACE_MASK);
    ASSERT_EQ(bus->write32s(RV_SHADE_DIM_X, {1, 1, 3}), tlm::TLM_OK_RESPONSE);
    // Generation 0 of a 2-pixel row. Ray 0 hits at sample 1 (half way between samples 0 and 1,
    // t = 1.5 and 2.5 from z = -1: the point (0.5, 0.5, 1)); no parallel hits, so the normal is
    // the gradient along z, facing the ray: (0, 0, -1). The same index on both sides: the ray goes
    // straight on with the whole of its reach, weight x transparency so far = 0.5, and nothing
    // reflects (a zero weight is not issued). Ray 1 hits nothing.
    const ka k0{0.4f, 0.2f, 0.1f, 0.5f};
    rv::ray_batch gen0 = row(0, 2, {k0, rv::eq::clear_leaf});
    for (rv::ray_record& r : gen0.rays) {
        r.geom.origin = {0.5, 0.5, -1.0};
        r.slices.first = 0;
        r.slices.count = 3;
        r.spawns = true;
    }
    gen0.hits.resize(2);
    gen0.hits[0].main = 1;
    gen0.hits[0].at_main = 0.5f;
    gen0.hits[0].v_main[0] = 10.0f;
    gen0.hits[0].v_main[1] = 20.0f;
    sc_time delay = ns(2);
    ASSERT_EQ(vcp->send(gen0, delay), tlm::TLM_OK_RESPONSE);
    EXPECT_TRUE(frame->seen.empty()) << "the row waits for its higher-order rays";
    EXPECT_EQ(delay, ns(2) + ps(k_cycle_ps)) << "the unit's one cycle";
    const std::vector<rv::ray_record> kids = gen0.children; // back in the batch, as its answer
    ASSERT_EQ(kids.size(), 1u);
    EXPECT_EQ(kids[0].pixel, 0u);
    EXPECT_EQ(kids[0].generation, 1);
    EXPECT_FLOAT_EQ(kids[0].weight, 0.5f);
    EXPECT_NEAR(kids[0].geom.origin.z, 1.0, 1e-12);
    EXPECT_NEAR(kids[0].geom.direction.z, 1.0, 1e-12);
    // Generation 1: the child meets nothing more, composited to (0.2, 0, 0; 0.3). Pixel 0 sums
    // 1 x K0 (no background: its ray went on) + 0.5 x (0.2, 0, 0), background 0.5 x 0.3.
    rv::ray_batch gen1;
    gen1.rays = kids;
    gen1.composited = {ka{0.2f, 0.0f, 0.0f, 0.3f}};
    gen1.hits.resize(1);
    gen1.last = true;
    ASSERT_EQ(vcp->send(gen1), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(frame->seen.size(), 1u);
    EXPECT_EQ(frame->seen[0].address, 0u);
    expect_pixels(frame->seen[0],
                  {pixel(ka{0.5f, 0.2f, 0.1f, 0.15f}, 1.0f), pixel(rv::eq::clear_leaf, 1.0f)});
    EXPECT_EQ(done_at().size(), 1u);
}

} // namespace
