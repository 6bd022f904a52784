// The order of points along a Morton (Z-order) curve over their bounding box: points in a row lie
// near each other, so a closest-point query can start from its predecessor's answer (evaluate,
// the vertex fit's first evaluation).
#pragma once

#include "symremesh/core/types.h"

#include <vector>

namespace symremesh {

// Indices of `points` sorted by their 63-bit Morton code (21 bits per axis; ties by index).
// Non-finite coordinates count as the box's minimum.
std::vector<int> mortonOrder(const std::vector<Vec3>& points);

}  // namespace symremesh
