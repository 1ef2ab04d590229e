// SPDX-License-Identifier: BSD-3-Clause
// The validator's own collision world, independent of the motion planner's. Internal to the
// validate module.
#pragma once

#include <dart/dynamics/SmartPointer.hpp>
#include <memory>
#include <optional>
#include <string>

#include "sast/core/joints.h"
#include "sast/core/problem.h"
#include "sast/robot/robot.h"
#include "sast/sim/dart_shape.h"  // dartShape(), for the scene and the replay

namespace sast {

/// A copy of `robot`'s skeleton for FCL, which has no capsules: each capsule becomes the cylinder
/// and the two spheres it is made of. Every collision shape gets a DynamicsAspect.
dart::dynamics::SkeletonPtr fclRobotCopy(const Robot& robot);

/// Robot links (a copy of the Robot's skeleton, see fclRobotCopy()), obstacles and objects in one
/// FCL collision group with primitive shapes. Objects are shrunk by `contact_tolerance` on every
/// side, so that resting contact, or a penetration of an object up to that depth, is not a
/// collision.
///
/// Robot pairs already in contact at q_start (a robot mounted on the table, links that overlap by
/// construction) are never checked, nor adjacent links, nor pairs inside the hand
/// (Robot::handBodies()). The fingers are open with an empty hand and closed to the held object's
/// width while holding it, as the motion planner has them. `robot` must outlive the scene.
class ValidationScene {
 public:
  ValidationScene(const Problem& problem, const Robot& robot, double contact_tolerance,
                  double held_tolerance);
  ~ValidationScene();
  ValidationScene(const ValidationScene&) = delete;
  ValidationScene& operator=(const ValidationScene&) = delete;

  /// Objects vs objects and obstacles at `a`; nullopt when collision-free, else the pair
  /// ("c0 vs table").
  std::optional<std::string> arrangementCollision(const Arrangement& a);

  /// Places the objects for motionCollision(); `held` (or -1) is attached to the TCP at `grasp`
  /// (the TCP pose in the object's frame) instead.
  void setMotion(const Arrangement& a, int held, const Pose& grasp);

  /// The robot at q: links vs obstacles, objects and each other; the held object vs obstacles,
  /// the other objects and the links outside the hand. nullopt when collision-free, else the
  /// first colliding pair ("panda_link4 vs c2").
  std::optional<std::string> motionCollision(const JointVector& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sast
