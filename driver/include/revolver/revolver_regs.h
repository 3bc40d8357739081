/* SPDX-License-Identifier: MIT
 * ReVolver register map: the one header shared by the SystemC model and the C driver.
 * Plain C11 that also compiles as C++17. docs/register-map.md is generated from this file. */
#ifndef REVOLVER_REVOLVER_REGS_H
#define REVOLVER_REVOLVER_REGS_H

#include <stdint.h>

/* ---------------------------------------------------------------------------------------------
 * Machine constants
 * ------------------------------------------------------------------------------------------- */
#define RV_ID_VALUE 0x52564C56u   /* "RVLV" in every unit's ID register */
#define RV_VERSION_VALUE 0x00010001u /* register-map version 1.1 */
#define RV_MAX_NODES 512u         /* VMU nodes in the full machine: one per slice (s.4.2.2) */
#define RV_MAX_SIDE 512u          /* largest volume side: one node holds one slice */
#define RV_MAX_IMAGE_SIDE 8192u   /* largest image side */
#define RV_LUT_ENTRY_BYTES 20u    /* one LUT entry as streamed: 5 x IEEE-754 float32, LE */
#define RV_LUT_ENTRIES_8BIT 256u  /* an 8-bit volume indexes a 256-entry table */
#define RV_LUT_ENTRIES_16BIT 65536u /* a 16-bit volume indexes a 65536-entry table directly */
#define RV_FB_PIXEL_BYTES 16u     /* frame buffer pixel: RGBA float32 */

/* ---------------------------------------------------------------------------------------------
 * Host bus address map (what the host sees; every range belongs to the SCU, s.4.1)
 * ------------------------------------------------------------------------------------------- */
#define RV_HOST_SCU_REGS_BASE 0x00000000u   /* SCU registers */
#define RV_HOST_SCU_REGS_SIZE 0x00001000u
#define RV_HOST_STREAM_BASE 0x00100000u     /* stream window: volume and LUT data, write-only */
#define RV_HOST_STREAM_SIZE 0x00100000u
#define RV_HOST_FRAME_BASE 0x10000000u      /* frame window: frame buffer pixels, read-only */
#define RV_HOST_FRAME_SIZE 0x40000000u

/* ---------------------------------------------------------------------------------------------
 * Internal bus address map (the SCU is the initiator; the units are targets)
 * ------------------------------------------------------------------------------------------- */
#define RV_RAYGEN_BASE 0x01000000u      /* ray generator registers */
#define RV_RAYGEN_SIZE 0x00001000u
#define RV_LUT_BASE 0x02000000u         /* c/alpha-LUT registers */
#define RV_LUT_SIZE 0x00001000u
#define RV_LUT_TABLE_BASE 0x02100000u   /* c/alpha-LUT table memory, RV_LUT_ENTRY_BYTES per entry */
#define RV_LUT_TABLE_SIZE 0x00140000u   /* 65536 x 20 bytes */
#define RV_VCP_BASE 0x03000000u         /* VCP tree registers */
#define RV_VCP_SIZE 0x00001000u
#define RV_SHADE_BASE 0x04000000u       /* shading unit registers */
#define RV_SHADE_SIZE 0x00001000u
#define RV_BEAM_BASE 0x05000000u        /* VMU beam read: the modes of every node's read */
#define RV_BEAM_SIZE 0x00001000u
#define RV_FB_BASE 0x08000000u          /* frame buffer registers */
#define RV_FB_SIZE 0x00001000u
#define RV_FB_MEM_BASE 0x40000000u      /* frame buffer pixel memory */
#define RV_FB_MEM_SIZE 0x40000000u
#define RV_VMU_BASE 0x80000000u         /* VMU node 0; node i at RV_VMU_NODE_BASE(i) */
#define RV_VMU_NODE_STRIDE 0x00400000u  /* 4 MiB per node */
#define RV_VMU_NODE_BASE(i) (RV_VMU_BASE + (uint32_t)(i) * RV_VMU_NODE_STRIDE)
#define RV_VMU_REGS_OFFSET 0x00000000u  /* node registers */
#define RV_VMU_REGS_SIZE 0x00001000u
#define RV_VMU_BANK_X_OFFSET 0x00100000u /* X bank: slice x = i, voxel (y, z) at y + ny z */
#define RV_VMU_BANK_Y_OFFSET 0x00200000u /* Y bank: slice y = i, voxel (x, z) at x + nx z */
#define RV_VMU_BANK_Z_OFFSET 0x00300000u /* Z bank: slice z = i, voxel (x, y) at x + nx y */
#define RV_VMU_BANK_SIZE 0x00080000u    /* 512 x 512 voxels x 2 bytes */

/* ---------------------------------------------------------------------------------------------
 * Register offsets, relative to the unit's base
 * ------------------------------------------------------------------------------------------- */
