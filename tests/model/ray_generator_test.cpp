// SPDX-License-Identifier: MIT
// The ray generator alone: its registers written through its internal-bus socket, START, and the
// batches it sends on its link to a recording target standing for the VMU beam, which also hands
// ray tracing's children back in the batch as the shading unit does.
//
// The view used throughout, worked by hand from eq::camera_ray (gluLookAt conventions): a 2 x 2
// parallel view of a 2 x 2 x 2 volume, eye (1, 1, -4) looking at (1, 1, 1), up +y, view height 2.
// Forward f = +z, right r = f x up = -x, up u = r x f = +y. Pixel (c, w) has screen offsets
// sx = c - 0.5 and sy = 0.5 - w (half the view height is 1), so its ray starts at
// eye + sx r + sy u = (1.5 - c, 1.5 - w, -4) and runs along +z: principal axis z, slices 0 and 1
// at t = 4.5 and 5.5, 2 samples each, 2 tree leaves (the volume's side along z).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "raygen/ray_generator.h"
#include "revolver/revolver_regs.h"
#include "support/unit_bench.h"

namespace {

using namespace rv::test;
using rv::float_to_bits;

constexpr uint32_t k_cycle_ps = 160000; // 160 ns, the discrete machine cycle (s.4.4)

class RayGenerator : public unit_bench {
protected:
    void SetUp() override
    {
        unit_bench::SetUp();
        raygen = &make<rv::ray_generator>("raygen");
        bus = &make<test_initiator>("scu");
        vmu = &make<recording_target>("vmu_beam");
        aborts = &make<sc_core::sc_signal<uint64_t>>("frames_aborted_line");
        abort_probe = &make<signal_probe<uint64_t>>("scu_abort_input");
        bus->socket.bind(raygen->in);
        raygen->out.bind(vmu->socket);
        raygen->frames_aborted.bind(*aborts);
        abort_probe->in.bind(*aborts);
        elaborate();
    }
    // The view above, as the SCU's bursts write it (MODE..CYCLE_PS, EYE_X..VIEW_HEIGHT).
    void program(uint32_t mode, uint32_t width = 2, uint32_t height = 2, float fov = 0.0f)
    {
        auto f = [](float v) { return float_to_bits(v); };
        ASSERT_EQ(bus->write32s(RV_RAYGEN_MODE, {mode, width, height, 2, 2, 2, k_cycle_ps}),
                  tlm::TLM_OK_RESPONSE);
        ASSERT_EQ(bus->write32s(RV_RAYGEN_EYE_X, {f(1), f(1), f(-4), f(1), f(1), f(1), f(0), f(1),
                                                  f(0), f(fov), f(2)}),
                  tlm::TLM_OK_RESPONSE);
    }
    // START with an annotated delay: the frame begins at that time.
    void start(const sc_time& delay)
    {
        sc_time d = delay;
        uint32_t go = RV_RAYGEN_CTRL_START;
        ASSERT_EQ(bus->access(tlm::TLM_WRITE_COMMAND, RV_RAYGEN_CTRL, &go, 4, d),
                  tlm::TLM_OK_RESPONSE);
    }
    static sc_time cycles(double n) { return ps(n * k_cycle_ps); }

