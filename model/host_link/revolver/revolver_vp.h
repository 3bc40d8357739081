/* SPDX-License-Identifier: MIT
 * The virtual platform as a device: creates the SystemC model of the machine and hands out the
 * HAL port (revolver_hal.h) through which the driver reaches it. C-callable. */
#ifndef REVOLVER_REVOLVER_VP_H
#define REVOLVER_REVOLVER_VP_H

#include <stddef.h>
#include <stdint.h>

#include "revolver/revolver_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rv_vp rv_vp;

typedef struct rv_vp_config {
    uint32_t nodes;              /**< VMU nodes, 1..512 (default 512) */
    uint32_t host_bus_width;     /**< host bus width in bytes (default 4) */
    double host_bus_mhz;         /**< host bus clock (default 33) */
    uint32_t internal_bus_width; /**< internal bus width in bytes (default 8) */
    double internal_bus_mhz;     /**< internal bus clock (default 66) */
    /* The simulator, not the machine (docs/design.md, "Simulation speed"): none of these
     * changes the simulated time, the transaction counts or the trace. */
    uint32_t threads;          /**< threads for the stage kernels, 0 = every core (default 0) */
    int exhaustive;            /**< nonzero: compute every sample (default 0: leave out only
                                  what cannot change the image; the same bits) */
    float early_termination;   /**< 0 = off (default); else in (0, 1): stop computing a ray once
                                  its transparency is below it (an approximation: no channel
                                  moves by more than it) */
    uint32_t parallel_samples; /**< a stage whose row has fewer samples to work on runs on one
                                    thread (default 4096; 0: always on every thread) */
} rv_vp_config;

/** What the simulator did (not the machine's figures, which rv_frame_info gives). */
typedef struct rv_vp_stats {
    uint32_t threads;          /**< threads the stage kernels use */
    uint64_t computed_samples; /**< samples the last (or running) frame computed (with early
                                    termination including the reads of a chunk past a ray's
                                    stopping sample) */
} rv_vp_stats;

/** Fill a configuration with the defaults. */
void rv_vp_config_default(rv_vp_config *config);
/** Build a virtual platform (a fresh SystemC kernel each time). NULL on failure, with the
 *  reason in error (if not NULL). */
rv_vp *rv_vp_create(const rv_vp_config *config, char *error, size_t error_size);
/** The HAL port of this platform (NULL for a NULL or destroyed platform). A driver handle
 *  opened on it may outlive the platform: after rv_vp_destroy its calls fail with RV_ERR_BUS
 *  and rv_close is safe, in either order. */
const rv_hal *rv_vp_hal(rv_vp *vp);
/** What the simulator did; 0 on success, -1 on a NULL argument. */
int rv_vp_stats_get(const rv_vp *vp, rv_vp_stats *stats);
/** Simulated time now, in picoseconds. */
uint64_t rv_vp_time_ps(const rv_vp *vp);
/** Start recording every bus and link transaction (clears an earlier recording). */
void rv_vp_trace_start(rv_vp *vp);
/** Write the recording as Perfetto / Chrome trace-event JSON; 0 on success. */
int rv_vp_trace_write(rv_vp *vp, const char *path);
/** Transactions served per unit since the platform was built (bus and pipeline links; counted
 *  whether or not a trace is recording), as "unit=count" lines; the caller frees the string
 *  with free(). NULL on failure. */
char *rv_vp_transaction_counts(rv_vp *vp);
/** Release the platform; NULL and a platform destroyed already are accepted. Every rv_vp_*
 *  call on a destroyed platform returns its failure value (NULL, -1 or 0) or does nothing. */
void rv_vp_destroy(rv_vp *vp);

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_REVOLVER_VP_H */
