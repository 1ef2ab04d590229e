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
  const auto size = [&](double v, const std::string& key) {
    requireInRange(v, limits::kMinSize, limits::kMaxSize, where + "." + key, " m");
  };
  switch (s.type) {
    case Shape::Type::Box:
      for (int i = 0; i < 3; ++i) size(s.size[i], "size");
      break;
    case Shape::Type::Sphere:
      size(s.radius, "radius");
      break;
    case Shape::Type::Cylinder:
      size(s.radius, "radius");
      size(s.length, "length");
      break;
  }
}

void checkPose(const Pose& p, const std::string& where) {
  const std::string e = poseDefect(p);
  if (!e.empty()) throw InputError(where + e);
}

void checkArrangement(const Arrangement& a, const std::vector<Object>& objects,
                      const std::string& where) {
  for (std::size_t i = 0; i < a.size() && i < objects.size(); ++i)
    checkPose(a[i], where + "." + printable(objects[i].name));
}

}  // namespace

Problem::Problem(Data data) : d_(std::move(data)) {
  if (d_.objects.size() > limits::kMaxObjects)
    throw InputError("objects: " + std::to_string(d_.objects.size()) + " objects, at most " +
                     std::to_string(limits::kMaxObjects) + " are supported");
  if (d_.obstacles.size() > limits::kMaxObstacles)
    throw InputError("obstacles: " + std::to_string(d_.obstacles.size()) + " obstacles, at most " +
                     std::to_string(limits::kMaxObstacles) + " are supported");
  std::set<std::string> names;
  const auto unique = [&](const std::string& name, const std::string& where) {
    if (name.empty()) throw InputError(where + ".name: must not be empty");
    if (!names.insert(name).second)
      throw InputError(where + ".name: duplicate name '" + printable(name) + "'");
  };
  for (std::size_t i = 0; i < d_.obstacles.size(); ++i) {
    const std::string where = "obstacles[" + std::to_string(i) + "]";
    unique(d_.obstacles[i].name, where);
    checkShape(d_.obstacles[i].shape, where);
    checkPose(d_.obstacles[i].pose, where + ".pose");
  }
  for (std::size_t i = 0; i < d_.objects.size(); ++i) {
    const std::string where = "objects[" + std::to_string(i) + "]";
    unique(d_.objects[i].name, where);
    checkShape(d_.objects[i].shape, where);
    requireInRange(d_.objects[i].mass, limits::kMinMass, limits::kMaxMass, where + ".mass", " kg");
    const Shape& s = d_.objects[i].shape;
    const Symmetry sym = d_.objects[i].symmetry;
    if (sym != Symmetry::None && s.type != Shape::Type::Box)
      throw InputError(where + ".symmetry: '" + symmetryName(sym) + "' needs a box");
    if (sym == Symmetry::Cube && (s.size.maxCoeff() - s.size.minCoeff() > 1e-9 * s.size.maxCoeff()))
      throw InputError(where + ".symmetry: 'cube' needs a box with three equal sides");
  }
  if (d_.start.size() != d_.objects.size()) throw InputError("start: needs one pose per object");
  if (d_.goal.size() != d_.objects.size()) throw InputError("goal: needs one pose per object");
  checkArrangement(d_.start, d_.objects, "start");
  checkArrangement(d_.goal, d_.objects, "goal");

  const RobotSpec& r = d_.robot;
  checkPose(r.base, "robot.base");
  checkPose(r.tcp_offset, "robot.tcp_offset");
  for (std::size_t j = 0; j < r.start.size(); ++j)
    requireInRange(r.start[j], -limits::kMaxJointValue, limits::kMaxJointValue,
                   "robot.start[" + std::to_string(j) + "]", "");
  if (r.gripper) {
    if (r.gripper->max_opening != 0.0)  // 0: from the finger joints' limits
      requireInRange(r.gripper->max_opening, limits::kMinSize, limits::kMaxGripper,
                     "robot.gripper.max_opening", " m");
    requireInRange(r.gripper->finger_depth, limits::kMinSize, limits::kMaxGripper,
                   "robot.gripper.finger_depth", " m");
  }

  const PhysicsParams& p = d_.physics;
  requireInRange(p.time_step, limits::kMinTimeStep, limits::kMaxTimeStep, "physics.time_step",
                 " s");
  requireInRange(p.settle_time, p.time_step, limits::kMaxSettleTime, "physics.settle_time",
                 " s (from the time step)");
  requireInRange(p.displacement_tolerance, limits::kMinDisplacementTolerance,
                 limits::kMaxDisplacementTolerance, "physics.displacement_tolerance", " m");
  requireInRange(p.friction, limits::kMinFriction, limits::kMaxFriction, "physics.friction", "");
  for (int i = 0; i < 3; ++i) {
    requireInRange(d_.workspace.min[i], -limits::kMaxCoordinate, limits::kMaxCoordinate,
                   "workspace.min", " m");
    requireInRange(d_.workspace.max[i], -limits::kMaxCoordinate, limits::kMaxCoordinate,
                   "workspace.max", " m");
    if (!(d_.workspace.min[i] <= d_.workspace.max[i]))
      throw InputError("workspace: min must not exceed max");
  }
}

void Problem::requireArrangement(const Arrangement& a, const std::string& where) const {
  if (a.size() != d_.objects.size())
    throw InputError(where + ": " + std::to_string(a.size()) + " poses for " +
                     std::to_string(d_.objects.size()) + " objects");
  checkArrangement(a, d_.objects, where);
}

std::vector<Symmetry> Problem::symmetries() const {
  std::vector<Symmetry> s;
  for (const Object& o : d_.objects) s.push_back(o.symmetry);
  return s;
}

int Problem::objectIndex(const std::string& name) const {
  for (std::size_t i = 0; i < d_.objects.size(); ++i)
    if (d_.objects[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sast