    rv::ray_generator* raygen = nullptr;
    sc_core::sc_signal<uint64_t>* aborts = nullptr;
    signal_probe<uint64_t>* abort_probe = nullptr;
    test_initiator* bus = nullptr;
    recording_target* vmu = nullptr;
};

TEST_F(RayGenerator, RegisterAccessRulesAndTheirDecoding)
{
    EXPECT_EQ(bus->read32(RV_RAYGEN_ID), RV_ID_VALUE);
    EXPECT_EQ(bus->write32(RV_RAYGEN_STATUS, 1), tlm::TLM_COMMAND_ERROR_RESPONSE);
    uint32_t v = 0;
    EXPECT_EQ(bus->read32(0x028, v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << "after CYCLE_PS: a hole";
    program(RV_MODE_SAMPLING_MASK | RV_MODE_RAYTRACE_MASK);
    ASSERT_EQ(bus->write32s(RV_RAYGEN_SPACING_X,
                            {float_to_bits(0.5f), float_to_bits(1.0f), float_to_bits(2.0f)}),
              tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(bus->write32s(RV_RAYGEN_RT_BOUNCES, {5, 2}), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(bus->write32(RV_RAYGEN_CUT_COUNT, 9), tlm::TLM_OK_RESPONSE);
    const rv::kernel::raygen_config c = raygen->config();
    EXPECT_FALSE(c.camera.perspective);
    EXPECT_EQ(c.camera.eye, rv::eq::vec3(1, 1, -4));
    EXPECT_EQ(c.camera.center, rv::eq::vec3(1, 1, 1));
    EXPECT_EQ(c.camera.up, rv::eq::vec3(0, 1, 0));
    EXPECT_EQ(c.camera.view_height, 2.0);
    EXPECT_EQ(c.camera.width, 2u);
    EXPECT_EQ(c.dims[2], 2u);
    EXPECT_EQ(c.spacing[0], 0.5);
    EXPECT_EQ(c.spacing[2], 2.0);
    EXPECT_TRUE(c.equal_step);
    EXPECT_TRUE(c.raytrace);
    EXPECT_EQ(c.max_bounces, 5u);
    EXPECT_EQ(c.skip, 2u);
    EXPECT_EQ(c.cut_count, RV_MAX_CUT_PLANES) << "a count above 6 is clamped";
    EXPECT_FALSE(c.section_on);
}

TEST_F(RayGenerator, OneBatchPerRowWhenItsLastRayHasEntered)
{
    program(0);
    start(ns(100));
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), RV_RAYGEN_STATUS_BUSY);
    EXPECT_EQ(bus->read32(RV_RAYGEN_CTRL), 0u) << "START clears itself";
    run(ns(10000));
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), 0u);
    EXPECT_FALSE(raygen->failed());
    const auto rows = vmu->batches();
    ASSERT_EQ(rows.size(), 2u);
    // The frame starts at the START write's time; a row of 2 rays enters in 2 cycles.
    EXPECT_EQ(rows[0]->at(), ns(100) + cycles(2));
    EXPECT_EQ(rows[1]->at(), ns(100) + cycles(4));
    EXPECT_EQ(rows[0]->delay, SC_ZERO_TIME) << "the generator waits; it annotates nothing";
    for (uint32_t w = 0; w < 2; ++w) {
        const rv::ray_batch& b = rows[w]->batch;
        EXPECT_EQ(b.last, w == 1);
        ASSERT_EQ(b.rays.size(), 2u);
        EXPECT_EQ(b.values.size(), 4u) << "2 samples per ray, slots zeroed";
        for (uint32_t c = 0; c < 2; ++c) {
            const rv::ray_record& r = b.rays[c];
            EXPECT_EQ(r.pixel, c + 2 * w);
            EXPECT_DOUBLE_EQ(r.geom.origin.x, 1.5 - c);
            EXPECT_DOUBLE_EQ(r.geom.origin.y, 1.5 - w);
            EXPECT_DOUBLE_EQ(r.geom.origin.z, -4.0);
            EXPECT_EQ(r.geom.direction, rv::eq::vec3(0, 0, 1));
            EXPECT_EQ(r.slices.axis, 2u);
            EXPECT_EQ(r.slices.u, 0u);
            EXPECT_EQ(r.slices.v, 1u);
            EXPECT_EQ(r.slices.first, 0);
            EXPECT_EQ(r.slices.step, 1);
            EXPECT_EQ(r.slices.count, 2);
            EXPECT_EQ(r.tree_span, 2);
            EXPECT_EQ(r.first_value, 2 * c);
            EXPECT_FALSE(r.section);
            EXPECT_FALSE(r.spawns) << "no ray tracing";
        }
    }
}

TEST_F(RayGenerator, AStartWhileBusyIsIgnored)
{
    program(0);
    start(SC_ZERO_TIME);
    run(cycles(1));
    start(SC_ZERO_TIME);
    run(ns(10000));
    EXPECT_EQ(vmu->batches().size(), 2u) << "one frame of 2 rows, not two frames";
    start(SC_ZERO_TIME); // idle again: a new frame
    run(ns(10000));
    EXPECT_EQ(vmu->batches().size(), 4u);
}

TEST_F(RayGenerator, AnErrorAnswerEndsTheFrame)
{
    program(0);
    vmu->answer = tlm::TLM_GENERIC_ERROR_RESPONSE;
    start(SC_ZERO_TIME);
    run(ns(10000));
    EXPECT_EQ(vmu->batches().size(), 1u) << "no row after the refused one";
    EXPECT_TRUE(raygen->failed());
    settle();
    EXPECT_EQ(abort_probe->values, std::vector<uint64_t>{1}) << "the abort wire tells the SCU";
    EXPECT_EQ(abort_probe->times, std::vector<sc_time>{cycles(2)}) << "when row 0 was refused";
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), 0u) << "not left busy";
    vmu->answer = tlm::TLM_OK_RESPONSE;
    start(SC_ZERO_TIME);
    run(ns(10000));
    EXPECT_EQ(vmu->batches().size(), 3u);
    EXPECT_FALSE(raygen->failed());
    settle();
    EXPECT_EQ(abort_probe->values.size(), 1u) << "a good frame aborts nothing";
}

