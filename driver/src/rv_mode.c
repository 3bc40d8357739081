/* SPDX-License-Identifier: MIT
 * The rendering mode: rv_check_mode, the one place that says which values and combinations are
 * valid (the driver's setters and the scene parser ask it), the RENDER_MODE word, rv_set_mode. */
#include <math.h>

#include "rv_internal.h"

/* The API's enumerators are the register fields' values. */
RV_STATIC_ASSERT(RV_CONTINUOUS == RV_MODE_MODEL_CONTINUOUS &&
                     RV_PERSPECTIVE == RV_MODE_PROJ_PERSPECTIVE &&
                     RV_INDEX_DIFFERENCE == RV_MODE_INDEX_DIFFERENCE &&
                     RV_INDEX_PREINTEGRATED == RV_MODE_INDEX_PAIR &&
                     RV_SAMPLING_EQUAL_STEP == RV_MODE_SAMPLING_EQUAL_STEP &&
                     RV_MEMORY_SKEWED == RV_MODE_MEMORY_SKEWED &&
                     RV_MEMORY_SLICES == RV_MODE_MEMORY_SLICES &&
                     RV_PRECISION_FIXED8 == RV_MODE_PRECISION_FIXED8 &&
                     RV_PRECISION_FIXED12 == RV_MODE_PRECISION_FIXED12 &&
                     RV_PRECISION_FIXED16 == RV_MODE_PRECISION_FIXED16,
                 "rv_mode's enumerators are RENDER_MODE's field values");

uint32_t rv_render_mode_word(const rv_mode *mode, rv_projection projection)
{
    return ((uint32_t)mode->model << RV_MODE_MODEL_SHIFT) |
           ((uint32_t)projection << RV_MODE_PROJ_SHIFT) |
           ((uint32_t)mode->lut_index << RV_MODE_INDEX_SHIFT) |
           ((mode->depth_gradient_shading ? 1u : 0u) << RV_MODE_SHADING_SHIFT) |
           ((uint32_t)mode->sampling << RV_MODE_SAMPLING_SHIFT) |
           ((uint32_t)mode->memory << RV_MODE_MEMORY_SHIFT) |
           ((mode->count_bank_loads ? 1u : 0u) << RV_MODE_ACCOUNT_SHIFT) |
           ((mode->opacity_correction ? 1u : 0u) << RV_MODE_OPACITY_CORRECT_SHIFT) |
           ((uint32_t)mode->precision << RV_MODE_PRECISION_SHIFT) |
           ((mode->raytrace ? 1u : 0u) << RV_MODE_RAYTRACE_SHIFT) |
           ((mode->gradient_shading ? 1u : 0u) << RV_MODE_GRADIENT_SHIFT);
}

/* Why ray tracing refuses each RENDER_MODE field of RV_MODE_RAYTRACE_EXCLUDES, in the order
 * reported: it reads the crossed voxel and its 4 neighbours (s.4.2.2 (3)) of the machine's own
 * memory and sampling, composites in float and does no shading (s.4.1). */
static const struct {
    uint32_t mask;
    const char *field;
    const char *reason;
} raytrace_excludes[] = {
    {RV_MODE_MODEL_MASK, "model",
     "ray tracing reads the crossed voxel and its 4 neighbours (s.4.2.2): only the discrete model"},
    {RV_MODE_SHADING_MASK, "depth_gradient_shading", "ray tracing does no shading (s.4.1)"},
    {RV_MODE_SAMPLING_MASK, "sampling",
     "ray tracing runs on the machine's own memory and sampling: principal-axis sampling only"},
    {RV_MODE_MEMORY_MASK, "memory",
     "ray tracing runs on the machine's own memory and sampling: triple storage only"},
    {RV_MODE_ACCOUNT_MASK, "count_bank_loads",
     "ray tracing runs on the machine's own memory and sampling: no bank-load counting"},
    {RV_MODE_PRECISION_MASK, "precision", "ray tracing composites in float"},
    {RV_MODE_GRADIENT_MASK, "gradient_shading", "ray tracing does no shading (s.4.1)"},
};

