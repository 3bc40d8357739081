// SPDX-License-Identifier: MIT
#include "raygen/ray_generator.h"

#include "revolver/revolver_regs.h"

namespace rv {

ray_generator::ray_generator(sc_core::sc_module_name name) : mmio_unit(name, "RAYGEN", RV_RAYGEN_SIZE) {}

} // namespace rv
