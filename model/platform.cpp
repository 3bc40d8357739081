// SPDX-License-Identifier: MIT
// The whole machine built and bound in the block diagram's order (Fig. 2; platform.h).
#include "platform.h"

#include <stdexcept>

#include "revolver/revolver_regs.h"

namespace rv {

void platform_config::validate() const
{
    if (nodes == 0 || nodes > RV_MAX_NODES) {
        throw std::invalid_argument("platform: nodes must be 1.." + std::to_string(RV_MAX_NODES));
    }
    simulation.validate();
    host_bus.validate("platform.host_bus");
    internal_bus.validate("platform.internal_bus");
}

static const platform_config& validated(const platform_config& c)
{
    c.validate();
    return c;
}

platform::platform(sc_core::sc_module_name name, const platform_config& config)
    : sc_module(name), simulation(validated(config).simulation),
      host("host", config.host_bus),                     // the host computer's bus interface
      host_bus("host_bus", config.host_bus),             // host <-> SCU
      host_faults("host_faults", faults),                // faults of the host bus, when armed
      control("scu", config.nodes, config.host_bus),     // System Control Unit (s.4.1)
      internal_bus("internal_bus", config.internal_bus), // SCU <-> units
      raygen("raygen"),                                  // ray generation stage
      nodes("vmu", config.nodes,
            [](const char* n, size_t i) { return new vmu_node(n, static_cast<unsigned>(i)); }),
      vmu("vmu_beam", nodes), // the beam read over all nodes
      lut("lut"),             // c/alpha-LUT
      vcp("vcp"),             // VCP tree
      shading("shading"),     // shading stage
      frame("frame"),         // frame buffer
      link_rays("link_rays", "raygen", "vmu_beam", link_monitor::payload::rays),
      link_values("link_values", "vmu_beam", "lut", link_monitor::payload::rays),
      link_leaves("link_leaves", "lut", "vcp", link_monitor::payload::rays),
      link_pixels("link_pixels", "vcp", "shading", link_monitor::payload::rays),
      link_frame("link_frame", "shading", "frame", link_monitor::payload::bytes),
      irq_line("irq_line"), frame_done_line("frame_done_line"),
      frames_aborted_line("frames_aborted_line"), debug_port("debug_port"), m_config(config)
{
    // Host bus: the host sees only the SCU.
    connect(host.out, host_bus.in, "host_out", {});
    host_bus.name_initiator(0, "host");
    attach(host_bus, 0, RV_HOST_SCU_REGS_BASE, RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE, "scu",
           host_faults.in);
    connect(host_faults.out, control.host_in, "scu_host_in",
            protocol_target{RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE, true});
    control.irq.bind(irq_line); // the host interrupt
    host.irq.bind(irq_line);
    // The other fault points: the host's interrupt input, the frame-done wire, the banks.
    host.set_faults(faults);
    shading.set_faults(faults);

    // Internal bus, in the order of Fig. 2: ray generation, VMU, LUT, VCP tree, shading, frame.
    connect(control.bus_out, internal_bus.in, "scu_bus_out", {});
    internal_bus.name_initiator(0, "scu");
    connect(debug_port, internal_bus.in, "debug_port", {});
    internal_bus.name_initiator(1, "debug");
    unsigned t = 0;
    attach(internal_bus, t++, RV_RAYGEN_BASE, RV_RAYGEN_SIZE, "raygen", raygen.in);
    for (unsigned i = 0; i < config.nodes; ++i) {
        attach(internal_bus, t++, RV_VMU_NODE_BASE(i), RV_VMU_NODE_STRIDE,
               "vmu" + std::to_string(i), nodes[i].in);
        nodes[i].set_faults(faults);
    }
    attach(internal_bus, t++, RV_BEAM_BASE, RV_BEAM_SIZE, "vmu_beam", vmu.in);
    attach(internal_bus, t++, RV_LUT_BASE, RV_LUT_TABLE_BASE + RV_LUT_TABLE_SIZE - RV_LUT_BASE,
           "lut", lut.in);
    attach(internal_bus, t++, RV_VCP_BASE, RV_VCP_SIZE, "vcp", vcp.in);
    attach(internal_bus, t++, RV_SHADE_BASE, RV_SHADE_SIZE, "shading", shading.in);
    attach(internal_bus, t++, RV_FB_BASE, RV_FB_MEM_BASE + RV_FB_MEM_SIZE - RV_FB_BASE, "frame",
           frame.in);

    // The pipeline's links (s.4.1, Fig. 2): one transaction per batch of rays.
    // The units whose kernels the simulator accelerates share its state.
    raygen.attach(simulation);
    vmu.attach(simulation);
    lut.attach(simulation);
    vcp.attach(simulation);
    const protocol_target link{k_link_payload_bytes, false}; // one word: the ray count
    connect(raygen.out, link_rays.in, "raygen_out", link);   // rays -> every node reads its slice
    connect(link_rays.out, vmu.rays_in, "vmu_rays_in", link);
    connect(vmu.values_out, link_values.in, "vmu_values_out", link); // values -> c, transparency
    connect(link_values.out, lut.values_in, "lut_values_in", link);
    connect(lut.leaves_out, link_leaves.in, "lut_leaves_out", link); // (K, alpha) -> eq. (4) tree
    connect(link_leaves.out, vcp.leaves_in, "vcp_leaves_in", link);
    connect(vcp.pixels_out, link_pixels.in, "vcp_pixels_out", link); // composited rays -> pixels
    connect(link_pixels.out, shading.pixels_in, "shading_pixels_in", link);
    const protocol_target rows{RV_FB_MEM_SIZE, false}; // shaded rows -> the frame memory
    connect(shading.frame_out, link_frame.in, "shading_frame_out", rows);
    connect(link_frame.out, frame.pixels_in, "frame_pixels_in", rows);
    shading.frame_done.bind(frame_done_line); // the frame-done wire to the SCU
    control.frame_done_in.bind(frame_done_line);
    raygen.frames_aborted.bind(frames_aborted_line); // a frame a stage's error ended
    control.frames_aborted_in.bind(frames_aborted_line);
}

template <class From, class To>
void platform::connect(From& from, To& to, const std::string& what, const protocol_target& target)
{
    if (!m_config.check_protocol) {
        from.bind(to);
        return;
    }
    const std::string name = "check_" + what;
    protocol_checker& c = *m_checkers.emplace_back(
        std::make_unique<protocol_checker>(name.c_str(), m_protocol, target));
    from.bind(c.in);
    c.out.bind(to);
}

template <class To>
void platform::attach(system_bus& bus, unsigned index, uint64_t base, uint64_t size,
                      const std::string& name, To& socket)
{
    // Every target here serves plain memory-mapped reads: a debug read must see the same.
    connect(bus.out, socket, name, protocol_target{size, true});
    bus.map(index, base, size, name);
}

unsigned platform::debug_access(tlm::tlm_command command, uint64_t address, void* data,
                                unsigned len)
{
    tlm::tlm_generic_payload gp;
    gp.set_command(command);
    gp.set_address(address);
    gp.set_data_ptr(static_cast<unsigned char*>(data));
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    return debug_port->transport_dbg(gp);
}

void platform::set_trace(trace_sink* sink)
{
    host_bus.set_trace(sink);
    internal_bus.set_trace(sink);
    for (link_monitor* l : {&link_rays, &link_values, &link_leaves, &link_pixels, &link_frame}) {
        l->set_trace(sink);
    }
}

std::map<std::string, uint64_t> platform::transaction_counts() const
{
    std::map<std::string, uint64_t> by_range;
    host_bus.add_counts(by_range);
    internal_bus.add_counts(by_range);
    for (const link_monitor* l :
         {&link_rays, &link_values, &link_leaves, &link_pixels, &link_frame}) {
        if (l->transactions() != 0) by_range[l->target()] += l->transactions();
    }
    std::map<std::string, uint64_t> by_unit;
    for (const auto& [name, n] : by_range) {
        const bool node = name.rfind("vmu", 0) == 0 && name.size() > 3 &&
                          name.find_first_not_of("0123456789", 3) == std::string::npos;
        by_unit[node ? "vmu" : name] += n;
    }
    return by_unit;
}

std::string platform::describe_address_map() const
{
    return "host bus:\n" + host_bus.describe_map() + "internal bus:\n" +
           internal_bus.describe_map();
}

} // namespace rv
