/* SPDX-License-Identifier: MIT
 * ReVolver register map: the one header shared by the SystemC model and the C driver.
 * Plain C11 that also compiles as C++17. docs/register-map.md is generated from this file.
 * Every register is written once, in RV_REGISTER_LIST (offset, access, reset, description); the
 * offset constants RV_<UNIT>_<NAME>, the model's register banks and the docs come from it. */
#ifndef REVOLVER_REVOLVER_REGS_H
#define REVOLVER_REVOLVER_REGS_H

#include <stdbool.h>
#include <stdint.h>

/* A compile-time check in C11 and in C++17. */
#ifdef __cplusplus
#define RV_STATIC_ASSERT(cond, message) static_assert(cond, message)
#else
#define RV_STATIC_ASSERT(cond, message) _Static_assert(cond, message)
#endif

/* ---------------------------------------------------------------------------------------------
 * Machine constants
 * ------------------------------------------------------------------------------------------- */
#define RV_ID_VALUE 0x52564C56u   /* "RVLV" in every unit's ID register */
#define RV_VERSION_VALUE 0x00010004u /* register-map version 1.4 */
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
 * Cut planes: RV_MAX_CUT_PLANES planes of RV_CUT_PLANE_WORDS float32 words each (point x, y, z,
 * normal x, y, z), plane i at <UNIT>_CUT_BASE + RV_CUT_PLANE_STRIDE i; the block is in the SCU
 * (the host writes it) and again in the ray generator (the SCU forwards it).
 * ------------------------------------------------------------------------------------------- */
#define RV_MAX_CUT_PLANES 6u
#define RV_CUT_PLANE_WORDS 6u
#define RV_CUT_PLANE_STRIDE 24u   /* bytes from one plane to the next: RV_CUT_PLANE_WORDS words */
#define RV_SCU_CUT_BASE 0x104u    /* plane 0, right after RV_SCU_CUT_COUNT */
#define RV_RAYGEN_CUT_BASE 0x104u /* plane 0, right after RV_RAYGEN_CUT_COUNT */
/* Word w (0..5) of plane i of the block at base. */
#define RV_CUT_PLANE_REG(base, i, w)                                                               \
    ((base) + RV_CUT_PLANE_STRIDE * (uint32_t)(i) + 4u * (uint32_t)(w))
#define RV_SCU_CUT_PX(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 0)
#define RV_SCU_CUT_PY(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 1)
#define RV_SCU_CUT_PZ(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 2)
#define RV_SCU_CUT_NX(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 3)
#define RV_SCU_CUT_NY(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 4)
#define RV_SCU_CUT_NZ(i) RV_CUT_PLANE_REG(RV_SCU_CUT_BASE, i, 5)
#define RV_RAYGEN_CUT_PX(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 0)
#define RV_RAYGEN_CUT_PY(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 1)
#define RV_RAYGEN_CUT_PZ(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 2)
#define RV_RAYGEN_CUT_NX(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 3)
#define RV_RAYGEN_CUT_NY(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 4)
#define RV_RAYGEN_CUT_NZ(i) RV_CUT_PLANE_REG(RV_RAYGEN_CUT_BASE, i, 5)

/* The register list's entries of plane i, named <UNIT>_CUT<i>_PX .. _NZ (the names before the
 * macros above, kept: RV_SCU_CUT2_NX is RV_SCU_CUT_NX(2)); all RV_MAX_CUT_PLANES of a unit. */