TEST_F(RayGenerator, ACutPlaneClipsEveryRaysSamples)
{
    program(0);
    // Plane 0: point (0, 0, 1), normal +z: removes z > 1, so slice 1 (z = 1.5) goes.
    auto f = [](float v) { return float_to_bits(v); };
    ASSERT_EQ(bus->write32s(RV_RAYGEN_CUT_COUNT, {1, f(0), f(0), f(1), f(0), f(0), f(1)}),
              tlm::TLM_OK_RESPONSE);
    start(SC_ZERO_TIME);
    run(ns(10000));
    const auto rows = vmu->batches();
    ASSERT_EQ(rows.size(), 2u);
    for (const rv::ray_record& r : rows[0]->batch.rays) {
        EXPECT_EQ(r.slices.first, 0);
        EXPECT_EQ(r.slices.count, 1);
    }
    EXPECT_EQ(rows[0]->batch.rays[1].first_value, 1u) << "the value slots follow the counts";
    EXPECT_EQ(rows[0]->batch.values.size(), 2u);
}

TEST_F(RayGenerator, TheSectionAloneAndOverTheVolume)
{
    program(0);
    auto f = [](float v) { return float_to_bits(v); };
    // The plane z = 1: each ray meets it at t = 5, inside the volume.
    ASSERT_EQ(
        bus->write32s(RV_RAYGEN_SECTION_CTRL, {RV_SECTION_ON, f(0), f(0), f(1), f(0), f(0), f(1)}),
        tlm::TLM_OK_RESPONSE);
    start(SC_ZERO_TIME);
    run(ns(10000));
    ASSERT_EQ(vmu->batches().size(), 2u);
    const rv::ray_record& alone = vmu->batches()[0]->batch.rays[0];
    EXPECT_TRUE(alone.section);
    EXPECT_DOUBLE_EQ(alone.section_t, 5.0);
    EXPECT_EQ(alone.section_point, rv::eq::vec3(1.5, 1.5, 1.0));
    EXPECT_EQ(alone.slices.count, 0) << "the section alone samples no slice";
    // Over the volume: only what lies behind the plane (z >= 1, slice 1) is kept.
    ASSERT_EQ(bus->write32(RV_RAYGEN_SECTION_CTRL, RV_SECTION_ON | RV_SECTION_OVER_VOLUME),
              tlm::TLM_OK_RESPONSE);
    start(SC_ZERO_TIME);
    run(ns(10000));
    ASSERT_EQ(vmu->batches().size(), 4u);
    const rv::ray_record& over = vmu->batches()[2]->batch.rays[0];
    EXPECT_TRUE(over.section);
    EXPECT_EQ(over.slices.first, 1);
    EXPECT_EQ(over.slices.count, 1);
}