/* SCU (host bus) */
#define RV_SCU_ID 0x000u
#define RV_SCU_VERSION 0x004u
#define RV_SCU_CTRL 0x008u
#define RV_SCU_STATUS 0x00Cu
#define RV_SCU_IRQ_STATUS 0x010u
#define RV_SCU_ERROR 0x014u
#define RV_SCU_CMD 0x018u
#define RV_SCU_CMD_FREE 0x01Cu
#define RV_SCU_NODES 0x020u
#define RV_SCU_VOL_DIM_X 0x030u
#define RV_SCU_VOL_DIM_Y 0x034u
#define RV_SCU_VOL_DIM_Z 0x038u
#define RV_SCU_VOL_FORMAT 0x03Cu
#define RV_SCU_LUT_ENTRIES 0x040u
#define RV_SCU_STREAM_LEFT 0x044u
#define RV_SCU_IMG_WIDTH 0x050u
#define RV_SCU_IMG_HEIGHT 0x054u
#define RV_SCU_RENDER_MODE 0x058u
#define RV_SCU_EYE_X 0x060u
#define RV_SCU_EYE_Y 0x064u
#define RV_SCU_EYE_Z 0x068u
#define RV_SCU_CENTER_X 0x06Cu
#define RV_SCU_CENTER_Y 0x070u
#define RV_SCU_CENTER_Z 0x074u
#define RV_SCU_UP_X 0x078u
#define RV_SCU_UP_Y 0x07Cu
#define RV_SCU_UP_Z 0x080u
#define RV_SCU_FOV_DEG 0x084u
#define RV_SCU_VIEW_HEIGHT 0x088u
#define RV_SCU_BG_R 0x08Cu
#define RV_SCU_BG_G 0x090u
#define RV_SCU_BG_B 0x094u
#define RV_SCU_SHADE_AMBIENT 0x098u
#define RV_SCU_SHADE_DIFFUSE 0x09Cu
#define RV_SCU_FRAME_NS_LO 0x0A0u
#define RV_SCU_FRAME_NS_HI 0x0A4u
#define RV_SCU_FRAME_RAYS 0x0A8u
#define RV_SCU_FRAME_SAMPLES_LO 0x0ACu
#define RV_SCU_FRAME_SAMPLES_HI 0x0B0u
#define RV_SCU_FRAME_CYCLE_PS 0x0B4u
#define RV_SCU_FRAME_PARAM_NS 0x0B8u
#define RV_SCU_FRAME_FILL_NS 0x0BCu
#define RV_SCU_DRAM_ACCESS_PS 0x0C0u
#define RV_SCU_DRAM_PAGE_PS 0x0C4u
#define RV_SCU_DRAM_LAYOUT 0x0C8u
#define RV_SCU_FRAME_CONFLICTS_LO 0x0CCu
#define RV_SCU_FRAME_CONFLICTS_HI 0x0D0u
#define RV_SCU_FRAME_STALLS_LO 0x0D4u
#define RV_SCU_FRAME_STALLS_HI 0x0D8u
#define RV_SCU_SPACING_X 0x0DCu
#define RV_SCU_SPACING_Y 0x0E0u
#define RV_SCU_SPACING_Z 0x0E4u
#define RV_SCU_RT_DELTA 0x0E8u
#define RV_SCU_RT_BOUNCES 0x0ECu
#define RV_SCU_RT_SKIP 0x0F0u
#define RV_SCU_RT_WEIGHTING 0x0F4u
#define RV_SCU_RT_REFLECT 0x0F8u
#define RV_SCU_RT_TRANSMIT 0x0FCu
#define RV_SCU_CUT_COUNT 0x100u
#define RV_SCU_CUT_BASE 0x104u /* plane i: 6 float32 words at BASE + 24 i: point x, y, z, normal x, y, z */
#define RV_SCU_CUT0_PX (RV_SCU_CUT_BASE + 0x00u)
#define RV_SCU_CUT0_PY (RV_SCU_CUT_BASE + 0x04u)
#define RV_SCU_CUT0_PZ (RV_SCU_CUT_BASE + 0x08u)
#define RV_SCU_CUT0_NX (RV_SCU_CUT_BASE + 0x0Cu)
#define RV_SCU_CUT0_NY (RV_SCU_CUT_BASE + 0x10u)
#define RV_SCU_CUT0_NZ (RV_SCU_CUT_BASE + 0x14u)
#define RV_SCU_CUT1_PX (RV_SCU_CUT_BASE + 0x18u)
#define RV_SCU_CUT1_PY (RV_SCU_CUT_BASE + 0x1Cu)
#define RV_SCU_CUT1_PZ (RV_SCU_CUT_BASE + 0x20u)
#define RV_SCU_CUT1_NX (RV_SCU_CUT_BASE + 0x24u)
#define RV_SCU_CUT1_NY (RV_SCU_CUT_BASE + 0x28u)
#define RV_SCU_CUT1_NZ (RV_SCU_CUT_BASE + 0x2Cu)
#define RV_SCU_CUT2_PX (RV_SCU_CUT_BASE + 0x30u)
#define RV_SCU_CUT2_PY (RV_SCU_CUT_BASE + 0x34u)
#define RV_SCU_CUT2_PZ (RV_SCU_CUT_BASE + 0x38u)
#define RV_SCU_CUT2_NX (RV_SCU_CUT_BASE + 0x3Cu)
#define RV_SCU_CUT2_NY (RV_SCU_CUT_BASE + 0x40u)
#define RV_SCU_CUT2_NZ (RV_SCU_CUT_BASE + 0x44u)
#define RV_SCU_CUT3_PX (RV_SCU_CUT_BASE + 0x48u)
#define RV_SCU_CUT3_PY (RV_SCU_CUT_BASE + 0x4Cu)
#define RV_SCU_CUT3_PZ (RV_SCU_CUT_BASE + 0x50u)
#define RV_SCU_CUT3_NX (RV_SCU_CUT_BASE + 0x54u)
#define RV_SCU_CUT3_NY (RV_SCU_CUT_BASE + 0x58u)
#define RV_SCU_CUT3_NZ (RV_SCU_CUT_BASE + 0x5Cu)
#define RV_SCU_CUT4_PX (RV_SCU_CUT_BASE + 0x60u)
#define RV_SCU_CUT4_PY (RV_SCU_CUT_BASE + 0x64u)
#define RV_SCU_CUT4_PZ (RV_SCU_CUT_BASE + 0x68u)
#define RV_SCU_CUT4_NX (RV_SCU_CUT_BASE + 0x6Cu)
#define RV_SCU_CUT4_NY (RV_SCU_CUT_BASE + 0x70u)
#define RV_SCU_CUT4_NZ (RV_SCU_CUT_BASE + 0x74u)
#define RV_SCU_CUT5_PX (RV_SCU_CUT_BASE + 0x78u)
#define RV_SCU_CUT5_PY (RV_SCU_CUT_BASE + 0x7Cu)
#define RV_SCU_CUT5_PZ (RV_SCU_CUT_BASE + 0x80u)
#define RV_SCU_CUT5_NX (RV_SCU_CUT_BASE + 0x84u)
#define RV_SCU_CUT5_NY (RV_SCU_CUT_BASE + 0x88u)
#define RV_SCU_CUT5_NZ (RV_SCU_CUT_BASE + 0x8Cu)
#define RV_MAX_CUT_PLANES 6u
#define RV_SCU_SECTION_CTRL 0x200u
#define RV_SCU_SECTION_PX 0x204u
#define RV_SCU_SECTION_PY 0x208u
#define RV_SCU_SECTION_PZ 0x20Cu
#define RV_SCU_SECTION_NX 0x210u
#define RV_SCU_SECTION_NY 0x214u
#define RV_SCU_SECTION_NZ 0x218u

/* VMU node (internal bus, per node) */
#define RV_VMU_ID 0x000u
#define RV_VMU_INDEX 0x004u
#define RV_VMU_DIM_X 0x008u
#define RV_VMU_DIM_Y 0x00Cu
#define RV_VMU_DIM_Z 0x010u
#define RV_VMU_FORMAT 0x014u
#define RV_VMU_BANK_CTRL 0x018u
#define RV_VMU_BANK_STATUS 0x01Cu
#define RV_VMU_LATENCY 0x020u

/* VMU beam read (the node array as one pipeline stage) */
#define RV_BEAM_ID 0x000u
#define RV_BEAM_MODE 0x004u
#define RV_BEAM_RT_DELTA 0x008u
#define RV_BEAM_CYCLE_PS 0x00Cu

/* c/alpha-LUT */
#define RV_LUT_ID 0x000u
#define RV_LUT_ENTRIES 0x004u
#define RV_LUT_MODE 0x008u
#define RV_LUT_INDEX_MODE RV_LUT_MODE /* its name before register-map 1.1 */
#define RV_LUT_CYCLE_PS 0x00Cu
#define RV_LUT_RT_DELTA 0x010u
#define RV_LUT_LATENCY 0x014u

