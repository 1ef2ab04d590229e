// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/robot.h"

#include <algorithm>
#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>

#include "sast/core/error.h"
#include "sast/robot/chain.h"
#include "sast/robot/panda.h"
#include "sast/robot/robot_urdf.h"

namespace sast {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Computes every shape's lazily cached values now, so that skeleton copies sharing the
// (immutable) shapes only ever read them from their threads.
void warmShapes(const dart::dynamics::SkeletonPtr& skel) {
  for (std::size_t b = 0; b < skel->getNumBodyNodes(); ++b)
    for (auto* node : skel->getBodyNode(b)->getShapeNodes()) {
      node->getShape()->getBoundingBox();
      node->getShape()->getVolume();
    }
}

}  // namespace

Robot::Robot(const RobotSpec& spec, RobotParams params) : spec_(spec), params_(params) {
  if (spec.model == "panda") {
    panda_ = true;
    gripper_ = panda::gripper();
    skel_ = panda::makeSkeleton(spec.base);
    tcp_link_ = panda::kTcpLink;
    tcp_offset_ = panda::tcpInHand();
    for (int i = 0; i < panda::kDof; ++i)
      spec_.arm_joints.push_back("panda_joint" + std::to_string(i + 1));
    never_colliding_ = {{"panda_link1", "panda_link3"}};
    panda_chain_ = true;
    panda_base_ = spec.base;
    panda_flange_in_tcp_ = panda::flangeInTcp();
  } else if (!spec.model.empty()) {
    throw InputError("robot.model: unknown built-in model '" + spec.model + "' (known: panda)");
  } else {
    if (spec.urdf.empty()) throw InputError("robot: give a built-in model or a urdf file");
    skel_ = robot_detail::loadUrdf(spec);
    gripper_ = spec.gripper.value_or(GripperSpec{0.0, GripperSpec{}.finger_depth});
    tcp_link_ = spec.tcp_link;
    tcp_offset_ = spec.tcp_offset;
    robot_detail::checkUrdfArm(*skel_, spec);
    // Joints that are not planned rest at 0, or their limit nearest to 0 (fingers: open, below).
    for (std::size_t i = 0; i < skel_->getNumDofs(); ++i) {
      auto* dof = skel_->getDof(i);
      dof->setPosition(std::clamp(0.0, dof->getPositionLowerLimit(), dof->getPositionUpperLimit()));
    }
  }
  warmShapes(skel_);
  bindSkeleton();
  // DART's BodyNodeCollisionFilter skips a skeleton's own pairs unless this is on.
  skel_->enableSelfCollisionCheck();
  joint_names_ = spec_.arm_joints;
  lower_.resize(dof());
  upper_.resize(dof());
  max_velocity_.resize(dof());
  max_acceleration_.resize(dof());
  for (std::size_t i = 0; i < dof(); ++i) {
    const auto* d = skel_->getDof(dof_indices_[i]);
    // DART reads <limit velocity> as the DOF's velocity limits; a missing one is 0 or infinite.
    const double v = d->getVelocityUpperLimit();
    max_velocity_[i] = panda_                      ? panda::kMaxVelocity[i]
                       : std::isfinite(v) && v > 0 ? v
                                                   : kDefaultVelocityLimit;
    max_acceleration_[i] = panda_ ? panda::kMaxAcceleration[i] : kDefaultAccelerationLimit;
    const bool revolute = d->getJoint()->getType() == "RevoluteJoint";
    const double bound = revolute ? kPi : 1.0;
    lower_[i] = std::isfinite(d->getPositionLowerLimit()) ? d->getPositionLowerLimit() : -bound;
    upper_[i] = std::isfinite(d->getPositionUpperLimit()) ? d->getPositionUpperLimit() : bound;
    if (!(lower_[i] <= upper_[i]))
      throw InputError(spec.urdf + ": joint '" + joint_names_[i] + "': lower limit above upper");
  }
  if (!spec.start.empty() && spec.start.size() != dof())
    throw InputError("robot.start: expected " + std::to_string(dof()) + " joint values, got " +
                     std::to_string(spec.start.size()));
  if (!panda_) {
    findFingers();
    readSrdf();
    findChain();
    if (!panda_chain_)
      seeds_ = std::make_shared<chain::SeedTable>(*chain_, lower_, upper_, params_.ik_seed_table);
  }
  findHand();
  measureHand();
  setFingerOpening(gripper_.max_opening);
}

