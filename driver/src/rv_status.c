/* SPDX-License-Identifier: MIT */
/* Status codes as text (rv_status_str). */
#include "revolver/revolver.h"

const char *rv_status_str(rv_status status)
{
    switch (status) {
    case RV_OK: return "ok";
    case RV_ERR_NULL: return "a required pointer argument is NULL";
    case RV_ERR_BAD_HAL: return "the HAL lacks an operation";
    case RV_ERR_NO_DEVICE: return "no ReVolver device answers (ID register mismatch)";
    case RV_ERR_BUS: return "a bus access failed";
    case RV_ERR_TIMEOUT: return "the device did not finish within the timeout";
    case RV_ERR_BAD_DIMS: return "volume side is 0 or larger than the node count (512)";
    case RV_ERR_BAD_FORMAT: return "unknown voxel format";
    case RV_ERR_BAD_SIZE: return "buffer size does not match what the call needs";
    case RV_ERR_LUT_SIZE: return "LUT must have 256 or 65536 entries";
    case RV_ERR_LUT_MISMATCH: return "LUT size does not match the volume's voxel format";
    case RV_ERR_BAD_VALUE: return "a value is out of range or not finite";
    case RV_ERR_BAD_VIEW: return "image size out of 1..8192 or degenerate camera";
    case RV_ERR_NO_VOLUME: return "no volume uploaded";
    case RV_ERR_NO_LUT: return "no LUT loaded";
    case RV_ERR_NO_VIEW: return "no view set";
    case RV_ERR_BUSY: return "device busy: a render is running, or the device is open already";
    case RV_ERR_NOT_STARTED: return "no render was started";
    case RV_ERR_NO_FRAME: return "no frame has been rendered";
    case RV_ERR_DEVICE: return "the device reported an error";
    case RV_ERR_UNSUPPORTED: return "the machine does not support this combination of modes";
    case RV_ERR_NO_MEMORY: return "out of memory";
    case RV_ERR_NO_RAYTRACE: return "ray tracing is on but no ray-tracing parameters were set";
    case RV_ERR_BAD_HANDLE: return "the device handle is not open (closed, or never opened)";
    case RV_ERR_LOST_IRQ:
        return "the device finished but its interrupt never arrived (lost interrupt)";
    case RV_ERR_UPLOAD_CORRUPT:
        return "upload verification: the volume the device received differs from the one sent";
    case RV_ERR_BANK_CORRUPT:
        return "upload verification: a VMU bank does not hold the volume written to it";
    }
    return "unknown status";
}
