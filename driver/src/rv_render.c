/* SPDX-License-Identifier: MIT
 * View, spacing, cut planes, section, timing, ray tracing; render start/wait and frame read-back.
 * The mode is in rv_mode.c. */
#include <math.h>

#include "rv_internal.h"

static bool finite3(const float v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* A camera is degenerate when eye == center or up is (nearly) parallel to the view direction. */
static bool camera_is_degenerate(const rv_view *v)
{
    double f[3], len2 = 0.0, up2 = 0.0, c2 = 0.0;
    for (int i = 0; i < 3; ++i) {
        f[i] = (double)v->center[i] - (double)v->eye[i];
        len2 += f[i] * f[i];
        up2 += (double)v->up[i] * v->up[i];
    }
    if (len2 == 0.0 || up2 == 0.0) {
        return true;
    }
    double c[3] = {f[1] * v->up[2] - f[2] * v->up[1], f[2] * v->up[0] - f[0] * v->up[2],
                   f[0] * v->up[1] - f[1] * v->up[0]};
    for (int i = 0; i < 3; ++i) {
        c2 += c[i] * c[i];
    }
    /* sin^2 of the angle between f and up below 1e-8: under 0.006 degrees apart */
    return c2 <= 1e-8 * len2 * up2;
}

rv_status rv_set_view(rv_device *dev, const rv_view *view)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || view == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (view->width == 0 || view->height == 0 || view->width > RV_MAX_IMAGE_SIDE ||
        view->height > RV_MAX_IMAGE_SIDE) {
        return RV_ERR_BAD_VIEW;
    }
    if (view->projection != RV_PARALLEL && view->projection != RV_PERSPECTIVE) {
        return RV_ERR_BAD_VALUE;
    }
    if (!finite3(view->eye) || !finite3(view->center) || !finite3(view->up) ||
        !finite3(view->background) || !isfinite(view->fov_deg) || !isfinite(view->view_height)) {
        return RV_ERR_BAD_VALUE;
    }
    if (view->projection == RV_PERSPECTIVE && !(view->fov_deg > 0.0f && view->fov_deg < 180.0f)) {
        return RV_ERR_BAD_VIEW;
    }
    if (view->projection == RV_PARALLEL && !(view->view_height > 0.0f)) {
        return RV_ERR_BAD_VIEW;
    }
    if (camera_is_degenerate(view)) {
        return RV_ERR_BAD_VIEW;
    }
    static const uint32_t vec_regs[3][3] = {
        {RV_SCU_EYE_X, RV_SCU_EYE_Y, RV_SCU_EYE_Z},
        {RV_SCU_CENTER_X, RV_SCU_CENTER_Y, RV_SCU_CENTER_Z},
        {RV_SCU_UP_X, RV_SCU_UP_Y, RV_SCU_UP_Z},
    };
    const float *vecs[3] = {view->eye, view->center, view->up};
    dev->view_valid = false;
    rv_status st = RV_OK;
    for (int v = 0; v < 3 && st == RV_OK; ++v) {
        for (int i = 0; i < 3 && st == RV_OK; ++i) {
            st = rv_reg_write(dev, vec_regs[v][i], rv_f32_bits(vecs[v][i]));
        }
    }
    if (st != RV_OK || (st = rv_reg_write(dev, RV_SCU_IMG_WIDTH, view->width)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_IMG_HEIGHT, view->height)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_FOV_DEG, rv_f32_bits(view->fov_deg))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_VIEW_HEIGHT, rv_f32_bits(view->view_height))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_BG_R, rv_f32_bits(view->background[0]))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_BG_G, rv_f32_bits(view->background[1]))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_BG_B, rv_f32_bits(view->background[2]))) != RV_OK) {
        return st;
    }
    dev->view = *view;
    if ((st = rv_write_render_mode(dev)) != RV_OK) {
        return st;
    }
    dev->view_valid = true;
    return RV_OK;
}

rv_status rv_set_spacing(rv_device *dev, const float spacing[3])
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || spacing == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    for (int i = 0; i < 3; ++i) {
        if (!isfinite(spacing[i]) || !(spacing[i] > 0.0f)) {
            return RV_ERR_BAD_VALUE;
        }
    }
    rv_status st;
    if ((st = rv_reg_write(dev, RV_SCU_SPACING_X, rv_f32_bits(spacing[0]))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_SPACING_Y, rv_f32_bits(spacing[1]))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_SPACING_Z, rv_f32_bits(spacing[2]))) != RV_OK) {
        return st;
    }
    return RV_OK;
}

