// SPDX-License-Identifier: MIT
// Hand-built rays for the unit and kernel tests (SystemC-free).
#ifndef RV_TESTS_SUPPORT_RAY_BUILDERS_H
#define RV_TESTS_SUPPORT_RAY_BUILDERS_H

#include "kernels/ray_batch.h"

namespace rv::test {

// Pixel 0's ray from (0.5, 0.5, -1) along +z: principal axis z, `count` samples from slice 0,
// its values from slot 0.
inline ray_record ray_along_z(int count)
{
    ray_record r;
    r.pixel = 0;
    r.geom = {{0.5, 0.5, -1.0}, {0, 0, 1}};
    r.slices = eq::slice_range{};
    r.slices.axis = 2;
    r.slices.u = 0;
    r.slices.v = 1;
    r.slices.step = 1;
    r.slices.count = count;
    r.first_value = 0;
    return r;
}

} // namespace rv::test

#endif
