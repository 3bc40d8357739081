// SPDX-License-Identifier: MIT
// Shading stage (s.4.1): depth-gradient shading of the composited screen.
#ifndef RV_MODEL_SHADING_SHADING_UNIT_H
#define RV_MODEL_SHADING_SHADING_UNIT_H

#include "common/mmio_unit.h"

namespace rv {

class shading_unit : public mmio_unit {
public:
    explicit shading_unit(sc_core::sc_module_name name);
};

} // namespace rv

#endif
