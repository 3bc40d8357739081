/* SPDX-License-Identifier: MIT
 * The smallest host program: opens the virtual platform through the driver, uploads a small
 * volume and a LUT, and reports what the device says. C11, driver API only. */
#include <stdio.h>
#include <stdlib.h>

#include "revolver/revolver.h"
#include "revolver/revolver_vp.h"

int main(void)
{
    char error[256];
    rv_vp *vp = rv_vp_create(NULL, error, sizeof error);
    if (vp == NULL) {
        fprintf(stderr, "render_minimal: %s\n", error);
        return 1;
    }
    rv_device *dev = NULL;
    rv_status st = rv_open(&dev, rv_vp_hal(vp));
    enum { N = 32 };
    static unsigned char voxels[N * N * N];
    for (unsigned i = 0; i < N * N * N; ++i) {
        voxels[i] = (unsigned char)(i % 251u);
    }
    rv_volume_desc desc = {N, N, N, RV_VOXEL_U8};
    if (st == RV_OK) {
        st = rv_upload_volume(dev, &desc, voxels, sizeof voxels);
    }
    static rv_lut_entry lut[256];
    for (unsigned i = 0; i < 256; ++i) {
        float v = (float)i / 255.0f;
        lut[i] = (rv_lut_entry){v, v, v, v, 1.0f};
    }
    if (st == RV_OK) {
        st = rv_load_lut(dev, lut, 256);
    }
    printf("render_minimal: %s (device time %.3f us)\n", rv_status_str(st),
           (double)rv_vp_time_ps(vp) / 1e6);
    rv_close(dev);
    rv_vp_destroy(vp);
    return st == RV_OK ? 0 : 1;
}
