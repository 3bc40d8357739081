// SPDX-License-Identifier: MIT
// C++ access to a virtual platform made by rv_vp_create (tests, tools).
#ifndef RV_MODEL_HOST_LINK_VP_HAL_H
#define RV_MODEL_HOST_LINK_VP_HAL_H

#include "common/trace.h"
#include "platform.h"
#include "revolver/revolver_vp.h"

namespace rv {

platform& vp_platform(rv_vp* vp);
trace_recorder& vp_recorder(rv_vp* vp);

} // namespace rv

#endif
