// SPDX-License-Identifier: MIT
// One scene as the driver takes it (volume, LUT, view, mode), for the tests. No platform: the
// tests that render it through the virtual platform use render_support.h.
#ifndef RV_TESTS_SUPPORT_SCENE_H
#define RV_TESTS_SUPPORT_SCENE_H

#include <cstdint>
#include <vector>

#include "revolver/revolver.h"

namespace rv::test {

struct scene {
    rv_volume_desc desc{};
    std::vector<uint8_t> voxels;
    std::vector<rv_lut_entry> lut;
    rv_view view{};
    rv_mode mode{};
};

// The camera as gluLookAt's three points, into a view.
inline void aim(rv_view& v, const float eye[3], const float center[3], const float up[3])
{
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = eye[i];
        v.center[i] = center[i];
        v.up[i] = up[i];
    }
}

} // namespace rv::test

#endif
