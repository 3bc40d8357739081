/* SPDX-License-Identifier: MIT
 * Firmware as its own process: the driver reaches a platform started elsewhere with
 * `revolver vp --listen ADDRESS` through the socket HAL (docs/vp-protocol.md), uploads a small
 * volume and a LUT, renders one 64 x 64 frame and reports what the device says. C11, the driver
 * library only: no SystemC in this process, so it runs under a debugger like any program.
 *
 *   revolver vp --listen unix:/tmp/rv.sock &
 *   firmware_over_socket unix:/tmp/rv.sock */
#include <stdio.h>

#include "revolver/revolver.h"
#include "revolver/revolver_socket_hal.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: firmware_over_socket unix:PATH | 127.0.0.1:PORT\n");
        return 2;
    }
    char error[256];
    rv_socket_hal *port = NULL;
    if (rv_socket_hal_connect(argv[1], &port, error, sizeof error) != 0) {
        fprintf(stderr, "firmware_over_socket: %s\n", error);
        return 1;
    }
    rv_device *dev = NULL;
    rv_status st = rv_open(&dev, rv_socket_hal_port(port));
    enum { N = 32 };
    static unsigned char voxels[N * N * N];
    for (unsigned i = 0; i < N * N * N; ++i) {
        voxels[i] = (unsigned char)(i % 251u);
    }
    const rv_volume_desc desc = {N, N, N, RV_VOXEL_U8};
    if (st == RV_OK) st = rv_upload_volume(dev, &desc, voxels, sizeof voxels);
    static rv_lut_entry lut[256];
    for (unsigned i = 0; i < 256; ++i) {
        const float v = (float)i / 255.0f;
        lut[i] = (rv_lut_entry){v, v, v, v, 1.0f};
    }
    if (st == RV_OK) st = rv_load_lut(dev, lut, 256);
    rv_view view = RV_VIEW_INIT;
    view.projection = RV_PERSPECTIVE;
    view.eye[0] = 80.0f;
    view.eye[1] = -40.0f;
    view.eye[2] = 50.0f;
    view.center[0] = view.center[1] = view.center[2] = N / 2.0f;
    view.up[1] = 0.0f; /* z up */
    view.up[2] = 1.0f;
    view.fov_deg = 30.0f;
    view.width = view.height = 64;
    rv_mode mode = RV_MODE_INIT;
    mode.model = RV_CONTINUOUS;
    if (st == RV_OK) st = rv_set_view(dev, &view);
    if (st == RV_OK) st = rv_set_mode(dev, &mode);
    if (st == RV_OK) st = rv_render_start(dev);
    if (st == RV_OK) st = rv_wait(dev, 1000000u);
    static float frame[4 * 64 * 64];
    if (st == RV_OK) st = rv_read_frame(dev, frame, sizeof frame / sizeof frame[0]);
    rv_frame_info info = {0};
    if (st == RV_OK) st = rv_frame_info_get(dev, &info);
    printf("firmware_over_socket: %s (frame %.3f us, %u rays, %llu samples; centre pixel "
           "opacity %.3f)\n",
           st == RV_OK ? "ok" : rv_status_str(st), (double)info.simulated_ns / 1e3,
           (unsigned)info.rays, (unsigned long long)info.samples, frame[4 * (32 + 64 * 32) + 3]);
    rv_close(dev);
    rv_socket_hal_close(port);
    return st == RV_OK ? 0 : 1;
}
