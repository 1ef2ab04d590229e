// SPDX-License-Identifier: BSD-3-Clause
// Parallel-jaw grasp sets of primitive shapes (Robot::grasps).
#include <algorithm>
#include <cmath>

#include "sast/robot/robot.h"

namespace sast {

namespace {

using Vec3 = Eigen::Vector3d;

// m: the fingers stay this far inside a face's edge in the grasps near its ends.
constexpr double kEdgeMargin = 0.001;
// m: grasps near the ends of a face only where they are this far from its middle one.
constexpr double kMinOffset = 0.02;

// What the grasp sets need of the gripper and the robot's parameters.
struct Fingers {
  double max_width;      // widest object across the fingers (clearance on both sides)
  double palm;           // from the TCP back to the palm (finger_depth)
  double tip;            // from the TCP on to the fingertips
  double half_width;     // of the fingers, along the TCP's x
  double tip_clearance;  // of the fingertips from the opposite face
  double min_contact;    // of the fingers along the object's depth
};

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

// How deep (m) the TCP goes past a face into an object `thickness` deep along the approach:
// half the finger depth, but never so deep that the fingertips come within tip_clearance of the
// opposite face (the fingertip grasp of a low object: the TCP may then stay outside the face).
// Negative infinity when the fingers would touch less than min_contact of the object's depth.
double graspDepth(double thickness, const Fingers& f) {
  const double depth = std::min(f.palm / 2, thickness - f.tip_clearance - f.tip);
  const double contact = std::min(thickness, depth + f.tip) - std::max(0.0, depth - f.palm);
  return contact >= f.min_contact - 1e-9 ? depth : -INFINITY;
}

// Offsets (m) of a grasp's centre line along a face `length` long across the fingers' width:
// the middle, and near both ends where the face is long enough.
std::vector<double> offsetsAlong(double length, const Fingers& f) {
  const double end = length / 2 - f.half_width - kEdgeMargin;
  if (end < kMinOffset) return {0.0};
  return {0.0, end, -end};
}

// Box (half extents h): approach each face along its inward normal; the fingers close along
// either of the face's two axes whose width fits, both ways round (two or four rotations about
// the approach axis per face), on the face's middle and, along a long face, near both ends.
std::vector<Pose> boxGrasps(const Vec3& h, const Fingers& f) {
  std::vector<Pose> out;
  for (int a : {2, 0, 1}) {  // the object's +-z faces first (top-down when it stands upright)
    const double depth = graspDepth(2 * h[a], f);
    if (!std::isfinite(depth)) continue;
    for (double side : {1.0, -1.0}) {
      const Vec3 normal = side * Vec3::Unit(a);
      for (int c = 0; c < 3; ++c) {
        if (c == a || 2 * h[c] > f.max_width) continue;
        const int b = 3 - a - c;  // along the face, across the fingers' width
        for (double offset : offsetsAlong(2 * h[b], f))
          for (double turn : {1.0, -1.0})
            out.push_back(tcpFrame(-normal, turn * Vec3::Unit(c),
                                   normal * (h[a] - depth) + offset * Vec3::Unit(b)));
      }
    }
  }
  return out;
}

// Cylinder (axis z): on both end faces, closing across the diameter at `n` yaw angles; side
// grasps at `n` angles around the axis, closing across the diameter (tangentially: at the
// middle of the side and near both ends) or along the axis, each both ways round.
std::vector<Pose> cylinderGrasps(double r, double length, const Fingers& f, int n) {
  std::vector<Pose> out;
  constexpr double kTwoPi = 6.28318530717958647692;
  const bool across = 2 * r <= f.max_width;
  const double end_depth = graspDepth(length, f);
  if (across && std::isfinite(end_depth))
    for (double side : {1.0, -1.0}) {
      const Vec3 normal = side * Vec3::UnitZ();
      for (int k = 0; k < n; ++k) {
        const double yaw = kTwoPi * k / n;
        out.push_back(tcpFrame(-normal, Vec3(std::cos(yaw), std::sin(yaw), 0),
                               normal * (length / 2 - end_depth)));
      }
    }
  const bool along = length <= f.max_width;
  const double side_depth = graspDepth(2 * r, f);
  if (!std::isfinite(side_depth)) return out;
  for (int k = 0; k < n; ++k) {
    const double theta = kTwoPi * k / n;
    const Vec3 normal(std::cos(theta), std::sin(theta), 0);
    const Vec3 position = normal * (r - side_depth);
    for (double turn : {1.0, -1.0}) {
      if (across)
        for (double offset : offsetsAlong(length, f))
          out.push_back(tcpFrame(-normal, turn * Vec3(-normal.y(), normal.x(), 0),
                                 position + offset * Vec3::UnitZ()));
      if (along) out.push_back(tcpFrame(-normal, turn * Vec3::UnitZ(), position));
    }
  }
  return out;
}

}  // namespace

std::vector<Pose> Robot::grasps(const Shape& shape) const {
  const Fingers f{gripper_.max_opening - 2 * params_.grasp_clearance,
                  gripper_.finger_depth,
                  tip_reach_,
                  finger_half_width_,
                  params_.fingertip_clearance,
                  params_.grasp_min_contact};
  switch (shape.type) {
    case Shape::Type::Box:
      return boxGrasps(shape.size / 2, f);
    case Shape::Type::Sphere:
      return boxGrasps(Vec3::Constant(shape.radius), f);
    case Shape::Type::Cylinder:
      return cylinderGrasps(shape.radius, shape.length, f,
                            std::max(1, params_.cylinder_grasp_angles));
  }
  return {};
}

double Robot::graspWidth(const Shape& shape, const Pose& grasp) const {
  const Eigen::Vector3d y = grasp.linear().col(1);
  double w = 0;
  switch (shape.type) {
    case Shape::Type::Box:
      w = y.cwiseAbs().dot(shape.size);
      break;
    case Shape::Type::Sphere:
      w = 2 * shape.radius;
      break;
    case Shape::Type::Cylinder:
      w = std::abs(y.z()) * shape.length +
          2 * shape.radius * std::sqrt(std::max(0.0, 1 - y.z() * y.z()));
      break;
  }
  return std::min(w, gripper_.max_opening);
}

}  // namespace sast