Robot::Robot(const Robot& other)
    : spec_(other.spec_),
      params_(other.params_),
      gripper_(other.gripper_),
      panda_(other.panda_),
      skel_(other.skel_->cloneSkeleton()),
      joint_names_(other.joint_names_),
      lower_(other.lower_),
      upper_(other.upper_),
      max_velocity_(other.max_velocity_),
      max_acceleration_(other.max_acceleration_),
      tcp_link_(other.tcp_link_),
      tcp_offset_(other.tcp_offset_),
      fingers_(other.fingers_),
      finger_span_(other.finger_span_),
      finger_names_(other.finger_names_),
      hand_bodies_(other.hand_bodies_),
      never_colliding_(other.never_colliding_),
      chain_(other.chain_),
      panda_chain_(other.panda_chain_),
      panda_base_(other.panda_base_),
      panda_flange_in_tcp_(other.panda_flange_in_tcp_),
      seeds_(other.seeds_),
      hand_corners_(other.hand_corners_),
      tip_reach_(other.tip_reach_),
      finger_half_width_(other.finger_half_width_) {
  bindSkeleton();
}

Robot& Robot::operator=(const Robot& other) {
  if (this != &other) *this = Robot(other);
  return *this;
}

Robot::Robot(Robot&&) noexcept = default;
Robot& Robot::operator=(Robot&&) noexcept = default;
Robot::~Robot() = default;

void Robot::bindSkeleton() {
  tcp_body_ = skel_->getBodyNode(tcp_link_);
  dof_indices_.clear();
  for (const auto& name : spec_.arm_joints)
    dof_indices_.push_back(skel_->getJoint(name)->getDof(0)->getIndexInSkeleton());
}

bool Robot::withinLimits(const JointVector& q, double tol) const {
  if (static_cast<std::size_t>(q.size()) != dof()) return false;
  for (std::size_t i = 0; i < dof(); ++i)
    if (!std::isfinite(q[i]) || q[i] < lower_[i] - tol || q[i] > upper_[i] + tol) return false;
  return true;
}

void Robot::setPositions(const JointVector& q) {
  if (static_cast<std::size_t>(q.size()) != dof())
    throw InputError("joint vector has " + std::to_string(q.size()) + " values, the robot has " +
                     std::to_string(dof()) + " arm joints");
  for (std::size_t i = 0; i < dof(); ++i) skel_->setPosition(dof_indices_[i], q[i]);
}

Pose Robot::tcpPose(const JointVector& q) {
  setPositions(q);
  return tcp_body_->getWorldTransform() * tcp_offset_;
}

std::vector<LinkShape> Robot::linkShapes(const JointVector& q) {
  setPositions(q);
  std::vector<LinkShape> out;
  for (std::size_t b = 0; b < skel_->getNumBodyNodes(); ++b) {
    const auto* body = skel_->getBodyNode(b);
    for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
      LinkShape s;
      s.link = body->getName();
      s.pose = node->getWorldTransform();
      const auto* shape = node->getShape().get();
      if (const auto* box = dynamic_cast<const dart::dynamics::BoxShape*>(shape)) {
        s.kind = LinkShape::Box;
        s.size = box->getSize();
      } else if (const auto* sphere = dynamic_cast<const dart::dynamics::SphereShape*>(shape)) {
        s.kind = LinkShape::Sphere;
        s.radius = sphere->getRadius();
      } else if (const auto* cyl = dynamic_cast<const dart::dynamics::CylinderShape*>(shape)) {
        s.kind = LinkShape::Cylinder;
        s.radius = cyl->getRadius();
        s.length = cyl->getHeight();
      } else if (const auto* cap = dynamic_cast<const dart::dynamics::CapsuleShape*>(shape)) {
        s.kind = LinkShape::Capsule;
        s.radius = cap->getRadius();
        s.length = cap->getHeight();
      } else {  // meshes and other shapes: their bounding box
        const auto& bb = shape->getBoundingBox();
        s.kind = LinkShape::Box;
        s.size = bb.computeFullExtents();
        s.pose = s.pose * Eigen::Translation3d(bb.computeCenter());
      }
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace sast
