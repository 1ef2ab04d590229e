// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <dart/dynamics/SmartPointer.hpp>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sast/core/joints.h"
#include "sast/core/params.h"
#include "sast/core/pose.h"
#include "sast/core/problem.h"

namespace dart::collision {
class BodyNodeCollisionFilter;
}

namespace sast::chain {
struct Chain;
class SeedTable;
}  // namespace sast::chain

namespace sast {

/// A primitive collision shape of a robot link, posed in the world.
struct LinkShape {
  enum Kind { Box, Sphere, Cylinder, Capsule };
  std::string link;                                ///< name of the body node it belongs to
  Kind kind = Box;                                 ///< primitive type
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full extents (mesh: its bounding box)
  double radius = 0.0;                             ///< Sphere, Cylinder, Capsule
  double length = 0.0;  ///< Cylinder: extent along local z; Capsule: length of the cylindrical part
  Pose pose = Pose::Identity();  ///< centre of the shape in the world
};

/// rad/s (m/s): the velocity limit of a URDF arm joint whose <limit velocity> is missing or 0
/// (MoveIt's default too).
inline constexpr double kDefaultVelocityLimit = 1.0;
/// rad/s^2 (m/s^2): the acceleration limit of every URDF arm joint (URDF has no acceleration
/// limits; MoveIt's default too).
inline constexpr double kDefaultAccelerationLimit = 1.0;

/// Tuning of the inverse kinematics and the grasp sets; the defaults suit the paper's scenes.
/// Each field is described (unit, range, meaning) once, in Described<RobotParams> below.
struct RobotParams {
  int panda_q7_samples = 24;
  int ik_restarts = 80;
  int ik_iterations = 50;
  int ik_seed_table = 20000;
  int ik_stall_window = 5;
  int ik_self_motion_steps = 3;
  double ik_self_motion_step = 0.3;
  bool closed_form_ik = true;
  double ik_tolerance = 1e-7;
  double ik_distinct = 1e-3;
  double grasp_clearance = 0.002;
  int cylinder_grasp_angles = 8;
  double fingertip_clearance = 0.005;
  double grasp_min_contact = 0.01;
};

template <>
struct Described<RobotParams> {
  static constexpr const char* name = "RobotParams";
  template <class V>
  static void fields(V& v) {
    using P = RobotParams;
    // Each value of q7 gives up to 8 closed-form branches; the values are stratified over its
    // joint range, in a random order.
    v(&P::panda_q7_samples,
      ParamInfo("panda_q7_samples", "", 1, 10000,
                "Panda: values of the redundancy parameter q7 tried per IK query"));
    v(&P::ik_restarts, ParamInfo("ik_restarts", "", 1, 10000,
                                 "URDF arms: restarts of the damped-least-squares IK per query"));
    v(&P::ik_iterations, ParamInfo("ik_iterations", "", 1, 100000,
                                   "URDF arms: damped-least-squares iterations per restart"));
    // Sampled once, at construction (shared by copies); each query starts its first
    // ik_restarts / 2 restarts from those whose TCP is nearest the target (docs/robot.md), the
    // rest from random configurations.
    v(&P::ik_seed_table,
      ParamInfo("ik_seed_table", "", 0, 1e6,
                "URDF arms (generic IK): configurations sampled once to seed the restarts"));
    // Stuck at a limit or in a local minimum.
    v(&P::ik_stall_window,
      ParamInfo("ik_stall_window", "", 0, 100000,
                "URDF arms: a restart is abandoned when its pose error has not halved over this "
                "many iterations; 0: never"));
    v(&P::ik_self_motion_steps,
      ParamInfo("ik_self_motion_steps", "", 0, 1000,
                "URDF arms with more than 6 joints to the TCP: further solutions per restart, "
                "walking along the self-motion (both ways)"));
    v(&P::ik_self_motion_step,
      ParamInfo("ik_self_motion_step", "rad", 1e-4, 3.2,
                "largest joint change (m for prismatic joints) of one self-motion step"));
    v(&P::closed_form_ik,
      ParamInfo("closed_form_ik",
                "URDF arms with the Panda's kinematic chain: IK in closed form (as the built-in "
                "Panda), not numerically (`--generic-ik`: false)"));
    v(&P::ik_tolerance, ParamInfo("ik_tolerance", "m and rad", 1e-12, 1e-2,
                                  "a solution is kept when its TCP is this close to the target"));
    v(&P::ik_distinct,
      ParamInfo("ik_distinct", "rad", 1e-9, 1,
                "two solutions closer than this (largest joint difference) count as one"));
    // An object is graspable across a width w when w + 2 * grasp_clearance <=
    // gripper().max_opening.
    v(&P::grasp_clearance, ParamInfo("grasp_clearance", "m", 0, 0.1,
                                     "free space kept between each open finger and the object"));
    v(&P::cylinder_grasp_angles,
      ParamInfo("cylinder_grasp_angles", "", 1, 360,
                "cylinders: yaw angles (top-down) and angles around the axis (side grasps) per "
                "full turn"));
    // The face opposite the one a grasp approaches is the one an object rests on when grasped
    // top-down: the supporting surface.
    v(&P::fingertip_clearance,
      ParamInfo("fingertip_clearance", "m", 0, 0.1,
                "the fingertips stop at least this far short of the face opposite the approached "
                "one"));
    // Shallower objects are not grasped across that face pair.
    v(&P::grasp_min_contact,
      ParamInfo("grasp_min_contact", "m", 0, 0.5,
                "least finger contact along the object's depth (along the approach)"));
  }
};

/// Arm kinematics + collision geometry. Built-in Panda (RobotSpec.model == "panda") or any URDF
/// arm. Copyable: a copy owns an independent DART skeleton (one per thread).
///
/// The TCP frame: z is the approach direction (out of the palm, between the fingers), y the
/// fingers' closing direction. A grasp is the TCP pose in the object's frame.
class Robot {
 public:
  /// Builds the robot; throws InputError for a bad URDF file, unknown joint or link.
  explicit Robot(const RobotSpec& spec, RobotParams params = {});
  Robot(const Robot& other);
  Robot& operator=(const Robot& other);
  Robot(Robot&&) noexcept;
  Robot& operator=(Robot&&) noexcept;
  ~Robot();

