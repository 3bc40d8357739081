// SPDX-License-Identifier: MIT
#include "voxel/vmu_array.h"

#include <algorithm>

#include "revolver/revolver_regs.h"

namespace rv {

vmu_array::vmu_array(sc_core::sc_module_name name, sc_core::sc_vector<vmu_node>& nodes)
    : sc_module(name), rays_in("rays_in"), values_out("values_out"), m_nodes(nodes),
      m_load(static_cast<unsigned>(nodes.size()))
{
    rays_in.register_b_transport(this, &vmu_array::b_transport);
}

void vmu_array::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch& batch = *batch_of(gp.get_data_ptr());
    if (batch.first) m_frame_stalls = 0;
    batch.conflicts = batch.stall_cycles = 0;
    const unsigned banks = static_cast<unsigned>(m_nodes.size());
    // Reads a triple-storage node makes in one machine cycle: the bank capacity per cycle.
    const uint32_t capacity = batch.continuous ? 4 : 1;
    if (batch.raytrace) {
        read_traced(batch);
        delay += mmio_unit::cycles(m_nodes[0].regs().get(RV_VMU_LATENCY), batch.cycle_ps);
        values_out->b_transport(gp, delay);
        return;
    }
    batch.section_values.assign((batch.section_ctrl & RV_SECTION_ON) ? batch.rays.size() : 0, 0.0f);
    for (size_t r = 0; r < batch.section_values.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        if (!ray.section) continue;
        // The section's point lies between slices: it reads the one or two slices around it.
        const axis a = static_cast<axis>(ray.slices.axis);
        batch.section_values[r] = eq::point_sample(
            [&](int k, int u, int v) { return m_nodes[k].voxel(a, u, v); }, ray.section_point,
            ray.slices, batch.dims, batch.continuous);
    }
    for (const ray_record& ray : batch.rays) {
        const eq::slice_range& s = ray.slices;
        float* out = batch.values.data() + ray.first_value;
        // The machine itself (triple banks, principal-axis sampling) cannot conflict: every
        // sample is on another slice, so in another node. Only the what-ifs are accounted,
        // unless ACCOUNT asks to count (and so show) it.
        if (!s.equal_step && batch.memory == RV_MODE_MEMORY_TRIPLE && !batch.account) {
            for (int j = 0; j < s.count; ++j) {
                const int k = s.first + j * s.step; // depth order: reversed for a negative direction
                out[j] = m_nodes[k].sample(ray, batch.continuous);
            }
            continue;
        }
        auto log = [&](const uint32_t voxel[3]) {
            m_load.add(bank_of(batch.memory, s.axis, voxel, banks));
        };
        const axis a = static_cast<axis>(s.axis);
        for (int j = 0; j < s.count; ++j) {
            if (!s.equal_step) {
                out[j] = m_nodes[s.first + j * s.step].sample_logged(ray, batch.continuous, log);
                continue;
            }
            // An equal-step sample lies between slices: it reads the principal-axis banks of
            // the one or two slices around it.
            const eq::vec3 p = eq::sample_point(ray.geom, s, j);
            out[j] = eq::point_sample(
                [&](int k, int u, int v) {
                    uint32_t at[3];
                    at[s.axis] = static_cast<uint32_t>(k);
                    at[s.u] = static_cast<uint32_t>(u);
                    at[s.v] = static_cast<uint32_t>(v);
                    log(at);
                    return m_nodes[k].voxel(a, u, v);
                },
                p, s, batch.dims, batch.continuous);
        }
        batch.stall_cycles += m_load.finish(capacity, batch.conflicts) - 1;
    }
    m_frame_stalls += batch.stall_cycles;
    // The row's last ray leaves the nodes LATENCY cycles after it entered, later by every stall
    // of this frame so far (the pipeline waited for the busy banks).
    delay += mmio_unit::cycles(m_nodes[0].regs().get(RV_VMU_LATENCY) + m_frame_stalls,
                               batch.cycle_ps);
    values_out->b_transport(gp, delay);
}

// Every node reads the crossed voxel and its 4 neighbours in the same cycle. The model reads
// only what can change the result (docs/design.md, "Ray tracing"): the main ray's samples up to
// its first surface candidate and one more (beyond them nothing is composited or located), and the
// parallel rays' samples up to k_neighbour_slices + 1 past that hit (beyond it their hits do not
// count). Without a hit the
// parallel rays are not needed. The plain renderer reads everything, so the tests that compare
// the two show that nothing read later could have mattered.
void vmu_array::read_traced(ray_batch& batch)
{
    batch.parallel_values.clear();
    for (ray_record& ray : batch.rays) {
        const eq::slice_range& s = ray.slices;
        float* main = batch.values.data() + ray.first_value;
        ray.read_parallel = 0;
        ray.first_parallel = static_cast<uint32_t>(batch.parallel_values.size());
        int hit = -1;
        int j = 0;
        for (; j < s.count && hit < 0; ++j) {
            main[j] = m_nodes[s.first + j * s.step].sample(ray, false);
            if (rt::is_candidate(main, j, ray.candidates_from, batch.rt_delta)) hit = j;
        }
        // One sample past the hit locates the surface between its two samples (rt::crossing).
        if (hit >= 0 && j < s.count) {
            main[j] = m_nodes[s.first + j * s.step].sample(ray, false);
            ++j;
        }
        ray.read_main = static_cast<uint32_t>(j);
        if (hit < 0 || !ray.spawns) continue; // no normal needed
        const int limit = std::min(s.count, hit + rt::k_neighbour_slices + 2);
        batch.parallel_values.resize(ray.first_parallel + 4 * static_cast<size_t>(limit));
        for (int k = 0; k < limit; ++k) {
            float centre;
            m_nodes[s.first + k * s.step].sample_cross(
                ray, centre, batch.parallel_values.data() + ray.first_parallel + 4 * k);
        }
        ray.read_parallel = static_cast<uint32_t>(limit);
    }
}

} // namespace rv
