// SPDX-License-Identifier: MIT
// The paper's equations as pure functions, shared by the model's units and the plain renderer.
// SystemC-free. An umbrella over the pieces, one concern each; include the piece you need.
#ifndef RV_MODEL_COMMON_EQUATIONS_H
#define RV_MODEL_COMMON_EQUATIONS_H

#include "common/camera.h"      // camera, ray_geometry, index_ray, camera_ray (s.4.1)
#include "common/clipping.h"    // cut planes, cross-section hit and clipping
#include "common/compositing.h" // ka, kad, combine (eq. (4)), tree, fixed point (s.4.3)
#include "common/lut.h"         // lut_entry, lut_index, lut_lookup, leaf_of (s.4.2.3)
#include "common/sampling.h"    // principal axis, slices, box interval, equal steps (s.4.2.1)
#include "common/shading.h"     // surface_point, tangent, shade_factor, pixel_of (s.4.1)
#include "common/vec3.h"        // eq::vec3 (glm::dvec3), normalize
#include "common/vmu_read.h"    // bilinear, slice_sample, point_sample (s.4.2.2)

#endif