rv_status rv_set_cut_planes(rv_device *dev, const rv_plane *planes, uint32_t count)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || (planes == NULL && count > 0)) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (count > RV_MAX_CUT_PLANES) {
        return RV_ERR_BAD_VALUE;
    }
    for (uint32_t i = 0; i < count; ++i) {
        if (!finite3(planes[i].point) || !finite3(planes[i].normal) ||
            (planes[i].normal[0] == 0.0f && planes[i].normal[1] == 0.0f &&
             planes[i].normal[2] == 0.0f)) {
            return RV_ERR_BAD_VALUE;
        }
    }
    rv_status st;
    for (uint32_t i = 0; i < count; ++i) {
        const float *words[2] = {planes[i].point, planes[i].normal};
        for (uint32_t w = 0; w < RV_CUT_PLANE_WORDS; ++w) {
            st = rv_reg_write(dev, RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, w),
                              rv_f32_bits(words[w / 3][w % 3]));
            if (st != RV_OK) {
                return st;
            }
        }
    }
    return rv_reg_write(dev, RV_SCU_CUT_COUNT, count);
}

rv_status rv_set_section(rv_device *dev, const rv_section *section)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || section == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    const rv_plane *p = &section->plane;
    if ((section->enabled != 0 && section->enabled != 1) ||
        (section->over_volume != 0 && section->over_volume != 1)) {
        return RV_ERR_BAD_VALUE;
    }
    if (section->enabled &&
        (!finite3(p->point) || !finite3(p->normal) ||
         (p->normal[0] == 0.0f && p->normal[1] == 0.0f && p->normal[2] == 0.0f))) {
        return RV_ERR_BAD_VALUE;
    }
    const uint32_t words[7] = {(section->enabled ? RV_SECTION_ON : 0u) |
                                   (section->over_volume ? RV_SECTION_OVER_VOLUME : 0u),
                               rv_f32_bits(p->point[0]),
                               rv_f32_bits(p->point[1]),
                               rv_f32_bits(p->point[2]),
                               rv_f32_bits(p->normal[0]),
                               rv_f32_bits(p->normal[1]),
                               rv_f32_bits(p->normal[2])};
    /* SECTION_CTRL, PX .. NZ are neighbours (revolver_regs.h checks it). */
    for (uint32_t i = 0; i < 7; ++i) {
        const rv_status st = rv_reg_write(dev, RV_SCU_SECTION_CTRL + 4u * i, words[i]);
        if (st != RV_OK) {
            return st;
        }
    }
    dev->section = *section;
    return RV_OK;
}

rv_status rv_set_timing(rv_device *dev, const rv_timing *timing)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || timing == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (timing->dram_access_ps == 0 || timing->dram_access_ps > RV_DRAM_TIME_MAX_PS ||
        timing->dram_page_ps == 0 || timing->dram_page_ps > RV_DRAM_TIME_MAX_PS ||
        (timing->layout != RV_LAYOUT_PAGE_PAIRS && timing->layout != RV_LAYOUT_RANDOM &&
         timing->layout != RV_LAYOUT_PAGE_ROW)) {
        return RV_ERR_BAD_VALUE;
    }
    rv_status st;
    if ((st = rv_reg_write(dev, RV_SCU_DRAM_ACCESS_PS, timing->dram_access_ps)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_DRAM_PAGE_PS, timing->dram_page_ps)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_DRAM_LAYOUT, (uint32_t)timing->layout)) != RV_OK) {
        return st;
    }
    return RV_OK;
}

rv_status rv_set_raytrace(rv_device *dev, const rv_raytrace *rt)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || rt == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (!isfinite(rt->delta) || !(rt->delta > 0.0f) || rt->max_bounces > RV_RT_MAX_BOUNCES ||
        rt->skip > RV_RT_MAX_SKIP ||
        (rt->weighting != RV_WEIGHT_FRESNEL && rt->weighting != RV_WEIGHT_FIXED) ||
        !isfinite(rt->reflect) || !isfinite(rt->transmit) || rt->reflect < 0.0f ||
        rt->transmit < 0.0f || !(rt->reflect + rt->transmit <= 1.0f) ||
        (rt->normals != RV_NORMALS_PARALLEL_RAYS && rt->normals != RV_NORMALS_GRADIENT) ||
        rt->supersample > RV_RT_MAX_SUPERSAMPLE) {
        return RV_ERR_BAD_VALUE;
    }
    const uint32_t options =
        (rt->normals == RV_NORMALS_GRADIENT ? RV_RT_OPTION_GRADIENT_NORMALS : 0u) |
        (rt->supersample << RV_RT_SUPERSAMPLE_SHIFT);
    dev->raytrace_valid = false;
    rv_status st;
    if ((st = rv_reg_write(dev, RV_SCU_RT_DELTA, rv_f32_bits(rt->delta))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_BOUNCES, rt->max_bounces)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_SKIP, rt->skip)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_WEIGHTING, (uint32_t)rt->weighting)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_REFLECT, rv_f32_bits(rt->reflect))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_TRANSMIT, rv_f32_bits(rt->transmit))) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_RT_OPTIONS, options)) != RV_OK) {
        return st;
    }
    dev->raytrace_valid = true;
    dev->rt_supersample = rt->supersample;
    return RV_OK;
}

