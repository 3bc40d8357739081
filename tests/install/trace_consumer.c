/* SPDX-License-Identifier: MIT
 * A user's test written only against the installed headers: it traces an upload and a tiny
 * render in memory (rv_vp_trace_*) and asserts on the events, as docs/tracing.md describes
 * them. Prints "trace_consumer: ok". */
#include <stdio.h>
#include <string.h>

#include <revolver/revolver.h>
#include <revolver/revolver_regs.h>
#include <revolver/revolver_vp.h>

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            printf("trace_consumer: failed: %s (line %d)\n", #cond, __LINE__);                     \
            return 1;                                                                              \
        }                                                                                          \
    } while (0)

static void count_rows(const rv_vp_trace_event *e, void *user)
{
    if (strcmp(e->target, "frame") == 0 && strcmp(e->initiator, "shading") == 0 && e->ok) {
        ++*(unsigned *)user;
    }
}

int main(void)
{
    char error[256];
    rv_vp *vp = rv_vp_create(NULL, error, sizeof error);
    CHECK(vp != NULL);
    rv_device *dev = NULL;
    CHECK(rv_open(&dev, rv_vp_hal(vp)) == RV_OK);

    /* The upload: every bank write the SCU makes, and nothing else. */
    const rv_vp_trace_filter banks = {"vmu*", "scu", 0, 0};
    CHECK(rv_vp_trace_set_filter(vp, &banks) == 0);
    rv_vp_trace_start(vp);
    static unsigned char voxels[8 * 8 * 8];
    for (unsigned i = 0; i < sizeof voxels; ++i) {
        voxels[i] = (unsigned char)(i * 7u);
    }
    const rv_volume_desc desc = {8, 8, 8, RV_VOXEL_U8};
    CHECK(rv_upload_volume(dev, &desc, voxels, sizeof voxels) == RV_OK);
    const size_t n = rv_vp_trace_count(vp);
    CHECK(n == 8 + 8 * 17); /* 8 geometry bursts; per plane 8 X, 8 Y and 1 Z bank writes */
    uint64_t z_bytes = 0, last_start = 0;
    for (size_t i = 0; i < n; ++i) {
        rv_vp_trace_event e;
        CHECK(rv_vp_trace_get(vp, i, &e) == 0);
        CHECK(strncmp(e.target, "vmu", 3) == 0 && strcmp(e.initiator, "scu") == 0);
        CHECK(e.is_write == 1 && e.ok == 1 && e.duration_ps > 0);
        CHECK(e.start_ps >= last_start); /* in the order they started */
        last_start = e.start_ps;
        if (e.length == 64) {
            z_bytes += e.length; /* a whole plane: a Z bank's slice */
        }
    }
    CHECK(z_bytes == sizeof voxels);

    /* A 4 x 3 render: each row reaches the frame buffer from the shading unit in one
     * transaction. */
    static rv_lut_entry lut[256];
    for (unsigned i = 0; i < 256; ++i) {
        lut[i] = (rv_lut_entry){1.0f, 1.0f, 1.0f, (float)i / 255.0f, 1.0f};
    }
    CHECK(rv_load_lut(dev, lut, 256) == RV_OK);
    rv_view view = RV_VIEW_INIT;
    view.eye[0] = view.eye[1] = 4.0f;
    view.eye[2] = -30.0f;
    view.center[0] = view.center[1] = view.center[2] = 4.0f;
    view.width = 4;
    view.height = 3;
    CHECK(rv_set_view(dev, &view) == RV_OK);
    unsigned rows = 0;
    CHECK(rv_vp_trace_set_filter(vp, NULL) == 0);
    CHECK(rv_vp_trace_set_callback(vp, count_rows, &rows) == 0);
    rv_vp_trace_start(vp);
    CHECK(rv_render_start(dev) == RV_OK);
    CHECK(rv_wait(dev, 1000000u) == RV_OK);
    rv_vp_trace_stop(vp);
    CHECK(rows == 3);
    CHECK(rv_vp_trace_count(vp) > 3 * 6); /* every link of the pipeline, and the host's */

    rv_close(dev);
    rv_vp_destroy(vp);
    printf("trace_consumer: ok\n");
    return 0;
}