TEST_F(RayGenerator, RayTracingChildrenComeBackAsTheRowsNextGeneration)
{
    program(RV_MODE_RAYTRACE_MASK); // RT_BOUNCES 3 and RT_SKIP 1 from reset
    rv::ray_record child;
    child.pixel = 1;
    child.geom = {{0.5, 0.5, -1.0}, {0.0, 0.0, 1.0}};
    child.generation = 1;
    child.weight = 0.5f;
    int row0_calls = 0;
    vmu->on_transport = [&](tlm::tlm_generic_payload& gp, sc_time&) {
        rv::ray_batch* b = rv::batch_of(gp);
        // The shading stage returns one reflected ray for row 0's primary rays, in the batch
        // the transaction answers with.
        if (b->rays[0].generation == 0 && b->rays[0].pixel == 0 && row0_calls++ == 0) {
            b->children.assign(1, child);
        }
    };
    start(SC_ZERO_TIME);
    run(ns(10000));
    const auto sent = vmu->batches();
    ASSERT_EQ(sent.size(), 3u) << "row 0, its one child, row 1";
    const rv::ray_record& primary = sent[0]->batch.rays[0];
    EXPECT_TRUE(primary.spawns) << "generation 0 < 3 bounces";
    EXPECT_EQ(primary.candidates_from, 1);
    const rv::ray_batch& gen1 = sent[1]->batch;
    ASSERT_EQ(gen1.rays.size(), 1u);
    EXPECT_EQ(gen1.rays[0].pixel, 1u);
    EXPECT_EQ(gen1.rays[0].generation, 1);
    EXPECT_EQ(gen1.rays[0].weight, 0.5f);
    EXPECT_TRUE(gen1.rays[0].spawns) << "generation 1 < 3 bounces";
    EXPECT_EQ(gen1.rays[0].candidates_from, 2) << "1 + RT_SKIP";
    // Placed like a primary ray: slices 0 and 1 along +z from z = -1.
    EXPECT_EQ(gen1.rays[0].slices.axis, 2u);
    EXPECT_EQ(gen1.rays[0].slices.count, 2);
    EXPECT_EQ(gen1.rays[0].first_value, 0u);
    EXPECT_EQ(gen1.values.size(), 2u);
    EXPECT_FALSE(gen1.last);
    // One cycle for the child, then row 1's two rays.
    EXPECT_EQ(sent[0]->at(), cycles(2));
    EXPECT_EQ(sent[1]->at(), cycles(3));
    EXPECT_EQ(sent[2]->at(), cycles(5));
    EXPECT_TRUE(sent[2]->batch.last);
}

TEST_F(RayGenerator, PerspectiveRaysFanOutFromTheEye)
{
    // 2 x 1, 60 degrees: t = tan 30 = 1 / sqrt 3, aspect 2, so pixel c gets
    // f + r (c - 0.5) t * 2 = ((1 - 2c) / sqrt 3, 0, 1) before normalising: (+-1/2, 0, sqrt 3 / 2),
    // 30 degrees either side of +z.
    program(RV_MODE_PROJ_PERSPECTIVE << RV_MODE_PROJ_SHIFT, 2, 1, 60.0f);
    start(SC_ZERO_TIME);
    run(ns(10000));
    ASSERT_EQ(vmu->batches().size(), 1u);
    const rv::ray_batch& b = vmu->batches()[0]->batch;
    for (int c = 0; c < 2; ++c) {
        const rv::ray_record& r = b.rays[c];
        EXPECT_EQ(r.geom.origin, rv::eq::vec3(1, 1, -4)) << "every ray starts at the eye";
        EXPECT_NEAR(r.geom.direction.x, c == 0 ? 0.5 : -0.5, 1e-12);
        EXPECT_NEAR(r.geom.direction.y, 0.0, 1e-12);
        EXPECT_NEAR(r.geom.direction.z, std::sqrt(3.0) / 2, 1e-12);
        EXPECT_EQ(r.slices.axis, 2u);
        EXPECT_EQ(r.slices.step, 1);
        // Slice k at t = (k + 4.5) / (sqrt 3 / 2): x = 1 +- t / 2 = 1 +- 2.6 (k = 0) is outside
        // [0, 2]: the ray misses the volume.
        EXPECT_EQ(r.slices.count, 0);
    }
}

