// SPDX-License-Identifier: MIT
// The vector type the equations use: GLM's double-precision 3-vector, in world or voxel-index
// space (docs/design.md, "Coordinates"; docs/coordinates.md). SystemC-free.
#ifndef RV_MODEL_COMMON_VEC3_H
#define RV_MODEL_COMMON_VEC3_H

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace rv::eq {

// v[0], v[1], v[2] are x, y, z; +, -, * (by a scalar), glm::dot, glm::cross and glm::length
// evaluate the same products and left-to-right sums the hand-written forms did.
using vec3 = glm::dvec3;

// The unit vector along `a`, as a * (1 / |a|). Unlike glm::normalize (NaN), a vector of zero (or
// NaN) length comes back unchanged.
inline vec3 normalize(const vec3& a)
{
    const double n = glm::length(a);
    return n > 0 ? a * (1.0 / n) : a;
}

} // namespace rv::eq

#endif