static bool is_bit(int value)
{
    return value == 0 || value == 1;
}

/* The first problem of the mode, or RV_OK. */
static rv_status first_problem(const rv_mode *m, const rv_section *section, const char **field,
                               const char **reason)
{
    *field = NULL;
    *reason = NULL;
    if (m == NULL) {
        *field = "mode";
        *reason = "is NULL";
        return RV_ERR_NULL;
    }
    /* Each value in range. */
    struct {
        bool ok;
        const char *field, *reason;
    } const values[] = {
        {m->model == RV_DISCRETE || m->model == RV_CONTINUOUS, "model",
         "must be RV_DISCRETE or RV_CONTINUOUS"},
        {m->lut_index == RV_INDEX_VALUE || m->lut_index == RV_INDEX_DIFFERENCE ||
             m->lut_index == RV_INDEX_PREINTEGRATED,
         "lut_index", "must be RV_INDEX_VALUE, RV_INDEX_DIFFERENCE or RV_INDEX_PREINTEGRATED"},
        {is_bit(m->depth_gradient_shading), "depth_gradient_shading", "must be 0 or 1"},
        {m->sampling == RV_SAMPLING_PRINCIPAL || m->sampling == RV_SAMPLING_EQUAL_STEP, "sampling",
         "must be RV_SAMPLING_PRINCIPAL or RV_SAMPLING_EQUAL_STEP"},
        {m->memory == RV_MEMORY_TRIPLE || m->memory == RV_MEMORY_SKEWED ||
             m->memory == RV_MEMORY_SLICES,
         "memory", "must be RV_MEMORY_TRIPLE, RV_MEMORY_SKEWED or RV_MEMORY_SLICES"},
        {is_bit(m->count_bank_loads), "count_bank_loads", "must be 0 or 1"},
        {is_bit(m->opacity_correction), "opacity_correction", "must be 0 or 1"},
        {m->precision == RV_PRECISION_FLOAT || m->precision == RV_PRECISION_FIXED8 ||
             m->precision == RV_PRECISION_FIXED12 || m->precision == RV_PRECISION_FIXED16,
         "precision", "must be RV_PRECISION_FLOAT, _FIXED8, _FIXED12 or _FIXED16"},
        {is_bit(m->raytrace), "raytrace", "must be 0 or 1"},
        {is_bit(m->gradient_shading), "gradient_shading", "must be 0 or 1"},
    };
    for (size_t i = 0; i < sizeof values / sizeof values[0]; ++i) {
        if (!values[i].ok) {
            *field = values[i].field;
            *reason = values[i].reason;
            return RV_ERR_BAD_VALUE;
        }
    }
    /* What ray tracing cannot be combined with: the register fields decide, the table names. */
    if (m->raytrace) {
        const uint32_t excluded = rv_render_mode_word(m, RV_PARALLEL) & RV_MODE_RAYTRACE_EXCLUDES;
        for (size_t i = 0; i < sizeof raytrace_excludes / sizeof raytrace_excludes[0]; ++i) {
            if (excluded & raytrace_excludes[i].mask) {
                *field = raytrace_excludes[i].field;
                *reason = raytrace_excludes[i].reason;
                return RV_ERR_UNSUPPORTED;
            }
        }
        if (excluded != 0) { /* a field added to the mask but not to the table above */
            *field = "mode";
            *reason = "ray tracing excludes a RENDER_MODE field this mode sets";
            return RV_ERR_UNSUPPORTED;
        }
        if (section != NULL && section->enabled) {
            *field = "section";
            *reason = "ray tracing has no cross-section";
            return RV_ERR_UNSUPPORTED;
        }
        if (m->lut_index == RV_INDEX_PREINTEGRATED) {
            *field = "lut_index";
            *reason = "ray tracing classifies each sample on its own (s.5.1): no pre-integrated "
                      "table";
            return RV_ERR_UNSUPPORTED;
        }
    }
    if (m->gradient_shading) {
        if (m->depth_gradient_shading) {
            *field = "gradient_shading";
            *reason = "one shading at a time: depth-gradient or gradient";
            return RV_ERR_UNSUPPORTED;
        }
        if (m->sampling != RV_SAMPLING_PRINCIPAL) {
            *field = "gradient_shading";
            *reason = "the gradient is read around a slice's point: principal-axis sampling only";
            return RV_ERR_UNSUPPORTED;
        }
        if (!isfinite(m->shading_specular) || m->shading_specular < 0.0f) {
            *field = "shading_specular";
            *reason = "with gradient shading, must be finite and >= 0";
            return RV_ERR_BAD_VALUE;
        }
        if (!isfinite(m->shading_shininess) || m->shading_shininess < 1.0f) {
            *field = "shading_shininess";
            *reason = "with gradient shading, must be finite and >= 1";
            return RV_ERR_BAD_VALUE;
        }
        for (int i = 0; i < 3; ++i) {
            if (!isfinite(m->light[i])) {
                *field = "light";
                *reason = "with gradient shading, must be finite (0, 0, 0: a headlight)";
                return RV_ERR_BAD_VALUE;
            }
        }
    }
    if (m->depth_gradient_shading || m->gradient_shading) {
        if (!isfinite(m->shading_ambient) || m->shading_ambient < 0.0f) {
            *field = "shading_ambient";
            *reason = "with shading, must be finite and >= 0";
            return RV_ERR_BAD_VALUE;
        }
        if (!isfinite(m->shading_diffuse) || m->shading_diffuse < 0.0f) {
            *field = "shading_diffuse";
            *reason = "with shading, must be finite and >= 0";
            return RV_ERR_BAD_VALUE;
        }
    }
    return RV_OK;
}

