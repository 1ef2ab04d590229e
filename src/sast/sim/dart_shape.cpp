// SPDX-License-Identifier: BSD-3-Clause
#include "sast/sim/dart_shape.h"

#include <algorithm>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/SphereShape.hpp>

namespace sast {

namespace dd = dart::dynamics;

dd::ShapePtr dartShape(const Shape& shape, double shrink) {
  const auto less = [&](double extent, double by) { return std::max(extent - by, 0.5 * extent); };
  switch (shape.type) {
    case Shape::Type::Box:
      return std::make_shared<dd::BoxShape>(Eigen::Vector3d(less(shape.size.x(), 2 * shrink),
                                                            less(shape.size.y(), 2 * shrink),
                                                            less(shape.size.z(), 2 * shrink)));
    case Shape::Type::Sphere:
      return std::make_shared<dd::SphereShape>(less(shape.radius, shrink));
    case Shape::Type::Cylinder:
      return std::make_shared<dd::CylinderShape>(less(shape.radius, shrink),
                                                 less(shape.length, 2 * shrink));
  }
  return nullptr;
}

}  // namespace sast
