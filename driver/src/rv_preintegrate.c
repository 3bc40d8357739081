/* SPDX-License-Identifier: MIT
 * Pre-integrated classification, a what-if (docs/design.md, "Pre-integrated classification"):
 * the host turns a 256-entry transfer function into the 65536-entry table of (front, back)
 * segments that RV_INDEX_PREINTEGRATED indexes, and says which table size a volume and an
 * index mode need. */
#include <math.h>
#include <stdlib.h>

#include "rv_internal.h"

size_t rv_lut_entries_for(rv_voxel_format format, rv_lut_index index)
{
    if (format != RV_VOXEL_U8 && format != RV_VOXEL_U16) {
        return 0;
    }
    if (index == RV_INDEX_PREINTEGRATED) {
        /* 256 x 256 pairs of 8-bit values; 16-bit pairs would need 2^32 entries. */
        return format == RV_VOXEL_U8 ? RV_LUT_ENTRIES_16BIT : 0;
    }
    return format == RV_VOXEL_U16 ? RV_LUT_ENTRIES_16BIT : RV_LUT_ENTRIES_8BIT;
}

/* Sub-steps per unit of value the segment passes: the transfer function is linear between its
 * entries, so 8 midpoints a unit leave an error of order (1/8)^2 of its curvature-free part. */
enum { SUBSTEPS_PER_VALUE = 8 };

/* The transfer function sampled at the midpoints of its sub-steps, (k + 0.5) / 8 for k in
 * [0, 255 * 8): colour and log-transparency per voxel (-INFINITY where it is opaque). */
typedef struct fine_tf {
    float r[255 * SUBSTEPS_PER_VALUE], g[255 * SUBSTEPS_PER_VALUE], b[255 * SUBSTEPS_PER_VALUE];
    double log_alpha[255 * SUBSTEPS_PER_VALUE];
    double through[255 * SUBSTEPS_PER_VALUE]; /* a^(1/n) for the segments of one length */
} fine_tf;

static double mix(double p, double q, double f)
{
    return p + f * (q - p);
}

static void sample_tf(const rv_lut_entry *tf, fine_tf *fine)
{
    for (int k = 0; k < 255 * SUBSTEPS_PER_VALUE; ++k) {
        const int i = k / SUBSTEPS_PER_VALUE;
        const double f = ((k % SUBSTEPS_PER_VALUE) + 0.5) / SUBSTEPS_PER_VALUE;
        fine->r[k] = (float)mix(tf[i].r, tf[i + 1].r, f);
        fine->g[k] = (float)mix(tf[i].g, tf[i + 1].g, f);
        fine->b[k] = (float)mix(tf[i].b, tf[i + 1].b, f);
        const double alpha = 1.0 - mix(tf[i].opacity, tf[i + 1].opacity, f);
        fine->log_alpha[k] = alpha > 0.0 ? log(alpha) : -INFINITY;
    }
}

/* The segment of one voxel from value `front` to `back` (front != back): the ray crosses the
 * sub-steps between them in order, each one 1 / n of the voxel with n = 8 |back - front|; a
 * sub-step of transparency a per voxel lets a^(1/n) through (`through`, computed once for every
 * segment of that length) and emits its colour times the rest (emission and absorption,
 * eq. (1) in the limit). */
static rv_lut_entry segment(const rv_lut_entry *tf, const fine_tf *fine, const double *through,
                            int front, int back)
{
    const int n = SUBSTEPS_PER_VALUE * abs(back - front);
    /* Up: the midpoints front + 1/16, front + 3/16, ...; down: front - 1/16, front - 3/16, ... */
    const int first = front < back ? SUBSTEPS_PER_VALUE * front : SUBSTEPS_PER_VALUE * front - 1;
    const int step = front < back ? 1 : -1;
    double transparency = 1.0, r = 0.0, g = 0.0, b = 0.0;
    for (int i = 0, k = first; i < n; ++i, k += step) {
        if (through[k] == 1.0) {
            continue; /* clear: lets everything through, adds nothing */
        }
        const double added = transparency * (1.0 - through[k]);
        r += added * fine->r[k];
        g += added * fine->g[k];
        b += added * fine->b[k];
        transparency *= through[k];
        if (transparency < 1e-12) {
            transparency = 0.0; /* what is left behind cannot reach 1e-12 of the output */
            break;
        }
    }
    const double opacity = 1.0 - transparency;
    const int middle = (front + back) / 2;
    rv_lut_entry e;
    if (opacity > 0.0) {
        /* The colour the device multiplies by the opacity: K / opacity. */
        e.r = (float)(r / opacity);
        e.g = (float)(g / opacity);
        e.b = (float)(b / opacity);
    } else {
        e.r = tf[middle].r;
        e.g = tf[middle].g;
        e.b = tf[middle].b;
    }
    e.opacity = (float)opacity;
    e.refractive_index = tf[middle].refractive_index;
    return e;
}

rv_status rv_preintegrate_lut(const rv_lut_entry *tf, size_t count, rv_lut_entry *out)
{
    if (tf == NULL || out == NULL) {
        return RV_ERR_NULL;
    }
    if (count != RV_LUT_ENTRIES_8BIT) {
        return RV_ERR_LUT_SIZE;
    }
    if (rv_check_lut(tf, count, NULL, NULL, NULL) != RV_OK) {
        return RV_ERR_BAD_VALUE;
    }
    fine_tf *fine = malloc(sizeof *fine);
    if (fine == NULL) {
        return RV_ERR_NO_MEMORY;
    }
    sample_tf(tf, fine);
    for (int v = 0; v < 256; ++v) {
        out[(size_t)v * 257] = tf[v]; /* a constant value: the 1-D entry exactly */
    }
    /* By the value span d = |back - front|: every sub-step of such a segment is 1 / (8 d) of
     * the voxel, so its transparencies are computed once for all 2 (256 - d) of them. */
    for (int d = 1; d < 256; ++d) {
        const double h = 1.0 / (SUBSTEPS_PER_VALUE * d);
        for (int k = 0; k < 255 * SUBSTEPS_PER_VALUE; ++k) {
            fine->through[k] = fine->log_alpha[k] == 0.0 ? 1.0 : exp(h * fine->log_alpha[k]);
        }
        for (int front = 0; front + d < 256; ++front) {
            const int back = front + d;
            out[(size_t)front * 256 + (size_t)back] = segment(tf, fine, fine->through, front, back);
            out[(size_t)back * 256 + (size_t)front] = segment(tf, fine, fine->through, back, front);
        }
    }
    free(fine);
    return RV_OK;
}
