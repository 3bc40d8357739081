// SPDX-License-Identifier: MIT
// The camera a driver view describes (rv_set_view): the device's registers hold float32, so the
// camera is taken from the same floats. SystemC-free; used by the plain and reference renderers.
#ifndef RV_MODEL_COMMON_VIEW_H
#define RV_MODEL_COMMON_VIEW_H

#include "common/equations.h"
#include "revolver/revolver.h"

namespace rv::eq {

inline camera camera_of(const rv_view& view)
{
    camera c;
    c.perspective = view.projection == RV_PERSPECTIVE;
    c.eye = {view.eye[0], view.eye[1], view.eye[2]};
    c.center = {view.center[0], view.center[1], view.center[2]};
    c.up = {view.up[0], view.up[1], view.up[2]};
    c.fov_deg = view.fov_deg;
    c.view_height = view.view_height;
    c.width = view.width;
    c.height = view.height;
    return c;
}

} // namespace rv::eq

#endif
