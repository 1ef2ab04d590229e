// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/symmetry.h"

#include <cassert>
#include <cmath>

namespace sast {

namespace {

std::vector<Eigen::Matrix3d> boxRotations() {
  std::vector<Eigen::Matrix3d> r{Eigen::Matrix3d::Identity()};
  for (int axis = 0; axis < 3; ++axis)
    r.push_back(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::Unit(axis)).toRotationMatrix());
  return r;
}

/// The 24 proper rotations of a cube: signed permutation matrices of determinant 1.
std::vector<Eigen::Matrix3d> cubeRotations() {
  std::vector<Eigen::Matrix3d> r{Eigen::Matrix3d::Identity()};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (int row = 0; row < 3; ++row) m(row, p[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
      if (m.determinant() > 0 && !m.isIdentity()) r.push_back(m);
    }
  return r;
}

}  // namespace

const char* symmetryName(Symmetry s) {
  switch (s) {
    case Symmetry::None:
      return "none";
    case Symmetry::Box:
      return "box";
    case Symmetry::Cube:
      return "cube";
  }
  return "?";
}

std::optional<Symmetry> symmetryFromName(const std::string& name) {
  for (Symmetry s : {Symmetry::None, Symmetry::Box, Symmetry::Cube})
    if (name == symmetryName(s)) return s;
  return std::nullopt;
}

const std::vector<Eigen::Matrix3d>& symmetryRotations(Symmetry s) {
  static const std::vector<Eigen::Matrix3d> none{Eigen::Matrix3d::Identity()};
  static const std::vector<Eigen::Matrix3d> box = boxRotations();
  static const std::vector<Eigen::Matrix3d> cube = cubeRotations();
  switch (s) {
    case Symmetry::Box:
      return box;
    case Symmetry::Cube:
      return cube;
    case Symmetry::None:
      break;
  }
  return none;
}

Pose turned(const Pose& b, const Eigen::Matrix3d& s) {
  Pose t = b;
  t.linear() = b.linear() * s;
  return t;
}

Eigen::Matrix3d nearestSymmetry(Symmetry s, const Pose& a, const Pose& b) {
  const std::vector<Eigen::Matrix3d>& rotations = symmetryRotations(s);
  Eigen::Matrix3d best = rotations.front();
  double nearest = INFINITY;
  for (const Eigen::Matrix3d& r : rotations) {
    const double angle = rotationAngle(a, turned(b, r));
    if (angle < nearest) {
      nearest = angle;
      best = r;
    }
  }
  return best;
}

double rotationAngle(Symmetry s, const Pose& a, const Pose& b) {
  return rotationAngle(a, turned(b, nearestSymmetry(s, a, b)));
}

double se3Distance(Symmetry s, const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() + rotationAngle(s, a, b);
}

bool approxEqual(Symmetry s, const Pose& a, const Pose& b, double tol) {
  return (a.translation() - b.translation()).norm() <= tol && rotationAngle(s, a, b) <= tol;
}

double arrangementDistance(const std::vector<Symmetry>& symmetries, const Arrangement& a,
                           const Arrangement& b) {
  assert(a.size() == b.size() && symmetries.size() == a.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += se3Distance(symmetries[i], a[i], b[i]);
  return d;
}

bool approxEqual(const std::vector<Symmetry>& symmetries, const Arrangement& a,
                 const Arrangement& b, double tol) {
  if (a.size() != b.size() || symmetries.size() != a.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!approxEqual(symmetries[i], a[i], b[i], tol)) return false;
  return true;
}

}  // namespace sast
