// SPDX-License-Identifier: BSD-3-Clause
// Robot: finding the hand and its fingers, and measuring them.
#include <algorithm>
#include <cmath>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "sast/core/error.h"
#include "sast/robot/robot.h"

namespace sast {

void Robot::measureHand() {
  // The hand as findHand() found it, its fingers where they are (open: see the constructor).
  std::vector<const dart::dynamics::BodyNode*> hand;
  for (const std::string& name : hand_bodies_) hand.push_back(skel_->getBodyNode(name));
  const Pose tcp_inverse = (tcp_body_->getWorldTransform() * tcp_offset_).inverse();
  hand_corners_.clear();
  tip_reach_ = finger_half_width_ = 0.0;
  std::vector<std::vector<Eigen::Vector3d>> boxes;
  for (const auto* body : hand)
    for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
      const auto& bb = node->getShape()->getBoundingBox();
      const Pose in_tcp = tcp_inverse * node->getWorldTransform();
      std::vector<Eigen::Vector3d> corners;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1 ? bb.getMax() : bb.getMin()).x(),
                                (i & 2 ? bb.getMax() : bb.getMin()).y(),
                                (i & 4 ? bb.getMax() : bb.getMin()).z());
        corners.push_back(in_tcp * c);
      }
      boxes.push_back(corners);
      hand_corners_.insert(hand_corners_.end(), corners.begin(), corners.end());
    }
  for (const Eigen::Vector3d& c : hand_corners_) tip_reach_ = std::max(tip_reach_, c.z());
  // The fingers: what reaches below the palm (beyond finger_depth from the TCP towards it).
  for (const auto& corners : boxes) {
    double deepest = -1e9, widest = 0.0;
    for (const Eigen::Vector3d& c : corners) {
      deepest = std::max(deepest, c.z());
      widest = std::max(widest, std::abs(c.x()));
    }
    if (deepest > -gripper_.finger_depth + 1e-6)
      finger_half_width_ = std::max(finger_half_width_, widest);
  }
}

double Robot::handLowestZ(const Pose& tcp_world) const {
  double lowest = tcp_world.translation().z();
  for (const Eigen::Vector3d& c : hand_corners_) lowest = std::min(lowest, (tcp_world * c).z());
  return lowest;
}

void Robot::findHand() {
  // The hand: the nearest body at or rigidly above the TCP link that carries a finger joint
  // (the TCP body itself without fingers), and everything below it.
  const dart::dynamics::BodyNode* hand = tcp_body_;
  for (const auto* b = tcp_body_; b; b = b->getParentBodyNode()) {
    bool carries = false;
    for (std::size_t j = 0; j < b->getNumChildJoints(); ++j)
      carries = carries || std::count(finger_names_.begin(), finger_names_.end(),
                                      b->getChildJoint(j)->getName()) > 0;
    if (carries) {
      hand = b;
      break;
    }
    if (b->getParentJoint()->getNumDofs() > 0) break;
  }
  std::vector<const dart::dynamics::BodyNode*> open{hand};
  hand_bodies_.clear();
  while (!open.empty()) {
    const auto* b = open.back();
    open.pop_back();
    hand_bodies_.push_back(b->getName());
    for (std::size_t c = 0; c < b->getNumChildBodyNodes(); ++c)
      open.push_back(b->getChildBodyNode(c));
  }
}

namespace {

// A point that moves with `body`: the mean of its collision shapes' bounding-box centres (its
// origin without shapes), in the world.
Eigen::Vector3d bodyPoint(const dart::dynamics::BodyNode* body) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
    sum += node->getWorldTransform() * node->getShape()->getBoundingBox().computeCenter();
    ++n;
  }
  return n ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(body->getWorldTransform().translation());
}

}  // namespace