#define RV_CUT_PLANE_ENTRIES_(X, unit, i)                                                          \
    X(unit, CUT##i##_PX, RV_##unit##_CUT_PX(i), RW, 0, "Cut plane " #i " point x, float32 bits")  \
    X(unit, CUT##i##_PY, RV_##unit##_CUT_PY(i), RW, 0, "Cut plane " #i " point y, float32 bits")  \
    X(unit, CUT##i##_PZ, RV_##unit##_CUT_PZ(i), RW, 0, "Cut plane " #i " point z, float32 bits")  \
    X(unit, CUT##i##_NX, RV_##unit##_CUT_NX(i), RW, 0, "Cut plane " #i " normal x, float32 bits") \
    X(unit, CUT##i##_NY, RV_##unit##_CUT_NY(i), RW, 0, "Cut plane " #i " normal y, float32 bits") \
    X(unit, CUT##i##_NZ, RV_##unit##_CUT_NZ(i), RW, 0, "Cut plane " #i " normal z, float32 bits")
#define RV_CUT_PLANE_LIST_(X, unit)                                                                \
    RV_CUT_PLANE_ENTRIES_(X, unit, 0) RV_CUT_PLANE_ENTRIES_(X, unit, 1)                            \
    RV_CUT_PLANE_ENTRIES_(X, unit, 2) RV_CUT_PLANE_ENTRIES_(X, unit, 3)                            \
    RV_CUT_PLANE_ENTRIES_(X, unit, 4) RV_CUT_PLANE_ENTRIES_(X, unit, 5)
RV_STATIC_ASSERT(RV_MAX_CUT_PLANES == 6u, "RV_CUT_PLANE_LIST_ writes out planes 0..5");
RV_STATIC_ASSERT(RV_CUT_PLANE_STRIDE == 4u * RV_CUT_PLANE_WORDS, "a plane's words fill its stride");

/* ---------------------------------------------------------------------------------------------
 * Register list: X(UNIT, NAME, OFFSET, ACCESS, RESET, "description"), one entry per register;
 * OFFSET is relative to the unit's base. The constants RV_<UNIT>_<NAME> below, the model's
 * register banks and docs/register-map.md are generated from it: a register is added here only.
 * ACCESS: RO read-only, RW read-write, WO write-only, W1C write 1 to clear.
 * ------------------------------------------------------------------------------------------- */
#define RV_ACCESS_RO 0
#define RV_ACCESS_RW 1
#define RV_ACCESS_WO 2
#define RV_ACCESS_W1C 3

#define RV_REGISTER_LIST(X)                                                                        \
    X(SCU, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56 ('RVLV')")               \
    X(SCU, VERSION, 0x004u, RO, RV_VERSION_VALUE, "Register-map version, major << 16 | minor")     \
    X(SCU, CTRL, 0x008u, RW, 0, "bit 0 RESET (self-clearing), bit 1 IRQ_EN, bit 2 VERIFY (upload checksums)") \
    X(SCU, STATUS, 0x00Cu, RO, 0, "bit 0 BUSY, 1 VOLUME_VALID, 2 LUT_VALID, 3 FRAME_VALID, 4 STREAM, 5 ERROR") \
    X(SCU, IRQ_STATUS, 0x010u, W1C, 0, "bit 0 DONE, bit 1 ERROR; write 1 to clear")                \
    X(SCU, ERROR, 0x014u, RO, 0, "Code of the last failed command (RV_SCU_ERR_*)")                 \
    X(SCU, CMD, 0x018u, WO, 0, "Command FIFO: write a RV_SCU_CMD_* code")                          \
    X(SCU, CMD_FREE, 0x01Cu, RO, RV_SCU_CMD_FIFO_DEPTH, "Free entries in the command FIFO")        \
    X(SCU, NODES, 0x020u, RO, RV_MAX_NODES, "Number of VMU nodes (largest volume side)")           \
    X(SCU, VOL_DIM_X, 0x030u, RW, 0, "Volume size along x, 1..NODES")                              \
    X(SCU, VOL_DIM_Y, 0x034u, RW, 0, "Volume size along y, 1..NODES")                              \
    X(SCU, VOL_DIM_Z, 0x038u, RW, 0, "Volume size along z, 1..NODES")                              \
    X(SCU, VOL_FORMAT, 0x03Cu, RW, 0, "Voxel format: 0 uint8, 1 uint16 little-endian")             \
    X(SCU, LUT_ENTRIES, 0x040u, RW, 0, "Entries of the next LUT stream: 256 or 65536")             \
    X(SCU, STREAM_LEFT, 0x044u, RO, 0, "Bytes the active stream still expects")                    \
    X(SCU, IMG_WIDTH, 0x050u, RW, 0, "Image width in pixels, 1..8192")                             \
    X(SCU, IMG_HEIGHT, 0x054u, RW, 0, "Image height in pixels, 1..8192")                           \
    X(SCU, RENDER_MODE, 0x058u, RW, 0, "bit 0 model, 1 projection, 2-3 LUT index, 4 shading, 5 sampling, 6-7 memory, 8 account, 9 opacity correction, 10-11 precision, 12 ray tracing, 13 gradient shading") \
    X(SCU, EYE_X, 0x060u, RW, 0, "Eye x, float32 bits")                                            \
    X(SCU, EYE_Y, 0x064u, RW, 0, "Eye y, float32 bits")                                            \
    X(SCU, EYE_Z, 0x068u, RW, 0, "Eye z, float32 bits")                                            \
    X(SCU, CENTER_X, 0x06Cu, RW, 0, "Look-at centre x, float32 bits")                              \
    X(SCU, CENTER_Y, 0x070u, RW, 0, "Look-at centre y, float32 bits")                              \
    X(SCU, CENTER_Z, 0x074u, RW, 0, "Look-at centre z, float32 bits")                              \
    X(SCU, UP_X, 0x078u, RW, 0, "Up vector x, float32 bits")                                       \
    X(SCU, UP_Y, 0x07Cu, RW, 0, "Up vector y, float32 bits")                                       \
    X(SCU, UP_Z, 0x080u, RW, 0, "Up vector z, float32 bits")                                       \
    X(SCU, FOV_DEG, 0x084u, RW, 0, "Vertical field of view in degrees (perspective), float32 bits") \
    X(SCU, VIEW_HEIGHT, 0x088u, RW, 0, "View height in voxels (parallel), float32 bits")           \
    X(SCU, BG_R, 0x08Cu, RW, 0, "Background red, float32 bits")                                    \
    X(SCU, BG_G, 0x090u, RW, 0, "Background green, float32 bits")                                  \
    X(SCU, BG_B, 0x094u, RW, 0, "Background blue, float32 bits")                                   \
    X(SCU, SHADE_AMBIENT, 0x098u, RW, 0, "Depth-gradient or gradient shading: ambient term, float32 bits") \
    X(SCU, SHADE_DIFFUSE, 0x09Cu, RW, 0, "Depth-gradient or gradient shading: diffuse term, float32 bits") \
    X(SCU, FRAME_NS_LO, 0x0A0u, RO, 0, "Simulated time of the last frame in ns, low word")         \
    X(SCU, FRAME_NS_HI, 0x0A4u, RO, 0, "Simulated time of the last frame in ns, high word")        \
    X(SCU, FRAME_RAYS, 0x0A8u, RO, 0, "Rays issued for the last frame")                            \
    X(SCU, FRAME_SAMPLES_LO, 0x0ACu, RO, 0, "Samples composited in the last frame, low word")      \
    X(SCU, FRAME_SAMPLES_HI, 0x0B0u, RO, 0, "Samples composited in the last frame, high word")     \
    X(SCU, FRAME_CYCLE_PS, 0x0B4u, RO, 0, "Machine cycle of the last frame in picoseconds")        \
    X(SCU, FRAME_PARAM_NS, 0x0B8u, RO, 0, "Parameter load of the last frame (before its first ray), ns") \
    X(SCU, FRAME_FILL_NS, 0x0BCu, RO, 0, "Pipeline fill and drain of the last frame, ns")          \
    X(SCU, DRAM_ACCESS_PS, 0x0C0u, RW, RV_DRAM_ACCESS_PS, "VMU DRAM random-access time, ps")       \
    X(SCU, DRAM_PAGE_PS, 0x0C4u, RW, RV_DRAM_PAGE_PS, "VMU DRAM fast-page-mode cycle, ps")         \
    X(SCU, DRAM_LAYOUT, 0x0C8u, RW, 0, "Continuous model reads, as RV_DRAM_LAYOUT_*")              \
    X(SCU, FRAME_CONFLICTS_LO, 0x0CCu, RO, 0, "Bank-conflicting reads of the last frame, low word") \
    X(SCU, FRAME_CONFLICTS_HI, 0x0D0u, RO, 0, "Bank-conflicting reads of the last frame, high word") \
    X(SCU, FRAME_STALLS_LO, 0x0D4u, RO, 0, "Stall cycles of the last frame (conflicts), low word") \
    X(SCU, FRAME_STALLS_HI, 0x0D8u, RO, 0, "Stall cycles of the last frame (conflicts), high word") \
    X(SCU, SPACING_X, 0x0DCu, RW, RV_SPACING_ONE, "Voxel spacing along x (world units), float32 bits") \
    X(SCU, SPACING_Y, 0x0E0u, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")           \
    X(SCU, SPACING_Z, 0x0E4u, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")           \
    X(SCU, RT_DELTA, 0x0E8u, RW, 0, "Ray tracing: surface threshold delta on adjacent values, float32 bits") \
    X(SCU, RT_BOUNCES, 0x0ECu, RW, RV_RT_DEFAULT_BOUNCES, "Ray tracing: intersections traced, 0..7") \
    X(SCU, RT_SKIP, 0x0F0u, RW, 1, "Ray tracing: differences a higher-order ray ignores at its origin, 0..8") \
    X(SCU, RT_WEIGHTING, 0x0F4u, RW, RV_RT_WEIGHT_FRESNEL, "Ray tracing: 0 Fresnel, 1 fixed coefficients") \
    X(SCU, RT_REFLECT, 0x0F8u, RW, 0, "Ray tracing, fixed weighting: reflected share, float32 bits") \
    X(SCU, RT_TRANSMIT, 0x0FCu, RW, 0, "Ray tracing, fixed weighting: refracted share, float32 bits") \
    X(SCU, CUT_COUNT, 0x100u, RW, 0, "Cut planes in use, 0..6")                                    \
    RV_CUT_PLANE_LIST_(X, SCU)                                                                     \
    X(SCU, SECTION_CTRL, 0x200u, RW, 0, "bit 0 ON, bit 1 OVER_VOLUME: the cross-section")          \
    X(SCU, SECTION_PX, 0x204u, RW, 0, "Section plane point x, float32 bits")                       \
    X(SCU, SECTION_PY, 0x208u, RW, 0, "Section plane point y, float32 bits")                       \
    X(SCU, SECTION_PZ, 0x20Cu, RW, 0, "Section plane point z, float32 bits")                       \
    X(SCU, SECTION_NX, 0x210u, RW, 0, "Section plane normal x, float32 bits")                      \
    X(SCU, SECTION_NY, 0x214u, RW, 0, "Section plane normal y, float32 bits")                      \
    X(SCU, SECTION_NZ, 0x218u, RW, 0, "Section plane normal z, float32 bits")                      \
    X(SCU, SHADE_SPECULAR, 0x220u, RW, 0, "Gradient shading: specular term, float32 bits")         \
    X(SCU, SHADE_SHININESS, 0x224u, RW, 0, "Gradient shading: specular exponent, float32 bits")    \
    X(SCU, LIGHT_X, 0x228u, RW, 0, "Gradient shading: direction to the light x (world; 0,0,0: headlight), float32 bits") \
    X(SCU, LIGHT_Y, 0x22Cu, RW, 0, "Gradient shading: direction to the light y, float32 bits")     \
    X(SCU, LIGHT_Z, 0x230u, RW, 0, "Gradient shading: direction to the light z, float32 bits")     \
    X(SCU, RT_OPTIONS, 0x234u, RW, 0, "Ray tracing what-ifs: bit 0 gradient normals, bits 4-6 rays per pixel side (0 or 1: one ray)") \
    X(SCU, STREAM_SUM_LO, 0x240u, RO, 0, "VERIFY: positional sum of the volume as streamed in, low word") \
    X(SCU, STREAM_SUM_HI, 0x244u, RO, 0, "VERIFY: positional sum of the volume as streamed in, high word") \
    X(SCU, BANK_SUM_X_LO, 0x248u, RO, 0, "VERIFY: positional sum of the X banks read back, low word") \
    X(SCU, BANK_SUM_X_HI, 0x24Cu, RO, 0, "VERIFY: positional sum of the X banks read back, high word") \
    X(SCU, BANK_SUM_Y_LO, 0x250u, RO, 0, "VERIFY: positional sum of the Y banks read back, low word") \
    X(SCU, BANK_SUM_Y_HI, 0x254u, RO, 0, "VERIFY: positional sum of the Y banks read back, high word") \
    X(SCU, BANK_SUM_Z_LO, 0x258u, RO, 0, "VERIFY: positional sum of the Z banks read back, low word") \
    X(SCU, BANK_SUM_Z_HI, 0x25Cu, RO, 0, "VERIFY: positional sum of the Z banks read back, high word") \
    X(VMU, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                        \
    X(VMU, INDEX, 0x004u, RO, 0, "This node's number i: it holds slice i of each axis")            \
    X(VMU, DIM_X, 0x008u, RW, 0, "Volume size along x")                                            \
    X(VMU, DIM_Y, 0x00Cu, RW, 0, "Volume size along y")                                            \
    X(VMU, DIM_Z, 0x010u, RW, 0, "Volume size along z")                                            \
    X(VMU, FORMAT, 0x014u, RW, 0, "Voxel format, as RV_SCU_VOL_FORMAT")                            \
    X(VMU, BANK_CTRL, 0x018u, WO, 0, "bit 0 CONFIGURE: allocate the banks this node needs")        \
    X(VMU, BANK_STATUS, 0x01Cu, RO, 0, "bit 0/1/2: X/Y/Z bank present")                            \
    X(VMU, LATENCY, 0x020u, RO, RV_VMU_LATENCY_CYCLES, "Stage latency in machine cycles")          \
    X(VMU, SUM_X_LO, 0x024u, RO, 0, "Positional sum of the X bank as stored (read: the bank is read back), low word") \
    X(VMU, SUM_X_HI, 0x028u, RO, 0, "High word of the sum the last SUM_X_LO read latched")        \
    X(VMU, SUM_Y_LO, 0x02Cu, RO, 0, "Positional sum of the Y bank as stored, low word")            \
    X(VMU, SUM_Y_HI, 0x030u, RO, 0, "High word of the sum the last SUM_Y_LO read latched")        \
    X(VMU, SUM_Z_LO, 0x034u, RO, 0, "Positional sum of the Z bank as stored, low word")            \
    X(VMU, SUM_Z_HI, 0x038u, RO, 0, "High word of the sum the last SUM_Z_LO read latched")        \
    X(BEAM, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                       \
    X(BEAM, MODE, 0x004u, RW, 0, "As RENDER_MODE bits 0 model, 6-7 memory, 8 account, 12 ray tracing, 13 gradient; bit 16 ray tracing's gradient normals") \
    X(BEAM, RT_DELTA, 0x008u, RW, 0, "Ray tracing: surface threshold delta, float32 bits")         \
    X(BEAM, CYCLE_PS, 0x00Cu, RW, 0, "Machine cycle in picoseconds")                               \
    X(LUT, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                        \
    X(LUT, ENTRIES, 0x004u, RW, 0, "Entries in the table: 256 or 65536")                           \
    X(LUT, MODE, 0x008u, RW, 0, "As RENDER_MODE bits 2-3 index, 9 opacity correction, 12 ray tracing, 13 gradient; bit 16 SECTION_OVER") \
    X(LUT, CYCLE_PS, 0x00Cu, RW, 0, "Machine cycle in picoseconds")                                \
    X(LUT, RT_DELTA, 0x010u, RW, 0, "Ray tracing: surface-candidate threshold delta, float32 bits") \
    X(LUT, LATENCY, 0x014u, RO, RV_LUT_LATENCY_CYCLES, "Stage latency in machine cycles")          \
    X(LUT, SHADE_AMBIENT, 0x018u, RW, 0, "Gradient shading: ambient term, float32 bits")           \
    X(LUT, SHADE_DIFFUSE, 0x01Cu, RW, 0, "Gradient shading: diffuse term, float32 bits")           \
    X(LUT, SHADE_SPECULAR, 0x020u, RW, 0, "Gradient shading: specular term, float32 bits")         \
    X(LUT, SHADE_SHININESS, 0x024u, RW, 0, "Gradient shading: specular exponent, float32 bits")    \
    X(LUT, LIGHT_X, 0x028u, RW, 0, "Gradient shading: direction to the light x (0,0,0: headlight), float32 bits") \
    X(LUT, LIGHT_Y, 0x02Cu, RW, 0, "Gradient shading: direction to the light y, float32 bits")     \
    X(LUT, LIGHT_Z, 0x030u, RW, 0, "Gradient shading: direction to the light z, float32 bits")     \
    X(LUT, SPACING_X, 0x034u, RW, RV_SPACING_ONE, "Gradient shading: voxel spacing along x, float32 bits") \
    X(LUT, SPACING_Y, 0x038u, RW, RV_SPACING_ONE, "Gradient shading: voxel spacing along y, float32 bits") \
    X(LUT, SPACING_Z, 0x03Cu, RW, RV_SPACING_ONE, "Gradient shading: voxel spacing along z, float32 bits") \
    X(RAYGEN, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                     \
    X(RAYGEN, CTRL, 0x004u, RW, 0, "bit 0 START: generate the frame's rays; bit 1 ABORT: issue no further row") \
    X(RAYGEN, STATUS, 0x008u, RO, 0, "bit 0 BUSY")                                                 \
    X(RAYGEN, MODE, 0x00Cu, RW, 0, "As RV_SCU_RENDER_MODE; bits 16-18 ray tracing's rays per pixel side (0: 1)")\
    X(RAYGEN, WIDTH, 0x010u, RW, 0, "Image width")                                                 \
    X(RAYGEN, HEIGHT, 0x014u, RW, 0, "Image height")                                               \
    X(RAYGEN, DIM_X, 0x018u, RW, 0, "Volume size along x")                                         \
    X(RAYGEN, DIM_Y, 0x01Cu, RW, 0, "Volume size along y")                                         \
    X(RAYGEN, DIM_Z, 0x020u, RW, 0, "Volume size along z")                                         \
    X(RAYGEN, CYCLE_PS, 0x024u, RW, 0, "Machine cycle in picoseconds: one ray enters per cycle")   \
    X(RAYGEN, EYE_X, 0x040u, RW, 0, "Eye x, float32 bits")                                         \
    X(RAYGEN, EYE_Y, 0x044u, RW, 0, "Eye y, float32 bits")                                         \
    X(RAYGEN, EYE_Z, 0x048u, RW, 0, "Eye z, float32 bits")                                         \
    X(RAYGEN, CENTER_X, 0x04Cu, RW, 0, "Centre x, float32 bits")                                   \
    X(RAYGEN, CENTER_Y, 0x050u, RW, 0, "Centre y, float32 bits")                                   \
    X(RAYGEN, CENTER_Z, 0x054u, RW, 0, "Centre z, float32 bits")                                   \
    X(RAYGEN, UP_X, 0x058u, RW, 0, "Up x, float32 bits")                                           \
    X(RAYGEN, UP_Y, 0x05Cu, RW, 0, "Up y, float32 bits")                                           \
    X(RAYGEN, UP_Z, 0x060u, RW, 0, "Up z, float32 bits")                                           \
    X(RAYGEN, FOV_DEG, 0x064u, RW, 0, "Field of view, float32 bits")                               \
    X(RAYGEN, VIEW_HEIGHT, 0x068u, RW, 0, "Parallel view height, float32 bits")                    \
    X(RAYGEN, SPACING_X, 0x06Cu, RW, RV_SPACING_ONE, "Voxel spacing along x, float32 bits")        \
    X(RAYGEN, SPACING_Y, 0x070u, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")        \
    X(RAYGEN, SPACING_Z, 0x074u, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")        \
    X(RAYGEN, RT_BOUNCES, 0x07Cu, RW, RV_RT_DEFAULT_BOUNCES, "Ray tracing: intersections traced")  \
    X(RAYGEN, RT_SKIP, 0x080u, RW, 1, "Ray tracing: differences a higher-order ray ignores")       \
    X(RAYGEN, CUT_COUNT, 0x100u, RW, 0, "Cut planes in use, 0..6")                                 \
    RV_CUT_PLANE_LIST_(X, RAYGEN)                                                                  \
    X(RAYGEN, SECTION_CTRL, 0x200u, RW, 0, "bit 0 ON, bit 1 OVER_VOLUME: the cross-section")       \
    X(RAYGEN, SECTION_PX, 0x204u, RW, 0, "Section plane point x, float32 bits")                    \
    X(RAYGEN, SECTION_PY, 0x208u, RW, 0, "Section plane point y, float32 bits")                    \
    X(RAYGEN, SECTION_PZ, 0x20Cu, RW, 0, "Section plane point z, float32 bits")                    \
    X(RAYGEN, SECTION_NX, 0x210u, RW, 0, "Section plane normal x, float32 bits")                   \
    X(RAYGEN, SECTION_NY, 0x214u, RW, 0, "Section plane normal y, float32 bits")                   \
    X(RAYGEN, SECTION_NZ, 0x218u, RW, 0, "Section plane normal z, float32 bits")                   \
    X(VCP, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                        \
    X(VCP, LEVELS, 0x004u, RO, RV_VCP_LEVELS_MAX, "Tree levels, log2 of the node count")                 \
    X(VCP, CTRL, 0x008u, RW, 0, "bit 0 DEPTH: also composite the opacity-weighted depth; as RENDER_MODE bits 10-11 precision, 12 ray tracing") \
    X(VCP, CYCLE_PS, 0x00Cu, RW, 0, "Machine cycle in picoseconds")                                \
    X(VCP, LATENCY, 0x010u, RO, RV_VCP_LATENCY_CYCLES, "Stage latency in machine cycles: one per tree level")\
    X(SHADE, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                      \
    X(SHADE, CTRL, 0x004u, RW, 0, "bit 0: depth-gradient shading on; bit 1 ray tracing's gradient normals; as RENDER_MODE bit 12 ray tracing") \
    X(SHADE, BG_R, 0x008u, RW, 0, "Background red, float32 bits")                                  \
    X(SHADE, BG_G, 0x00Cu, RW, 0, "Background green, float32 bits")                                \
    X(SHADE, BG_B, 0x010u, RW, 0, "Background blue, float32 bits")                                 \
    X(SHADE, AMBIENT, 0x014u, RW, 0, "Ambient term of the shading factor, float32 bits")           \
    X(SHADE, DIFFUSE, 0x018u, RW, 0, "Diffuse term of the shading factor, float32 bits")           \
    X(SHADE, CYCLE_PS, 0x01Cu, RW, 0, "Machine cycle in picoseconds")                              \
    X(SHADE, SPACING_X, 0x020u, RW, RV_SPACING_ONE, "Voxel spacing along x, float32 bits")         \
    X(SHADE, SPACING_Y, 0x024u, RW, RV_SPACING_ONE, "Voxel spacing along y, float32 bits")         \
    X(SHADE, SPACING_Z, 0x028u, RW, RV_SPACING_ONE, "Voxel spacing along z, float32 bits")         \
    X(SHADE, RT_WEIGHTING, 0x02Cu, RW, RV_RT_WEIGHT_FRESNEL, "Ray tracing: as RV_SCU_RT_WEIGHTING") \
    X(SHADE, RT_REFLECT, 0x030u, RW, 0, "Ray tracing: fixed reflected share, float32 bits")        \
    X(SHADE, RT_TRANSMIT, 0x034u, RW, 0, "Ray tracing: fixed refracted share, float32 bits")       \
    X(SHADE, DIM_X, 0x038u, RW, 0, "Ray tracing: volume size along x")                             \
    X(SHADE, DIM_Y, 0x03Cu, RW, 0, "Ray tracing: volume size along y")                             \
    X(SHADE, DIM_Z, 0x040u, RW, 0, "Ray tracing: volume size along z")                             \
    X(SHADE, LATENCY, 0x044u, RO, RV_SHADE_LATENCY_CYCLES, "Stage latency in machine cycles")      \
    X(FB, ID, 0x000u, RO, RV_ID_VALUE, "Identification, reads 0x52564C56")                         \
    X(FB, WIDTH, 0x004u, RW, 0, "Frame width in pixels")                                           \
    X(FB, HEIGHT, 0x008u, RW, 0, "Frame height in pixels")                                         \
    X(FB, CTRL, 0x00Cu, WO, 0, "bit 0 CONFIGURE: allocate WIDTH x HEIGHT RGBA float32 pixels")

/* The offsets, RV_<UNIT>_<NAME>: in C++ uint32_t constants, in C enumerators (int). Both work in
 * constant expressions, case labels and static assertions, neither in #if. */
#ifdef __cplusplus
#define RV_REG_OFFSET_CONSTANT_(unit, name, offset, access, reset, description)                   \
    static constexpr uint32_t RV_##unit##_##name = (offset);
RV_REGISTER_LIST(RV_REG_OFFSET_CONSTANT_)
#else
#define RV_REG_OFFSET_CONSTANT_(unit, name, offset, access, reset, description)                   \
    RV_##unit##_##name = (offset),
enum rv_register_offset { RV_REGISTER_LIST(RV_REG_OFFSET_CONSTANT_) };
#endif
#undef RV_REG_OFFSET_CONSTANT_

/* ---------------------------------------------------------------------------------------------
 * Bursts over neighbouring registers. The SCU passes a frame's parameters on to the units as
 * bursts (model/control/scu.cpp: start_render, forward_cut_planes, the volume upload), and it and
 * the driver (driver/src) address the cut planes and the section from their first word. Every
 * layout they rely on is checked here: reordering the list breaks the build, not the machine.
 * ------------------------------------------------------------------------------------------- */
#define RV_ASSERT_NEXT_(prev, next)                                                                \
    RV_STATIC_ASSERT((next) == (prev) + 4u, #next " must follow " #prev ": a burst runs over both")
/* VMU node geometry, one burst per node: DIM_X, DIM_Y, DIM_Z, FORMAT, BANK_CTRL. */
RV_ASSERT_NEXT_(RV_VMU_DIM_X, RV_VMU_DIM_Y);
RV_ASSERT_NEXT_(RV_VMU_DIM_Y, RV_VMU_DIM_Z);
RV_ASSERT_NEXT_(RV_VMU_DIM_Z, RV_VMU_FORMAT);
RV_ASSERT_NEXT_(RV_VMU_FORMAT, RV_VMU_BANK_CTRL);
/* Frame buffer: WIDTH, HEIGHT, CTRL. */
RV_ASSERT_NEXT_(RV_FB_WIDTH, RV_FB_HEIGHT);
RV_ASSERT_NEXT_(RV_FB_HEIGHT, RV_FB_CTRL);
/* Shading unit: CTRL, BG_R, BG_G, BG_B, AMBIENT, DIFFUSE, CYCLE_PS, SPACING_X..Z; RT_WEIGHTING,
 * RT_REFLECT, RT_TRANSMIT, DIM_X..Z. */
RV_ASSERT_NEXT_(RV_SHADE_CTRL, RV_SHADE_BG_R);
RV_ASSERT_NEXT_(RV_SHADE_BG_R, RV_SHADE_BG_G);
RV_ASSERT_NEXT_(RV_SHADE_BG_G, RV_SHADE_BG_B);
RV_ASSERT_NEXT_(RV_SHADE_BG_B, RV_SHADE_AMBIENT);
RV_ASSERT_NEXT_(RV_SHADE_AMBIENT, RV_SHADE_DIFFUSE);
RV_ASSERT_NEXT_(RV_SHADE_DIFFUSE, RV_SHADE_CYCLE_PS);
RV_ASSERT_NEXT_(RV_SHADE_CYCLE_PS, RV_SHADE_SPACING_X);
RV_ASSERT_NEXT_(RV_SHADE_SPACING_X, RV_SHADE_SPACING_Y);
RV_ASSERT_NEXT_(RV_SHADE_SPACING_Y, RV_SHADE_SPACING_Z);
RV_ASSERT_NEXT_(RV_SHADE_RT_WEIGHTING, RV_SHADE_RT_REFLECT);
RV_ASSERT_NEXT_(RV_SHADE_RT_REFLECT, RV_SHADE_RT_TRANSMIT);
RV_ASSERT_NEXT_(RV_SHADE_RT_TRANSMIT, RV_SHADE_DIM_X);
RV_ASSERT_NEXT_(RV_SHADE_DIM_X, RV_SHADE_DIM_Y);
RV_ASSERT_NEXT_(RV_SHADE_DIM_Y, RV_SHADE_DIM_Z);
/* VMU beam: MODE, RT_DELTA, CYCLE_PS. LUT: MODE, CYCLE_PS. VCP tree: CTRL, CYCLE_PS. */
RV_ASSERT_NEXT_(RV_BEAM_MODE, RV_BEAM_RT_DELTA);
RV_ASSERT_NEXT_(RV_BEAM_RT_DELTA, RV_BEAM_CYCLE_PS);
RV_ASSERT_NEXT_(RV_LUT_MODE, RV_LUT_CYCLE_PS);
/* LUT, gradient shading: SHADE_AMBIENT .. SPACING_Z; SCU: SHADE_SPECULAR .. LIGHT_Z. */
RV_ASSERT_NEXT_(RV_LUT_SHADE_AMBIENT, RV_LUT_SHADE_DIFFUSE);
RV_ASSERT_NEXT_(RV_LUT_SHADE_DIFFUSE, RV_LUT_SHADE_SPECULAR);
RV_ASSERT_NEXT_(RV_LUT_SHADE_SPECULAR, RV_LUT_SHADE_SHININESS);
RV_ASSERT_NEXT_(RV_LUT_SHADE_SHININESS, RV_LUT_LIGHT_X);
RV_ASSERT_NEXT_(RV_LUT_LIGHT_X, RV_LUT_LIGHT_Y);
RV_ASSERT_NEXT_(RV_LUT_LIGHT_Y, RV_LUT_LIGHT_Z);
RV_ASSERT_NEXT_(RV_LUT_LIGHT_Z, RV_LUT_SPACING_X);
RV_ASSERT_NEXT_(RV_LUT_SPACING_X, RV_LUT_SPACING_Y);
RV_ASSERT_NEXT_(RV_LUT_SPACING_Y, RV_LUT_SPACING_Z);
RV_ASSERT_NEXT_(RV_SCU_SHADE_SPECULAR, RV_SCU_SHADE_SHININESS);
RV_ASSERT_NEXT_(RV_SCU_SHADE_SHININESS, RV_SCU_LIGHT_X);
RV_ASSERT_NEXT_(RV_SCU_LIGHT_X, RV_SCU_LIGHT_Y);
RV_ASSERT_NEXT_(RV_SCU_LIGHT_Y, RV_SCU_LIGHT_Z);
/* Upload verification: the SCU's three bank sums are read in one burst per node, SUM_X_LO ..
 * SUM_Z_HI; the driver reads STREAM_SUM_LO .. BANK_SUM_Z_HI. */
RV_ASSERT_NEXT_(RV_VMU_SUM_X_LO, RV_VMU_SUM_X_HI);
RV_ASSERT_NEXT_(RV_VMU_SUM_X_HI, RV_VMU_SUM_Y_LO);
RV_ASSERT_NEXT_(RV_VMU_SUM_Y_LO, RV_VMU_SUM_Y_HI);
RV_ASSERT_NEXT_(RV_VMU_SUM_Y_HI, RV_VMU_SUM_Z_LO);
RV_ASSERT_NEXT_(RV_VMU_SUM_Z_LO, RV_VMU_SUM_Z_HI);
RV_ASSERT_NEXT_(RV_SCU_STREAM_SUM_LO, RV_SCU_STREAM_SUM_HI);
RV_ASSERT_NEXT_(RV_SCU_STREAM_SUM_HI, RV_SCU_BANK_SUM_X_LO);
RV_ASSERT_NEXT_(RV_SCU_BANK_SUM_X_LO, RV_SCU_BANK_SUM_X_HI);
RV_ASSERT_NEXT_(RV_SCU_BANK_SUM_X_HI, RV_SCU_BANK_SUM_Y_LO);
RV_ASSERT_NEXT_(RV_SCU_BANK_SUM_Y_LO, RV_SCU_BANK_SUM_Y_HI);
RV_ASSERT_NEXT_(RV_SCU_BANK_SUM_Y_HI, RV_SCU_BANK_SUM_Z_LO);
RV_ASSERT_NEXT_(RV_SCU_BANK_SUM_Z_LO, RV_SCU_BANK_SUM_Z_HI);
RV_ASSERT_NEXT_(RV_VCP_CTRL, RV_VCP_CYCLE_PS);
/* Ray generator: RT_BOUNCES, RT_SKIP. */
RV_ASSERT_NEXT_(RV_RAYGEN_RT_BOUNCES, RV_RAYGEN_RT_SKIP);
/* Ray generator: MODE, WIDTH, HEIGHT, DIM_X, DIM_Y, DIM_Z, CYCLE_PS. */
RV_ASSERT_NEXT_(RV_RAYGEN_MODE, RV_RAYGEN_WIDTH);
RV_ASSERT_NEXT_(RV_RAYGEN_WIDTH, RV_RAYGEN_HEIGHT);
RV_ASSERT_NEXT_(RV_RAYGEN_HEIGHT, RV_RAYGEN_DIM_X);
RV_ASSERT_NEXT_(RV_RAYGEN_DIM_X, RV_RAYGEN_DIM_Y);
RV_ASSERT_NEXT_(RV_RAYGEN_DIM_Y, RV_RAYGEN_DIM_Z);
RV_ASSERT_NEXT_(RV_RAYGEN_DIM_Z, RV_RAYGEN_CYCLE_PS);
/* Ray generator: the camera and the spacing, EYE_X .. SPACING_Z. */
RV_ASSERT_NEXT_(RV_RAYGEN_EYE_X, RV_RAYGEN_EYE_Y);
RV_ASSERT_NEXT_(RV_RAYGEN_EYE_Y, RV_RAYGEN_EYE_Z);
RV_ASSERT_NEXT_(RV_RAYGEN_EYE_Z, RV_RAYGEN_CENTER_X);
RV_ASSERT_NEXT_(RV_RAYGEN_CENTER_X, RV_RAYGEN_CENTER_Y);
RV_ASSERT_NEXT_(RV_RAYGEN_CENTER_Y, RV_RAYGEN_CENTER_Z);
RV_ASSERT_NEXT_(RV_RAYGEN_CENTER_Z, RV_RAYGEN_UP_X);
RV_ASSERT_NEXT_(RV_RAYGEN_UP_X, RV_RAYGEN_UP_Y);
RV_ASSERT_NEXT_(RV_RAYGEN_UP_Y, RV_RAYGEN_UP_Z);
RV_ASSERT_NEXT_(RV_RAYGEN_UP_Z, RV_RAYGEN_FOV_DEG);
RV_ASSERT_NEXT_(RV_RAYGEN_FOV_DEG, RV_RAYGEN_VIEW_HEIGHT);
RV_ASSERT_NEXT_(RV_RAYGEN_VIEW_HEIGHT, RV_RAYGEN_SPACING_X);
RV_ASSERT_NEXT_(RV_RAYGEN_SPACING_X, RV_RAYGEN_SPACING_Y);
RV_ASSERT_NEXT_(RV_RAYGEN_SPACING_Y, RV_RAYGEN_SPACING_Z);
/* Cut planes: the SCU copies its block word for word after the ray generator's CUT_COUNT, in
 * one burst; both blocks have the same layout (the macros above) and stay clear of the section. */
RV_ASSERT_NEXT_(RV_RAYGEN_CUT_COUNT, RV_RAYGEN_CUT_BASE);
RV_ASSERT_NEXT_(RV_SCU_CUT_COUNT, RV_SCU_CUT_BASE);
RV_STATIC_ASSERT(RV_SCU_CUT_NZ(RV_MAX_CUT_PLANES - 1u) < RV_SCU_SECTION_CTRL,
                 "the SCU's cut planes end before its section registers");
RV_STATIC_ASSERT(RV_RAYGEN_CUT_NZ(RV_MAX_CUT_PLANES - 1u) < RV_RAYGEN_SECTION_CTRL,
                 "the ray generator's cut planes end before its section registers");
/* The section, SECTION_CTRL, PX, PY, PZ, NX, NY, NZ: the SCU forwards it in one burst, the driver
 * writes the SCU's from SECTION_CTRL on. */
RV_ASSERT_NEXT_(RV_SCU_SECTION_CTRL, RV_SCU_SECTION_PX);
RV_ASSERT_NEXT_(RV_SCU_SECTION_PX, RV_SCU_SECTION_PY);
RV_ASSERT_NEXT_(RV_SCU_SECTION_PY, RV_SCU_SECTION_PZ);
RV_ASSERT_NEXT_(RV_SCU_SECTION_PZ, RV_SCU_SECTION_NX);
RV_ASSERT_NEXT_(RV_SCU_SECTION_NX, RV_SCU_SECTION_NY);
RV_ASSERT_NEXT_(RV_SCU_SECTION_NY, RV_SCU_SECTION_NZ);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_CTRL, RV_RAYGEN_SECTION_PX);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_PX, RV_RAYGEN_SECTION_PY);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_PY, RV_RAYGEN_SECTION_PZ);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_PZ, RV_RAYGEN_SECTION_NX);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_NX, RV_RAYGEN_SECTION_NY);
RV_ASSERT_NEXT_(RV_RAYGEN_SECTION_NY, RV_RAYGEN_SECTION_NZ);
#undef RV_ASSERT_NEXT_

/* ---------------------------------------------------------------------------------------------
 * Register values
 * ------------------------------------------------------------------------------------------- */
/* --- RV_SCU_CTRL values --- */
#define RV_SCU_CTRL_RESET (1u << 0)      /* write 1: reset the machine (self-clearing) */
#define RV_SCU_CTRL_IRQ_EN (1u << 1)     /* raise the host interrupt on DONE/ERROR */
#define RV_SCU_CTRL_VERIFY (1u << 2)     /* UPLOAD_VOLUME also sums the stream and reads back
                                            every bank's sum (docs/reliability.md, "Faults") */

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
/* Pre-integrated classification, a what-if (docs/design.md): the table of 65536 entries is
 * indexed by the (front, back) pair of 8-bit values of a ray segment, front * 256 + back. */
#define RV_MODE_INDEX_PAIR 2u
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
#define RV_PRECISION_CODE_NONE 0xFFFFFFFFu /* rv_precision_code: no datapath of that width */
/* The datapath's fraction bits for a precision code (RENDER_MODE bits 10-11): 0 (float), 8, 12
 * or 16. The one definition of the encoding; any other code reads as float. */
static inline uint32_t rv_precision_bits(uint32_t code)
{
    switch (code) {
    case RV_MODE_PRECISION_FIXED8: return 8u;
    case RV_MODE_PRECISION_FIXED12: return 12u;
    case RV_MODE_PRECISION_FIXED16: return 16u;
    default: return 0u;
    }
}
/* Its inverse: the code of the datapath with fraction_bits bits (0: float), else
 * RV_PRECISION_CODE_NONE. */
static inline uint32_t rv_precision_code(uint32_t fraction_bits)
{
    for (uint32_t code = RV_MODE_PRECISION_FLOAT; code <= RV_MODE_PRECISION_FIXED16; ++code) {
        if (rv_precision_bits(code) == fraction_bits) {
            return code;
        }
    }
    return RV_PRECISION_CODE_NONE;
}
/* Bit 12: volume ray tracing (s.5): surfaces, reflected and refracted rays. */
#define RV_MODE_RAYTRACE_SHIFT 12u
#define RV_MODE_RAYTRACE_MASK (0x1u << RV_MODE_RAYTRACE_SHIFT)
/* Bit 13: gradient (Phong) shading, a what-if unit (docs/design.md, "Gradient shading"): each
 * VMU node also reads its sample's neighbours for the central differences (the extra reads
 * are bank loads and cost cycles), and the LUT shades each leaf by the gradient. */
#define RV_MODE_GRADIENT_SHIFT 13u
#define RV_MODE_GRADIENT_MASK (0x1u << RV_MODE_GRADIENT_SHIFT)
/* The RENDER_MODE fields ray tracing excludes (s.4.1, s.4.2.2): with RAYTRACE set each must be 0,
 * that is the discrete model, no shading of either kind, principal-axis sampling, triple memory,
 * no bank accounting and the float datapath. Ray tracing also excludes the cross-section (RV_SECTION_ON).
 * The driver's rv_check_mode and the SCU's RENDER check both test this mask. */
#define RV_MODE_RAYTRACE_EXCLUDES                                                                 \
    (RV_MODE_MODEL_MASK | RV_MODE_SHADING_MASK | RV_MODE_SAMPLING_MASK | RV_MODE_MEMORY_MASK |    \
     RV_MODE_ACCOUNT_MASK | RV_MODE_PRECISION_MASK | RV_MODE_GRADIENT_MASK)
RV_STATIC_ASSERT(RV_MODE_MODEL_DISCRETE == 0u && RV_MODE_SAMPLING_PRINCIPAL == 0u &&
                     RV_MODE_MEMORY_TRIPLE == 0u && RV_MODE_PRECISION_FLOAT == 0u,
                 "what ray tracing runs on is the 0 of each field it excludes");

/* --- Ray tracing (s.5): RV_SCU_RT_* --- */
#define RV_RT_MAX_BOUNCES 7u        /* at most 2^8 - 1 = 255 rays per pixel */
#define RV_RT_DEFAULT_BOUNCES 3u    /* the paper's assumption (s.5.3): 15 rays per pixel */
#define RV_RT_MAX_SKIP 8u
#define RV_RT_WEIGHT_FRESNEL 0u     /* Fresnel reflectance, the rest refracted */
#define RV_RT_WEIGHT_FIXED 1u       /* RT_REFLECT and RT_TRANSMIT */
/* RV_SCU_RT_OPTIONS: what-ifs beside the paper's ray tracing (docs/design.md, "Ray-tracing
 * what-ifs"). Gradient normals: the VMU nodes around a hit read the volume's gradient at the hit
 * point (central differences of the trilinear field, smoothed across) and the shading unit
 * takes the normal from it, instead of the 4 parallel rays' hits (s.5.2). Supersampling: k x k
 * primary rays a pixel; a row's primary rays, width x k^2, are at most RV_RT_MAX_ROW_RAYS (the
 * widest row of one ray a pixel: the ray generator's row holds no more). */
#define RV_RT_OPTION_GRADIENT_NORMALS (1u << 0)
#define RV_RT_SUPERSAMPLE_SHIFT 4u
#define RV_RT_SUPERSAMPLE_MASK (0x7u << RV_RT_SUPERSAMPLE_SHIFT)
#define RV_RT_MAX_SUPERSAMPLE 4u /* rays per pixel side: at most 16 primary rays a pixel */
#define RV_RT_MAX_ROW_RAYS RV_MAX_IMAGE_SIDE /* width x k^2 at most */
#define RV_RT_OPTIONS_KNOWN (RV_RT_OPTION_GRADIENT_NORMALS | RV_RT_SUPERSAMPLE_MASK)
/* The rays per pixel side an RT_OPTIONS value asks for: its field, 0 read as 1. */
static inline uint32_t rv_rt_supersample(uint32_t options)
{
    const uint32_t k = (options & RV_RT_SUPERSAMPLE_MASK) >> RV_RT_SUPERSAMPLE_SHIFT;
    return k == 0u ? 1u : k;
}

/* --- Each unit's own mode register: the RENDER_MODE fields it uses, at their RENDER_MODE
 * positions, plus its own bits. The SCU writes them when a frame starts (docs/design.md). --- */
#define RV_BEAM_MODE_FIELDS (RV_MODE_MODEL_MASK | RV_MODE_MEMORY_MASK | RV_MODE_ACCOUNT_MASK | \
                             RV_MODE_RAYTRACE_MASK | RV_MODE_GRADIENT_MASK)
#define RV_LUT_MODE_FIELDS (RV_MODE_INDEX_MASK | RV_MODE_OPACITY_CORRECT_MASK | RV_MODE_RAYTRACE_MASK | \
                            RV_MODE_GRADIENT_MASK)
#define RV_LUT_MODE_SECTION_OVER (1u << 16) /* the section's leaf keeps the table's opacity */
#define RV_LUT_INDEX_MODE RV_LUT_MODE       /* the register's name before register-map 1.1 */
#define RV_VCP_CTRL_FIELDS (RV_MODE_PRECISION_MASK | RV_MODE_RAYTRACE_MASK)
#define RV_SHADE_CTRL_FIELDS RV_MODE_RAYTRACE_MASK
#define RV_VCP_CTRL_DEPTH (1u << 0)    /* composite the depth channel too */
#define RV_SHADE_CTRL_DEPTH_GRADIENT (1u << 0) /* depth-gradient shading on */
/* Ray tracing's gradient normals (RV_RT_OPTION_GRADIENT_NORMALS), the units' own bits: the VMU
 * reads the gradient at each hit, the shading unit takes the normal from it; the ray generator's
 * MODE holds the rays per pixel side (RT_OPTIONS bits 4-6) at bits 16-18. */
#define RV_BEAM_MODE_RT_GRADIENT_SHIFT 16u
#define RV_BEAM_MODE_RT_GRADIENT_MASK (1u << RV_BEAM_MODE_RT_GRADIENT_SHIFT)
#define RV_BEAM_MODE_RT_GRADIENT RV_BEAM_MODE_RT_GRADIENT_MASK
#define RV_SHADE_CTRL_RT_GRADIENT (1u << 1)
#define RV_RAYGEN_MODE_SUPERSAMPLE_SHIFT 16u
#define RV_RAYGEN_MODE_SUPERSAMPLE_MASK (0x7u << RV_RAYGEN_MODE_SUPERSAMPLE_SHIFT)
/* Every RENDER_MODE field the machine knows: the SCU refuses a mode with any other bit. */
#define RV_MODE_KNOWN_FIELDS                                                                       \
    (RV_MODE_MODEL_MASK | RV_MODE_PROJ_MASK | RV_MODE_INDEX_MASK | RV_MODE_SHADING_MASK |         \
     RV_MODE_SAMPLING_MASK | RV_MODE_MEMORY_MASK | RV_MODE_ACCOUNT_MASK |                          \
     RV_MODE_OPACITY_CORRECT_MASK | RV_MODE_PRECISION_MASK | RV_MODE_RAYTRACE_MASK |             \
     RV_MODE_GRADIENT_MASK)
/* A unit's own bits lie outside the RENDER_MODE fields its mode register also holds. */
RV_STATIC_ASSERT((RV_LUT_MODE_SECTION_OVER & RV_MODE_KNOWN_FIELDS) == 0, "LUT_MODE bits overlap");
RV_STATIC_ASSERT((RV_VCP_CTRL_DEPTH & RV_VCP_CTRL_FIELDS) == 0, "VCP_CTRL bits overlap");
RV_STATIC_ASSERT((RV_SHADE_CTRL_DEPTH_GRADIENT & RV_SHADE_CTRL_FIELDS) == 0, "SHADE_CTRL bits overlap");
RV_STATIC_ASSERT(((RV_SHADE_CTRL_DEPTH_GRADIENT | RV_SHADE_CTRL_RT_GRADIENT) & RV_SHADE_CTRL_FIELDS) == 0 &&
                     (RV_SHADE_CTRL_DEPTH_GRADIENT & RV_SHADE_CTRL_RT_GRADIENT) == 0,
                 "SHADE_CTRL bits overlap");
RV_STATIC_ASSERT((RV_BEAM_MODE_RT_GRADIENT & RV_MODE_KNOWN_FIELDS) == 0, "BEAM_MODE bits overlap");
RV_STATIC_ASSERT((RV_RAYGEN_MODE_SUPERSAMPLE_MASK & RV_MODE_KNOWN_FIELDS) == 0,
                 "RAYGEN_MODE bits overlap");

/* --- RV_RAYGEN_CTRL / STATUS values --- */
#define RV_RAYGEN_CTRL_START (1u << 0) /* write 1: generate the frame's rays */
#define RV_RAYGEN_CTRL_ABORT (1u << 1) /* write 1: issue no further row of the frame (the SCU's
                                          reset, or a command failing while a frame runs) */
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

