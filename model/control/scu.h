// SPDX-License-Identifier: MIT
// System Control Unit (s.4.1): takes commands, the volume and parameters from the host and passes
// them to the units over the internal bus. Writes voxel (p, q, r) into node p's X bank, node q's
// Y bank and node r's Z bank (triple storage, s.4.2.2): the host sends the volume once.
#ifndef RV_MODEL_CONTROL_SCU_H
#define RV_MODEL_CONTROL_SCU_H

#include <cstdint>
#include <deque>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/bus_config.h"
#include "common/frame_report.h"
#include "common/reg.h"

namespace rv {

class scu : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<scu> host_in;    // host bus: registers, windows
    tlm_utils::simple_initiator_socket<scu> bus_out; // internal bus: the units

    SC_HAS_PROCESS(scu);
    scu(sc_core::sc_module_name name, unsigned nodes, const bus_config& host_bus);

    // The host interrupt line (DONE or ERROR pending and IRQ_EN set), and the frame-done wire
    // from the shading unit: signals, not transactions.
    sc_core::sc_out<bool> irq;
    sc_core::sc_in<frame_report> frame_done_in;
    sc_core::sc_in<uint64_t> frames_aborted_in; // from the ray generator

    // Level the SCU drives on the interrupt line.
    bool irq_level() const { return m_irq; }
    reg_bank& regs() { return m_regs; }

private:
    enum class activity { idle, volume_stream, lut_stream, draining };

    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);

    // Commands (the FIFO is served in order; a command starts when the previous one is done).
    void push_command(uint32_t code);
    void start_next();
    void start_upload();
    void start_lut_load();
    void start_render();
    uint32_t render_error() const;
    uint32_t frame_cycle_ps() const;
    bool pass_parameters(uint32_t cycle_ps);
    void fail(uint32_t error);
    void stop_frame();
    void complete_at(const sc_core::sc_time& when);
    void on_complete();
    void reset();
    void update_irq();
    void frame_done();
    void frame_aborted();
    uint32_t status() const;

    // Stream window.
    tlm::tlm_response_status stream_in(const unsigned char* data, unsigned len,
                                       sc_core::sc_time& delay);
    void fan_out_plane();
    // Upload verification (RV_SCU_CTRL_VERIFY): the nodes read their banks back and the SCU
    // adds their sums per axis into BANK_SUM_X/Y/Z; false if a node did not answer.
    bool read_back_sums();
    void set_sum(uint32_t lo_register, uint64_t sum);
    void forward_lut_entries();

    // Internal bus access at absolute time m_engine_time, which it advances.
    bool internal(tlm::tlm_command cmd, uint64_t address, unsigned char* data, unsigned len);
    bool forward_cut_planes();
    bool internal_write32s(uint64_t address, std::initializer_list<uint32_t> words);

    const unsigned m_nodes;
    const bus_config m_host_bus; // how fast stream data arrives within a burst
    reg_bank m_regs;
    sc_core::sc_time m_now;         // time of the host access being served
    sc_core::sc_time m_engine_time; // when the SCU's internal engine is next free
    std::deque<uint32_t> m_fifo;
    activity m_activity = activity::idle;
    sc_core::sc_event m_complete_event;
    uint64_t m_generation = 0; // bumped by reset: a stale completion is ignored
    uint64_t m_pending_generation = 0;

    // Volume stream: one z-plane is gathered, then fanned out to the three banks.
    uint32_t m_dims[3] = {0, 0, 0};
    unsigned m_voxel_bytes = 1;
    uint64_t m_stream_left = 0;
    std::vector<unsigned char> m_plane;
    size_t m_plane_fill = 0;
    uint32_t m_plane_z = 0;
    std::vector<unsigned char> m_gather; // one x column of a plane, for node x's X bank
    unsigned m_configured_nodes = 0;     // nodes whose banks the last volume allocated
    bool m_verify = false;               // this upload is verified (CTRL.VERIFY at its start)
    uint64_t m_stream_sum = 0;           // positional sum of the planes so far
    bool m_volume_valid = false;

    // LUT stream: whole entries are forwarded; a partial entry waits in m_lut_carry.
    uint32_t m_lut_entries = 0;
    bool m_lut_valid = false;
    uint64_t m_lut_offset = 0;
    std::vector<unsigned char> m_lut_carry;

    bool m_frame_valid = false;
    bool m_rendering = false;
    uint32_t m_frame_cycle_ps = 0;
    sc_core::sc_time m_frame_start;
    bool m_irq = false;
};

} // namespace rv

#endif
