/* SPDX-License-Identifier: MIT
 * The driver's open handles (docs/driver-api.md, "Handles"): every call checks that its handle
 * is one rv_open gave and rv_close has not taken back, so a closed, twice-closed or made-up
 * handle gets RV_ERR_BAD_HANDLE instead of a crash, and a device (a HAL: its context and
 * operations) is open under one handle at a time. A closed handle's memory is kept for the
 * next RV_RETIRED_HANDLES closes, so that a new handle does not take its address at once. */
#include <stdatomic.h>
#include <stdlib.h>

#include "rv_internal.h"
#include "rv_spinlock.h"

#define RV_RETIRED_HANDLES 64

static atomic_flag handles_lock = ATOMIC_FLAG_INIT;
static rv_device *live; /* the open handles, linked through next_live */
static rv_device *retired[RV_RETIRED_HANDLES];
static unsigned retired_next;

static void lock(void)
{
    rv_spin_lock(&handles_lock);
}

static void unlock(void)
{
    rv_spin_unlock(&handles_lock);
}

static bool same_device(const rv_hal *a, const rv_hal *b)
{
    return a->ctx == b->ctx && a->read32 == b->read32 && a->write32 == b->write32 &&
           a->write_block == b->write_block && a->read_block == b->read_block &&
           a->wait_irq == b->wait_irq;
}

bool rv_handle_live(const rv_device *dev)
{
    bool found = false;
    lock();
    for (const rv_device *d = live; d != NULL && !found; d = d->next_live) {
        found = d == dev;
    }
    unlock();
    return found;
}

bool rv_handle_claim(rv_device *dev)
{
    lock();
    for (const rv_device *d = live; d != NULL; d = d->next_live) {
        if (same_device(&d->hal, &dev->hal)) {
            unlock();
            return false;
        }
    }
    dev->next_live = live;
    live = dev;
    unlock();
    return true;
}

/* Takes dev out of the list of open handles (the lock held); false if it was not there. */
static bool unlink_live(const rv_device *dev)
{
    rv_device **at = &live;
    while (*at != NULL && *at != dev) {
        at = &(*at)->next_live;
    }
    if (*at == NULL) {
        return false;
    }
    *at = dev->next_live;
    return true;
}

bool rv_handle_forget(rv_device *dev)
{
    lock();
    const bool found = unlink_live(dev);
    unlock();
    if (found) {
        free(dev);
    }
    return found;
}

bool rv_handle_release(rv_device *dev)
{
    lock();
    if (!unlink_live(dev)) {
        unlock();
        return false;
    }
    rv_device *oldest = retired[retired_next];
    retired[retired_next] = dev;
    retired_next = (retired_next + 1) % RV_RETIRED_HANDLES;
    unlock();
    free(oldest);
    return true;
}