rv_status rv_render_start(rv_device *dev)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (!dev->volume_valid) {
        return RV_ERR_NO_VOLUME;
    }
    if (!dev->lut_valid) {
        return RV_ERR_NO_LUT;
    }
    if (dev->lut_entries != rv_lut_entries_for(dev->volume.format, dev->mode.lut_index)) {
        return RV_ERR_LUT_MISMATCH;
    }
    if (!dev->view_valid) {
        return RV_ERR_NO_VIEW;
    }
    if (dev->mode.raytrace && !dev->raytrace_valid) {
        return RV_ERR_NO_RAYTRACE;
    }
    /* Supersampled, a row's primary rays are width x k^2: at most the widest row (the device
     * refuses more too). */
    if (dev->mode.raytrace && dev->rt_supersample > 1 &&
        (uint64_t)dev->view.width * dev->rt_supersample * dev->rt_supersample >
            RV_RT_MAX_ROW_RAYS) {
        return RV_ERR_BAD_VALUE;
    }
    /* The mode was checked when it was set; the section may have come later. */
    rv_status st = rv_check_mode(&dev->mode, &dev->section, NULL, NULL);
    if (st != RV_OK) {
        return st;
    }
    st = rv_command(dev, RV_SCU_CMD_RENDER);
    if (st != RV_OK) {
        return st;
    }
    dev->render_running = true;
    return RV_OK;
}

rv_status rv_wait(rv_device *dev, uint32_t timeout_us)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL) {
        return RV_ERR_NULL;
    }
    if (!dev->render_running) {
        return RV_ERR_NOT_STARTED;
    }
    rv_status st = rv_wait_done(dev, timeout_us);
    if (st == RV_ERR_TIMEOUT || st == RV_ERR_BUS) {
        return st; /* still running, or not known to be over: wait again, or rv_reset */
    }
    dev->render_running = false;
    if (st != RV_OK) {
        return st;
    }
    uint32_t ns_lo = 0, ns_hi = 0, rays = 0, s_lo = 0, s_hi = 0, cycle = 0, param = 0, fill = 0;
    uint32_t c_lo = 0, c_hi = 0, st_lo = 0, st_hi = 0;
    if ((st = rv_reg_read(dev, RV_SCU_FRAME_NS_LO, &ns_lo)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_CONFLICTS_LO, &c_lo)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_CONFLICTS_HI, &c_hi)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_STALLS_LO, &st_lo)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_STALLS_HI, &st_hi)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_CYCLE_PS, &cycle)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_PARAM_NS, &param)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_FILL_NS, &fill)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_NS_HI, &ns_hi)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_RAYS, &rays)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_SAMPLES_LO, &s_lo)) != RV_OK ||
        (st = rv_reg_read(dev, RV_SCU_FRAME_SAMPLES_HI, &s_hi)) != RV_OK) {
        return st;
    }
    dev->frame_info.simulated_ns = ((uint64_t)ns_hi << 32) | ns_lo;
    dev->frame_info.rays = rays;
    dev->frame_info.samples = ((uint64_t)s_hi << 32) | s_lo;
    dev->frame_info.machine_cycle_ps = cycle;
    dev->frame_info.parameter_load_ns = param;
    dev->frame_info.pipeline_fill_ns = fill;
    dev->frame_info.bank_conflicts = ((uint64_t)c_hi << 32) | c_lo;
    dev->frame_info.stall_cycles = ((uint64_t)st_hi << 32) | st_lo;
    dev->frame_width = dev->view.width;
    dev->frame_height = dev->view.height;
    dev->frame_info.width = dev->frame_width;
    dev->frame_info.height = dev->frame_height;
    dev->frame_valid = true;
    return RV_OK;
}

rv_status rv_read_frame(rv_device *dev, float *rgba, size_t count)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || rgba == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (!dev->frame_valid) {
        return RV_ERR_NO_FRAME;
    }
    if (count != (size_t)4 * dev->frame_width * dev->frame_height) {
        return RV_ERR_BAD_SIZE;
    }
    /* Pixels are little-endian float32 on the bus, as on the hosts this driver targets. */
    if (dev->hal.read_block(dev->hal.ctx, RV_HOST_FRAME_BASE, rgba, count * sizeof(float)) !=
        RV_HAL_OK) {
        return RV_ERR_BUS;
    }
    return RV_OK;
}

rv_status rv_frame_info_get(rv_device *dev, rv_frame_info *info)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || info == NULL) {
        return RV_ERR_NULL;
    }
    /* While a frame runs its figures are not known, and the last frame's are not its: busy,
     * as rv_read_frame is. */
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (!dev->frame_valid) {
        return RV_ERR_NO_FRAME;
    }
    *info = dev->frame_info;
    return RV_OK;
}
