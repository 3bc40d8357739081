// SPDX-License-Identifier: MIT
// libFuzzer harness of the driver against the virtual platform (issue 18, item 1): the input is a
// program, one opcode byte and its operands at a time, of driver calls (every public call, with
// arguments that are valid, at a limit, or raw bytes) and raw register and window accesses
// through the HAL, on one platform of 16 nodes the whole run shares. The invariants: no crash
// (ASan, UBSan), no hang (libFuzzer's -timeout), every call returns one of rv_status's values,
// the TLM-2.0 base protocol holds on every socket (the platform's checkers abort otherwise), and
// after rv_reset a known scene renders to the known image, checked every 16th input and on the
// corpus's first. Opcodes 240..255 reset, set upload verification and arm the platform's faults
// (docs/reliability.md, "Faults"), so that the driver's ways out of a fault are fuzzed too.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzz_platform.h"

namespace {

using rv::fuzz::k_nodes;
constexpr unsigned k_max_ops = 48;
constexpr unsigned k_check_every = 16;

// The input, read a byte at a time; 0 once it is used up.
class program {
public:
    program(const uint8_t* data, size_t size) : m_data(data), m_size(size) {}
    bool done() const { return m_at >= m_size; }
    uint8_t byte() { return m_at < m_size ? m_data[m_at++] : 0; }
    uint32_t u32()
    {
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(byte()) << (8 * i);
        return v;
    }
    // Values at the limits the checks draw, and raw bits now and then.
    float real()
    {
        static const float palette[] = {0.0f,
                                        1.0f,
                                        -1.0f,
                                        0.5f,
                                        8.0f,
                                        16.0f,
                                        -40.0f,
                                        179.9f,
                                        1e-30f,
                                        1e30f,
                                        3e38f,
                                        -0.0f,
                                        std::numeric_limits<float>::quiet_NaN(),
                                        std::numeric_limits<float>::infinity(),
                                        30.0f,
                                        2.0f};
        const uint8_t b = byte();
        if (b < 224) return palette[b % (sizeof palette / sizeof palette[0])];
        const uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
    // Each 4-byte word of a valid `T`: kept, a small integer, a palette value or raw bits.
    template <class T>
    void mutate(T& value)
    {
        static_assert(sizeof(T) % 4 == 0, "structs of 4-byte fields");
        unsigned char* words = reinterpret_cast<unsigned char*>(&value);
        const unsigned n = byte() % 4; // words changed
        for (unsigned k = 0; k < n; ++k) {
            const size_t at = 4 * (byte() % (sizeof(T) / 4));
            uint32_t w = 0;
            switch (byte() % 3) {
            case 0: w = byte() % 10; break;
            case 1: {
                const float f = real();
                std::memcpy(&w, &f, 4);
                break;
            }
            default: w = u32(); break;
            }
            std::memcpy(words + at, &w, 4);
        }
    }

private:
    const uint8_t* m_data;
    size_t m_size;
    size_t m_at = 0;
};

void expect_status(rv_status st, const char* call)
{
    if (static_cast<unsigned>(st) <= static_cast<unsigned>(RV_ERR_BANK_CORRUPT)) return;
    std::fprintf(stderr, "fuzz: %s returned %d, not an rv_status\n", call, static_cast<int>(st));
    std::abort();
}

struct harness : rv::fuzz::known_platform {
    uint64_t inputs = 0;