void Robot::findFingers() {
  const auto isArm = [&](const dart::dynamics::Joint* j) {
    return std::count(spec_.arm_joints.begin(), spec_.arm_joints.end(), j->getName()) > 0;
  };
  std::vector<const dart::dynamics::Joint*> driven;
  for (std::size_t i = 0; i < spec_.fingers.size(); ++i) {
    const std::string key = spec_.urdf + ": robot.fingers[" + std::to_string(i) + "]: ";
    const auto* j = skel_->getJoint(spec_.fingers[i]);
    if (!j) throw InputError(key + "no joint '" + spec_.fingers[i] + "'");
    if (j->getNumDofs() != 1 || isArm(j))
      throw InputError(key + "joint '" + j->getName() +
                       "' is not a revolute or prismatic joint outside arm_joints");
    driven.push_back(j);
  }
  if (spec_.fingers.empty()) {
    // Found automatically: the movable joints that are not arm joints, below the nearest body
    // at or rigidly above the TCP link that has any (Panda: the hand, whose child the TCP link
    // panda_grasptarget is, beside the fingers).
    for (const auto* b = tcp_body_; b && driven.empty(); b = b->getParentBodyNode()) {
      for (std::size_t c = 0; c < b->getNumChildJoints(); ++c) {
        const auto* j = b->getChildJoint(c);
        if (j->getNumDofs() == 1 && !isArm(j)) driven.push_back(j);
      }
      if (b->getParentJoint()->getNumDofs() > 0) break;
    }
  }
  // A mimic joint follows its driver: drop mimics from the driven set, add every mimic joint of
  // a driven one.
  const auto mimics = [](const dart::dynamics::Joint* j) {
    return j->getActuatorType() == dart::dynamics::Joint::MIMIC && j->getMimicJoint();
  };
  std::vector<const dart::dynamics::Joint*> all;
  for (const auto* j : driven)
    if (!mimics(j)) all.push_back(j);
  const std::size_t n_driven = all.size();
  for (std::size_t i = 0; i < skel_->getNumJoints(); ++i) {
    const auto* j = skel_->getJoint(i);
    if (j->getNumDofs() == 1 && mimics(j) &&
        std::count(all.begin(), all.begin() + n_driven, j->getMimicJoint()))
      all.push_back(j);
  }
  // Closed: the limit of each driven joint at which its finger is nearer the TCP's closing (y)
  // axis... measured as the finger's offset along y; the opening is the sum of the fingers'
  // travel along y from closed to open.
  const auto limits = [&](const dart::dynamics::Joint* j) {
    const auto* d = j->getDof(0);
    if (!std::isfinite(d->getPositionLowerLimit()) || !std::isfinite(d->getPositionUpperLimit()))
      throw InputError(spec_.urdf + ": finger joint '" + j->getName() + "' needs finite limits");
    return std::make_pair(d->getPositionLowerLimit(), d->getPositionUpperLimit());
  };
  const auto offsetAlongY = [&](const dart::dynamics::Joint* j) {
    const Pose tcp = tcp_body_->getWorldTransform() * tcp_offset_;
    return (tcp.inverse() * bodyPoint(j->getChildBodyNode())).y();
  };
  fingers_.clear();
  finger_names_.clear();
  for (std::size_t i = 0; i < n_driven; ++i) {
    auto* d = skel_->getDof(all[i]->getDof(0)->getIndexInSkeleton());
    const auto [lo, hi] = limits(all[i]);
    d->setPosition(lo);
    const double y_lo = offsetAlongY(all[i]);
    d->setPosition(hi);
    const double y_hi = offsetAlongY(all[i]);
    const bool lo_closed = std::abs(y_lo) <= std::abs(y_hi);
    fingers_.push_back({d->getIndexInSkeleton(), lo_closed ? lo : hi, lo_closed ? hi : lo});
    finger_names_.push_back(all[i]->getName());
  }
  for (std::size_t i = n_driven; i < all.size(); ++i) {
    const auto* j = all[i];
    std::size_t k = 0;
    while (all[k] != j->getMimicJoint()) ++k;
    const double m = j->getMimicMultiplier(), o = j->getMimicOffset();
    limits(j);
    fingers_.push_back(
        {j->getDof(0)->getIndexInSkeleton(), m * fingers_[k].closed + o, m * fingers_[k].open + o});
    finger_names_.push_back(j->getName());
  }
  // The opening the limits give: the fingers' travel along y from closed to open.
  const auto place = [&](double s) {
    for (const Finger& f : fingers_) skel_->setPosition(f.dof, f.closed + s * (f.open - f.closed));
  };
  double span = 0;
  std::vector<double> closed_y;
  place(0);
  for (const auto* j : all) closed_y.push_back(offsetAlongY(j));
  place(1);
  for (std::size_t i = 0; i < all.size(); ++i) span += std::abs(offsetAlongY(all[i]) - closed_y[i]);
  finger_span_ = span;
  if (!(gripper_.max_opening > 0))
    gripper_.max_opening = span > 0 ? span : GripperSpec{}.max_opening;
}

std::vector<std::pair<std::size_t, double>> Robot::fingerPositions(double width) const {
  std::vector<std::pair<std::size_t, double>> out;
  const double s = finger_span_ > 0 ? std::clamp(width / finger_span_, 0.0, 1.0) : 1.0;
  for (const Finger& f : fingers_) out.emplace_back(f.dof, f.closed + s * (f.open - f.closed));
  return out;
}

void Robot::setFingerOpening(double width) {
  for (const auto& [dof, value] : fingerPositions(width)) skel_->setPosition(dof, value);
}

}  // namespace sast
