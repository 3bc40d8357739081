// SPDX-License-Identifier: MIT
// One VMU node (s.4.2.2, Figs. 4-5): banks X, Y, Z holding slice i of each axis.
#ifndef RV_MODEL_VOXEL_VMU_NODE_H
#define RV_MODEL_VOXEL_VMU_NODE_H

#include <array>
#include <cstdint>
#include <vector>

#include "common/mmio_unit.h"
#include "common/ray_packet.h"

namespace rv {

enum axis : unsigned { axis_x = 0, axis_y = 1, axis_z = 2 };

class vmu_node : public mmio_unit {
public:
    vmu_node(sc_core::sc_module_name name, unsigned index);

    unsigned index() const { return m_index; }
    // Bytes held in the bank of `a` (0 when this node holds no slice of that axis).
    size_t bank_bytes(axis a) const { return m_banks[a].size(); }
    // Voxel (u, v) of this node's slice of axis a; u is the lower-numbered other axis.
    // Layout (the shared header's RV_VMU_BANK_*_OFFSET): offset = u + n_u * v.
    uint32_t voxel(axis a, uint32_t u, uint32_t v) const;
    uint32_t dim(axis a) const { return m_dims[a]; }
    unsigned voxel_bytes() const { return m_voxel_bytes; }
    // This node's sample of a ray on its slice of the ray's principal axis (s.4.2.2): 1 voxel
    // in the discrete model, the 4 grid values around the point, bilinear, in the continuous.
    float sample(const ray_record& ray, bool continuous) const;
    // Ray tracing (s.4.2.2 (3)): the crossed voxel and its 4 in-slice neighbours, i.e. the
    // samples of the main ray and of the 4 parallel rays (rt::parallel order).
    void sample_cross(const ray_record& ray, float& main, float parallel[4]) const;
    // The same, telling `log` the (x, y, z) of every voxel it reads (for bank accounting).
    template <class Log>
    float sample_logged(const ray_record& ray, bool continuous, const Log& log) const
    {
        const eq::slice_range& s = ray.slices;
        const axis a = static_cast<axis>(s.axis);
        double pu, pv;
        eq::slice_point(ray.geom, s, static_cast<int>(m_index), pu, pv);
        return eq::slice_sample(
            [&](int u, int v) {
                uint32_t at[3];
                at[s.axis] = m_index;
                at[s.u] = static_cast<uint32_t>(u);
                at[s.v] = static_cast<uint32_t>(v);
                log(at);
                return voxel(a, u, v);
            },
            pu, pv, static_cast<int>(m_dims[s.u]), static_cast<int>(m_dims[s.v]), continuous);
    }

private:
    tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset, unsigned char* data,
                                          unsigned len, bool debug) override;
    void configure();

    const unsigned m_index;
    std::array<uint32_t, 3> m_dims{};
    unsigned m_voxel_bytes = 1;
    std::array<std::vector<uint8_t>, 3> m_banks; // allocated only for the slices this node holds
};

} // namespace rv

#endif
