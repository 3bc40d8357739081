// SPDX-License-Identifier: MIT
#include "pixel/vcp_tree.h"

#include "revolver/revolver_regs.h"

namespace rv {

vcp_tree::vcp_tree(sc_core::sc_module_name name) : mmio_unit(name, "VCP", RV_VCP_SIZE) {}

} // namespace rv
