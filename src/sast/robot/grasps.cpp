// SPDX-License-Identifier: BSD-3-Clause
// Parallel-jaw grasp sets of primitive shapes (Robot::grasps).
#include <algorithm>
#include <cmath>

#include "sast/robot/robot.h"

namespace sast {

namespace {

using Vec3 = Eigen::Vector3d;

// The TCP pose with approach direction `z` (into the object), closing direction `y` and origin
// `position`, all in the object's frame.
Pose tcpFrame(const Vec3& z, const Vec3& y, const Vec3& position) {
  Pose t = Pose::Identity();
  t.linear().col(0) = y.cross(z);
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

// Box (half extents h): approach each face along its inward normal; the fingers close along
// either of the face's two axes whose width fits, both ways round (two or four rotations about
// the approach axis per face).
std::vector<Pose> boxGrasps(const Vec3& h, double max_width, double half_finger_depth) {
  std::vector<Pose> out;
  for (int a : {2, 0, 1})  // the object's +-z faces first (top-down when it stands upright)
    for (double side : {1.0, -1.0}) {
      const Vec3 normal = side * Vec3::Unit(a);
      const Vec3 position = normal * (h[a] - std::min(half_finger_depth, h[a]));
      for (int c = 0; c < 3; ++c) {
        if (c == a || 2 * h[c] > max_width) continue;
        for (double turn : {1.0, -1.0})
          out.push_back(tcpFrame(-normal, turn * Vec3::Unit(c), position));
      }
    }
  return out;
}

// Cylinder (axis z): top-down on both end faces, closing across the diameter at `n` yaw angles;
// side grasps at `n` angles around the axis, closing across the diameter (tangentially) or
// along the axis, each both ways round.
std::vector<Pose> cylinderGrasps(double r, double length, double max_width,
                                 double half_finger_depth, int n) {
  std::vector<Pose> out;
  constexpr double kTwoPi = 6.28318530717958647692;
  const bool across = 2 * r <= max_width;
  if (across)
    for (double side : {1.0, -1.0}) {
      const Vec3 normal = side * Vec3::UnitZ();
      const Vec3 position = normal * (length / 2 - std::min(half_finger_depth, length / 2));
      for (int k = 0; k < n; ++k) {
        const double yaw = kTwoPi * k / n;
        out.push_back(tcpFrame(-normal, Vec3(std::cos(yaw), std::sin(yaw), 0), position));
      }
    }
  const bool along = length <= max_width;
  for (int k = 0; k < n; ++k) {
    const double theta = kTwoPi * k / n;
    const Vec3 normal(std::cos(theta), std::sin(theta), 0);
    const Vec3 position = normal * (r - std::min(half_finger_depth, r));
    for (double turn : {1.0, -1.0}) {
      if (across)
        out.push_back(tcpFrame(-normal, turn * Vec3(-normal.y(), normal.x(), 0), position));
      if (along) out.push_back(tcpFrame(-normal, turn * Vec3::UnitZ(), position));
    }
  }
  return out;
}

}  // namespace

std::vector<Pose> Robot::grasps(const Shape& shape) const {
  const double max_width = gripper_.max_opening - 2 * params_.grasp_clearance;
  const double half_depth = gripper_.finger_depth / 2;
  switch (shape.type) {
    case Shape::Type::Box:
      return boxGrasps(shape.size / 2, max_width, half_depth);
    case Shape::Type::Sphere:
      return boxGrasps(Vec3::Constant(shape.radius), max_width, half_depth);
    case Shape::Type::Cylinder:
      return cylinderGrasps(shape.radius, shape.length, max_width, half_depth,
                            std::max(1, params_.cylinder_grasp_angles));
  }
  return {};
}

}  // namespace sast