/* The machine cycle in ps (s.4.4): the voxel read time of a VMU node, from the DRAM times and
 * layout (RV_SCU_DRAM_*). Discrete model: one random access. Continuous model: 4 reads, which the
 * layout makes two page-mode pairs (the paper's 2 x (160 + 80) = 480 ns), 4 random accesses, or
 * one access and 3 page-mode cycles. Ray tracing (s.5.3): 5 reads, the crossed voxel and its
 * neighbours above and below in page mode, the left and right ones random: 3 x 160 + 2 x 80 =
 * 640 ns. */
static inline uint64_t rv_machine_cycle_ps(bool continuous, uint32_t access_ps, uint32_t page_ps,
                                           uint32_t layout, bool raytrace)
{
    if (raytrace) {
        return 3ull * access_ps + 2ull * page_ps;
    }
    if (!continuous) {
        return access_ps;
    }
    switch (layout) {
    case RV_DRAM_LAYOUT_RANDOM: return 4ull * access_ps;
    case RV_DRAM_LAYOUT_PAGE_ROW: return (uint64_t)access_ps + 3ull * page_ps;
    default: return 2ull * ((uint64_t)access_ps + page_ps);
    }
}

/* --- Pipeline stage latencies in machine cycles (reset values of the units' LATENCY) --- */
#define RV_VMU_LATENCY_CYCLES 1u   /* the voxel read: the machine cycle itself */
#define RV_LUT_LATENCY_CYCLES 1u   /* one table read */
#define RV_VCP_LEVELS_MAX 9u       /* the VCP tree of the full machine: log2(RV_MAX_NODES) levels */
#define RV_VCP_LATENCY_CYCLES RV_VCP_LEVELS_MAX /* one per tree level */
#define RV_SHADE_LATENCY_CYCLES 1u /* one pixel operation */
/* The pipeline's drain: the last pixel is written this many cycles after the last ray entered,
 * so a frame takes (rays + stall cycles + RV_PIPELINE_LATENCY_CYCLES) machine cycles, 12 extra. */
