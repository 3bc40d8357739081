/* SPDX-License-Identifier: MIT
 * Volume upload: the host sends the volume once; the SCU stores it three times (s.4.2.2). */
#include "rv_internal.h"

/* The positional sum of the host's voxels (revolver_regs.h, "Upload verification"). */
static uint64_t voxel_sum(const unsigned char *voxels, size_t count, size_t voxel_bytes)
{
    uint64_t sum = 0;
    for (size_t i = 0; i < count; ++i) {
        const uint32_t value = voxel_bytes == 2u
                                   ? (uint32_t)voxels[2 * i] | ((uint32_t)voxels[2 * i + 1] << 8)
                                   : voxels[i];
        sum += rv_voxel_sum_term(i, value);
    }
    return sum;
}

static rv_status read_sum(rv_device *dev, uint32_t lo_register, uint64_t *sum)
{
    uint32_t lo = 0, hi = 0;
    rv_status st = rv_reg_read(dev, lo_register, &lo);
    if (st == RV_OK) {
        st = rv_reg_read(dev, lo_register + 4u, &hi);
    }
    *sum = ((uint64_t)hi << 32) | lo;
    return st;
}

/* What the SCU received, then each of the three copies the nodes read back. */
static rv_status verify_upload(rv_device *dev, uint64_t sent)
{
    static const uint32_t copies[3] = {RV_SCU_BANK_SUM_X_LO, RV_SCU_BANK_SUM_Y_LO,
                                       RV_SCU_BANK_SUM_Z_LO};
    uint64_t sum = 0;
    rv_status st = read_sum(dev, RV_SCU_STREAM_SUM_LO, &sum);
    if (st != RV_OK) {
        return st;
    }
    if (sum != sent) {
        return RV_ERR_UPLOAD_CORRUPT;
    }
    for (int a = 0; a < 3; ++a) {
        if ((st = read_sum(dev, copies[a], &sum)) != RV_OK) {
            return st;
        }
        if (sum != sent) {
            return RV_ERR_BANK_CORRUPT;
        }
    }
    return RV_OK;
}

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
    if (dev->verify && (st = verify_upload(dev, voxel_sum(voxels, expected / voxel_bytes,
                                                          voxel_bytes))) != RV_OK) {
        return st;
    }
    dev->volume = *desc;
    dev->volume_valid = true;
    return RV_OK;
}
