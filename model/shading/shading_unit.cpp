// SPDX-License-Identifier: MIT
#include "shading/shading_unit.h"

#include "revolver/revolver_regs.h"

namespace rv {

shading_unit::shading_unit(sc_core::sc_module_name name)
    : mmio_unit(name, "SHADE", RV_SHADE_SIZE), pixels_in("pixels_in"), frame_out("frame_out"),
      children_out("children_out")
{
    pixels_in.register_b_transport(this, &shading_unit::link_transport);
}

// Without shading a row is written as it arrives. With depth-gradient shading the unit holds a
// line buffer: row w is shaded when row w + 1 (its lower neighbour) has arrived.
void shading_unit::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    const ray_batch& batch = *batch_of(gp.get_data_ptr());
    const bool shaded = (m_regs.get(RV_SHADE_CTRL) & RV_SHADE_CTRL_DEPTH_GRADIENT) != 0;
    delay += cycles(m_regs.get(RV_SHADE_LATENCY), batch.cycle_ps);
    for (const ray_record& ray : batch.rays) {
        m_figures.samples += static_cast<uint64_t>(ray.slices.count) + (ray.section ? 1 : 0);
    }
    m_figures.rays += batch.rays.size();
    m_figures.conflicts += batch.conflicts;
    m_figures.stall_cycles += batch.stall_cycles;
    if (batch.raytrace) {
        trace_transport(batch, delay);
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
        return;
    }
    if (!batch.rays.empty()) {
        row r;
        r.first_pixel = batch.rays.front().pixel;
        r.composited = batch.composited;
        if (shaded) {
            r.points.resize(batch.rays.size());
            for (size_t i = 0; i < batch.rays.size(); ++i) {
                r.points[i] = eq::surface_of(batch.rays[i].geom,
                                             eq::kad{batch.composited[i], batch.depth[i]},
                                             batch.spacing);
            }
        }
        m_window.push_back(std::move(r));
    }
    if (!shaded) {
        while (!m_window.empty()) {
            emit_row(nullptr, m_window.front(), nullptr, delay);
            m_window.pop_front();
        }
    } else if (m_window.size() >= 2) {
        const size_t n = m_window.size();
        emit_row(n >= 3 ? &m_window[n - 3] : nullptr, m_window[n - 2], &m_window[n - 1], delay);
        if (n == 3) m_window.pop_front();
    }
    if (batch.last) {
        if (shaded && !m_window.empty()) {
            const size_t n = m_window.size();
            emit_row(n >= 2 ? &m_window[n - 2] : nullptr, m_window[n - 1], nullptr, delay);
        }
        m_window.clear();
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    if (batch.last) {
        if (m_frame_done) {
            m_frame_done(sc_core::sc_time_stamp() + delay, m_figures);
        }
        m_figures = frame_figures{};
    }
}

// Ray tracing (s.5.2): no shading. Each ray adds its weighted colour to its pixel's sum; at a
// hit the unit finds the normal from the 5 rays' hits and issues the reflected and refracted
// rays back to the ray generator. A row is written when a generation has no children.
void shading_unit::trace_transport(const ray_batch& batch, sc_core::sc_time& delay)
{
    rt::params p;
    p.weights = m_regs.get(RV_SHADE_RT_WEIGHTING) == RV_RT_WEIGHT_FIXED ? rt::weighting::fixed
                                                                         : rt::weighting::fresnel;
    p.reflect = bits_to_float(m_regs.get(RV_SHADE_RT_REFLECT));
    p.transmit = bits_to_float(m_regs.get(RV_SHADE_RT_TRANSMIT));
    if (!batch.rays.empty() && batch.rays.front().generation == 0) {
        m_trace_first_pixel = batch.rays.front().pixel;
        m_trace_sums.assign(batch.rays.size(), rt::pixel_sum{});
    }
    m_children.rays.clear();
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const rt::hit_record& h = batch.hits[r];
        // At the bounce limit a hit ends the ray: what lies beyond counts as background.
        const bool hit = ray.spawns && h.main >= 0;
        rt::add_ray(m_trace_sums[ray.pixel - m_trace_first_pixel], ray.weight, batch.composited[r], !hit);
        if (!hit) continue;
        rt::child_ray kids[2];
        const unsigned n = rt::children_of(ray.geom, ray.slices, batch.dims, batch.spacing, h,
                                           ray.weight, batch.composited[r].alpha, p, kids);
        for (unsigned k = 0; k < n; ++k) {
            ray_record c;
            c.pixel = ray.pixel;
            c.geom = rt::child_geometry(kids[k], batch.spacing);
            c.generation = static_cast<uint8_t>(ray.generation + 1);
            c.weight = kids[k].weight;
            m_children.rays.push_back(c);
        }
    }
    if (!m_children.rays.empty()) {
        tlm::tlm_generic_payload back;
        back.set_command(tlm::TLM_WRITE_COMMAND);
        back.set_data_ptr(reinterpret_cast<unsigned char*>(&m_children));
        back.set_data_length(sizeof m_children);
        back.set_streaming_width(sizeof m_children);
        children_out->b_transport(back, delay);
        return;
    }
    row out;
    out.first_pixel = m_trace_first_pixel;
    out.composited.resize(m_trace_sums.size());
    for (size_t i = 0; i < m_trace_sums.size(); ++i) out.composited[i] = rt::as_leaf(m_trace_sums[i]);
    emit_row(nullptr, out, nullptr, delay);
    if (batch.last) {
        if (m_frame_done) m_frame_done(sc_core::sc_time_stamp() + delay, m_figures);
        m_figures = frame_figures{};
    }
}

void shading_unit::emit_row(const row* up, const row& cur, const row* down,
                            sc_core::sc_time& delay)
{
    const float bg[3] = {bits_to_float(m_regs.get(RV_SHADE_BG_R)),
                         bits_to_float(m_regs.get(RV_SHADE_BG_G)),
                         bits_to_float(m_regs.get(RV_SHADE_BG_B))};
    const float ambient = bits_to_float(m_regs.get(RV_SHADE_AMBIENT));
    const float diffuse = bits_to_float(m_regs.get(RV_SHADE_DIFFUSE));
    const size_t width = cur.composited.size();
    const row* rows[3] = {up, &cur, down};
    m_out.resize(width * 4);
    for (size_t c = 0; c < width; ++c) {
        float factor = 1.0f;
        if (!cur.points.empty()) {
            const eq::surface_point* window[3][3];
            for (int r = 0; r < 3; ++r) {
                for (int k = 0; k < 3; ++k) {
                    const size_t col = c + k - 1; // wraps past the left edge: rejected below
                    window[r][k] = rows[r] != nullptr && col < width ? &rows[r]->points[col]
                                                                     : nullptr;
                }
            }
            factor = eq::shade_factor(window, ambient, diffuse);
        }
        eq::pixel_of(cur.composited[c], factor, bg, m_out.data() + 4 * c);
    }
    // A row's pixels are contiguous in the frame buffer.
    tlm::tlm_generic_payload wr;
    const unsigned bytes = static_cast<unsigned>(m_out.size() * sizeof(float));
    wr.set_command(tlm::TLM_WRITE_COMMAND);
    wr.set_address(static_cast<uint64_t>(cur.first_pixel) * RV_FB_PIXEL_BYTES);
    wr.set_data_ptr(reinterpret_cast<unsigned char*>(m_out.data()));
    wr.set_data_length(bytes);
    wr.set_streaming_width(bytes);
    frame_out->b_transport(wr, delay);
}

} // namespace rv