#define RV_PIPELINE_LATENCY_CYCLES                                                                \
    (RV_VMU_LATENCY_CYCLES + RV_LUT_LATENCY_CYCLES + RV_VCP_LATENCY_CYCLES + RV_SHADE_LATENCY_CYCLES)
RV_STATIC_ASSERT((1u << RV_VCP_LEVELS_MAX) == RV_MAX_NODES, "the VCP tree has a leaf per node");

/* --- RV_VMU_BANK_CTRL values --- */
#define RV_VMU_BANK_CTRL_CONFIGURE (1u << 0) /* (re)allocate the banks for DIM_X/Y/Z, FORMAT */

/* --- RV_VMU_BANK_STATUS values --- */
#define RV_VMU_BANK_X_PRESENT (1u << 0)
#define RV_VMU_BANK_Y_PRESENT (1u << 1)
#define RV_VMU_BANK_Z_PRESENT (1u << 2)

/* --- Upload verification (RV_SCU_CTRL_VERIFY; docs/reliability.md, "Faults") ---
 * The positional sum of a volume: the sum over its voxels of value x (2 i + 1), modulo 2^64, with
 * i = x + nx (y + ny z) the voxel's index in the host's order. The SCU sums the stream as it
 * arrives (STREAM_SUM), every VMU node sums each bank it holds with each voxel's own index
 * (SUM_X/Y/Z), and the SCU adds the nodes' sums per axis (BANK_SUM_X/Y/Z): each of the three
 * copies sums to the same value. The weight is odd, so a flipped bit (a change of value by
 * +-2^b, b < 16) changes the sum by an odd multiple of 2^b, never 0 modulo 2^64: every single
 * flipped bit is detected, and so is a voxel written to another voxel's place. */
static inline uint64_t rv_voxel_sum_term(uint64_t index, uint32_t value)
{
    return (uint64_t)value * (2u * index + 1u);
}
/* Reading back a bank takes one fast-page-mode cycle per voxel (RV_SCU_DRAM_PAGE_PS); the nodes
 * read their banks at the same time. */

/* --- RV_FB_CTRL values --- */
#define RV_FB_CTRL_CONFIGURE (1u << 0) /* (re)allocate WIDTH x HEIGHT pixels */

#endif /* REVOLVER_REVOLVER_REGS_H */
