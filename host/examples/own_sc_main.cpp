// SPDX-License-Identifier: MIT
// A SystemC top level of the user's own (docs/systemc-library.md): it instantiates the platform,
// binds its own test bench to the host bus and the interrupt line, and runs the unmodified C
// driver inside the simulation, in the bench's thread, through a HAL written on b_transport.
// It renders an 8^3 block of one value along z and checks the frame against the closed form
// (8 samples of transparency 0.9 over a blue background). Prints "own_sc_main: ok".
#include <cmath>
#include <cstdio>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "platform.h" // installed in include/revolver/model
#include "revolver/revolver.h"

namespace {

class bench : public sc_core::sc_module {
public:
    tlm_utils::simple_initiator_socket<bench> out{"out"};
    sc_core::sc_in<bool> irq{"irq"};
    bool passed = false;

    SC_HAS_PROCESS(bench);
    explicit bench(sc_core::sc_module_name name) : sc_module(name) { SC_THREAD(run); }

private:
    // The HAL: each operation one (or, for blocks, a few) TLM transactions from this thread.
    bool transport(tlm::tlm_command command, uint32_t address, unsigned char* data, size_t len)
    {
        for (size_t done = 0; done < len;) {
            const unsigned n = static_cast<unsigned>(len - done < 4096 ? len - done : 4096);
            tlm::tlm_generic_payload gp;
            gp.set_command(command);
            gp.set_address(address + done);
            gp.set_data_ptr(data + done);
            gp.set_data_length(n);
            gp.set_streaming_width(n);
            gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
            sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
            out->b_transport(gp, delay);
            wait(delay);
            if (!gp.is_response_ok()) return false;
            done += n;
        }
        return true;
    }
    static bench& self(void* ctx) { return *static_cast<bench*>(ctx); }
    static int read32(void* ctx, uint32_t address, uint32_t* value)
    {
        unsigned char b[4] = {0, 0, 0, 0};
        const bool ok = self(ctx).transport(tlm::TLM_READ_COMMAND, address, b, 4);
        *value = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<uint32_t>(b[3]) << 24);
        return ok ? RV_HAL_OK : RV_HAL_BUS_ERROR;
    }
    static int write32(void* ctx, uint32_t address, uint32_t value)
    {
        unsigned char b[4] = {
            static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
            static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 24)};
        return self(ctx).transport(tlm::TLM_WRITE_COMMAND, address, b, 4) ? RV_HAL_OK
                                                                          : RV_HAL_BUS_ERROR;
    }
    static int write_block(void* ctx, uint32_t address, const void* data, size_t len)
    {
        auto* p = static_cast<unsigned char*>(const_cast<void*>(data));
        return self(ctx).transport(tlm::TLM_WRITE_COMMAND, address, p, len) ? RV_HAL_OK
                                                                            : RV_HAL_BUS_ERROR;
    }
    static int read_block(void* ctx, uint32_t address, void* data, size_t len)
    {
        auto* p = static_cast<unsigned char*>(data);
        return self(ctx).transport(tlm::TLM_READ_COMMAND, address, p, len) ? RV_HAL_OK
                                                                           : RV_HAL_BUS_ERROR;
    }
    static int wait_irq(void* ctx, uint32_t timeout_us)
    {
        bench& b = self(ctx);
        if (!b.irq.read())
            b.wait(sc_core::sc_time(timeout_us, sc_core::SC_US), b.irq.posedge_event());
        return b.irq.read() ? RV_HAL_OK : RV_HAL_TIMEOUT;
    }

    bool render_block()
    {
        const rv_hal hal = {this, read32, write32, write_block, read_block, wait_irq};
        rv_device* dev = nullptr;
        if (rv_open(&dev, &hal) != RV_OK) return false;
        const uint32_t n = 8;
        std::vector<unsigned char> voxels(n * n * n, 200);
        const rv_volume_desc desc = {n, n, n, RV_VOXEL_U8};
        std::vector<rv_lut_entry> lut(256, rv_lut_entry{0, 0, 0, 0, 1});
        lut[200] = rv_lut_entry{1.0f, 0.5f, 0.25f, 0.1f, 1.0f};
        rv_view view = RV_VIEW_INIT;
        view.projection = RV_PARALLEL;
        view.eye[0] = view.eye[1] = view.center[0] = view.center[1] = view.center[2] = n / 2.0f;
        view.eye[2] = -10.0f;
        view.view_height = static_cast<float>(n);
        view.width = view.height = n;
        view.background[2] = 0.5f;
        std::vector<float> frame(4 * n * n);
        rv_status st = rv_upload_volume(dev, &desc, voxels.data(), voxels.size());
        if (st == RV_OK) st = rv_load_lut(dev, lut.data(), lut.size());
        if (st == RV_OK) st = rv_set_view(dev, &view);
        if (st == RV_OK) st = rv_render_start(dev);
        if (st == RV_OK) st = rv_wait(dev, 1000000u);
        if (st == RV_OK) st = rv_read_frame(dev, frame.data(), frame.size());
        rv_close(dev);
        if (st != RV_OK) {
            std::printf("own_sc_main: %s\n", rv_status_str(st));
            return false;
        }
        // L = 8 samples of transparency 0.9: opacity 1 - 0.9^8, colour c (1 - 0.9^8).
        const double coverage = 1.0 - std::pow(0.9, 8);
        for (uint32_t p = 0; p < n * n; ++p) {
            const double want[4] = {coverage, 0.5 * coverage,
                                    0.25 * coverage + 0.5 * (1 - coverage), coverage};
            for (int c = 0; c < 4; ++c) {
                if (std::fabs(frame[4 * p + c] - want[c]) > 1e-6) {
                    std::printf("own_sc_main: pixel %u channel %d is %g, not %g\n", p, c,
                                frame[4 * p + c], want[c]);
                    return false;
                }
            }
        }
        return true;
    }

    void run()
    {
        passed = render_block();
        sc_core::sc_stop();
    }
};

} // namespace

int sc_main(int, char**)
{
    rv::platform machine("revolver", rv::platform_config{});
    bench test_bench("bench");
    test_bench.out.bind(machine.host_bus.in); // beside the platform's own (idle) host bridge
    machine.host_bus.name_initiator(1, "bench");
    test_bench.irq.bind(machine.irq_line);
    sc_core::sc_start();
    std::printf("own_sc_main: %s (simulated %.3f us)\n", test_bench.passed ? "ok" : "FAILED",
                sc_core::sc_time_stamp().to_seconds() * 1e6);
    return test_bench.passed ? 0 : 1;
}
