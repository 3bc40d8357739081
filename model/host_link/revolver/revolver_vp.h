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
/** One recorded transaction (docs/tracing.md, "Events"). Its strings stay valid until the
 *  platform is destroyed. */
typedef struct rv_vp_trace_event {
    const char *target;    /**< the unit that served it ("scu", "vmu0".."vmu511", "lut", ...) */
    const char *initiator; /**< the unit that started it ("host", "scu", "raygen", ...) */
    int is_write;          /**< 1 write, 0 read */
    uint64_t address;      /**< on the bus that carried it; 0 on a point-to-point link */
    uint32_t length;       /**< bytes; on a pipeline link, the batch's rays */
    int ok;                /**< 1 if the target answered OK, 0 if with an error */
    uint64_t start_ps;     /**< simulated time it started */
    uint64_t duration_ps;  /**< simulated time it took */
} rv_vp_trace_event;

/** Which transactions a recording keeps. Every set condition must hold. */
typedef struct rv_vp_trace_filter {
    const char *target;    /**< NULL: any; else a unit name, or a prefix ending in '*' ("vmu*") */
    const char *initiator; /**< NULL: any; the same form */
    uint64_t address_lo;   /**< with address_hi > address_lo: addresses in [lo, hi) only */
    uint64_t address_hi;
} rv_vp_trace_filter;

/** Called as each kept transaction ends (inside the simulation: it must not call the driver
 *  or the platform). */
typedef void (*rv_vp_trace_fn)(const rv_vp_trace_event *event, void *user);

/** Start recording the bus and link transactions the filter admits (clears an earlier
 *  recording; the filter and callback stay as set). */
void rv_vp_trace_start(rv_vp *vp);
/** Stop recording; the recording stays readable. */
void rv_vp_trace_stop(rv_vp *vp);
/** Set the filter (copied; NULL: keep everything) for the transactions recorded from now on;
 *  0 on success, -1 on a destroyed platform. */
int rv_vp_trace_set_filter(rv_vp *vp, const rv_vp_trace_filter *filter);
/** Set a callback for each kept transaction as it ends (NULL: none); 0, or -1. */
int rv_vp_trace_set_callback(rv_vp *vp, rv_vp_trace_fn fn, void *user);
/** Keep at most max_events transactions in a recording (0: no limit, the default), so that a
 *  recording's memory is bounded before it is spent: the transactions past the limit are not
 *  recorded, and rv_vp_trace_truncated says so. 0, or -1 on a destroyed platform. */
int rv_vp_trace_set_limit(rv_vp *vp, size_t max_events);
/** 1 if the recording since rv_vp_trace_start left transactions out at its limit, 0 if not,
 *  -1 on a destroyed platform. */
int rv_vp_trace_truncated(const rv_vp *vp);
/** Transactions recorded, in the order they started. */
size_t rv_vp_trace_count(const rv_vp *vp);
/** Recorded transaction `index` into *event; 0, or -1 (index out of range, NULL argument). */
int rv_vp_trace_get(const rv_vp *vp, size_t index, rv_vp_trace_event *event);
/** Write the recording as Perfetto / Chrome trace-event JSON; 0 on success. */
int rv_vp_trace_write(rv_vp *vp, const char *path);
/** Transactions served per unit since the platform was built (bus and pipeline links; counted
 *  whether or not a trace is recording), as "unit=count" lines; the caller frees the string
 *  with free(). NULL on failure. */
char *rv_vp_transaction_counts(rv_vp *vp);
/** Faults the platform can be made to show (docs/reliability.md, "Faults"), as
 *  rv_vp_inject_fault's `fault`; the status the driver returns for each is in parentheses. */
typedef enum rv_vp_fault {
    RV_VP_FAULT_NONE = 0,      /**< none: disarms */
    RV_VP_FAULT_BUS_ERROR = 1, /**< the n-th host-bus transaction answered with an error and not
                                    served (RV_ERR_BUS) */
    RV_VP_FAULT_NO_ANSWER = 2, /**< the shading unit never reports the n-th frame done: the
                                    driver's time-out (RV_ERR_TIMEOUT) */
    RV_VP_FAULT_LOST_IRQ = 3,  /**< the n-th interrupt never reaches the host (RV_ERR_LOST_IRQ) */
    RV_VP_FAULT_BANK_FLIP = 4, /**< in the n-th volume upload, a bit of a voxel flips in a VMU
                                    bank once it is stored (RV_ERR_BANK_CORRUPT with upload
                                    verification; undetected, a wrong image, without) */
    RV_VP_FAULT_BAD_BURST = 5  /**< the n-th burst of volume data reaches the SCU with a bit
                                    flipped (RV_ERR_UPLOAD_CORRUPT with verification) */
} rv_vp_fault;

/** Arm `fault` (an rv_vp_fault) to strike once, at the n-th occurrence of what it acts on from
 *  now (n >= 1): the n-th host-bus transaction, frame, interrupt, upload or volume burst. One
 *  fault is armed at a time; arming replaces the last, RV_VP_FAULT_NONE disarms. 0 on success,
 *  -1 on a destroyed platform, an unknown fault or n == 0. */
int rv_vp_inject_fault(rv_vp *vp, uint32_t fault, uint64_t n);
/** 1 if the armed fault has struck, 0 if not (or none is armed), -1 on a destroyed platform. */
int rv_vp_fault_fired(const rv_vp *vp);
/** Parse "NAME" or "NAME@N" (bus-error, no-answer, lost-irq, bank-flip, bad-burst; N >= 1,
 *  default 1) as --inject takes it. 0 on success; -1 with a message in error (if not NULL). */
int rv_vp_fault_parse(const char *spec, uint32_t *fault, uint64_t *n, char *error,
                      size_t error_size);

/** Release the platform; NULL and a platform destroyed already are accepted. Every rv_vp_*
 *  call on a destroyed platform returns its failure value (NULL, -1 or 0) or does nothing. */
void rv_vp_destroy(rv_vp *vp);

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_REVOLVER_VP_H */
