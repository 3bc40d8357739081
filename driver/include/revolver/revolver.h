/* SPDX-License-Identifier: MIT
 * ReVolver driver API (C11). Host programs use only this header (and a HAL port).
 * Every call validates its arguments and the device state, returns an rv_status, prints
 * nothing and leaves the device usable after an error. The docs this header names
 * (docs/NAME.md) are installed in PREFIX/share/doc/revolver. */
#ifndef REVOLVER_REVOLVER_H
#define REVOLVER_REVOLVER_H

#include <stddef.h>
#include <stdint.h>

#include "revolver/revolver_hal.h"

/** The API's version: raised whenever a declaration of this header changes shape (the changes
 *  are listed in docs/driver-api.md, "API versions"). 2: handles checked (RV_ERR_BAD_HANDLE),
 *  rv_frame_info's width and height, RV_MODE_INIT, RV_VIEW_INIT, rv_check_lut. 3: rv_reset,
 *  rv_set_upload_verify, RV_ERR_LOST_IRQ, RV_ERR_UPLOAD_CORRUPT, RV_ERR_BANK_CORRUPT. 4: RV_INDEX_PREINTEGRATED,
 *  rv_preintegrate_lut, rv_lut_entries_for. 5: rv_raytrace's normals and supersample
 *  (rv_normals). */
#define RV_API_VERSION 5

