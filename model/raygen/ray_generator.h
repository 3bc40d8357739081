// SPDX-License-Identifier: MIT
// Ray generation stage (s.4.1, s.4.2.1): one ray per pixel.
#ifndef RV_MODEL_RAYGEN_RAY_GENERATOR_H
#define RV_MODEL_RAYGEN_RAY_GENERATOR_H

#include "common/mmio_unit.h"

namespace rv {

class ray_generator : public mmio_unit {
public:
    explicit ray_generator(sc_core::sc_module_name name);
};

} // namespace rv

#endif