/* Ray generator */
#define RV_RAYGEN_ID 0x000u
#define RV_RAYGEN_CTRL 0x004u
#define RV_RAYGEN_STATUS 0x008u
#define RV_RAYGEN_MODE 0x00Cu
#define RV_RAYGEN_WIDTH 0x010u
#define RV_RAYGEN_HEIGHT 0x014u
#define RV_RAYGEN_DIM_X 0x018u
#define RV_RAYGEN_DIM_Y 0x01Cu
#define RV_RAYGEN_DIM_Z 0x020u
#define RV_RAYGEN_CYCLE_PS 0x024u
#define RV_RAYGEN_EYE_X 0x040u
#define RV_RAYGEN_EYE_Y 0x044u
#define RV_RAYGEN_EYE_Z 0x048u
#define RV_RAYGEN_CENTER_X 0x04Cu
#define RV_RAYGEN_CENTER_Y 0x050u
#define RV_RAYGEN_CENTER_Z 0x054u
#define RV_RAYGEN_UP_X 0x058u
#define RV_RAYGEN_UP_Y 0x05Cu
#define RV_RAYGEN_UP_Z 0x060u
#define RV_RAYGEN_FOV_DEG 0x064u
#define RV_RAYGEN_VIEW_HEIGHT 0x068u
#define RV_RAYGEN_SPACING_X 0x06Cu
#define RV_RAYGEN_SPACING_Y 0x070u
#define RV_RAYGEN_SPACING_Z 0x074u
#define RV_RAYGEN_RT_BOUNCES 0x07Cu
#define RV_RAYGEN_RT_SKIP 0x080u
#define RV_RAYGEN_CUT_COUNT 0x100u
#define RV_RAYGEN_CUT_BASE 0x104u /* as RV_SCU_CUT_BASE */
#define RV_RAYGEN_SECTION_CTRL 0x200u
#define RV_RAYGEN_SECTION_PX 0x204u
#define RV_RAYGEN_SECTION_PY 0x208u
#define RV_RAYGEN_SECTION_PZ 0x20Cu
#define RV_RAYGEN_SECTION_NX 0x210u
#define RV_RAYGEN_SECTION_NY 0x214u
#define RV_RAYGEN_SECTION_NZ 0x218u
#define RV_RAYGEN_CUT0_PX (RV_RAYGEN_CUT_BASE + 0x00u)
#define RV_RAYGEN_CUT0_PY (RV_RAYGEN_CUT_BASE + 0x04u)
#define RV_RAYGEN_CUT0_PZ (RV_RAYGEN_CUT_BASE + 0x08u)
#define RV_RAYGEN_CUT0_NX (RV_RAYGEN_CUT_BASE + 0x0Cu)
#define RV_RAYGEN_CUT0_NY (RV_RAYGEN_CUT_BASE + 0x10u)
#define RV_RAYGEN_CUT0_NZ (RV_RAYGEN_CUT_BASE + 0x14u)
#define RV_RAYGEN_CUT1_PX (RV_RAYGEN_CUT_BASE + 0x18u)
#define RV_RAYGEN_CUT1_PY (RV_RAYGEN_CUT_BASE + 0x1Cu)
#define RV_RAYGEN_CUT1_PZ (RV_RAYGEN_CUT_BASE + 0x20u)
#define RV_RAYGEN_CUT1_NX (RV_RAYGEN_CUT_BASE + 0x24u)
#define RV_RAYGEN_CUT1_NY (RV_RAYGEN_CUT_BASE + 0x28u)
#define RV_RAYGEN_CUT1_NZ (RV_RAYGEN_CUT_BASE + 0x2Cu)
#define RV_RAYGEN_CUT2_PX (RV_RAYGEN_CUT_BASE + 0x30u)
#define RV_RAYGEN_CUT2_PY (RV_RAYGEN_CUT_BASE + 0x34u)
#define RV_RAYGEN_CUT2_PZ (RV_RAYGEN_CUT_BASE + 0x38u)
#define RV_RAYGEN_CUT2_NX (RV_RAYGEN_CUT_BASE + 0x3Cu)
#define RV_RAYGEN_CUT2_NY (RV_RAYGEN_CUT_BASE + 0x40u)
#define RV_RAYGEN_CUT2_NZ (RV_RAYGEN_CUT_BASE + 0x44u)
#define RV_RAYGEN_CUT3_PX (RV_RAYGEN_CUT_BASE + 0x48u)
#define RV_RAYGEN_CUT3_PY (RV_RAYGEN_CUT_BASE + 0x4Cu)
#define RV_RAYGEN_CUT3_PZ (RV_RAYGEN_CUT_BASE + 0x50u)
#define RV_RAYGEN_CUT3_NX (RV_RAYGEN_CUT_BASE + 0x54u)
#define RV_RAYGEN_CUT3_NY (RV_RAYGEN_CUT_BASE + 0x58u)
#define RV_RAYGEN_CUT3_NZ (RV_RAYGEN_CUT_BASE + 0x5Cu)
#define RV_RAYGEN_CUT4_PX (RV_RAYGEN_CUT_BASE + 0x60u)
#define RV_RAYGEN_CUT4_PY (RV_RAYGEN_CUT_BASE + 0x64u)
#define RV_RAYGEN_CUT4_PZ (RV_RAYGEN_CUT_BASE + 0x68u)
#define RV_RAYGEN_CUT4_NX (RV_RAYGEN_CUT_BASE + 0x6Cu)
#define RV_RAYGEN_CUT4_NY (RV_RAYGEN_CUT_BASE + 0x70u)
#define RV_RAYGEN_CUT4_NZ (RV_RAYGEN_CUT_BASE + 0x74u)
#define RV_RAYGEN_CUT5_PX (RV_RAYGEN_CUT_BASE + 0x78u)
#define RV_RAYGEN_CUT5_PY (RV_RAYGEN_CUT_BASE + 0x7Cu)
#define RV_RAYGEN_CUT5_PZ (RV_RAYGEN_CUT_BASE + 0x80u)
#define RV_RAYGEN_CUT5_NX (RV_RAYGEN_CUT_BASE + 0x84u)
#define RV_RAYGEN_CUT5_NY (RV_RAYGEN_CUT_BASE + 0x88u)
#define RV_RAYGEN_CUT5_NZ (RV_RAYGEN_CUT_BASE + 0x8Cu)

/* VCP tree */
#define RV_VCP_ID 0x000u
#define RV_VCP_LEVELS 0x004u
#define RV_VCP_CTRL 0x008u
#define RV_VCP_CYCLE_PS 0x00Cu
#define RV_VCP_LATENCY 0x010u

/* Shading unit */
#define RV_SHADE_ID 0x000u
#define RV_SHADE_CTRL 0x004u
#define RV_SHADE_BG_R 0x008u
#define RV_SHADE_BG_G 0x00Cu
#define RV_SHADE_BG_B 0x010u
#define RV_SHADE_AMBIENT 0x014u
#define RV_SHADE_DIFFUSE 0x018u
#define RV_SHADE_CYCLE_PS 0x01Cu
#define RV_SHADE_SPACING_X 0x020u
#define RV_SHADE_SPACING_Y 0x024u
#define RV_SHADE_SPACING_Z 0x028u
#define RV_SHADE_RT_WEIGHTING 0x02Cu
#define RV_SHADE_RT_REFLECT 0x030u
#define RV_SHADE_RT_TRANSMIT 0x034u
#define RV_SHADE_DIM_X 0x038u
#define RV_SHADE_DIM_Y 0x03Cu
#define RV_SHADE_DIM_Z 0x040u
#define RV_SHADE_LATENCY 0x044u

/* Frame buffer */
#define RV_FB_ID 0x000u
#define RV_FB_WIDTH 0x004u
#define RV_FB_HEIGHT 0x008u
#define RV_FB_CTRL 0x00Cu

/* ---------------------------------------------------------------------------------------------
 * Register values
 * ------------------------------------------------------------------------------------------- */
