// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace sast {

/// The valid ranges of a problem's numbers (docs/formats.md, "Valid ranges"): what the simulator,
/// the planners and the validator honour, with their extremes exercised by the tests. Problem's
/// constructor rejects anything outside them, so that no value reaches DART or OMPL that they
/// would assert on, overflow with or take unbounded time for.
namespace limits {
inline constexpr double kMaxCoordinate = 100.0;  ///< m, |x|, |y|, |z| of every position
inline constexpr double kMaxAngle = 10.0;        ///< rad, |roll|, |pitch|, |yaw| in a file
inline constexpr double kMinQuatNorm = 1e-6;     ///< a file's quaternion is normalised from ...
inline constexpr double kMaxQuatNorm = 1e6;      ///< ... a norm in this range
inline constexpr double kMinSize = 1e-3;         ///< m, box extents, radii, cylinder lengths
inline constexpr double kMaxSize = 100.0;        ///< m
inline constexpr double kMinMass = 1e-3;         ///< kg
inline constexpr double kMaxMass = 1e3;          ///< kg
inline constexpr double kMinTimeStep = 1e-4;     ///< s
inline constexpr double kMaxTimeStep = 0.01;     ///< s
inline constexpr double kMaxSettleTime = 10.0;   ///< s (and at least one time step)
/// m: a cube resting on the table drifts ~0.1 mm while its contacts settle (1e-6 made it unstable)
inline constexpr double kMinDisplacementTolerance = 1e-3;
inline constexpr double kMaxDisplacementTolerance = 1.0;  ///< m
/// Coulomb coefficient: at 0.001 and below (0 included) the replay of a generated plan made
/// DART's LCP NaN and abort; 0.003 and up ran (journal/2026-12-24-reliability-three.md)
inline constexpr double kMinFriction = 0.01;
inline constexpr double kMaxFriction = 10.0;
inline constexpr double kMaxJointValue = 100.0;  ///< rad or m, |q| of robot.start
inline constexpr double kMaxGripper = 1.0;       ///< m, gripper max_opening and finger_depth
inline constexpr std::size_t kMaxObjects = 1000;
inline constexpr std::size_t kMaxObstacles = 1000;
/// The most steps (simulator steps, interpolated states) one loop may count: far more than any
/// input within the ranges above gives, and far below the overflow of the count's type.
inline constexpr double kMaxSteps = 1e9;
}  // namespace limits

/// The valid range [lo, hi] of a parameter (ValidateParams, TimingParams).
struct ValueRange {
  double lo, hi;
};

/// `ratio` (a duration over a time step, a distance over a resolution) rounded up to a count of
/// at least 1 step. Throws std::overflow_error when it exceeds limits::kMaxSteps or is NaN: a
/// caller that let such values through failed to validate its inputs (a bug, not bad input).
inline long stepsUp(double ratio) {
  if (!(ratio <= limits::kMaxSteps))
    throw std::overflow_error("step count " + std::to_string(ratio) + " exceeds the limit");
  return ratio > 1 ? static_cast<long>(std::ceil(ratio)) : 1L;
}

/// The same, rounded to the nearest count (0 for ratios below 0.5).
inline long stepsRounded(double ratio) {
  if (!(ratio <= limits::kMaxSteps))
    throw std::overflow_error("step count " + std::to_string(ratio) + " exceeds the limit");
  return ratio > 0 ? std::lround(ratio) : 0L;
}

}  // namespace sast
