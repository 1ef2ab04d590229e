// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/robot.h"

#include <algorithm>
#include <cmath>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <fstream>

#include "sast/core/error.h"
#include "sast/robot/panda.h"

namespace sast {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string listNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Loads spec.urdf through DART's URDF loader with a fixed root, placed at spec.base.
dart::dynamics::SkeletonPtr loadUrdf(const RobotSpec& spec) {
  const std::string& path = spec.urdf;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !std::ifstream(path).good())
    throw InputError("robot.urdf: cannot read URDF file '" + path + "'");
  dart::utils::DartLoader::Options options;
  options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
  dart::utils::DartLoader loader(options);
  const std::string abs = std::filesystem::absolute(path).lexically_normal().string();
  dart::dynamics::SkeletonPtr skel = loader.parseSkeleton(dart::common::Uri::createFromPath(abs));
  if (!skel) throw InputError(path + ": not a URDF robot DART can load (see the messages above)");
  dart::dynamics::Joint* root = skel->getRootJoint();
  root->setTransformFromParentBodyNode(spec.base * root->getTransformFromParentBodyNode());
  return skel;
}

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
  } else if (!spec.model.empty()) {
    throw InputError("robot.model: unknown built-in model '" + spec.model + "' (known: panda)");
  } else {
    if (spec.urdf.empty()) throw InputError("robot: give a built-in model or a urdf file");
    skel_ = loadUrdf(spec);
    gripper_ = spec.gripper.value_or(GripperSpec{});
    tcp_link_ = spec.tcp_link;
    tcp_offset_ = spec.tcp_offset;
    if (!skel_->getBodyNode(tcp_link_)) {
      std::vector<std::string> links;
      for (std::size_t b = 0; b < skel_->getNumBodyNodes(); ++b)
        links.push_back(skel_->getBodyNode(b)->getName());
      throw InputError(spec.urdf + ": robot.tcp_link: no link '" + tcp_link_ +
                       "' (links: " + listNames(links) + ")");
    }
    if (spec.arm_joints.empty())
      throw InputError(spec.urdf + ": robot.arm_joints: must not be empty");
    for (std::size_t i = 0; i < spec.arm_joints.size(); ++i) {
      const std::string& name = spec.arm_joints[i];
      const std::string key = spec.urdf + ": robot.arm_joints[" + std::to_string(i) + "]: ";
      const dart::dynamics::Joint* joint = skel_->getJoint(name);
      if (!joint) {
        std::vector<std::string> joints;
        for (std::size_t j = 0; j < skel_->getNumJoints(); ++j)
          if (skel_->getJoint(j)->getNumDofs() == 1)
            joints.push_back(skel_->getJoint(j)->getName());
        throw InputError(key + "no joint '" + name + "' (movable joints: " + listNames(joints) +
                         ")");
      }
      if (joint->getNumDofs() != 1)
        throw InputError(key + "joint '" + name + "' is not a revolute or prismatic joint");
      if (std::count(spec.arm_joints.begin(), spec.arm_joints.end(), name) > 1)
        throw InputError(key + "joint '" + name + "' is listed twice");
    }
    // Joints that are not planned (fingers, ...) rest at 0, or their limit nearest to 0.
    for (std::size_t i = 0; i < skel_->getNumDofs(); ++i) {
      auto* dof = skel_->getDof(i);
      dof->setPosition(std::clamp(0.0, dof->getPositionLowerLimit(), dof->getPositionUpperLimit()));
    }
  }
  warmShapes(skel_);
  // DART's BodyNodeCollisionFilter skips a skeleton's own pairs unless this is on.
  skel_->enableSelfCollisionCheck();
  bindSkeleton();
  joint_names_ = spec_.arm_joints;
  lower_.resize(dof());
  upper_.resize(dof());
  for (std::size_t i = 0; i < dof(); ++i) {
    const auto* d = skel_->getDof(dof_indices_[i]);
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
      tcp_link_(other.tcp_link_),
      tcp_offset_(other.tcp_offset_) {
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

std::shared_ptr<dart::collision::BodyNodeCollisionFilter> Robot::selfCollisionFilter() const {
  auto filter = std::make_shared<dart::collision::BodyNodeCollisionFilter>();
  for (std::size_t b = 1; b < skel_->getNumBodyNodes(); ++b) {
    const auto* body = skel_->getBodyNode(b);
    if (body->getParentBodyNode())
      filter->addBodyNodePairToBlackList(body, body->getParentBodyNode());
  }
  for (const auto& [a, b] : neverCollidingPairs()) filter->addBodyNodePairToBlackList(a, b);
  return filter;
}

std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>>
Robot::neverCollidingPairs() const {
  if (!panda_) return {};
  return {{skel_->getBodyNode("panda_link1"), skel_->getBodyNode("panda_link3")}};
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

std::vector<JointVector> Robot::inverseKinematics(const Pose& tcp_world, std::mt19937_64& rng,
                                                  int max_solutions) {
  if (max_solutions <= 0 || !tcp_world.matrix().allFinite()) return {};
  return panda_ ? pandaIk(tcp_world, rng, max_solutions) : numericIk(tcp_world, rng, max_solutions);
}

namespace {

// Adds q to `solutions` when it is within limits, reaches `target` within the tolerance (checked
// by the robot's forward kinematics), and differs from every solution found so far.
bool acceptSolution(Robot& robot, const JointVector& q, const Pose& target,
                    std::vector<JointVector>& solutions) {
  const RobotParams& p = robot.params();
  if (!robot.withinLimits(q)) return false;
  const Pose t = robot.tcpPose(q);
  if ((t.translation() - target.translation()).norm() > p.ik_tolerance ||
      rotationAngle(t, target) > p.ik_tolerance)
    return false;
  for (const auto& s : solutions)
    if ((s - q).cwiseAbs().maxCoeff() < p.ik_distinct) return false;
  solutions.push_back(q);
  return true;
}

}  // namespace

std::vector<JointVector> Robot::pandaIk(const Pose& tcp_world, std::mt19937_64& rng,
                                        int max_solutions) {
  const Pose flange = spec_.base.inverse() * tcp_world * panda::flangeInTcp();
  const int n = std::max(1, params_.panda_q7_samples);
  std::vector<int> bins(n);
  for (int i = 0; i < n; ++i) bins[i] = i;
  std::shuffle(bins.begin(), bins.end(), rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double lo = panda::kLower[6], span = panda::kUpper[6] - panda::kLower[6];
  std::vector<JointVector> solutions;
  for (int bin : bins) {
    const double q7 = lo + span * (bin + unit(rng)) / n;
    for (const auto& q : panda::flangeIk(flange, q7)) {
      acceptSolution(*this, q, tcp_world, solutions);
      if (static_cast<int>(solutions.size()) >= max_solutions) return solutions;
    }
  }
  return solutions;
}

std::vector<JointVector> Robot::numericIk(const Pose& tcp_world, std::mt19937_64& rng,
                                          int max_solutions) {
  // Damped least squares on the 6-D pose error (world frame: angular, then linear, as DART's
  // Jacobians), clamped to the joint limits, from random starts.
  constexpr double kDamping = 1e-2;  // lambda of (J J^T + lambda^2 I)
  constexpr double kMaxStep = 0.3;   // rad (or m) per iteration, largest joint change
  const double converged = params_.ik_tolerance * 1e-2;
  std::vector<JointVector> solutions;
  const Eigen::Vector3d offset = tcp_offset_.translation();
  for (int restart = 0; restart < params_.ik_restarts; ++restart) {
    JointVector q(dof());
    for (std::size_t i = 0; i < dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(lower_[i], upper_[i])(rng);
    for (int it = 0; it < params_.ik_iterations; ++it) {
      const Pose t = tcpPose(q);
      Eigen::Matrix<double, 6, 1> e;
      const Eigen::AngleAxisd rot_error(tcp_world.linear() * t.linear().transpose());
      e.head<3>() = rot_error.angle() * rot_error.axis();
      e.tail<3>() = tcp_world.translation() - t.translation();
      if (e.head<3>().norm() < converged && e.tail<3>().norm() < converged) break;
      const dart::math::Jacobian full = skel_->getWorldJacobian(tcp_body_, offset);
      Eigen::MatrixXd j(6, dof());
      for (std::size_t i = 0; i < dof(); ++i) j.col(i) = full.col(dof_indices_[i]);
      const Eigen::Matrix<double, 6, 6> jjt =
          j * j.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
      JointVector dq = j.transpose() * jjt.ldlt().solve(e);
      const double biggest = dq.cwiseAbs().maxCoeff();
      if (biggest > kMaxStep) dq *= kMaxStep / biggest;
      q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    }
    acceptSolution(*this, q, tcp_world, solutions);
    if (static_cast<int>(solutions.size()) >= max_solutions) break;
  }
  return solutions;
}

}  // namespace sast