/* --- RV_SCU_CTRL values --- */
#define RV_SCU_CTRL_RESET (1u << 0)      /* write 1: reset the machine (self-clearing) */
#define RV_SCU_CTRL_IRQ_EN (1u << 1)     /* raise the host interrupt on DONE/ERROR */

/* --- RV_SCU_STATUS values --- */
#define RV_SCU_STATUS_BUSY (1u << 0)         /* a command is executing or queued */
#define RV_SCU_STATUS_VOLUME_VALID (1u << 1) /* a complete volume is in the banks */
#define RV_SCU_STATUS_LUT_VALID (1u << 2)    /* a complete LUT is loaded */
#define RV_SCU_STATUS_FRAME_VALID (1u << 3)  /* the frame buffer holds a finished frame */
#define RV_SCU_STATUS_STREAM (1u << 4)       /* the stream window expects data */
#define RV_SCU_STATUS_ERROR (1u << 5)        /* the last command failed: see RV_SCU_ERROR */

/* --- RV_SCU_IRQ_STATUS values (write 1 to clear) --- */
#define RV_SCU_IRQ_DONE (1u << 0)   /* a command finished */
#define RV_SCU_IRQ_ERROR (1u << 1)  /* a command failed */

/* --- RV_SCU_CMD values --- */
#define RV_SCU_CMD_NOP 0x00u
#define RV_SCU_CMD_UPLOAD_VOLUME 0x01u /* take nx*ny*nz voxels through the stream window */
#define RV_SCU_CMD_LOAD_LUT 0x02u      /* take LUT_ENTRIES entries through the stream window */
#define RV_SCU_CMD_RENDER 0x03u        /* render one frame with the current parameters */
#define RV_SCU_CMD_FIFO_DEPTH 16u

/* --- RV_SCU_ERROR values --- */
#define RV_SCU_ERR_NONE 0x00u
#define RV_SCU_ERR_BAD_COMMAND 0x01u  /* unknown command code */
#define RV_SCU_ERR_BAD_DIMS 0x02u     /* a volume side is 0 or above the node count */
#define RV_SCU_ERR_BAD_FORMAT 0x03u   /* VOL_FORMAT is not a known voxel format */
#define RV_SCU_ERR_BAD_LUT_SIZE 0x04u /* LUT_ENTRIES is neither 256 nor 65536 */
#define RV_SCU_ERR_NO_VOLUME 0x05u    /* render without a complete volume */
#define RV_SCU_ERR_NO_LUT 0x06u       /* render without a complete LUT */
#define RV_SCU_ERR_LUT_MISMATCH 0x07u /* LUT size does not match the voxel format */
#define RV_SCU_ERR_STRAY_DATA 0x08u   /* stream data with no stream command active */
#define RV_SCU_ERR_FIFO_FULL 0x09u    /* command written while the FIFO was full */
#define RV_SCU_ERR_BAD_VIEW 0x0Au     /* image size or view parameters out of range */
#define RV_SCU_ERR_INTERNAL_BUS 0x0Bu /* a unit answered an internal transaction with an error */
#define RV_SCU_ERR_UNSUPPORTED 0x0Cu  /* the command or mode is not implemented */
#define RV_SCU_ERR_BAD_TIMING 0x0Du   /* DRAM times or layout out of range */
#define RV_SCU_ERR_BAD_RAYTRACE 0x0Eu /* ray-tracing parameters (RT_*) out of range */

/* --- RV_SCU_VOL_FORMAT values --- */
#define RV_VOL_FORMAT_U8 0u  /* 1 byte per voxel */
#define RV_VOL_FORMAT_U16 1u /* 2 bytes per voxel, little-endian */

/* --- RV_SCU_RENDER_MODE fields --- */
#define RV_MODE_MODEL_SHIFT 0u
#define RV_MODE_MODEL_MASK (0x1u << RV_MODE_MODEL_SHIFT)
#define RV_MODE_MODEL_DISCRETE 0u
#define RV_MODE_MODEL_CONTINUOUS 1u
#define RV_MODE_PROJ_SHIFT 1u
#define RV_MODE_PROJ_MASK (0x1u << RV_MODE_PROJ_SHIFT)
#define RV_MODE_PROJ_PARALLEL 0u
#define RV_MODE_PROJ_PERSPECTIVE 1u
#define RV_MODE_INDEX_SHIFT 2u
#define RV_MODE_INDEX_MASK (0x3u << RV_MODE_INDEX_SHIFT)
#define RV_MODE_INDEX_VALUE 0u
#define RV_MODE_INDEX_DIFFERENCE 1u
#define RV_MODE_SHADING_SHIFT 4u
#define RV_MODE_SHADING_MASK (0x1u << RV_MODE_SHADING_SHIFT)
/* Bits 5-7: what-if architectures for the bank-conflict study (s.6.1); 0 is the machine. */
#define RV_MODE_SAMPLING_SHIFT 5u
#define RV_MODE_SAMPLING_MASK (0x1u << RV_MODE_SAMPLING_SHIFT)
#define RV_MODE_SAMPLING_PRINCIPAL 0u  /* one sample per slice of the principal axis */
#define RV_MODE_SAMPLING_EQUAL_STEP 1u /* one sample per voxel of distance along the ray */
#define RV_MODE_MEMORY_SHIFT 6u
#define RV_MODE_MEMORY_MASK (0x3u << RV_MODE_MEMORY_SHIFT)
#define RV_MODE_MEMORY_TRIPLE 0u /* ReVolver: slice i of each axis in node i */
#define RV_MODE_MEMORY_SKEWED 1u /* CUBE: one copy, voxel (x, y, z) in bank (x + y + z) mod n */
#define RV_MODE_MEMORY_SLICES 2u /* one copy, z-slice i in bank i */
/* Bit 8: count bank loads even for the machine's own configuration (which cannot conflict;
 * counting proves it, at some simulation cost). */
#define RV_MODE_ACCOUNT_SHIFT 8u
#define RV_MODE_ACCOUNT_MASK (0x1u << RV_MODE_ACCOUNT_SHIFT)
/* Bit 9: correct each sample's opacity for its step length (alpha^(1/|d_major|)), opt-in. */
#define RV_MODE_OPACITY_CORRECT_SHIFT 9u
#define RV_MODE_OPACITY_CORRECT_MASK (0x1u << RV_MODE_OPACITY_CORRECT_SHIFT)
/* Bits 10-11: the LUT outputs' and the VCP tree's arithmetic. */
#define RV_MODE_PRECISION_SHIFT 10u
#define RV_MODE_PRECISION_MASK (0x3u << RV_MODE_PRECISION_SHIFT)
#define RV_MODE_PRECISION_FLOAT 0u   /* IEEE single */
#define RV_MODE_PRECISION_FIXED8 1u  /* unsigned fractions of 8 bits */
#define RV_MODE_PRECISION_FIXED12 2u /* 12 bits */
#define RV_MODE_PRECISION_FIXED16 3u /* 16 bits */
/* The fraction bits of a PRECISION code (0: float). */
static inline uint32_t rv_precision_bits(uint32_t code)
{
    return code == RV_MODE_PRECISION_FIXED8    ? 8u
           : code == RV_MODE_PRECISION_FIXED12 ? 12u
           : code == RV_MODE_PRECISION_FIXED16 ? 16u
                                               : 0u;
}
/* Bit 12: volume ray tracing (s.5): surfaces, reflected and refracted rays. */
#define RV_MODE_RAYTRACE_SHIFT 12u
#define RV_MODE_RAYTRACE_MASK (0x1u << RV_MODE_RAYTRACE_SHIFT)

