// SPDX-License-Identifier: MIT
// Fault injection (issue 18, item 3; docs/reliability.md, "Faults"): each fault the platform can
// be made to show gives its own driver status, nothing hangs, and after rv_reset the device
// renders the scene to the bits a fresh device renders. Upload verification detects the bank's
// flipped bit and the corrupted burst; without it they go through, and the picture is wrong.
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "revolver/revolver_vp.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

rv_vp_config machine()
{
    return machine_of(32);
}

const scene& the_scene()
{
    static const scene s = off_axis_scene(24, 20, 28, 32);
    return s;
}

const std::vector<float>& fresh_frame()
{
    static const std::vector<float> frame = [] {
        const rv_vp_config c = machine();
        vp_device d(&c);
        return render_vp(d, the_scene());
    }();
    return frame;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void arm(vp_device& d, rv_vp_fault fault, uint64_t n = 1)
{
    ASSERT_EQ(rv_vp_inject_fault(d.vp(), fault, n), 0);
    ASSERT_EQ(rv_vp_fault_fired(d.vp()), 0);
}

// After the fault: rv_reset, then the whole scene again, to a fresh device's bits.
void expect_recovery(vp_device& d)
{
    ASSERT_EQ(rv_reset(d.dev()), RV_OK);
    rv_frame_info info{};
    EXPECT_EQ(rv_frame_info_get(d.dev(), &info), RV_ERR_NO_FRAME) << "the reset forgot the frame";
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_VOLUME) << "and the volume";
    EXPECT_TRUE(same_bits(render_vp(d, the_scene()), fresh_frame()))
        << "after the reset the device renders as a fresh one";
}

// The status the upload of the scene's volume returns.
rv_status upload(vp_device& d)
{
    const scene& s = the_scene();
    return rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size());
}

// The scene loaded and its frame waited for (1 s of device time: 200 times the frame's).
rv_status render_and_wait(vp_device& d)
{
    load_scene(d.dev(), the_scene());
    const rv_status st = rv_render_start(d.dev());
    return st != RV_OK ? st : rv_wait(d.dev(), 1000000);
}

// One fault, the call it breaks, and the status that call returns.
struct case_result {
    rv_status status;
    bool fired;
};

case_result bus_error()
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    arm(d, RV_VP_FAULT_BUS_ERROR, 5); // a geometry register write of the upload
    const rv_status st = upload(d);
    const case_result r{st, rv_vp_fault_fired(d.vp()) == 1};
    expect_recovery(d);
    return r;
}

case_result no_answer()
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    arm(d, RV_VP_FAULT_NO_ANSWER);
    const rv_status st = render_and_wait(d);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_ERR_TIMEOUT) << "still no answer: the frame runs on";
    EXPECT_EQ(rv_set_view(d.dev(), &the_scene().view), RV_ERR_BUSY);
    const case_result r{st, rv_vp_fault_fired(d.vp()) == 1};
    expect_recovery(d);
    return r;
}

case_result lost_irq()
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    load_scene(d.dev(), the_scene());
    arm(d, RV_VP_FAULT_LOST_IRQ);
    check(rv_render_start(d.dev()), "start");
    const rv_status st = rv_wait(d.dev(), 1000000);
    const case_result r{st, rv_vp_fault_fired(d.vp()) == 1};
    // The interrupt was acknowledged: the next command's interrupt arrives.
    check(rv_render_start(d.dev()), "start again");
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_OK) << "the next interrupt is not lost";
    expect_recovery(d);
    return r;
}

// An upload fault with verification on: the upload is refused and leaves no volume.
case_result verified_upload(rv_vp_fault fault)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    check(rv_set_upload_verify(d.dev(), 1), "verify");
    arm(d, fault);
    const rv_status st = upload(d);
    const case_result r{st, rv_vp_fault_fired(d.vp()) == 1};
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_VOLUME) << "a corrupt volume is not valid";
    expect_recovery(d);
    return r;
}

case_result bank_flip()
{
    return verified_upload(RV_VP_FAULT_BANK_FLIP);
}

case_result bad_burst()
{
    return verified_upload(RV_VP_FAULT_BAD_BURST);
}

