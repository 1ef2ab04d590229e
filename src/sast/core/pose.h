// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sast {

/// A rigid transform in SE(3): rotation + translation, in metres and radians.
using Pose = Eigen::Isometry3d;

/// Builds a pose from a translation and fixed-axis X-Y-Z roll/pitch/yaw angles (as in URDF).
Pose poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// Builds a pose from a translation and a unit quaternion.
Pose poseFromXyzQuat(const Eigen::Vector3d& xyz, const Eigen::Quaterniond& q);

/// Empty when `p` can be a pose of a problem or plan: its position within
/// limits::kMaxCoordinate, its rotation a finite rotation matrix; else what is wrong with it, as
/// ".xyz: ..." or ": ..." to append to the pose's key path.
std::string poseDefect(const Pose& p);

/// Empty when the quaternion `q` of a file can be normalised: its norm within
/// [limits::kMinQuatNorm, limits::kMaxQuatNorm] (a norm that overflows is outside); else why not.
std::string quaternionError(const Eigen::Quaterniond& q);

/// Rotation angle (radians, in [0, pi]) of the relative rotation between two poses.
double rotationAngle(const Pose& a, const Pose& b);

/// The paper's SE(3) distance: Euclidean distance of the translations plus the angle between
/// the rotations.
double se3Distance(const Pose& a, const Pose& b);

/// True when both translation (metres) and rotation (radians) differ by at most `tol`.
bool approxEqual(const Pose& a, const Pose& b, double tol = 1e-9);

/// An arrangement (Definition 1 of the paper): one pose per object, indexed like
/// Problem::objects().
using Arrangement = std::vector<Pose>;

/// Summed SE(3) distance between the poses of each object in two arrangements of equal size.
double arrangementDistance(const Arrangement& a, const Arrangement& b);

/// True when every object's pose agrees within `tol` (see approxEqual).
bool approxEqual(const Arrangement& a, const Arrangement& b, double tol = 1e-9);

}  // namespace sast
