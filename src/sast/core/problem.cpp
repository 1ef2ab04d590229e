// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/problem.h"

#include <cmath>
#include <set>

#include "sast/core/error.h"

namespace sast {

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.type = Type::Box;
  s.size = size;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::Sphere;
  s.radius = radius;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Eigen::Vector3d Shape::halfExtents() const {
  switch (type) {
    case Type::Box:
      return size / 2.0;
    case Type::Sphere:
      return Eigen::Vector3d::Constant(radius);
    case Type::Cylinder:
      return {radius, radius, length / 2.0};
  }
  return Eigen::Vector3d::Zero();
}

const char* shapeTypeName(Shape::Type type) {
  switch (type) {
    case Shape::Type::Box:
      return "box";
    case Shape::Type::Sphere:
      return "sphere";
    case Shape::Type::Cylinder:
      return "cylinder";
  }
  return "?";
}

namespace {

void checkShape(const Shape& s, const std::string& where) {
  const auto positive = [&](double v, const std::string& key) {
    if (!(std::isfinite(v) && v > 0.0))
      throw InputError(where + "." + key + ": must be a positive finite number");
  };
  switch (s.type) {
    case Shape::Type::Box:
      for (int i = 0; i < 3; ++i) positive(s.size[i], "size");
      break;
    case Shape::Type::Sphere:
      positive(s.radius, "radius");
      break;
    case Shape::Type::Cylinder:
      positive(s.radius, "radius");
      positive(s.length, "length");
      break;
  }
}

}  // namespace

Problem::Problem(Data data) : d_(std::move(data)) {
  std::set<std::string> names;
  const auto unique = [&](const std::string& name, const std::string& where) {
    if (name.empty()) throw InputError(where + ".name: must not be empty");
    if (!names.insert(name).second)
      throw InputError(where + ".name: duplicate name '" + name + "'");
  };
  for (std::size_t i = 0; i < d_.obstacles.size(); ++i) {
    const std::string where = "obstacles[" + std::to_string(i) + "]";
    unique(d_.obstacles[i].name, where);
    checkShape(d_.obstacles[i].shape, where);
  }
  for (std::size_t i = 0; i < d_.objects.size(); ++i) {
    const std::string where = "objects[" + std::to_string(i) + "]";
    unique(d_.objects[i].name, where);
    checkShape(d_.objects[i].shape, where);
    if (!(std::isfinite(d_.objects[i].mass) && d_.objects[i].mass > 0.0))
      throw InputError(where + ".mass: must be a positive finite number");
  }
  if (d_.start.size() != d_.objects.size())
    throw InputError("start: needs one pose per object");
  if (d_.goal.size() != d_.objects.size()) throw InputError("goal: needs one pose per object");
  const PhysicsParams& p = d_.physics;
  const auto positive = [](double v, const char* key) {
    if (!(std::isfinite(v) && v > 0.0))
      throw InputError(std::string("physics.") + key + ": must be a positive finite number");
  };
  positive(p.time_step, "time_step");
  positive(p.settle_time, "settle_time");
  positive(p.displacement_tolerance, "displacement_tolerance");
  if (!(std::isfinite(p.friction) && p.friction >= 0.0))
    throw InputError("physics.friction: must be a non-negative finite number");
  for (int i = 0; i < 3; ++i)
    if (!(d_.workspace.min[i] <= d_.workspace.max[i]))
      throw InputError("workspace: min must not exceed max");
}

int Problem::objectIndex(const std::string& name) const {
  for (std::size_t i = 0; i < d_.objects.size(); ++i)
    if (d_.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sast
