/* SPDX-License-Identifier: MIT
 * Volume upload: the host sends the volume once; the SCU stores it three times (s.4.2.2). */
#include "rv_internal.h"

rv_status rv_upload_volume(rv_device *dev, const rv_volume_desc *desc, const void *voxels,
                           size_t bytes)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || desc == NULL || voxels == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (desc->nx == 0 || desc->ny == 0 || desc->nz == 0 || desc->nx > RV_MAX_SIDE ||
        desc->ny > RV_MAX_SIDE || desc->nz > RV_MAX_SIDE) {
        return RV_ERR_BAD_DIMS;
    }
    if (desc->format != RV_VOXEL_U8 && desc->format != RV_VOXEL_U16) {
        return RV_ERR_BAD_FORMAT;
    }
    size_t voxel_bytes = desc->format == RV_VOXEL_U16 ? 2u : 1u;
    size_t expected = (size_t)desc->nx * desc->ny * desc->nz * voxel_bytes;
    if (bytes != expected) {
        return RV_ERR_BAD_SIZE;
    }
    uint32_t nodes = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_NODES, &nodes);
    if (st != RV_OK) {
        return st;
    }
    if (desc->nx > nodes || desc->ny > nodes || desc->nz > nodes) {
        return RV_ERR_BAD_DIMS; /* a smaller machine than the full 512 nodes */
    }

    /* A failed upload leaves no valid volume: the banks were being overwritten. */
    dev->volume_valid = false;
    if ((st = rv_reg_write(dev, RV_SCU_VOL_DIM_X, desc->nx)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_VOL_DIM_Y, desc->ny)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_VOL_DIM_Z, desc->nz)) != RV_OK ||
        (st = rv_reg_write(dev, RV_SCU_VOL_FORMAT, (uint32_t)desc->format)) != RV_OK ||
        (st = rv_command(dev, RV_SCU_CMD_UPLOAD_VOLUME)) != RV_OK ||
        (st = rv_stream(dev, voxels, bytes)) != RV_OK ||
        (st = rv_wait_done(dev, RV_COMMAND_TIMEOUT_US)) != RV_OK) {
        return st;
    }
    dev->volume = *desc;
    dev->volume_valid = true;
    return RV_OK;
}