TEST(Faults, EachGivesItsOwnStatusAndTheDeviceRendersAfterAReset)
{
    const struct {
        const char* name;
        case_result (*run)();
        rv_status expected;
    } cases[] = {{"bus-error", bus_error, RV_ERR_BUS},
                 {"no-answer", no_answer, RV_ERR_TIMEOUT},
                 {"lost-irq", lost_irq, RV_ERR_LOST_IRQ},
                 {"bank-flip", bank_flip, RV_ERR_BANK_CORRUPT},
                 {"bad-burst", bad_burst, RV_ERR_UPLOAD_CORRUPT}};
    std::set<rv_status> seen;
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const case_result r = c.run();
        EXPECT_TRUE(r.fired) << "the fault struck";
        EXPECT_EQ(r.status, c.expected) << rv_status_str(r.status);
        seen.insert(r.status);
    }
    EXPECT_EQ(seen.size(), 5u) << "five faults, five statuses";
}

// Without verification the two upload faults go through: the upload succeeds and the picture is
// wrong (which is what verification is for). The flipped bit is where the fault plan says.
TEST(Faults, WithoutVerificationTheCorruptionReachesThePicture)
{
    const scene& s = the_scene();
    for (const rv_vp_fault fault : {RV_VP_FAULT_BANK_FLIP, RV_VP_FAULT_BAD_BURST}) {
        SCOPED_TRACE(fault);
        const rv_vp_config c = machine();
        vp_device d(&c);
        arm(d, fault);
        const std::vector<float> frame = render_vp(d, s);
        EXPECT_EQ(rv_vp_fault_fired(d.vp()), 1);
        EXPECT_FALSE(same_bits(frame, fresh_frame())) << "the corrupted voxel shows";
        if (fault != RV_VP_FAULT_BANK_FLIP) continue;
        // The centre voxel's X copy, in node nx/2 at (y + ny z), has its top bit flipped; its Z
        // copy (node nz/2) is intact.
        const uint32_t x = s.desc.nx / 2, y = s.desc.ny / 2, z = s.desc.nz / 2;
        const uint8_t sent = s.voxels[x + s.desc.nx * (y + static_cast<size_t>(s.desc.ny) * z)];
        const auto x_copy =
            d.debug_read(RV_VMU_NODE_BASE(x) + RV_VMU_BANK_X_OFFSET + y + s.desc.ny * z, 1);
        const auto z_copy =
            d.debug_read(RV_VMU_NODE_BASE(z) + RV_VMU_BANK_Z_OFFSET + x + s.desc.nx * y, 1);
        EXPECT_EQ(x_copy[0], sent ^ 0x80);
        EXPECT_EQ(z_copy[0], sent);
    }
}

// Verification moves no pixel and no frame figure; it costs the upload the banks' read-back.
TEST(Faults, VerificationMovesNoPixelAndCostsTheUploadTheReadBack)
{
    const scene& s = the_scene();
    uint64_t upload_ps[2] = {0, 0};
    rv_frame_info info[2]{};
    std::vector<float> frames[2];
    for (int verify = 0; verify < 2; ++verify) {
        const rv_vp_config c = machine();
        vp_device d(&c);
        check(rv_set_upload_verify(d.dev(), verify), "verify");
        const uint64_t t0 = rv_vp_time_ps(d.vp());
        check(upload(d), "upload");
        upload_ps[verify] = rv_vp_time_ps(d.vp()) - t0;
        check(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), "lut");
        check(rv_set_view(d.dev(), &s.view), "view");
        check(rv_set_mode(d.dev(), &s.mode), "mode");
        check(rv_render_start(d.dev()), "start");
        check(rv_wait(d.dev(), 1000000), "wait");
        frames[verify].resize(4 * static_cast<size_t>(s.view.width) * s.view.height);
        check(rv_read_frame(d.dev(), frames[verify].data(), frames[verify].size()), "read");
        check(rv_frame_info_get(d.dev(), &info[verify]), "info");
    }
    EXPECT_TRUE(same_bits(frames[0], frames[1]));
    EXPECT_EQ(info[0].simulated_ns, info[1].simulated_ns);
    // Each node reads its three slices back, one 80 ns page cycle a voxel, all nodes at once.
    const uint64_t read_back_ps =
        80000ull * (s.desc.ny * s.desc.nz + s.desc.nx * s.desc.nz + s.desc.nx * s.desc.ny);
    EXPECT_GE(upload_ps[1], upload_ps[0] + read_back_ps);
    EXPECT_LT(upload_ps[1], upload_ps[0] + read_back_ps + read_back_ps / 4) << "and little more";
    EXPECT_EQ(rv_set_upload_verify(nullptr, 1), RV_ERR_NULL);
}