  /// Number of arm joints.
  std::size_t dof() const { return joint_names_.size(); }
  /// Names of the arm joints, in JointVector order.
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// Lower joint limits (continuous URDF joints: -pi).
  const JointVector& lowerLimits() const { return lower_; }
  /// Upper joint limits (continuous URDF joints: +pi).
  const JointVector& upperLimits() const { return upper_; }
  /// rad/s (m/s): each arm joint's speed limit (Panda: the datasheet's; URDF: <limit
  /// velocity>, else kDefaultVelocityLimit).
  const JointVector& velocityLimits() const { return max_velocity_; }
  /// rad/s^2 (m/s^2): each arm joint's acceleration limit (Panda: the datasheet's; URDF:
  /// kDefaultAccelerationLimit).
  const JointVector& accelerationLimits() const { return max_acceleration_; }
  /// True when q has dof() finite values, each within its limits widened by tol.
  bool withinLimits(const JointVector& q, double tol = 1e-9) const;
  /// The robot's base pose in the world.
  const Pose& basePose() const { return spec_.base; }
  /// The parameters the robot was built with.
  const RobotParams& params() const { return params_; }

  /// Forward kinematics: the TCP pose in the world frame (base included). Sets the skeleton to q.
  Pose tcpPose(const JointVector& q);

  /// IK: up to max_solutions distinct solutions within limits, each verified by forward
  /// kinematics (Panda and URDF arms with its chain: closed form with q7 as redundancy
  /// parameter; other URDF arms: damped least squares from seeds near the target and along the
  /// self-motion). Empty when the pose is unreachable; never throws for a valid pose.
  std::vector<JointVector> inverseKinematics(const Pose& tcp_world, std::mt19937_64& rng,
                                             int max_solutions = 8);

  /// The gripper: max opening and finger depth.
  const GripperSpec& gripper() const { return gripper_; }

  /// The finger joints moved by the gripper (the driven ones and their mimic joints); empty for
  /// the built-in Panda, whose fingers are fixed at the maximum opening.
  const std::vector<std::string>& fingerJoints() const { return finger_names_; }
  /// Skeleton DOF index and position of every finger joint for an opening of `width` (m, clamped
  /// to [0, gripper().max_opening]): linear in the driven joints between the limit nearer the
  /// TCP's closing axis (closed) and the other (open); mimic joints follow their multiplier and
  /// offset. Applies to copies of skeleton() too (same DOF indices).
  std::vector<std::pair<std::size_t, double>> fingerPositions(double width) const;
  /// Sets the fingers of skeleton() to `width` (see fingerPositions()).
  void setFingerOpening(double width);
  /// Width of `shape` between the fingers of `grasp` (the extent along the TCP's y axis), at
  /// most gripper().max_opening: the opening the fingers close to while holding it.
  double graspWidth(const Shape& shape, const Pose& grasp) const;
  /// Names of the hand's bodies: the bodies rigidly joined to tcpBody() and every body below
  /// them (fingers included, also where they are siblings of the TCP link). A held object is
  /// not checked against these.
  const std::vector<std::string>& handBodies() const { return hand_bodies_; }

