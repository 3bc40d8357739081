// SPDX-License-Identifier: MIT
#include "raygen/ray_generator.h"

#include <algorithm>

#include "revolver/revolver_regs.h"

namespace rv {

ray_generator::ray_generator(sc_core::sc_module_name name)
    : mmio_unit(name, "RAYGEN", RV_RAYGEN_SIZE), out("out"), children_in("children_in")
{
    children_in.register_b_transport(this, &ray_generator::children_transport);
    m_regs.on_write(RV_RAYGEN_CTRL, [this](uint32_t v) {
        if ((v & RV_RAYGEN_CTRL_START) && !m_busy) {
            m_busy = true;
            m_start.notify(m_access_time - sc_core::sc_time_stamp());
        }
        m_regs.set(RV_RAYGEN_CTRL, 0);
    });
    m_regs.on_read(RV_RAYGEN_STATUS, [this] { return m_busy ? RV_RAYGEN_STATUS_BUSY : 0u; });
    SC_THREAD(run);
}

eq::camera ray_generator::camera() const
{
    auto f = [this](uint32_t reg) { return static_cast<double>(bits_to_float(m_regs.get(reg))); };
    eq::camera c;
    c.perspective = ((m_regs.get(RV_RAYGEN_MODE) & RV_MODE_PROJ_MASK) >> RV_MODE_PROJ_SHIFT) ==
                    RV_MODE_PROJ_PERSPECTIVE;
    c.eye = {f(RV_RAYGEN_EYE_X), f(RV_RAYGEN_EYE_Y), f(RV_RAYGEN_EYE_Z)};
    c.center = {f(RV_RAYGEN_CENTER_X), f(RV_RAYGEN_CENTER_Y), f(RV_RAYGEN_CENTER_Z)};
    c.up = {f(RV_RAYGEN_UP_X), f(RV_RAYGEN_UP_Y), f(RV_RAYGEN_UP_Z)};
    c.fov_deg = f(RV_RAYGEN_FOV_DEG);
    c.view_height = f(RV_RAYGEN_VIEW_HEIGHT);
    c.width = m_regs.get(RV_RAYGEN_WIDTH);
    c.height = m_regs.get(RV_RAYGEN_HEIGHT);
    return c;
}

void ray_generator::run()
{
    for (;;) {
        sc_core::wait(m_start);
        generate_frame();
        m_busy = false;
    }
}

// The shading stage hands back a row's next generation (s.4.1): the generator issues it next.
void ray_generator::children_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&)
{
    std::swap(m_children, *batch_of(gp.get_data_ptr()));
    m_have_children = true;
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void ray_generator::issue(ray_batch& batch, const sc_core::sc_time& cycle)
{
    sc_core::wait(cycle * static_cast<double>(batch.rays.size()));
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_data_ptr(reinterpret_cast<unsigned char*>(&batch));
    gp.set_data_length(sizeof batch);
    gp.set_streaming_width(sizeof batch);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    out->b_transport(gp, delay);
}

// One batch per image row: the row's rays enter the pipeline one per machine cycle, so the row
// is handed on when its last ray has entered. Ray tracing: then the row's higher-order rays,
// generation by generation, until a generation has no children. The model issues a row's
// generations back to back; the machine would interleave them with the next rows' rays to hide
// the pipeline's round trip, so only the rays count, one cycle each (docs/design.md, "Timing").
void ray_generator::generate_frame()
{
    const eq::camera cam = camera();
    const sc_core::sc_time cycle(static_cast<double>(m_regs.get(RV_RAYGEN_CYCLE_PS)),
                                 sc_core::SC_PS);
    ray_batch batch;
    batch.continuous = ((m_regs.get(RV_RAYGEN_MODE) & RV_MODE_MODEL_MASK) >>
                        RV_MODE_MODEL_SHIFT) == RV_MODE_MODEL_CONTINUOUS;
    batch.dims[0] = m_regs.get(RV_RAYGEN_DIM_X);
    batch.dims[1] = m_regs.get(RV_RAYGEN_DIM_Y);
    batch.dims[2] = m_regs.get(RV_RAYGEN_DIM_Z);
    batch.cycle_ps = m_regs.get(RV_RAYGEN_CYCLE_PS);
    batch.spacing[0] = bits_to_float(m_regs.get(RV_RAYGEN_SPACING_X));
    batch.spacing[1] = bits_to_float(m_regs.get(RV_RAYGEN_SPACING_Y));
    batch.spacing[2] = bits_to_float(m_regs.get(RV_RAYGEN_SPACING_Z));
    const uint32_t mode = m_regs.get(RV_RAYGEN_MODE);
    batch.memory = (mode & RV_MODE_MEMORY_MASK) >> RV_MODE_MEMORY_SHIFT;
    batch.account = (mode & RV_MODE_ACCOUNT_MASK) != 0;
    batch.opacity_correct = (mode & RV_MODE_OPACITY_CORRECT_MASK) != 0;
    static const unsigned bits[4] = {0, 8, 12, 16};
    batch.fixed_bits = bits[(mode & RV_MODE_PRECISION_MASK) >> RV_MODE_PRECISION_SHIFT];
    const bool equal_step = ((mode & RV_MODE_SAMPLING_MASK) >> RV_MODE_SAMPLING_SHIFT) ==
                            RV_MODE_SAMPLING_EQUAL_STEP;
    batch.raytrace = (mode & RV_MODE_RAYTRACE_MASK) != 0;
    batch.rt_delta = bits_to_float(m_regs.get(RV_RAYGEN_RT_DELTA));
    const unsigned bounces = m_regs.get(RV_RAYGEN_RT_BOUNCES);
    const unsigned skip = m_regs.get(RV_RAYGEN_RT_SKIP);
    batch.section_ctrl = m_regs.get(RV_RAYGEN_SECTION_CTRL);
    auto reg_f = [this](uint32_t r) { return static_cast<double>(bits_to_float(m_regs.get(r))); };
    const eq::plane section{{reg_f(RV_RAYGEN_SECTION_PX), reg_f(RV_RAYGEN_SECTION_PY), reg_f(RV_RAYGEN_SECTION_PZ)},
                            {reg_f(RV_RAYGEN_SECTION_NX), reg_f(RV_RAYGEN_SECTION_NY), reg_f(RV_RAYGEN_SECTION_NZ)}};
    const bool section_on = (batch.section_ctrl & RV_SECTION_ON) != 0;
    const bool section_over = (batch.section_ctrl & RV_SECTION_OVER_VOLUME) != 0;
    eq::plane planes[RV_MAX_CUT_PLANES];
    const unsigned cuts = std::min<uint32_t>(m_regs.get(RV_RAYGEN_CUT_COUNT), RV_MAX_CUT_PLANES);
    for (unsigned i = 0; i < cuts; ++i) {
        auto f = [&](unsigned k) {
            return static_cast<double>(bits_to_float(m_regs.get(RV_RAYGEN_CUT_BASE + 24 * i + 4 * k)));
        };
        planes[i] = eq::plane{{f(0), f(1), f(2)}, {f(3), f(4), f(5)}};
    }
    // A ray's samples and its place in the batch's value memory.
    auto place = [&](ray_batch& b, ray_record& r, uint32_t& samples) {
        r.slices = equal_step ? eq::equal_step_samples(r.geom, b.dims)
                              : eq::sample_slices(r.geom, b.dims);
        eq::clip_samples(r.slices, r.geom, b.spacing, planes, cuts);
        r.spawns = b.raytrace && r.generation < bounces;
        r.candidates_from = rt::first_candidate(r.generation, skip);
        r.first_value = samples;
        samples += static_cast<uint32_t>(r.slices.count);
    };
    for (uint32_t row = 0; row < cam.height; ++row) {
        batch.rays.clear();
        uint32_t samples = 0;
        for (uint32_t col = 0; col < cam.width; ++col) {
            ray_record r;
            r.pixel = col + cam.width * row;
            r.geom = eq::index_ray(eq::camera_ray(cam, col, row), batch.spacing);
            place(batch, r, samples);
            if (section_on) {
                r.section = eq::section_hit(r.geom, batch.spacing, section, batch.dims,
                                            r.section_t, r.section_point);
                if (!section_over) r.slices.count = 0; // the section alone
                else eq::clip_to_behind(r.slices, r.geom, batch.spacing, section);
            }
            batch.rays.push_back(r);
        }
        batch.values.assign(samples, 0.0f);
        batch.first = row == 0;
        batch.last = row + 1 == cam.height;
        m_have_children = false;
        issue(batch, cycle);
        // The row's higher-order rays: the shading stage returned them during the transport.
        while (m_have_children) {
            m_have_children = false;
            ray_batch next = std::move(m_children);
            m_children = ray_batch{};
            samples = 0;
            for (ray_record& r : next.rays) place(batch, r, samples);
            batch.rays.swap(next.rays);
            batch.values.assign(samples, 0.0f);
            batch.first = false;
            issue(batch, cycle);
        }
    }
}

} // namespace rv