rv_status rv_check_mode(const rv_mode *mode, const rv_section *section, const char **field,
                        const char **reason)
{
    const char *f, *r;
    const rv_status st = first_problem(mode, section, &f, &r);
    if (field != NULL) {
        *field = f;
    }
    if (reason != NULL) {
        *reason = r;
    }
    return st;
}

rv_status rv_write_render_mode(rv_device *dev)
{
    return rv_reg_write(dev, RV_SCU_RENDER_MODE,
                        rv_render_mode_word(&dev->mode, dev->view.projection));
}

rv_status rv_set_mode(rv_device *dev, const rv_mode *mode)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || mode == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    /* The cross-section is checked when the render starts: it may be set after the mode. */
    rv_status st = rv_check_mode(mode, NULL, NULL, NULL);
    if (st != RV_OK) {
        return st;
    }
    rv_mode previous = dev->mode;
    dev->mode = *mode;
    if (mode->gradient_shading &&
        ((st = rv_reg_write(dev, RV_SCU_SHADE_SPECULAR, rv_f32_bits(mode->shading_specular))) !=
             RV_OK ||
         (st = rv_reg_write(dev, RV_SCU_SHADE_SHININESS, rv_f32_bits(mode->shading_shininess))) !=
             RV_OK ||
         (st = rv_reg_write(dev, RV_SCU_LIGHT_X, rv_f32_bits(mode->light[0]))) != RV_OK ||
         (st = rv_reg_write(dev, RV_SCU_LIGHT_Y, rv_f32_bits(mode->light[1]))) != RV_OK ||
         (st = rv_reg_write(dev, RV_SCU_LIGHT_Z, rv_f32_bits(mode->light[2]))) != RV_OK)) {
        dev->mode = previous;
        return st;
    }
    if ((mode->depth_gradient_shading || mode->gradient_shading) &&
        ((st = rv_reg_write(dev, RV_SCU_SHADE_AMBIENT, rv_f32_bits(mode->shading_ambient))) !=
             RV_OK ||
         (st = rv_reg_write(dev, RV_SCU_SHADE_DIFFUSE, rv_f32_bits(mode->shading_diffuse))) !=
             RV_OK)) {
        dev->mode = previous;
        return st;
    }
    st = rv_write_render_mode(dev);
    if (st != RV_OK) {
        dev->mode = previous;
    }
    return st;
}