// A reset the bus cuts short fails and may be made again; a lost interrupt of a command that
// failed gives the device's code too.
TEST(Faults, AResetABusErrorCutsShortIsMadeAgainAndALostErrorKeepsItsCode)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    load_scene(d.dev(), the_scene());
    arm(d, RV_VP_FAULT_BUS_ERROR, 2);
    EXPECT_EQ(rv_reset(d.dev()), RV_ERR_BUS);
    EXPECT_EQ(rv_vp_fault_fired(d.vp()), 1);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_VOLUME) << "a cut-short reset forgot it all";
    expect_recovery(d); // the second reset
    // Stray stream data while the frame runs makes the SCU fail (and end the frame): ERROR,
    // whose interrupt is lost; the wait finds the cause and the device's code is read.
    load_scene(d.dev(), the_scene());
    check(rv_render_start(d.dev()), "start");
    arm(d, RV_VP_FAULT_LOST_IRQ);
    const rv_hal* hal = rv_vp_hal(d.vp());
    const uint8_t junk[8] = {1};
    EXPECT_NE(hal->write_block(hal->ctx, RV_HOST_STREAM_BASE, junk, sizeof junk), RV_HAL_OK);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_ERR_LOST_IRQ);
    EXPECT_EQ(rv_vp_fault_fired(d.vp()), 1);
    EXPECT_EQ(rv_device_error(d.dev()), RV_SCU_ERR_STRAY_DATA);
    expect_recovery(d);
}

// 16-bit voxels: verification passes a good upload (every copy's sum with 2-byte values and
// their indices) and catches both corruptions, whichever byte of a voxel they hit.
TEST(Faults, VerificationOfSixteenBitVolumes)
{
    scene s = the_scene();
    s.desc.format = RV_VOXEL_U16;
    s.voxels = smooth_volume(s.desc.nx, s.desc.ny, s.desc.nz, 2);
    const struct {
        rv_vp_fault fault;
        uint64_t n;
        rv_status expected;
    } cases[] = {{RV_VP_FAULT_NONE, 1, RV_OK},
                 {RV_VP_FAULT_BANK_FLIP, 1, RV_ERR_BANK_CORRUPT},
                 {RV_VP_FAULT_BAD_BURST, 1, RV_ERR_UPLOAD_CORRUPT},
                 {RV_VP_FAULT_BAD_BURST, 2, RV_ERR_UPLOAD_CORRUPT}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.fault);
        const rv_vp_config config = machine();
        vp_device d(&config);
        check(rv_set_upload_verify(d.dev(), 1), "verify");
        arm(d, c.fault, c.n);
        EXPECT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), c.expected);
    }
}

TEST(Faults, TheInjectionApiRefusesWhatItCannotArm)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    EXPECT_EQ(rv_vp_inject_fault(d.vp(), 6, 1), -1) << "no such fault";
    EXPECT_EQ(rv_vp_inject_fault(d.vp(), RV_VP_FAULT_BUS_ERROR, 0), -1) << "n counts from 1";
    EXPECT_EQ(rv_vp_inject_fault(nullptr, RV_VP_FAULT_BUS_ERROR, 1), -1);
    EXPECT_EQ(rv_vp_fault_fired(nullptr), -1);
    EXPECT_EQ(rv_set_upload_verify(d.dev(), 2), RV_ERR_BAD_VALUE);
    // Armed and disarmed: nothing strikes.
    arm(d, RV_VP_FAULT_BUS_ERROR);
    arm(d, RV_VP_FAULT_NONE);
    EXPECT_TRUE(same_bits(render_vp(d, the_scene()), fresh_frame()));
    EXPECT_EQ(rv_vp_fault_fired(d.vp()), 0);
    uint32_t fault = 0;
    uint64_t n = 0;
    char error[160] = "";
    EXPECT_EQ(rv_vp_fault_parse("lost-irq@12", &fault, &n, error, sizeof error), 0);
    EXPECT_EQ(fault, static_cast<uint32_t>(RV_VP_FAULT_LOST_IRQ));
    EXPECT_EQ(n, 12u);
    EXPECT_EQ(rv_vp_fault_parse("bank-flip", &fault, &n, error, sizeof error), 0);
    EXPECT_EQ(n, 1u);
    for (const char* bad : {"", "flip", "bus-error@", "bus-error@0", "bus-error@-1",
                            "bus-error@4294967296", "bus-error@1x"}) {
        EXPECT_EQ(rv_vp_fault_parse(bad, &fault, &n, error, sizeof error), -1) << bad;
        EXPECT_NE(std::string(error), "") << bad;
    }
}

} // namespace