    void run(program& p, rv_device*& dev);
    void run_recovery_op(program& p, unsigned op, rv_device* dev);
};

// A reset, upload verification on or off (or a bad value), a fault armed (or a bad one), or the
// fault's state read and the fault disarmed.
void harness::run_recovery_op(program& p, unsigned op, rv_device* dev)
{
    switch (op % 4) {
    case 0: expect_status(rv_reset(dev), "rv_reset"); break;
    case 1: expect_status(rv_set_upload_verify(dev, p.byte() % 3), "rv_set_upload_verify"); break;
    case 2: {
        const uint32_t fault = p.byte() % (RV_VP_FAULT_BAD_BURST + 2); // one past the last
        const uint64_t n = p.byte() % 65;                              // 0 is refused
        const int r = rv_vp_inject_fault(vp, fault, n);
        if (r != (fault <= RV_VP_FAULT_BAD_BURST && n > 0 ? 0 : -1)) {
            std::fprintf(stderr, "fuzz: rv_vp_inject_fault(%u, %llu) returned %d\n", fault,
                         static_cast<unsigned long long>(n), r);
            std::abort();
        }
        break;
    }
    default:
        if (rv_vp_fault_fired(vp) < 0) {
            std::fprintf(stderr, "fuzz: rv_vp_fault_fired failed on a live platform\n");
            std::abort();
        }
        (void)rv_vp_inject_fault(vp, RV_VP_FAULT_NONE, 1);
        break;
    }
}

void harness::run(program& p, rv_device*& dev)
{
    static std::vector<float> frame(4 * 40 * 40 + 8);
    for (unsigned op = 0; op < k_max_ops && !p.done(); ++op) {
        const uint8_t code = p.byte();
        const bool null_arg = (code & 0x80) != 0 && p.byte() < 16; // now and then a NULL
        if (code >= 240) {
            run_recovery_op(p, code - 240u, null_arg ? nullptr : dev);
            continue;
        }
        switch (code % 20) {
        case 0: { // rv_upload_volume
            rv_volume_desc d{1u + p.byte() % 20, 1u + p.byte() % 20, 1u + p.byte() % 20,
                             RV_VOXEL_U8};
            // The format as the C driver sees an int: 2 is no rv_voxel_format (C++ may not
            // load it as one, so it goes in as bytes).
            const uint32_t format = p.byte() % 3;
            std::memcpy(&d.format, &format, sizeof format);
            const size_t bytes = static_cast<size_t>(d.nx) * d.ny * d.nz * (format == 1 ? 2 : 1);
            const size_t given = p.byte() < 16 ? bytes - 1 + p.byte() % 3 : bytes;
            expect_status(rv_upload_volume(dev, null_arg ? nullptr : &d, voxels.data(),
                                           std::min(given, voxels.size())),
                          "rv_upload_volume");
            break;
        }
        case 1: { // rv_load_lut, a valid table with a few fields changed
            const uint8_t which = p.byte();
            std::vector<rv_lut_entry>& base = which % 2 ? lut16 : lut8;
            std::vector<rv_lut_entry> t(base.begin(), base.end());
            for (unsigned k = p.byte() % 3; k > 0; --k) p.mutate(t[p.u32() % t.size()]);
            const size_t count = which % 7 == 6 ? t.size() - 1 : t.size();
            expect_status(rv_load_lut(dev, null_arg ? nullptr : t.data(), count), "rv_load_lut");
            break;
        }
        case 2: { // rv_set_view, kept to 39 x 39 pixels at most
            rv_view v = view;
            p.mutate(v);
            v.width %= 40;
            v.height %= 40;
            expect_status(rv_set_view(dev, null_arg ? nullptr : &v), "rv_set_view");
            break;
        }
        case 3: {
            rv_mode m = RV_MODE_INIT;
            p.mutate(m);
            expect_status(rv_set_mode(dev, null_arg ? nullptr : &m), "rv_set_mode");
            break;
        }
        case 4: {
            const float s[3] = {p.real(), p.real(), p.real()};
            expect_status(rv_set_spacing(dev, null_arg ? nullptr : s), "rv_set_spacing");
            break;
        }
        case 5: {
            rv_plane planes[RV_MAX_CUT_PLANES + 1] = {};
            const uint32_t n = p.byte() % (RV_MAX_CUT_PLANES + 2);
            for (uint32_t i = 0; i < n; ++i) {
                planes[i] = rv_plane{{8, 8, 8}, {1, 0, 0}};
                p.mutate(planes[i]);
            }
            expect_status(rv_set_cut_planes(dev, null_arg ? nullptr : planes, n),
                          "rv_set_cut_planes");
            break;
        }
        case 6: {
            rv_section s{1, static_cast<int>(p.byte() % 2), rv_plane{{8, 8, 8}, {0, 1, 0}}};
            p.mutate(s);
            expect_status(rv_set_section(dev, null_arg ? nullptr : &s), "rv_set_section");
            break;
        }
        case 7: {
            rv_raytrace rt{40.0f, 2, 1, RV_WEIGHT_FRESNEL, 0, 0, RV_NORMALS_PARALLEL_RAYS, 1};
            p.mutate(rt);
            rt.max_bounces %= 9; // up to one past the limit
            rt.supersample %= RV_RT_MAX_SUPERSAMPLE + 2;
            expect_status(rv_set_raytrace(dev, null_arg ? nullptr : &rt), "rv_set_raytrace");
            break;
        }
        case 8: {
            rv_timing t{160000, 80000, RV_LAYOUT_PAGE_PAIRS};
            p.mutate(t);
            expect_status(rv_set_timing(dev, null_arg ? nullptr : &t), "rv_set_timing");
            break;
        }
        case 9: expect_status(rv_render_start(dev), "rv_render_start"); break;
        case 10: expect_status(rv_wait(dev, 100u * p.byte()), "rv_wait"); break;
        case 11: { // rv_read_frame with the right count, one too few, or 0
            const size_t want = p.byte() % 3;
            size_t count = 4 * 40 * 40;
            rv_frame_info info{};
            if (rv_frame_info_get(dev, &info) == RV_OK) count = 4ull * info.width * info.height;
            if (want == 1 && count > 0) --count;
            if (want == 2) count = 0;
            expect_status(rv_read_frame(dev, null_arg ? nullptr : frame.data(),
                                        std::min(count, frame.size())),
                          "rv_read_frame");
            break;
        }
        case 12: {
            rv_frame_info info{};
            expect_status(rv_frame_info_get(dev, null_arg ? nullptr : &info), "rv_frame_info_get");
            (void)rv_device_error(dev);
            break;
        }
        case 13: { // a raw register write anywhere in the SCU's block
            const uint32_t reg = (p.u32() % RV_HOST_SCU_REGS_SIZE) & ~3u;
            uint32_t value = p.u32();
            // An image of up to 8192^2 is the machine's to render, but not in a fuzzer's time.
            if (reg == RV_SCU_IMG_WIDTH || reg == RV_SCU_IMG_HEIGHT) value %= 64;
            (void)hal->write32(hal->ctx, RV_HOST_SCU_REGS_BASE + reg, value);
            break;
        }
        case 14: {
            const uint32_t reg = (p.u32() % RV_HOST_SCU_REGS_SIZE) & ~3u;
            uint32_t v = 0;
            (void)hal->read32(hal->ctx, RV_HOST_SCU_REGS_BASE + reg, &v);
            break;
        }
        case 15: { // raw bytes into the stream window, as a host would push a volume or LUT
            uint8_t burst[64];
            const size_t n = 1 + p.byte() % sizeof burst;
            for (size_t i = 0; i < n; ++i) burst[i] = p.byte();
            (void)hal->write_block(hal->ctx, RV_HOST_STREAM_BASE + (p.byte() % 4) * 4, burst, n);
            break;
        }
        case 16: { // a raw read of the frame window
            float px[16];
            (void)hal->read_block(hal->ctx, RV_HOST_FRAME_BASE + 16u * p.byte(), px, sizeof px);
            break;
        }
        case 17: (void)hal->wait_irq(hal->ctx, 10u * p.byte()); break;
        case 18: { // close and open again: rv_open resets the device
            rv_close(dev);
            if (p.byte() < 32) {
                expect_status(rv_wait(dev, 1), "rv_wait on a closed handle");
            }
            dev = nullptr;
            rv_status st = rv_open(&dev, hal);
            expect_status(st, "rv_open");
            if (st == RV_ERR_BUS && rv_vp_fault_fired(vp) == 1) {
                // An armed bus error struck the open itself: without it the open succeeds.
                (void)rv_vp_inject_fault(vp, RV_VP_FAULT_NONE, 1);
                st = rv_open(&dev, hal);
            }
            if (dev == nullptr) {
                std::fprintf(stderr, "fuzz: rv_open failed on the platform\n");
                std::abort();
            }
            break;
        }
        default: {
            size_t entry = 0;
            const char *field = nullptr, *reason = nullptr;
            rv_lut_entry e = lut8[0];
            p.mutate(e);
            std::vector<rv_lut_entry> t(lut8);
            t[p.byte()] = e;
            expect_status(rv_check_lut(t.data(), t.size(), &entry, &field, &reason),
                          "rv_check_lut");
            break;
        }
        }
    }
}

harness& the_harness()
{
    static harness h;
    return h;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    harness& h = the_harness();
    rv::fuzz::record_input(data, size); // RV_FUZZ_RECORD=DIR (docs/reliability.md)
    rv_device* dev = nullptr;
    if (rv_open(&dev, h.hal) != RV_OK || dev == nullptr) {
        std::fprintf(stderr, "fuzz: rv_open failed at the start of an input\n");
        std::abort();
    }
    program p(data, size);
    h.run(p, dev);
    // A fault left armed strikes no later input.
    (void)rv_vp_inject_fault(h.vp, RV_VP_FAULT_NONE, 1);
    if (h.inputs++ % k_check_every == 0) {
        const rv_status reset = rv_reset(dev);
        const std::vector<float> again =
            reset == RV_OK ? h.known_frame_on(dev) : std::vector<float>{};
        rv_close(dev);
        h.expect_golden(again, "after rv_reset");
        return 0;
    }
    rv_close(dev);
    return 0;
}