/* --- Ray tracing (s.5): RV_SCU_RT_* --- */
#define RV_RT_MAX_BOUNCES 7u        /* at most 2^8 - 1 = 255 rays per pixel */
#define RV_RT_DEFAULT_BOUNCES 3u    /* the paper's assumption (s.5.3): 15 rays per pixel */
#define RV_RT_MAX_SKIP 8u
#define RV_RT_WEIGHT_FRESNEL 0u     /* Fresnel reflectance, the rest refracted */
#define RV_RT_WEIGHT_FIXED 1u       /* RT_REFLECT and RT_TRANSMIT */

/* --- Each unit's own mode register: the RENDER_MODE fields it uses, at their RENDER_MODE
 * positions, plus its own bits. The SCU writes them when a frame starts. --- */
#define RV_BEAM_MODE_FIELDS (RV_MODE_MODEL_MASK | RV_MODE_MEMORY_MASK | RV_MODE_ACCOUNT_MASK | \
                             RV_MODE_RAYTRACE_MASK)
#define RV_LUT_MODE_FIELDS (RV_MODE_INDEX_MASK | RV_MODE_OPACITY_CORRECT_MASK | RV_MODE_RAYTRACE_MASK)
#define RV_LUT_MODE_SECTION_OVER (1u << 16) /* the section's leaf keeps the table's opacity */
#define RV_VCP_CTRL_FIELDS (RV_MODE_PRECISION_MASK | RV_MODE_RAYTRACE_MASK)
#define RV_SHADE_CTRL_FIELDS RV_MODE_RAYTRACE_MASK
#define RV_VCP_CTRL_DEPTH (1u << 0)    /* composite the depth channel too */
#define RV_SHADE_CTRL_DEPTH_GRADIENT (1u << 0) /* depth-gradient shading on */

/* --- RV_RAYGEN_CTRL / STATUS values --- */
#define RV_RAYGEN_CTRL_START (1u << 0) /* write 1: generate the frame's rays */
#define RV_RAYGEN_STATUS_BUSY (1u << 0)

/* --- Machine cycle (s.4.4): the voxel read time of a VMU node's DRAM --- */
#define RV_DRAM_ACCESS_PS 160000u /* random access, 160 ns (reset value of SCU_DRAM_ACCESS_PS) */
#define RV_DRAM_PAGE_PS 80000u    /* fast-page-mode cycle, 80 ns (reset of SCU_DRAM_PAGE_PS) */
#define RV_DRAM_TIME_MAX_PS 1000000000u /* DRAM times are 1 ps .. 1 ms */

/* --- RV_SCU_SECTION_CTRL / RV_RAYGEN_SECTION_CTRL values: the cross-section --- */
#define RV_SECTION_ON (1u << 0)          /* draw the section plane */
#define RV_SECTION_OVER_VOLUME (1u << 1) /* over the volume behind it (else the section alone) */

/* --- Voxel spacing (world units per voxel), float32 bits; reset 1.0 --- */
#define RV_SPACING_ONE 0x3F800000u

/* --- RV_SCU_DRAM_LAYOUT values: how a continuous sample's 4 reads use the DRAM --- */
#define RV_DRAM_LAYOUT_PAGE_PAIRS 0u /* vertically adjacent voxels share a page: 2 x (access + page) */
#define RV_DRAM_LAYOUT_RANDOM 1u     /* no page mode: 4 x access */
#define RV_DRAM_LAYOUT_PAGE_ROW 2u   /* all 4 in one page: access + 3 x page */

/* --- Pipeline stage latencies in machine cycles (reset values of the units' LATENCY) --- */
#define RV_VMU_LATENCY_CYCLES 1u   /* the voxel read: the machine cycle itself */
#define RV_LUT_LATENCY_CYCLES 1u   /* one table read */
#define RV_SHADE_LATENCY_CYCLES 1u /* one pixel operation */

/* --- RV_VMU_BANK_CTRL values --- */
#define RV_VMU_BANK_CTRL_CONFIGURE (1u << 0) /* (re)allocate the banks for DIM_X/Y/Z, FORMAT */

/* --- RV_VMU_BANK_STATUS values --- */
#define RV_VMU_BANK_X_PRESENT (1u << 0)
#define RV_VMU_BANK_Y_PRESENT (1u << 1)
#define RV_VMU_BANK_Z_PRESENT (1u << 2)

/* --- RV_FB_CTRL values --- */
#define RV_FB_CTRL_CONFIGURE (1u << 0) /* (re)allocate WIDTH x HEIGHT pixels */

/* ---------------------------------------------------------------------------------------------
 * Register list: X(UNIT, NAME, ACCESS, RESET, "description"), offset RV_<UNIT>_<NAME>.
 * The model builds its register tables from it; docs/register-map.md is generated from it.
 * ACCESS: RO read-only, RW read-write, WO write-only, W1C write 1 to clear.
 * ------------------------------------------------------------------------------------------- */
#define RV_ACCESS_RO 0
#define RV_ACCESS_RW 1
#define RV_ACCESS_WO 2
#define RV_ACCESS_W1C 3

