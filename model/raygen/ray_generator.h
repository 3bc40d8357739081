// SPDX-License-Identifier: MIT
// Ray generation stage (s.4.1, s.4.2.1): one ray per pixel, parallel or perspective, with its
// principal axis and the slices it samples. One ray enters the pipeline per machine cycle.
#ifndef RV_MODEL_RAYGEN_RAY_GENERATOR_H
#define RV_MODEL_RAYGEN_RAY_GENERATOR_H

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/ray_packet.h"

namespace rv {

class ray_generator : public mmio_unit {
public:
    tlm_utils::simple_initiator_socket<ray_generator> out; // link to the VMU nodes
    // Ray tracing (s.4.1): the higher-order rays the shading stage returns.
    tlm_utils::simple_target_socket<ray_generator> children_in;

    SC_HAS_PROCESS(ray_generator);
    explicit ray_generator(sc_core::sc_module_name name);

    // The camera as the registers hold it.
    eq::camera camera() const;

private:
    void run();
    void generate_frame();
    void children_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // Issue `batch` to the VMU: its rays enter one per machine cycle.
    void issue(ray_batch& batch, const sc_core::sc_time& cycle);

    sc_core::sc_event m_start;
    ray_batch m_children; // the higher-order rays of the row's last generation
    bool m_have_children = false;
    bool m_busy = false;
};

} // namespace rv

#endif
