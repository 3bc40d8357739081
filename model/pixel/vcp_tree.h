// SPDX-License-Identifier: MIT
// VCP tree (s.4.3, Fig. 7): log2(n) levels of eq. (4) nodes.
#ifndef RV_MODEL_PIXEL_VCP_TREE_H
#define RV_MODEL_PIXEL_VCP_TREE_H

#include "common/mmio_unit.h"

namespace rv {

class vcp_tree : public mmio_unit {
public:
    explicit vcp_tree(sc_core::sc_module_name name);
};

} // namespace rv

#endif