#define RV_REGISTER_LIST(X)                                                                  \
    X(SCU, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56 ('RVLV')")                 \
    X(SCU, VERSION, RO, RV_VERSION_VALUE, "Register-map version, major << 16 | minor")      \
    X(SCU, CTRL, RW, 0, "bit 0 RESET (self-clearing), bit 1 IRQ_EN")                         \
    X(SCU, STATUS, RO, 0, "bit 0 BUSY, 1 VOLUME_VALID, 2 LUT_VALID, 3 FRAME_VALID, 4 STREAM, 5 ERROR") \
    X(SCU, IRQ_STATUS, W1C, 0, "bit 0 DONE, bit 1 ERROR; write 1 to clear")                   \
    X(SCU, ERROR, RO, 0, "Code of the last failed command (RV_SCU_ERR_*)")                   \
    X(SCU, CMD, WO, 0, "Command FIFO: write a RV_SCU_CMD_* code")                           \
    X(SCU, CMD_FREE, RO, RV_SCU_CMD_FIFO_DEPTH, "Free entries in the command FIFO")          \
    X(SCU, NODES, RO, RV_MAX_NODES, "Number of VMU nodes (largest volume side)")             \
    X(SCU, VOL_DIM_X, RW, 0, "Volume size along x, 1..NODES")                                 \
    X(SCU, VOL_DIM_Y, RW, 0, "Volume size along y, 1..NODES")                                 \
    X(SCU, VOL_DIM_Z, RW, 0, "Volume size along z, 1..NODES")                                 \
    X(SCU, VOL_FORMAT, RW, 0, "Voxel format: 0 uint8, 1 uint16 little-endian")              \
    X(SCU, LUT_ENTRIES, RW, 0, "Entries of the next LUT stream: 256 or 65536")               \
    X(SCU, STREAM_LEFT, RO, 0, "Bytes the active stream still expects")                     \
    X(SCU, IMG_WIDTH, RW, 0, "Image width in pixels, 1..8192")                               \
    X(SCU, IMG_HEIGHT, RW, 0, "Image height in pixels, 1..8192")                             \
    X(SCU, RENDER_MODE, RW, 0, "bit 0 model, 1 projection, 2-3 LUT index, 4 shading, 5 sampling, 6-7 memory, 8 account, 9 opacity correction, 10-11 precision, 12 ray tracing") \
    X(SCU, EYE_X, RW, 0, "Eye x, float32 bits")                                             \
    X(SCU, EYE_Y, RW, 0, "Eye y, float32 bits")                                             \
    X(SCU, EYE_Z, RW, 0, "Eye z, float32 bits")                                             \
    X(SCU, CENTER_X, RW, 0, "Look-at centre x, float32 bits")                                \
    X(SCU, CENTER_Y, RW, 0, "Look-at centre y, float32 bits")                                \
    X(SCU, CENTER_Z, RW, 0, "Look-at centre z, float32 bits")                                \
    X(SCU, UP_X, RW, 0, "Up vector x, float32 bits")                                        \
    X(SCU, UP_Y, RW, 0, "Up vector y, float32 bits")                                        \
    X(SCU, UP_Z, RW, 0, "Up vector z, float32 bits")                                        \
    X(SCU, FOV_DEG, RW, 0, "Vertical field of view in degrees (perspective), float32 bits")  \
    X(SCU, VIEW_HEIGHT, RW, 0, "View height in voxels (parallel), float32 bits")             \
    X(SCU, BG_R, RW, 0, "Background red, float32 bits")                                     \
    X(SCU, BG_G, RW, 0, "Background green, float32 bits")                                   \
    X(SCU, BG_B, RW, 0, "Background blue, float32 bits")                                    \
    X(SCU, SHADE_AMBIENT, RW, 0, "Depth-gradient shading: ambient term, float32 bits")        \
    X(SCU, SHADE_DIFFUSE, RW, 0, "Depth-gradient shading: diffuse term, float32 bits")        \
    X(SCU, FRAME_NS_LO, RO, 0, "Simulated time of the last frame in ns, low word")           \
    X(SCU, FRAME_NS_HI, RO, 0, "Simulated time of the last frame in ns, high word")          \
    X(SCU, FRAME_RAYS, RO, 0, "Rays issued for the last frame")                              \
    X(SCU, FRAME_SAMPLES_LO, RO, 0, "Samples composited in the last frame, low word")        \
    X(SCU, FRAME_SAMPLES_HI, RO, 0, "Samples composited in the last frame, high word")       \
    X(SCU, FRAME_CYCLE_PS, RO, 0, "Machine cycle of the last frame in picoseconds")           \
    X(SCU, FRAME_PARAM_NS, RO, 0, "Parameter load of the last frame (before its first ray), ns")\
    X(SCU, FRAME_FILL_NS, RO, 0, "Pipeline fill and drain of the last frame, ns")             \
    X(SCU, DRAM_ACCESS_PS, RW, RV_DRAM_ACCESS_PS, "VMU DRAM random-access time, ps")          \
    X(SCU, DRAM_PAGE_PS, RW, RV_DRAM_PAGE_PS, "VMU DRAM fast-page-mode cycle, ps")            \
    X(SCU, DRAM_LAYOUT, RW, 0, "Continuous model reads, as RV_DRAM_LAYOUT_*")                 \
    X(SCU, FRAME_CONFLICTS_LO, RO, 0, "Bank-conflicting reads of the last frame, low word")   \
    X(SCU, FRAME_CONFLICTS_HI, RO, 0, "Bank-conflicting reads of the last frame, high word")  \
    X(SCU, FRAME_STALLS_LO, RO, 0, "Stall cycles of the last frame (conflicts), low word")    \
    X(SCU, FRAME_STALLS_HI, RO, 0, "Stall cycles of the last frame (conflicts), high word")   \
    X(SCU, SPACING_X, RW, RV_SPACING_ONE, "Voxel spacing along x (world units), float32 bits")\
    X(SCU, SPACING_Y, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")              \
    X(SCU, SPACING_Z, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")              \
    X(SCU, RT_DELTA, RW, 0, "Ray tracing: surface threshold delta on adjacent values, float32 bits") \
    X(SCU, RT_BOUNCES, RW, RV_RT_DEFAULT_BOUNCES, "Ray tracing: intersections traced, 0..7")   \
    X(SCU, RT_SKIP, RW, 1, "Ray tracing: differences a higher-order ray ignores at its origin, 0..8") \
    X(SCU, RT_WEIGHTING, RW, RV_RT_WEIGHT_FRESNEL, "Ray tracing: 0 Fresnel, 1 fixed coefficients") \
    X(SCU, RT_REFLECT, RW, 0, "Ray tracing, fixed weighting: reflected share, float32 bits")  \
    X(SCU, RT_TRANSMIT, RW, 0, "Ray tracing, fixed weighting: refracted share, float32 bits") \
    X(SCU, CUT_COUNT, RW, 0, "Cut planes in use, 0..6")                                       \
    X(SCU, CUT0_PX, RW, 0, "Cut plane 0 point x, float32 bits")                               \
    X(SCU, CUT0_PY, RW, 0, "Cut plane 0 point y, float32 bits")                               \
    X(SCU, CUT0_PZ, RW, 0, "Cut plane 0 point z, float32 bits")                               \
    X(SCU, CUT0_NX, RW, 0, "Cut plane 0 normal x, float32 bits")                              \
    X(SCU, CUT0_NY, RW, 0, "Cut plane 0 normal y, float32 bits")                              \
    X(SCU, CUT0_NZ, RW, 0, "Cut plane 0 normal z, float32 bits")                              \
    X(SCU, CUT1_PX, RW, 0, "Cut plane 1 point x, float32 bits")                               \
    X(SCU, CUT1_PY, RW, 0, "Cut plane 1 point y, float32 bits")                               \
    X(SCU, CUT1_PZ, RW, 0, "Cut plane 1 point z, float32 bits")                               \
    X(SCU, CUT1_NX, RW, 0, "Cut plane 1 normal x, float32 bits")                              \
    X(SCU, CUT1_NY, RW, 0, "Cut plane 1 normal y, float32 bits")                              \
    X(SCU, CUT1_NZ, RW, 0, "Cut plane 1 normal z, float32 bits")                              \
    X(SCU, CUT2_PX, RW, 0, "Cut plane 2 point x, float32 bits")                               \
    X(SCU, CUT2_PY, RW, 0, "Cut plane 2 point y, float32 bits")                               \
    X(SCU, CUT2_PZ, RW, 0, "Cut plane 2 point z, float32 bits")                               \
    X(SCU, CUT2_NX, RW, 0, "Cut plane 2 normal x, float32 bits")                              \
    X(SCU, CUT2_NY, RW, 0, "Cut plane 2 normal y, float32 bits")                              \
    X(SCU, CUT2_NZ, RW, 0, "Cut plane 2 normal z, float32 bits")                              \
    X(SCU, CUT3_PX, RW, 0, "Cut plane 3 point x, float32 bits")                               \
    X(SCU, CUT3_PY, RW, 0, "Cut plane 3 point y, float32 bits")                               \
    X(SCU, CUT3_PZ, RW, 0, "Cut plane 3 point z, float32 bits")                               \
    X(SCU, CUT3_NX, RW, 0, "Cut plane 3 normal x, float32 bits")                              \
    X(SCU, CUT3_NY, RW, 0, "Cut plane 3 normal y, float32 bits")                              \
    X(SCU, CUT3_NZ, RW, 0, "Cut plane 3 normal z, float32 bits")                              \
    X(SCU, CUT4_PX, RW, 0, "Cut plane 4 point x, float32 bits")                               \
    X(SCU, CUT4_PY, RW, 0, "Cut plane 4 point y, float32 bits")                               \
    X(SCU, CUT4_PZ, RW, 0, "Cut plane 4 point z, float32 bits")                               \
    X(SCU, CUT4_NX, RW, 0, "Cut plane 4 normal x, float32 bits")                              \
    X(SCU, CUT4_NY, RW, 0, "Cut plane 4 normal y, float32 bits")                              \
    X(SCU, CUT4_NZ, RW, 0, "Cut plane 4 normal z, float32 bits")                              \
    X(SCU, CUT5_PX, RW, 0, "Cut plane 5 point x, float32 bits")                               \
    X(SCU, CUT5_PY, RW, 0, "Cut plane 5 point y, float32 bits")                               \
    X(SCU, CUT5_PZ, RW, 0, "Cut plane 5 point z, float32 bits")                               \
    X(SCU, CUT5_NX, RW, 0, "Cut plane 5 normal x, float32 bits")                              \
    X(SCU, CUT5_NY, RW, 0, "Cut plane 5 normal y, float32 bits")                              \
    X(SCU, CUT5_NZ, RW, 0, "Cut plane 5 normal z, float32 bits")                              \
    X(SCU, SECTION_CTRL, RW, 0, "bit 0 ON, bit 1 OVER_VOLUME: the cross-section")             \
    X(SCU, SECTION_PX, RW, 0, "Section plane point x, float32 bits")                          \
    X(SCU, SECTION_PY, RW, 0, "Section plane point y, float32 bits")                          \
    X(SCU, SECTION_PZ, RW, 0, "Section plane point z, float32 bits")                          \
    X(SCU, SECTION_NX, RW, 0, "Section plane normal x, float32 bits")                         \
    X(SCU, SECTION_NY, RW, 0, "Section plane normal y, float32 bits")                         \
    X(SCU, SECTION_NZ, RW, 0, "Section plane normal z, float32 bits")                         \
    X(VMU, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                          \
    X(VMU, INDEX, RO, 0, "This node's number i: it holds slice i of each axis")              \
    X(VMU, DIM_X, RW, 0, "Volume size along x")                                              \
    X(VMU, DIM_Y, RW, 0, "Volume size along y")                                              \
    X(VMU, DIM_Z, RW, 0, "Volume size along z")                                              \
    X(VMU, FORMAT, RW, 0, "Voxel format, as RV_SCU_VOL_FORMAT")                              \
    X(VMU, BANK_CTRL, WO, 0, "bit 0 CONFIGURE: allocate the banks this node needs")         \
    X(VMU, BANK_STATUS, RO, 0, "bit 0/1/2: X/Y/Z bank present")                              \
    X(VMU, LATENCY, RO, RV_VMU_LATENCY_CYCLES, "Stage latency in machine cycles")             \
    X(BEAM, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                         \
    X(BEAM, MODE, RW, 0, "As RENDER_MODE bits 0 model, 6-7 memory, 8 account, 12 ray tracing") \
    X(BEAM, RT_DELTA, RW, 0, "Ray tracing: surface threshold delta, float32 bits")            \
    X(BEAM, CYCLE_PS, RW, 0, "Machine cycle in picoseconds")                                  \
    X(LUT, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                          \
    X(LUT, ENTRIES, RW, 0, "Entries in the table: 256 or 65536")                             \
    X(LUT, MODE, RW, 0, "As RENDER_MODE bits 2-3 index, 9 opacity correction, 12 ray tracing; bit 16 SECTION_OVER") \
    X(LUT, CYCLE_PS, RW, 0, "Machine cycle in picoseconds")                                   \
    X(LUT, RT_DELTA, RW, 0, "Ray tracing: surface-candidate threshold delta, float32 bits")   \
    X(LUT, LATENCY, RO, RV_LUT_LATENCY_CYCLES, "Stage latency in machine cycles")             \
    X(RAYGEN, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                       \
    X(RAYGEN, CTRL, RW, 0, "bit 0 START: generate the frame's rays")                         \
    X(RAYGEN, STATUS, RO, 0, "bit 0 BUSY")                                                   \
    X(RAYGEN, MODE, RW, 0, "As RV_SCU_RENDER_MODE")                                          \
    X(RAYGEN, WIDTH, RW, 0, "Image width")                                                   \
    X(RAYGEN, HEIGHT, RW, 0, "Image height")                                                 \
    X(RAYGEN, DIM_X, RW, 0, "Volume size along x")                                           \
    X(RAYGEN, DIM_Y, RW, 0, "Volume size along y")                                           \
    X(RAYGEN, DIM_Z, RW, 0, "Volume size along z")                                           \
    X(RAYGEN, CYCLE_PS, RW, 0, "Machine cycle in picoseconds: one ray enters per cycle")    \
    X(RAYGEN, EYE_X, RW, 0, "Eye x, float32 bits")                                          \
    X(RAYGEN, EYE_Y, RW, 0, "Eye y, float32 bits")                                          \
    X(RAYGEN, EYE_Z, RW, 0, "Eye z, float32 bits")                                          \
    X(RAYGEN, CENTER_X, RW, 0, "Centre x, float32 bits")                                    \
    X(RAYGEN, CENTER_Y, RW, 0, "Centre y, float32 bits")                                    \
    X(RAYGEN, CENTER_Z, RW, 0, "Centre z, float32 bits")                                    \
    X(RAYGEN, UP_X, RW, 0, "Up x, float32 bits")                                            \
    X(RAYGEN, UP_Y, RW, 0, "Up y, float32 bits")                                            \
    X(RAYGEN, UP_Z, RW, 0, "Up z, float32 bits")                                            \
    X(RAYGEN, FOV_DEG, RW, 0, "Field of view, float32 bits")                                \
    X(RAYGEN, VIEW_HEIGHT, RW, 0, "Parallel view height, float32 bits")                     \
    X(RAYGEN, SPACING_X, RW, RV_SPACING_ONE, "Voxel spacing along x, float32 bits")           \
    X(RAYGEN, SPACING_Y, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")           \
    X(RAYGEN, SPACING_Z, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")           \
    X(RAYGEN, RT_BOUNCES, RW, RV_RT_DEFAULT_BOUNCES, "Ray tracing: intersections traced")      \
    X(RAYGEN, RT_SKIP, RW, 1, "Ray tracing: differences a higher-order ray ignores")          \
    X(RAYGEN, CUT_COUNT, RW, 0, "Cut planes in use, 0..6")                                    \
    X(RAYGEN, CUT0_PX, RW, 0, "Cut plane 0 point x, float32 bits")                            \
    X(RAYGEN, CUT0_PY, RW, 0, "Cut plane 0 point y, float32 bits")                            \
    X(RAYGEN, CUT0_PZ, RW, 0, "Cut plane 0 point z, float32 bits")                            \
    X(RAYGEN, CUT0_NX, RW, 0, "Cut plane 0 normal x, float32 bits")                           \
    X(RAYGEN, CUT0_NY, RW, 0, "Cut plane 0 normal y, float32 bits")                           \
    X(RAYGEN, CUT0_NZ, RW, 0, "Cut plane 0 normal z, float32 bits")                           \
    X(RAYGEN, CUT1_PX, RW, 0, "Cut plane 1 point x, float32 bits")                            \
    X(RAYGEN, CUT1_PY, RW, 0, "Cut plane 1 point y, float32 bits")                            \
    X(RAYGEN, CUT1_PZ, RW, 0, "Cut plane 1 point z, float32 bits")                            \
    X(RAYGEN, CUT1_NX, RW, 0, "Cut plane 1 normal x, float32 bits")                           \
    X(RAYGEN, CUT1_NY, RW, 0, "Cut plane 1 normal y, float32 bits")                           \
    X(RAYGEN, CUT1_NZ, RW, 0, "Cut plane 1 normal z, float32 bits")                           \
    X(RAYGEN, CUT2_PX, RW, 0, "Cut plane 2 point x, float32 bits")                            \
    X(RAYGEN, CUT2_PY, RW, 0, "Cut plane 2 point y, float32 bits")                            \
    X(RAYGEN, CUT2_PZ, RW, 0, "Cut plane 2 point z, float32 bits")                            \
    X(RAYGEN, CUT2_NX, RW, 0, "Cut plane 2 normal x, float32 bits")                           \
    X(RAYGEN, CUT2_NY, RW, 0, "Cut plane 2 normal y, float32 bits")                           \
    X(RAYGEN, CUT2_NZ, RW, 0, "Cut plane 2 normal z, float32 bits")                           \
    X(RAYGEN, CUT3_PX, RW, 0, "Cut plane 3 point x, float32 bits")                            \
    X(RAYGEN, CUT3_PY, RW, 0, "Cut plane 3 point y, float32 bits")                            \
    X(RAYGEN, CUT3_PZ, RW, 0, "Cut plane 3 point z, float32 bits")                            \
    X(RAYGEN, CUT3_NX, RW, 0, "Cut plane 3 normal x, float32 bits")                           \
    X(RAYGEN, CUT3_NY, RW, 0, "Cut plane 3 normal y, float32 bits")                           \
    X(RAYGEN, CUT3_NZ, RW, 0, "Cut plane 3 normal z, float32 bits")                           \
    X(RAYGEN, CUT4_PX, RW, 0, "Cut plane 4 point x, float32 bits")                            \
    X(RAYGEN, CUT4_PY, RW, 0, "Cut plane 4 point y, float32 bits")                            \
    X(RAYGEN, CUT4_PZ, RW, 0, "Cut plane 4 point z, float32 bits")                            \
    X(RAYGEN, CUT4_NX, RW, 0, "Cut plane 4 normal x, float32 bits")                           \
    X(RAYGEN, CUT4_NY, RW, 0, "Cut plane 4 normal y, float32 bits")                           \
    X(RAYGEN, CUT4_NZ, RW, 0, "Cut plane 4 normal z, float32 bits")                           \
    X(RAYGEN, CUT5_PX, RW, 0, "Cut plane 5 point x, float32 bits")                            \
    X(RAYGEN, CUT5_PY, RW, 0, "Cut plane 5 point y, float32 bits")                            \
    X(RAYGEN, CUT5_PZ, RW, 0, "Cut plane 5 point z, float32 bits")                            \
    X(RAYGEN, CUT5_NX, RW, 0, "Cut plane 5 normal x, float32 bits")                           \
    X(RAYGEN, CUT5_NY, RW, 0, "Cut plane 5 normal y, float32 bits")                           \
    X(RAYGEN, CUT5_NZ, RW, 0, "Cut plane 5 normal z, float32 bits")                           \
    X(RAYGEN, SECTION_CTRL, RW, 0, "bit 0 ON, bit 1 OVER_VOLUME: the cross-section")          \
    X(RAYGEN, SECTION_PX, RW, 0, "Section plane point x, float32 bits")                       \
    X(RAYGEN, SECTION_PY, RW, 0, "Section plane point y, float32 bits")                       \
    X(RAYGEN, SECTION_PZ, RW, 0, "Section plane point z, float32 bits")                       \
    X(RAYGEN, SECTION_NX, RW, 0, "Section plane normal x, float32 bits")                      \
    X(RAYGEN, SECTION_NY, RW, 0, "Section plane normal y, float32 bits")                      \
    X(RAYGEN, SECTION_NZ, RW, 0, "Section plane normal z, float32 bits")                      \
    X(VCP, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                          \
    X(VCP, LEVELS, RO, 9, "Tree levels, log2 of the node count")                             \
    X(VCP, CTRL, RW, 0, "bit 0 DEPTH: also composite the opacity-weighted depth; as RENDER_MODE bits 10-11 precision, 12 ray tracing") \
    X(VCP, CYCLE_PS, RW, 0, "Machine cycle in picoseconds")                                   \
    X(VCP, LATENCY, RO, 9, "Stage latency in machine cycles: one per tree level")             \
    X(SHADE, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                        \
    X(SHADE, CTRL, RW, 0, "bit 0: depth-gradient shading on; as RENDER_MODE bit 12 ray tracing") \
    X(SHADE, BG_R, RW, 0, "Background red, float32 bits")                                   \
    X(SHADE, BG_G, RW, 0, "Background green, float32 bits")                                 \
    X(SHADE, BG_B, RW, 0, "Background blue, float32 bits")                                  \
    X(SHADE, AMBIENT, RW, 0, "Ambient term of the shading factor, float32 bits")              \
    X(SHADE, DIFFUSE, RW, 0, "Diffuse term of the shading factor, float32 bits")              \
    X(SHADE, CYCLE_PS, RW, 0, "Machine cycle in picoseconds")                                 \
    X(SHADE, SPACING_X, RW, RV_SPACING_ONE, "Voxel spacing along x, float32 bits")            \
    X(SHADE, SPACING_Y, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")            \
    X(SHADE, SPACING_Z, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")            \
    X(SHADE, RT_WEIGHTING, RW, RV_RT_WEIGHT_FRESNEL, "Ray tracing: as RV_SCU_RT_WEIGHTING")   \
    X(SHADE, RT_REFLECT, RW, 0, "Ray tracing: fixed reflected share, float32 bits")           \
    X(SHADE, RT_TRANSMIT, RW, 0, "Ray tracing: fixed refracted share, float32 bits")          \
    X(SHADE, DIM_X, RW, 0, "Ray tracing: volume size along x")                                \
    X(SHADE, DIM_Y, RW, 0, "Ray tracing: volume size along y")                                \
    X(SHADE, DIM_Z, RW, 0, "Ray tracing: volume size along z")                                \
    X(SHADE, LATENCY, RO, RV_SHADE_LATENCY_CYCLES, "Stage latency in machine cycles")         \
    X(FB, ID, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                           \
    X(FB, WIDTH, RW, 0, "Frame width in pixels")                                             \
    X(FB, HEIGHT, RW, 0, "Frame height in pixels")                                           \
    X(FB, CTRL, WO, 0, "bit 0 CONFIGURE: allocate WIDTH x HEIGHT RGBA float32 pixels")

#endif /* REVOLVER_REVOLVER_REGS_H */
