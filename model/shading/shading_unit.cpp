// SPDX-License-Identifier: MIT
#include "shading/shading_unit.h"

#include "revolver/revolver_regs.h"

namespace rv {

shading_unit::shading_unit(sc_core::sc_module_name name) : mmio_unit(name, "SHADE", RV_SHADE_SIZE) {}

} // namespace rv