  /// Parallel-jaw grasps of a shape: TCP poses in the object's frame (box: every face, closing
  /// across each width that fits; cylinder: both end faces and around the side; sphere: as its
  /// cube), at the depth that keeps the fingertips fingertip_clearance short of the opposite
  /// face, and along long faces also near both ends (docs/robot.md). Deterministic.
  std::vector<Pose> grasps(const Shape& shape) const;

  /// m: how far the hand reaches beyond the TCP along the approach axis (the fingertips).
  double fingertipReach() const { return tip_reach_; }
  /// m: half the width of the fingers (their extent along the TCP's x) below the palm.
  double fingerHalfWidth() const { return finger_half_width_; }
  /// The lowest world z of the hand (the bodies rigidly attached to tcpBody(), by the bounding
  /// boxes of their collision shapes) with the TCP at `tcp_world`; the arm behind is ignored.
  double handLowestZ(const Pose& tcp_world) const;

  /// The DART skeleton (collision shapes on its body nodes), positioned at the last q set.
  dart::dynamics::SkeletonPtr skeleton() const { return skel_; }
  /// Sets the arm joints of the skeleton (other joints, such as fingers, stay fixed).
  void setPositions(const JointVector& q);
  /// Body node whose frame the held object is attached to (the TCP's parent link).
  dart::dynamics::BodyNode* tcpBody() const { return tcp_body_; }
  /// The TCP relative to tcpBody().
  const Pose& tcpOffset() const { return tcp_offset_; }

  /// A collision filter for checks that include the robot's own skeleton: skips parent/child
  /// bodies (their shapes touch at every joint) and the body pairs the model declares
  /// never-colliding (Panda: link1-link3, whose conservative capsules overlap for |q2| > 1.29
  /// although the real links never touch). Refers to this robot's skeleton only.
  std::shared_ptr<dart::collision::BodyNodeCollisionFilter> selfCollisionFilter() const;
  /// The body pairs the model declares never-colliding (selfCollisionFilter() skips them), for
  /// collision checks with their own filter (the motion planner's scene): the Panda's
  /// link1-link3, a URDF robot's SRDF disable_collisions pairs.
  std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>>
  neverCollidingPairs() const;

  /// Collision primitives of every link at configuration q (for the viewer).
  std::vector<LinkShape> linkShapes(const JointVector& q);

 private:
  void bindSkeleton();
  void measureHand();
  std::vector<JointVector> pandaIk(const Pose& tcp_world, std::mt19937_64& rng, int max_solutions);
  std::vector<JointVector> numericIk(const Pose& tcp_world, std::mt19937_64& rng,
                                     int max_solutions);
  void findFingers();
  void findHand();
  void readSrdf();
  void findChain();

  RobotSpec spec_;
  RobotParams params_;
  GripperSpec gripper_;
  bool panda_ = false;
  dart::dynamics::SkeletonPtr skel_;
  std::vector<std::string> joint_names_;
  std::vector<std::size_t> dof_indices_;  ///< skeleton DOF index of each arm joint
  JointVector lower_, upper_;
  JointVector max_velocity_, max_acceleration_;
  std::string tcp_link_;
  dart::dynamics::BodyNode* tcp_body_ = nullptr;
  Pose tcp_offset_ = Pose::Identity();

  /// A finger DOF: position = closed + s * (open - closed) for the opening fraction s.
  struct Finger {
    std::size_t dof;
    double closed, open;
  };
  std::vector<Finger> fingers_;
  double finger_span_ = 0;  ///< m, the opening at the open limits (0: no fingers)
  std::vector<std::string> finger_names_;
  std::vector<std::string> hand_bodies_;
  std::vector<std::pair<std::string, std::string>> never_colliding_;  ///< by body name

  /// The serial chain of the arm joints to the TCP (the generic IK's kinematics; immutable,
  /// shared by copies).
  std::shared_ptr<const chain::Chain> chain_;
  /// Closed form: a URDF arm whose chain is the Panda's (world -> panda link 0, flange -> TCP).
  bool panda_chain_ = false;
  Pose panda_base_ = Pose::Identity();
  Pose panda_flange_in_tcp_ = Pose::Identity();
  /// Generic IK: random in-limit configurations and their TCP poses, to start from (immutable,
  /// shared by copies).
  std::shared_ptr<const chain::SeedTable> seeds_;
  std::vector<Eigen::Vector3d> hand_corners_;  ///< the hand's bounding-box corners, TCP frame
  double tip_reach_ = 0.0;
  double finger_half_width_ = 0.0;
};

}  // namespace sast