TEST_F(RayGenerator, SpacingScalesTheRayIntoVoxelIndexSpace)
{
    program(0);
    ASSERT_EQ(bus->write32(RV_RAYGEN_SPACING_Z, float_to_bits(2.0f)), tlm::TLM_OK_RESPONSE);
    start(SC_ZERO_TIME);
    run(ns(10000));
    ASSERT_FALSE(vmu->batches().empty());
    const rv::ray_record& r = vmu->batches()[0]->batch.rays[0];
    // Index space: z / 2. The direction is not renormalised, so t stays the world distance.
    EXPECT_DOUBLE_EQ(r.geom.origin.z, -2.0);
    EXPECT_DOUBLE_EQ(r.geom.direction.z, 0.5);
    EXPECT_EQ(r.slices.count, 2);
    EXPECT_DOUBLE_EQ(rv::eq::slice_t(r.geom, 2, 0), 5.0)
        << "world z = -4 + 5 = 1: slice 0's centre";
}

} // namespace

namespace {

// ABORT (the SCU's reset, or a command failing while a frame runs): no row after it.
class RayGeneratorAbort : public RayGenerator {
protected:
    void write_ctrl(uint32_t v, const sc_time& delay = SC_ZERO_TIME)
    {
        sc_time d = delay;
        ASSERT_EQ(bus->access(tlm::TLM_WRITE_COMMAND, RV_RAYGEN_CTRL, &v, 4, d),
                  tlm::TLM_OK_RESPONSE);
    }
};

TEST_F(RayGeneratorAbort, ARunningFrameIssuesNoFurtherRow)
{
    program(0, 2, 6);
    start(SC_ZERO_TIME);
    run(cycles(4) + ns(1)); // rows 0 and 1 are in
    write_ctrl(RV_RAYGEN_CTRL_ABORT);
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), 0u) << "not busy from the abort on";
    run(ns(100000));
    EXPECT_EQ(vmu->batches().size(), 2u) << "of 6 rows";
    EXPECT_EQ(abort_probe->values.size(), 0u) << "the SCU asked: no frame-abort wire";
    // The next frame runs whole, from its own START.
    start(SC_ZERO_TIME);
    run(ns(100000));
    EXPECT_EQ(vmu->batches().size(), 2u + 6u);
    EXPECT_TRUE(vmu->batches().back()->batch.last);
}

TEST_F(RayGeneratorAbort, AStartRightAfterTheAbortIsTakenAtItsTime)
{
    program(0, 2, 6);
    start(SC_ZERO_TIME);
    run(cycles(1)); // inside row 0's two cycles
    write_ctrl(RV_RAYGEN_CTRL_ABORT);
    start(ns(50)); // before the aborted frame has woken
    run(ns(100000));
    const auto rows = vmu->batches();
    ASSERT_EQ(rows.size(), 6u) << "the aborted frame issued nothing, the new one all";
    EXPECT_EQ(rows[0]->at(), cycles(1) + ns(50) + cycles(2)) << "from the START's own time";
    EXPECT_TRUE(rows.back()->batch.last);
}

TEST_F(RayGeneratorAbort, AStartTakenDuringTheWindDownIsStoppedByTheNextAbort)
{
    program(0, 2, 6);
    start(SC_ZERO_TIME);
    run(cycles(1));
    write_ctrl(RV_RAYGEN_CTRL_ABORT);
    start(ns(50));
    write_ctrl(RV_RAYGEN_CTRL_ABORT); // before the thread has run at all
    run(ns(100000));
    EXPECT_TRUE(vmu->batches().empty()) << "neither frame issued a row";
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), 0u);
    start(SC_ZERO_TIME);
    run(ns(100000));
    EXPECT_EQ(vmu->batches().size(), 6u);
}

TEST_F(RayGeneratorAbort, AFrameAskedForButNotBegunNeverBegins)
{
    program(0, 2, 2);
    start(ns(1000));
    write_ctrl(RV_RAYGEN_CTRL_ABORT);
    run(ns(100000));
    EXPECT_TRUE(vmu->batches().empty());
    EXPECT_EQ(bus->read32(RV_RAYGEN_STATUS), 0u);
    write_ctrl(RV_RAYGEN_CTRL_ABORT); // idle: nothing to stop
    start(SC_ZERO_TIME);
    run(ns(100000));
    EXPECT_EQ(vmu->batches().size(), 2u);
}

} // namespace
