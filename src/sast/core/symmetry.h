// SPDX-License-Identifier: BSD-3-Clause
// Object symmetry: rotations of an object's own frame after which it looks the same, so that
// poses differing by one of them are the same physical pose (problem file key `symmetry`).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "sast/core/pose.h"

namespace sast {

/// The symmetry an object declares (docs/formats.md).
enum class Symmetry {
  None,  ///< every orientation is distinct (the default)
  Box,   ///< a box whose opposite faces look alike: turns by pi about its own x, y or z axis
  Cube,  ///< a cube whose faces all look alike: the cube's 24 rotations
};

/// The name in problem files: "none", "box", "cube".
const char* symmetryName(Symmetry s);
/// The symmetry called `name`, or nullopt.
std::optional<Symmetry> symmetryFromName(const std::string& name);

/// The rotations of `s`, in the object's frame, the identity first.
const std::vector<Eigen::Matrix3d>& symmetryRotations(Symmetry s);

/// The rotation S of `s` for which b turned by it (b.linear() * S) is closest to a.
Eigen::Matrix3d nearestSymmetry(Symmetry s, const Pose& a, const Pose& b);

/// `b` with its frame turned by S (rotation only): the same physical pose when S is of the
/// object's symmetry.
Pose turned(const Pose& b, const Eigen::Matrix3d& s);

/// rotationAngle(a, b) up to the symmetry: the smallest over the rotations S of `s`.
double rotationAngle(Symmetry s, const Pose& a, const Pose& b);

/// se3Distance(a, b) up to the symmetry.
double se3Distance(Symmetry s, const Pose& a, const Pose& b);

/// approxEqual(a, b, tol) up to the symmetry.
bool approxEqual(Symmetry s, const Pose& a, const Pose& b, double tol);

/// arrangementDistance up to each object's symmetry (`symmetries` indexed like the objects).
double arrangementDistance(const std::vector<Symmetry>& symmetries, const Arrangement& a,
                           const Arrangement& b);

/// approxEqual of arrangements up to each object's symmetry.
bool approxEqual(const std::vector<Symmetry>& symmetries, const Arrangement& a,
                 const Arrangement& b, double tol);

}  // namespace sast
