// SPDX-License-Identifier: BSD-3-Clause
// A problem shape as a DART shape: the one conversion the simulator, the motion planner's
// collision scene and the validator share.
#pragma once

#include <dart/dynamics/Shape.hpp>

#include "sast/core/problem.h"

namespace sast {

/// `shape` as a DART shape (box, sphere or cylinder), every extent reduced by 2 * `shrink`
/// (radii by `shrink`) but never below half of it; `shrink` 0: the shape itself.
dart::dynamics::ShapePtr dartShape(const Shape& shape, double shrink = 0);

}  // namespace sast
