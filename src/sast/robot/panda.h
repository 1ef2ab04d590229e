// SPDX-License-Identifier: BSD-3-Clause
// The built-in Franka Emika Panda: kinematic facts, DART skeleton with primitive collision
// geometry, and the closed-form inverse kinematics. Internal to the robot module.
#pragma once

#include <Eigen/Core>
#include <array>
#include <dart/dynamics/SmartPointer.hpp>
#include <string>
#include <vector>

#include "sast/core/pose.h"
#include "sast/core/problem.h"

namespace sast::panda {

constexpr int kDof = 7;
/// Joint position limits (rad) of the Panda datasheet.
constexpr std::array<double, kDof> kLower{-2.8973, -1.7628, -2.8973, -3.0718,
                                          -2.8973, -0.0175, -2.8973};
constexpr std::array<double, kDof> kUpper{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};

/// Joint velocity (rad/s) and acceleration (rad/s^2) limits of the Panda datasheet (Franka
/// Emika, "Robot and interface specifications": q-dot max and q-double-dot max).
constexpr std::array<double, kDof> kMaxVelocity{2.1750, 2.1750, 2.1750, 2.1750,
                                                2.6100, 2.6100, 2.6100};
constexpr std::array<double, kDof> kMaxAcceleration{15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0};

/// Each finger's travel at the fixed opening the model is built with (the maximum, 4 cm per
/// finger: 8 cm between the pads).
constexpr double kFingerTravel = 0.04;
/// The hand's TCP: 0.1034 m along the hand's z axis, the hand turned -pi/4 about the flange's z.
constexpr double kTcpDistance = 0.1034;
constexpr double kHandYaw = -0.78539816339744831;

/// Name of the body the TCP is attached to.
inline const std::string kTcpLink = "panda_hand";

/// The gripper: 8 cm opening; the fingers reach 2.34 cm from the TCP to the palm's collision
/// capsule (at 0.08 m in the hand frame).
GripperSpec gripper();

/// The TCP relative to the hand body.
Pose tcpInHand();

/// The flange (panda_link8) relative to the TCP: the inverse of the hand mounting and TCP offset.
Pose flangeInTcp();

/// The origin of joint i (0-based) in the frame of link i (franka_description); every joint
/// turns about its z axis.
Pose jointOrigin(int i);

/// The flange (panda_link8) in the frame of link 7.
Pose flangeInLink7();

/// Builds the arm + hand skeleton; `base` places panda_link0 in the world.
dart::dynamics::SkeletonPtr makeSkeleton(const Pose& base);

/// Closed-form IK (after He & Liu 2021): every joint solution (up to 8 branches) that puts the
/// flange at `flange` (in the panda_link0 frame) with the given q7. Angles are wrapped into the
/// joint limits where a 2*pi shift allows, not otherwise checked; callers verify by FK.
std::vector<Eigen::Matrix<double, kDof, 1>> flangeIk(const Pose& flange, double q7);

}  // namespace sast::panda