#ifdef __cplusplus
extern "C" {
#endif

/** Result of every driver call. 0 is success; each misuse has its own code. */
typedef enum rv_status {
    RV_OK = 0,
    RV_ERR_NULL = 1,            /**< a required pointer argument is NULL */
    RV_ERR_BAD_HAL = 2,         /**< the HAL lacks an operation */
    RV_ERR_NO_DEVICE = 3,       /**< the ID register did not read 'RVLV' */
    RV_ERR_BUS = 4,             /**< a bus access failed */
    RV_ERR_TIMEOUT = 5,         /**< the device did not finish within the timeout */
    RV_ERR_BAD_DIMS = 6,        /**< a volume side is 0 or above the node count (512) */
    RV_ERR_BAD_FORMAT = 7,      /**< unknown voxel format */
    RV_ERR_BAD_SIZE = 8,        /**< a buffer's size does not match what the call needs */
    RV_ERR_LUT_SIZE = 9,        /**< a LUT is neither 256 nor 65536 entries */
    RV_ERR_LUT_MISMATCH = 10,   /**< the LUT's size does not match the volume's voxel format */
    RV_ERR_BAD_VALUE = 11,      /**< a number is out of range or not finite */
    RV_ERR_BAD_VIEW = 12,       /**< an image side out of 1..8192, or a degenerate camera */
    RV_ERR_NO_VOLUME = 13,      /**< render before a volume was uploaded */
    RV_ERR_NO_LUT = 14,         /**< render before a LUT was loaded */
    RV_ERR_NO_VIEW = 15,        /**< render before a view was set */
    RV_ERR_BUSY = 16,           /**< a command while a render is running (call rv_wait first), the
                                   command queue full, or rv_open of a device open already */
    RV_ERR_NOT_STARTED = 17,    /**< rv_wait with no render started */
    RV_ERR_NO_FRAME = 18,       /**< read a frame that was never rendered */
    RV_ERR_DEVICE = 19,         /**< the device reported an error (see rv_device_error) */
    RV_ERR_UNSUPPORTED = 20,    /**< a combination of modes the machine does not have (the
                                   driver's check, rv_check_mode) */
    RV_ERR_NO_MEMORY = 21,      /**< the driver could not allocate its state */
    RV_ERR_NO_RAYTRACE = 22,    /**< ray tracing is on but rv_set_raytrace was never called */
    RV_ERR_BAD_HANDLE = 23,     /**< the handle is not open: closed already, or never opened */
    RV_ERR_LOST_IRQ = 24,       /**< the device finished (its DONE or ERROR is pending) but its
                                   interrupt never arrived: the interrupt path is faulty; the
                                   call's result is not taken (rv_reset) */
    RV_ERR_UPLOAD_CORRUPT = 25, /**< upload verification: the volume the SCU received is not the
                                     one sent (a corrupted transfer); no volume is valid */
    RV_ERR_BANK_CORRUPT = 26,   /**< upload verification: the SCU received the volume, but a VMU
                                   bank does not hold what was written; no volume is valid */
} rv_status;

/** Opaque device handle. */
typedef struct rv_device rv_device;

/** Voxel formats, as the device's VOL_FORMAT register. */
typedef enum rv_voxel_format {
    RV_VOXEL_U8 = 0,  /**< 1 byte per voxel; LUT of 256 entries */
    RV_VOXEL_U16 = 1, /**< 2 bytes per voxel, little-endian; LUT of 65536 entries */
} rv_voxel_format;

/** A volume in host memory: x varies fastest, index = x + nx (y + ny z). */
typedef struct rv_volume_desc {
    uint32_t nx, ny, nz;
    rv_voxel_format format;
} rv_volume_desc;

/** One LUT entry as the user gives it: colour, opacity (the driver converts to the
 *  hardware's transparency alpha = 1 - opacity), refractive index. */
typedef struct rv_lut_entry {
    float r, g, b;
    float opacity;
    float refractive_index;
} rv_lut_entry;

typedef enum rv_projection { RV_PARALLEL = 0, RV_PERSPECTIVE = 1 } rv_projection;

/** Camera as gluLookAt, plus the image size (docs/coordinates.md). */
typedef struct rv_view {
    rv_projection projection;
    float eye[3], center[3], up[3];
    float fov_deg;     /**< perspective: vertical field of view, in (0, 180) */
    float view_height; /**< parallel: height of the view in world units, > 0 */
    uint32_t width, height;
    float background[3];
} rv_view;

/** An rv_view that rv_set_view accepts: perspective, 30 degrees, from (0, 0, 2) towards the
 *  origin with y up, 256 x 256 pixels, a black background (view height 1 for a parallel
 *  projection). Set the camera for the volume. `rv_view v = RV_VIEW_INIT;` */
#define RV_VIEW_INIT                                                                               \
    {                                                                                              \
        RV_PERSPECTIVE, {0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 30.0f, 1.0f,   \
            256u, 256u,                                                                            \
        {                                                                                          \
            0.0f, 0.0f, 0.0f                                                                       \
        }                                                                                          \
    }

typedef enum rv_model { RV_DISCRETE = 0, RV_CONTINUOUS = 1 } rv_model;
/** How the c/alpha-LUT is indexed: by the sample's value, by the difference of adjacent values
 *  (s.4.2.3), or pre-integrated, a what-if (docs/design.md, "Pre-integrated classification"):
 *  by the (front, back) pair of an 8-bit volume's values at a ray segment's two ends, in a table
 *  of 65536 entries that rv_preintegrate_lut builds from a 256-entry transfer function. */
typedef enum rv_lut_index {
    RV_INDEX_VALUE = 0,
    RV_INDEX_DIFFERENCE = 1,
    RV_INDEX_PREINTEGRATED = 2
} rv_lut_index;

/** What-if architectures for the bank-conflict study (docs/design.md, "Bank conflicts");
 *  0 is the machine the paper describes. */
typedef enum rv_sampling {
    RV_SAMPLING_PRINCIPAL = 0, /**< one sample per slice of the principal axis (the machine) */
    RV_SAMPLING_EQUAL_STEP = 1 /**< one sample per voxel of distance along the ray */
} rv_sampling;
typedef enum rv_memory {
    RV_MEMORY_TRIPLE = 0, /**< triple storage: slice i of each axis in node i (the machine) */
    RV_MEMORY_SKEWED = 1, /**< CUBE's skewed single copy: bank (x + y + z) mod n */
    RV_MEMORY_SLICES = 2  /**< a single copy, z-slice i in bank i */
} rv_memory;

/** The datapath's arithmetic (docs/design.md, "Datapath precision"). */
typedef enum rv_precision {
    RV_PRECISION_FLOAT = 0,   /**< IEEE single */
    RV_PRECISION_FIXED8 = 1,  /**< unsigned fractions of 8 bits, rounded, saturated */
    RV_PRECISION_FIXED12 = 2, /**< 12 bits */
    RV_PRECISION_FIXED16 = 3  /**< 16 bits */
} rv_precision;

/** Rendering mode and parameters. */
typedef struct rv_mode {
    rv_model model;
    rv_lut_index lut_index;
    int depth_gradient_shading; /**< 0 off, 1 on (docs/design.md, "Depth-gradient shading") */
    float shading_ambient;      /**< with shading: ambient term, finite, >= 0 (e.g. 0.3) */
    float shading_diffuse;      /**< with shading: diffuse term, finite, >= 0 (e.g. 0.7) */
    rv_sampling sampling;       /**< RV_SAMPLING_PRINCIPAL unless studying conflicts */
    rv_memory memory;           /**< RV_MEMORY_TRIPLE unless studying conflicts */
    int count_bank_loads;       /**< 1: count bank loads even for the machine's own (conflict-free)
                                     configuration, to show it; 0: only for the what-ifs */
    int opacity_correction;     /**< 1: correct each sample's opacity for its step length
                                     (docs/design.md, "Opacity correction"); 0: the paper's LUT */
    rv_precision precision;     /**< the LUT outputs' and the VCP tree's arithmetic */
    int raytrace;               /**< 1: volume ray tracing (s.5; parameters from rv_set_raytrace);
                                     needs the discrete model, no shading, the machine's sampling,
                                     memory and float precision, no cross-section (rv_check_mode) */
    /* Gradient (Phong) shading, a what-if unit (docs/design.md, "Gradient shading"): each sample
     * is shaded by the volume's gradient (central differences the VMU nodes read), with
     * shading_ambient and shading_diffuse as its ambient and diffuse terms. The extra reads cost
     * machine cycles (the report's stall_cycles). Not with depth-gradient shading, equal-step
     * sampling or ray tracing. */
    int gradient_shading;   /**< 0 off, 1 on */
    float shading_specular; /**< with gradient shading: specular term, finite, >= 0 (e.g. 0.2) */
    float
        shading_shininess; /**< with gradient shading: specular exponent, finite, >= 1 (e.g. 20) */
    float light[3];        /**< with gradient shading: direction towards the light in world
                                  space (any length); 0, 0, 0: a headlight along each ray */
} rv_mode;

/** An rv_mode of the defaults: the discrete model, the value as LUT index, no shading (its
 *  terms 0.3 and 0.7 when turned on; gradient shading's specular 0.2 with exponent 20 and a
 *  headlight), the machine's sampling and memory, no bank counting, no opacity correction,
 *  float precision, no ray tracing. `rv_mode m = RV_MODE_INIT;` */
#define RV_MODE_INIT                                                                               \
    {                                                                                              \
        RV_DISCRETE, RV_INDEX_VALUE, 0, 0.3f, 0.7f, RV_SAMPLING_PRINCIPAL, RV_MEMORY_TRIPLE, 0, 0, \
            RV_PRECISION_FLOAT, 0, 0, 0.2f, 20.0f,                                                 \
        {                                                                                          \
            0.0f, 0.0f, 0.0f                                                                       \
        }                                                                                          \
    }

/** How the reflected and refracted rays weigh into the pixel (docs/design.md, "Ray tracing"). */
typedef enum rv_weighting {
    RV_WEIGHT_FRESNEL =
        0, /**< Fresnel reflectance from the two refractive indices; the rest refracts */
    RV_WEIGHT_FIXED = 1 /**< the fixed shares `reflect` and `transmit` */
} rv_weighting;

/** Where a ray-traced hit's normal comes from (docs/design.md, "Ray-tracing what-ifs"). */
typedef enum rv_normals {
    RV_NORMALS_PARALLEL_RAYS = 0, /**< the paper's: the hits of 4 parallel rays (s.5.2) */
    RV_NORMALS_GRADIENT = 1       /**< what-if: the volume's gradient at the hit, read by the nodes
                                 around it (central differences; extra reads and cycles) */
} rv_normals;

/** Volume ray tracing (s.5, docs/design.md "Ray tracing"). Zero-initialised, the what-ifs at
 *  the end are the paper's machine. */
typedef struct rv_raytrace {
    float delta;          /**< surface threshold on adjacent sample values, finite, > 0 */
    uint32_t max_bounces; /**< intersections traced per pixel, 0..7 (3: at most 15 rays) */
    uint32_t skip;        /**< differences a higher-order ray ignores next to its origin, 0..8 */
    rv_weighting weighting;
    float reflect, transmit; /**< RV_WEIGHT_FIXED: shares, each >= 0, sum <= 1 */
    rv_normals normals;      /**< RV_NORMALS_PARALLEL_RAYS (the paper) or RV_NORMALS_GRADIENT */
    uint32_t supersample;    /**< primary rays per pixel side, 0..4 (0 and 1: one ray a pixel;
                                  k: k x k rays, each a k x k-th of the pixel, k^2 cycles) */
} rv_raytrace;

/** The VMU nodes' DRAM (s.4.4): the machine cycle follows from it (docs/design.md, "Timing"). */
typedef enum rv_dram_layout {
    RV_LAYOUT_PAGE_PAIRS = 0, /**< continuous: 2 x (access + page), the paper's layout */
    RV_LAYOUT_RANDOM = 1,     /**< continuous: 4 x access */
    RV_LAYOUT_PAGE_ROW = 2    /**< continuous: access + 3 x page */
} rv_dram_layout;

typedef struct rv_timing {
    uint32_t dram_access_ps; /**< random-access time, 1 ps .. 1 ms (default 160000) */
    uint32_t dram_page_ps;   /**< fast-page-mode cycle, 1 ps .. 1 ms (default 80000) */
    rv_dram_layout layout;
} rv_timing;

/** What the device reports about the last frame. */
typedef struct rv_frame_info {
    uint64_t simulated_ns;      /**< first ray issued to last pixel written (upload excluded) */
    uint32_t rays;              /**< rays issued: one per pixel, plus the higher-order rays */
    uint64_t samples;           /**< samples composited */
    uint32_t machine_cycle_ps;  /**< the frame's machine cycle */
    uint32_t parameter_load_ns; /**< the SCU passing the parameters on, before the first ray */
    uint32_t pipeline_fill_ns;  /**< pipeline fill and drain (beyond (rays + stalls) x cycle) */
    uint64_t bank_conflicts;    /**< reads that found their bank busy (what-if architectures) */
    uint64_t stall_cycles;      /**< cycles the pipeline waited for busy banks */
    uint32_t width, height;     /**< the frame's image size, in pixels */
} rv_frame_info;

/** Open the device behind hal: check its ID, reset it, mask interrupts, then enable them.
 *  RV_ERR_BUSY (the device untouched) if the same HAL (context and operations) is open under
 *  another handle; a device whose ID cannot be read or is wrong is left as it was. */
rv_status rv_open(rv_device **dev, const rv_hal *hal);
/** Close the handle; the device is left idle with its interrupt masked. NULL, a closed handle
 *  and a handle whose platform was destroyed first are accepted (nothing happens to any
 *  device). Every other call on a closed handle returns RV_ERR_BAD_HANDLE. */
void rv_close(rv_device *dev);
/** Reset the device and this handle's view of it, as rv_open left them: no volume, LUT, view,
 *  frame or ray-tracing parameters, the default mode, spacing and timing, no cut planes or
 *  section, verification off; a frame running is stopped. The way back after any error of the
 *  device (RV_ERR_BUS, RV_ERR_TIMEOUT, RV_ERR_LOST_IRQ, RV_ERR_*_CORRUPT, RV_ERR_DEVICE); may
 *  itself fail with RV_ERR_BUS, and may then be called again. */
rv_status rv_reset(rv_device *dev);
/** Upload verification (docs/reliability.md, "Faults"), 0 off (after open) or 1 on: every
 *  rv_upload_volume then compares the positional sum of the voxels it sends with the SCU's sum
 *  of what it received (RV_ERR_UPLOAD_CORRUPT) and with the sum of each of the three copies the
 *  VMU nodes read back from their banks (RV_ERR_BANK_CORRUPT). It costs the read-back: one DRAM
 *  page cycle per voxel of a node's three slices. RV_ERR_BAD_VALUE for another value. */
rv_status rv_set_upload_verify(rv_device *dev, int on);
/** Upload a volume through the SCU's stream window; bytes must be nx*ny*nz*(1 or 2).
 *  Returns when the volume is in the VMU banks (and, with verification on, checked there). */
rv_status rv_upload_volume(rv_device *dev, const rv_volume_desc *desc, const void *voxels,
                           size_t bytes);
/** Load the c/alpha-LUT: count must be 256 or 65536 entries, each as rv_check_lut says. */
rv_status rv_load_lut(rv_device *dev, const rv_lut_entry *entries, size_t count);
/** The LUT check rv_load_lut makes, with no device: count 256 or 65536 (RV_ERR_LUT_SIZE), then
 *  every entry: r, g, b finite and >= 0, opacity in [0, 1], refractive_index finite and > 0
 *  (the device keeps it for ray tracing whatever the mode) (RV_ERR_BAD_VALUE). On an error
 *  `entry` is the first bad entry's index, `field` names its member (or "entries", "count") and
 *  `reason` says why (static strings; NULL on success; each pointer may be NULL). */
rv_status rv_check_lut(const rv_lut_entry *entries, size_t count, size_t *entry, const char **field,
                       const char **reason);
/** The LUT entries a volume of `format` needs under index mode `index`: 256 for 8-bit values,
 *  65536 for 16-bit ones, and 65536 for pre-integrated classification of 8-bit values; 0 where
 *  there is no table (pre-integrated 16-bit values: window them to 8 bits first; an unknown
 *  format). rv_render_start refuses any other size with RV_ERR_LUT_MISMATCH. */
size_t rv_lut_entries_for(rv_voxel_format format, rv_lut_index index);
/** Pre-integrated classification (docs/design.md, "Pre-integrated classification"): from a
 *  256-entry transfer function `tf` (as rv_load_lut takes it), the 65536-entry table of
 *  RV_INDEX_PREINTEGRATED into `out`. Entry front * 256 + back is one voxel of ray along which
 *  the value goes linearly from front to back, the function linear between its entries as the
 *  LUT reads it: its opacity, and the colour whose product with that opacity is what the
 *  segment emits (emission and absorption, integrated in 8 sub-steps per unit of value);
 *  entry v * 257 is tf[v] itself. The same table serves every step length: with
 *  opacity_correction the device raises a segment's transparency to the ray's step, as for a
 *  1-D entry (the error of that rule: docs/design.md). RV_ERR_NULL, RV_ERR_LUT_SIZE (count is
 *  not 256), RV_ERR_BAD_VALUE (an entry rv_check_lut refuses), RV_ERR_NO_MEMORY; `out` is
 *  written only on RV_OK and must not overlap `tf`. */
rv_status rv_preintegrate_lut(const rv_lut_entry *tf, size_t count, rv_lut_entry *out);
/** Set the camera and image size. */
rv_status rv_set_view(rv_device *dev, const rv_view *view);
/** Set the rendering mode. */
rv_status rv_set_mode(rv_device *dev, const rv_mode *mode);
/** Set the voxel spacing in world units per voxel along x, y, z (each finite, > 0; 1, 1, 1 after
 *  open): world coordinates are voxel index x spacing (docs/coordinates.md). */
rv_status rv_set_spacing(rv_device *dev, const float spacing[3]);
/** A cut plane in world coordinates: removes the side the normal points to. */
typedef struct rv_plane {
    float point[3];
    float normal[3]; /**< not zero; need not be unit length */
} rv_plane;

/** Set up to 6 cut planes (count 0 removes them all); each ray is clipped to what all keep. */
rv_status rv_set_cut_planes(rv_device *dev, const rv_plane *planes, uint32_t count);
/** A cross-section: the volume's values on a plane, through the LUT (docs/design.md). */
typedef struct rv_section {
    int enabled;     /**< 0 off, 1 on */
    int over_volume; /**< 0: the section alone, opaque; 1: over the volume behind it */
    rv_plane plane;  /**< world point and normal (not zero) */
} rv_section;

/** Set or clear the cross-section. */
rv_status rv_set_section(rv_device *dev, const rv_section *section);
/** Check a mode without a device: every value in range, and the combinations the machine can do.
 *  Ray tracing excludes the continuous model, shading, the what-if sampling and memory, bank-load
 *  counting, the fixed-point datapaths and (when section is not NULL) an enabled cross-section.
 *  rv_set_mode (with no section) and rv_render_start (with the section set) use this check.
 *  On an error *field names the rv_mode member ("section" for the section) and *reason says why,
 *  for a user to read; both are static strings, NULL on RV_OK, and either pointer may be NULL.
 *  Returns RV_OK, RV_ERR_NULL (mode is NULL), RV_ERR_BAD_VALUE or RV_ERR_UNSUPPORTED. */
rv_status rv_check_mode(const rv_mode *mode, const rv_section *section, const char **field,
                        const char **reason);
/** Set the DRAM timing (the defaults after open are the paper's 160 / 80 ns, page pairs). */
rv_status rv_set_timing(rv_device *dev, const rv_timing *timing);
/** Ray-tracing parameters; used when rv_mode.raytrace is 1. */
rv_status rv_set_raytrace(rv_device *dev, const rv_raytrace *raytrace);
/** Start rendering one frame; returns at once. */
rv_status rv_render_start(rv_device *dev);
/** Wait for the frame started by rv_render_start (timeout in device microseconds). */
rv_status rv_wait(rv_device *dev, uint32_t timeout_us);
/** Copy the last frame (RGBA float, row 0 at the top) into rgba, count = 4 * width * height. */
rv_status rv_read_frame(rv_device *dev, float *rgba, size_t count);
/** Figures of the last frame; RV_ERR_BUSY while a frame runs (until rv_wait returns RV_OK). */
rv_status rv_frame_info_get(rv_device *dev, rv_frame_info *info);
/** The device's own error code (RV_SCU_ERR_*) after RV_ERR_DEVICE. */
uint32_t rv_device_error(const rv_device *dev);
/** A short English text for a status code. */
const char *rv_status_str(rv_status status);

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_REVOLVER_H */
