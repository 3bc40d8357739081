/* SPDX-License-Identifier: MIT
 * The driver's one lock kind: a spin lock on an atomic_flag, for its short lists (the handle
 * table, the socket ports), so that the driver needs no thread library. */
#ifndef REVOLVER_DRIVER_RV_SPINLOCK_H
#define REVOLVER_DRIVER_RV_SPINLOCK_H

#include <stdatomic.h>

static inline void rv_spin_lock(atomic_flag *flag)
{
    while (atomic_flag_test_and_set_explicit(flag, memory_order_acquire)) {
    }
}

static inline void rv_spin_unlock(atomic_flag *flag)
{
    atomic_flag_clear_explicit(flag, memory_order_release);
}

#endif /* REVOLVER_DRIVER_RV_SPINLOCK_H */
