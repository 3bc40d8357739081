// SPDX-License-Identifier: MIT
// The plain renderer: the units' kernels in a loop over rows, no SystemC (plain_renderer.h).
#include "plain/plain_renderer.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/view.h"
#include "kernels/beam_acceleration.h"
#include "kernels/lut_kernel.h"
#include "kernels/raygen_kernel.h"
#include "kernels/shading_kernel.h"
#include "kernels/vcp_kernel.h"
#include "kernels/vmu_kernel.h"

namespace rv::plain {

settings settings_from(const rv_view& view, const rv_mode& mode, const float spacing[3])
{
    settings s;
    for (int i = 0; i < 3 && spacing != nullptr; ++i) s.spacing[i] = spacing[i];
    s.camera = eq::camera_of(view);
    s.continuous = mode.model == RV_CONTINUOUS;
    s.indexing = static_cast<eq::lut_indexing>(mode.lut_index); // RV_INDEX_* = RV_MODE_INDEX_*
    s.depth_gradient = mode.depth_gradient_shading != 0;
    s.equal_step = mode.sampling == RV_SAMPLING_EQUAL_STEP;
    s.opacity_correct = mode.opacity_correction != 0;
    s.fixed_bits = rv_precision_bits(static_cast<uint32_t>(mode.precision));
    s.ambient = mode.shading_ambient;
    s.diffuse = mode.shading_diffuse;
    s.raytrace = mode.raytrace != 0;
    s.gradient = mode.gradient_shading != 0;
    s.specular = mode.shading_specular;
    s.shininess = mode.shading_shininess;
    for (int i = 0; i < 3; ++i) {
        s.background[i] = view.background[i];
        s.light[i] = mode.light[i];
    }
    return s;
}

void set_section(settings& s, const rv_section& section)
{
    s.section_on = section.enabled != 0;
    s.section_over = section.over_volume != 0;
    s.section = planes_from(&section.plane, 1)[0];
}

void set_raytrace(settings& s, const rv_raytrace& r)
{
    if (r.normals != RV_NORMALS_PARALLEL_RAYS && r.normals != RV_NORMALS_GRADIENT)
        throw std::invalid_argument("plain renderer: unknown ray-tracing normals");
    if (r.supersample > RV_RT_MAX_SUPERSAMPLE) {
        throw std::invalid_argument("plain renderer: at most " +
                                    std::to_string(RV_RT_MAX_SUPERSAMPLE) + " rays a pixel side (" +
                                    std::to_string(r.supersample) + ")");
    }
    s.rt.delta = r.delta;
    s.rt.max_bounces = r.max_bounces;
    s.rt.skip = r.skip;
    s.rt.weights = r.weighting == RV_WEIGHT_FIXED ? rt::weighting::fixed : rt::weighting::fresnel;
    s.rt.reflect = r.reflect;
    s.rt.transmit = r.transmit;
    s.rt.normal_source =
        r.normals == RV_NORMALS_GRADIENT ? rt::normals::gradient : rt::normals::parallel_rays;
    s.rt.supersample = r.supersample > 1 ? r.supersample : 1;
}

std::vector<eq::plane> planes_from(const rv_plane* planes, size_t count)
{
    std::vector<eq::plane> out;
    for (size_t i = 0; i < count; ++i) {
        const rv_plane& p = planes[i];
        out.push_back(eq::plane{{p.point[0], p.point[1], p.point[2]},
                                {p.normal[0], p.normal[1], p.normal[2]}});
    }
    return out;
}

std::vector<eq::lut_entry> hardware_table(const rv_lut_entry* entries, size_t count)
{
    std::vector<eq::lut_entry> table(count);
    for (size_t i = 0; i < count; ++i) {
        const rv_lut_entry& e = entries[i];
        table[i] = eq::lut_entry{e.r, e.g, e.b, 1.0f - e.opacity, e.refractive_index};
    }
    return table;
}

namespace {

// The host-order volume read as the VMU nodes' banks: node k's bank of axis a holds slice k of
// that axis, voxel (u, v) with u along the lower-numbered other axis (the triple storage).
struct volume_banks {
    const volume_view& volume;
    uint32_t voxel(unsigned a, unsigned k, uint32_t u, uint32_t v) const
    {
        uint32_t at[3];
        at[a] = k;
        at[eq::slice_u(a)] = u;
        at[eq::slice_v(a)] = v;
        return voxel_at(volume, at[0], at[1], at[2]);
    }
    uint32_t dim(unsigned a) const { return volume.dims[a]; }
    // Slice k of axis a, for the kernel's reads: the host order's strides.
    kernel::detail::slice_ref slice(unsigned a, unsigned k) const
    {
        const size_t b = volume.voxel_bytes;
        const size_t stride[3] = {b, b * volume.dims[0], b * volume.dims[0] * volume.dims[1]};
        return {volume.data + k * stride[a], stride[eq::slice_u(a)], stride[eq::slice_v(a)],
                volume.voxel_bytes};
    }
};

// The units' configurations for these settings, as the SCU would write their registers.
struct stage_configs {
    kernel::raygen_config raygen;
    kernel::vmu_config vmu;
    kernel::lut_config lut;
    kernel::vcp_config vcp;
    kernel::shading_config shading;
};

stage_configs configs_of(const volume_view& volume, const settings& s)
{
    stage_configs c;
    kernel::raygen_config& g = c.raygen;
    g.camera = s.camera;
    for (int i = 0; i < 3; ++i) {
        g.dims[i] = c.shading.dims[i] = volume.dims[i];
        g.spacing[i] = c.shading.spacing[i] = s.spacing[i];
        c.shading.background[i] = s.background[i];
    }
    g.equal_step = s.equal_step;
    g.raytrace = s.raytrace;
    g.max_bounces = s.rt.max_bounces;
    g.skip = s.rt.skip;
    g.supersample = s.rt.supersample;
    if (s.raytrace &&
        uint64_t{s.camera.width} * g.supersample * g.supersample > RV_RT_MAX_ROW_RAYS) {
        throw std::invalid_argument("plain renderer: a supersampled row of more than " +
                                    std::to_string(RV_RT_MAX_ROW_RAYS) + " primary rays");
    }
    if (s.cut_planes.size() > RV_MAX_CUT_PLANES) {
        throw std::invalid_argument("plain renderer: more than " +
                                    std::to_string(RV_MAX_CUT_PLANES) + " cut planes");
    }
    g.cut_count = static_cast<unsigned>(s.cut_planes.size());
    std::copy(s.cut_planes.begin(), s.cut_planes.end(), g.cuts);
    g.section_on = s.section_on;
    g.section_over = s.section_over;
    g.section = s.section;
    c.vmu.continuous = s.continuous;
    c.vmu.raytrace = s.raytrace;
    c.vmu.rt_delta = s.rt.delta;
    c.vmu.rt_gradient = s.raytrace && s.rt.normal_source == rt::normals::gradient;
    // The oracle reads all 5 rays in full: comparing it with the model shows that what the
    // model skips cannot matter (docs/design.md, "Ray tracing").
    c.vmu.read_everything = true;
    c.lut.indexing = s.indexing;
    c.lut.opacity_correct = s.opacity_correct;
    c.lut.section_over = s.section_over;
    c.lut.raytrace = s.raytrace;
    c.lut.rt_delta = s.rt.delta;
    c.vmu.gradient = c.lut.gradient = s.gradient;
    c.lut.light.ambient = s.ambient;
    c.lut.light.diffuse = s.diffuse;
    c.lut.light.specular = s.specular;
    c.lut.light.shininess = s.shininess;
    for (int i = 0; i < 3; ++i) {
        c.lut.light.light[i] = s.light[i];
        // as the LUT's SPACING registers hold it: float32
        c.lut.light.spacing[i] = static_cast<float>(s.spacing[i]);
    }
    c.vcp.depth = s.depth_gradient;
    c.vcp.fixed_bits = s.fixed_bits;
    c.vcp.raytrace = s.raytrace;
    c.shading.depth_gradient = s.depth_gradient;
    c.shading.ambient = s.ambient;
    c.shading.diffuse = s.diffuse;
    c.shading.raytrace = s.raytrace;
    c.shading.rt = s.rt;
    return c;
}

} // namespace

// The pipeline of Fig. 2 as a loop: each row's batch through the same kernels the units call,
// in the same order, with the ray-tracing generations fed back as the ray generator does.
frame render(const volume_view& volume, const std::vector<eq::lut_entry>& table, const settings& s)
{
    if (table.empty()) throw std::invalid_argument("plain renderer: empty LUT");
    if (s.indexing == eq::lut_indexing::pair &&
        (table.size() != eq::k_pair_entries || volume.voxel_bytes != 1)) {
        throw std::invalid_argument(
            "plain renderer: pre-integrated classification needs an 8-bit volume and a table of "
            "65536 entries (" +
            std::to_string(table.size()) + " given)");
    }
    if (s.indexing == eq::lut_indexing::pair && s.raytrace) {
        throw std::invalid_argument("plain renderer: ray tracing classifies each sample on its "
                                    "own (s.5.1): no pre-integrated table");
    }
    const stage_configs c = configs_of(volume, s);
    const eq::camera& cam = s.camera;
    frame out;
    out.width = cam.width;
    out.height = cam.height;
    out.rgba.assign(4 * static_cast<size_t>(cam.width) * cam.height, 0.0f);
    std::vector<kernel::primary_hit> primary;
    if (s.record_surfaces) out.surfaces.resize(static_cast<size_t>(cam.width) * cam.height);
    const volume_banks banks{volume};
    // One bank per slice; the plain renderer reports no conflicts, the accounting only reads.
    const unsigned bank_count = std::max({volume.dims[0], volume.dims[1], volume.dims[2], 1u});
    bank_load load(bank_count);
    const kernel::lut_table lut{table.data(), table.size()};
    // The simulator's acceleration, exactly as the units use it (vmu_array, c_alpha_lut).
    std::unique_ptr<simulation> own;
    if (s.sim == nullptr) own = std::make_unique<simulation>();
    simulation& sim = s.sim != nullptr ? *s.sim : *own;
    const kernel::executor& exec = sim.executor();
    kernel::vmu_config vmu = c.vmu;
    kernel::lut_config lut_c = c.lut;
    kernel::occupancy& occ = sim.occupancy();
    occ.set_table(table.data(), table.size(), 0, s.indexing);
    occ.invalidate_table();
    // The volume's identity: its address and shape (settings::sim).
    const uint64_t volume_id = reinterpret_cast<uintptr_t>(volume.data) ^
                               (uint64_t{volume.dims[0]} << 1) ^ (uint64_t{volume.dims[1]} << 21) ^
                               (uint64_t{volume.dims[2]} << 41) ^ volume.voxel_bytes;
    kernel::accelerate_beam(vmu, sim, banks, volume_id);             // as vmu_array
    lut_c.compact = !sim.config().exhaustive && occ.table().clean(); // as c_alpha_lut
    kernel::line_buffer lines;
    kernel::trace_sums sums;
    std::vector<float> rgba;
    ray_batch& batch = sim.row_batch();
    auto write = [&](const kernel::shaded_row* up, const kernel::shaded_row& cur,
                     const kernel::shaded_row* down) {
        kernel::shade_row(c.shading, up, cur, down, rgba);
        std::copy(rgba.begin(), rgba.end(),
                  out.rgba.begin() + 4 * static_cast<size_t>(cur.first_pixel));
    };
    for (uint32_t row = 0; row < cam.height; ++row) {
        kernel::generate_row(c.raygen, row, batch, exec);
        // The row, then (ray tracing) each generation the shading kernel returned children for.
        for (;;) {
            kernel::count_batch(batch, out.rays, out.samples);
            kernel::vmu_read(vmu, banks, load, bank_count, batch, exec);
            out.computed_samples += kernel::computed_samples(batch);
            out.stall_cycles += batch.stall_cycles;
            kernel::lut_classify(lut_c, lut, batch, exec);
            kernel::vcp_composite(c.vcp, batch, exec);
            if (!s.raytrace) {
                lines.push(c.shading, batch, write);
                break;
            }
            kernel::shaded_row done;
            if (kernel::trace_generation(c.shading, sums, batch, done,
                                         s.record_surfaces ? &primary : nullptr)) {
                write(nullptr, done, nullptr);
                break;
            }
            kernel::next_generation(c.raygen, batch); // the children become the batch's rays
        }
    }
    for (const kernel::primary_hit& h : primary) {
        if (!out.surfaces[h.pixel].hit) out.surfaces[h.pixel] = primary_surface{true, h.surface};
    }
    return out;
}

} // namespace rv::plain
