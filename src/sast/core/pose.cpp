// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/pose.h"

#include <cassert>
#include <cmath>

#include "sast/core/error.h"
#include "sast/core/limits.h"

namespace sast {

Pose poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = xyz;
  return p;
}

Pose poseFromXyzQuat(const Eigen::Vector3d& xyz, const Eigen::Quaterniond& q) {
  Pose p = Pose::Identity();
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = xyz;
  return p;
}

std::string poseDefect(const Pose& p) {
  const Eigen::Vector3d t = p.translation();
  for (int i = 0; i < 3; ++i)
    if (const std::string e =
            rangeError(t[i], -limits::kMaxCoordinate, limits::kMaxCoordinate, " m");
        !e.empty())
      return ".xyz: " + e;
  const Eigen::Matrix3d r = p.linear();
  if (!r.allFinite() || !(r.transpose() * r).isIdentity(1e-6) || !(r.determinant() > 0))
    return ": the rotation is not a rotation matrix";
  return "";
}

std::string quaternionError(const Eigen::Quaterniond& q) {
  const std::string e = rangeError(q.norm(), limits::kMinQuatNorm, limits::kMaxQuatNorm);
  return e.empty() ? e : "quaternion norm " + e + ": it cannot be normalised reliably";
}

double rotationAngle(const Pose& a, const Pose& b) {
  // Quaternion form: accurate for small angles, unlike acos of the trace.
  return Eigen::Quaterniond(a.linear()).angularDistance(Eigen::Quaterniond(b.linear()));
}

double se3Distance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() + rotationAngle(a, b);
}

bool approxEqual(const Pose& a, const Pose& b, double tol) {
  return (a.translation() - b.translation()).norm() <= tol && rotationAngle(a, b) <= tol;
}

double arrangementDistance(const Arrangement& a, const Arrangement& b) {
  assert(a.size() == b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += se3Distance(a[i], b[i]);
  return d;
}

bool approxEqual(const Arrangement& a, const Arrangement& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!approxEqual(a[i], b[i], tol)) return false;
  return true;
}

}  // namespace sast
