// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/capsules.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <unordered_map>

#include "sast/core/error.h"

namespace sast {
namespace {

// Most capsules side by side that cover one flat box.
constexpr int kMaxBoxCapsules = 4;

// Capsules containing the box of full extents `size` centred at `centre` with axes `frame`.
void boxCapsules(const Pose& frame, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                 std::vector<Capsule>& out) {
  const Eigen::Vector3d half = size / 2;
  int axes[3] = {0, 1, 2};  // longest, middle, shortest half extent
  std::sort(axes, axes + 3, [&](int i, int j) { return half[i] > half[j]; });
  const double a = half[axes[0]], b = half[axes[1]], c = half[axes[2]];
  // n capsules along the longest axis, side by side along the middle one, each covering a
  // strip of half width b / n: radius sqrt((b/n)^2 + c^2).
  const int n = std::clamp(static_cast<int>(std::round(b / std::max(c, 1e-9))), 1, kMaxBoxCapsules);
  const double strip = b / n;
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d mid = centre, along = Eigen::Vector3d::Zero();
    mid[axes[1]] += -b + strip * (2 * k + 1);
    along[axes[0]] = a;
    out.push_back({frame * (mid - along), frame * (mid + along), std::hypot(strip, c)});
  }
}

// Capsules containing one collision shape, in the body's frame (`at`: the shape's pose in it).
void shapeCapsules(const dart::dynamics::Shape& shape, const Pose& at, std::vector<Capsule>& out) {
  const Eigen::Vector3d z(0, 0, 1);
  if (const auto* cap = dynamic_cast<const dart::dynamics::CapsuleShape*>(&shape)) {
    out.push_back(
        {at * (-cap->getHeight() / 2 * z), at * (cap->getHeight() / 2 * z), cap->getRadius()});
  } else if (const auto* sphere = dynamic_cast<const dart::dynamics::SphereShape*>(&shape)) {
    out.push_back({at.translation(), at.translation(), sphere->getRadius()});
  } else if (const auto* cyl = dynamic_cast<const dart::dynamics::CylinderShape*>(&shape)) {
    out.push_back(
        {at * (-cyl->getHeight() / 2 * z), at * (cyl->getHeight() / 2 * z), cyl->getRadius()});
  } else if (const auto* box = dynamic_cast<const dart::dynamics::BoxShape*>(&shape)) {
    boxCapsules(at, Eigen::Vector3d::Zero(), box->getSize(), out);
  } else {  // meshes and others: their bounding box
    const auto& bb = shape.getBoundingBox();
    boxCapsules(at, bb.computeCenter(), bb.computeFullExtents(), out);
  }
}

}  // namespace

CapsuleModel::CapsuleModel(const Robot& robot) : dof_(robot.dof()) {
  const dart::dynamics::SkeletonPtr skel = robot.skeleton();
  std::unordered_map<const dart::dynamics::Joint*, int> arm, finger;
  for (std::size_t i = 0; i < robot.dof(); ++i)
    arm[skel->getJoint(robot.jointNames()[i])] = static_cast<int>(i);
  for (const std::string& name : robot.fingerJoints()) {
    const dart::dynamics::Joint* joint = skel->getJoint(name);
    finger[joint] = static_cast<int>(fingers_.size());
    fingers_.push_back(joint->getPosition(0));
    finger_dofs_.push_back(joint->getDof(0)->getIndexInSkeleton());
  }
  const std::size_t n = skel->getNumBodyNodes();
  std::vector<Pose> part_world;  // each frame at the skeleton's current configuration
  std::vector<int> frame_of;     // of each body
  int rigid_parts = 0;
  for (std::size_t i = 0; i < n; ++i) {  // DART orders body nodes parents first
    const dart::dynamics::BodyNode* body = skel->getBodyNode(i);
    const dart::dynamics::BodyNode* parent = body->getParentBodyNode();
    const dart::dynamics::Joint* joint = body->getParentJoint();
    Body entry;
    entry.name = body->getName();
    entry.parent = parent ? static_cast<int>(parent->getIndexInSkeleton()) : -1;
    const auto it = arm.find(joint);
    const auto fit = finger.find(joint);
    entry.part = parent && it == arm.end() ? bodies_[entry.parent].part : rigid_parts++;
    if (parent && it == arm.end() && fit == finger.end()) {
      frame_of.push_back(frame_of[entry.parent]);
    } else {
      Part part;
      frame_of.push_back(static_cast<int>(parts_.size()));
      if (!parent) {  // the root: fixed where the robot is mounted (its base pose)
        part.fixed = body->getWorldTransform();
        part_world.push_back(part.fixed);
      } else {
        part.parent = frame_of[entry.parent];
        if (it != arm.end())
          part.joint = it->second;
        else
          part.finger = fit->second;
        const Pose joint_frame =
            parent->getWorldTransform() * joint->getTransformFromParentBodyNode();
        part.fixed = part_world[part.parent].inverse() * joint_frame;
        Pose motion = Pose::Identity();
        const double q = joint->getPosition(0);
        if (const auto* r = dynamic_cast<const dart::dynamics::RevoluteJoint*>(joint)) {
          part.axis = r->getAxis().normalized();
          motion.linear() = Eigen::AngleAxisd(q, part.axis).toRotationMatrix();
        } else if (const auto* p = dynamic_cast<const dart::dynamics::PrismaticJoint*>(joint)) {
          part.prismatic = true;
          part.axis = p->getAxis().normalized();
          part.travel = std::max(std::abs(p->getPositionLowerLimit(0)),
                                 std::abs(p->getPositionUpperLimit(0)));
          motion.translation() = q * part.axis;
        } else {
          throw InputError("robot: joint '" + joint->getName() +
                           "' is neither revolute nor prismatic (capsule model)");
        }
        part_world.push_back(joint_frame * motion);
      }
      parts_.push_back(part);
    }
    const int frame = frame_of.back();
    const Pose in_part = part_world[frame].inverse() * body->getWorldTransform();
    if (body == robot.tcpBody()) {
      tcp_body_ = static_cast<int>(i);
      tcp_frame_ = frame;
      tcp_in_part_ = in_part;
    }
    for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
      shapeCapsules(*node->getShape(), in_part * node->getRelativeTransform(), capsules_);
      capsule_part_.resize(capsules_.size(), frame);
      capsule_body_.resize(capsules_.size(), static_cast<int>(i));
    }
    bodies_.push_back(entry);
  }
  for (Body& b : bodies_) b.in_hand = b.part == bodies_[tcp_body_].part;
}

void CapsuleModel::setFingers(const std::vector<std::pair<std::size_t, double>>& positions) {
  for (const auto& [dof, value] : positions)
    for (std::size_t k = 0; k < finger_dofs_.size(); ++k)
      if (finger_dofs_[k] == dof) fingers_[k] = value;
}

void CapsuleModel::partFrames(const JointVector& q, std::vector<Eigen::Matrix3d>& rot,
                              std::vector<Eigen::Vector3d>& pos) const {
  rot.resize(parts_.size());
  pos.resize(parts_.size());
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const Part& part = parts_[p];
    if (part.parent < 0) {
      rot[p] = part.fixed.linear();
      pos[p] = part.fixed.translation();
      continue;
    }
    Eigen::Matrix3d r = rot[part.parent] * part.fixed.linear();
    Eigen::Vector3d t = rot[part.parent] * part.fixed.translation() + pos[part.parent];
    const double v = part.finger >= 0 ? fingers_[part.finger] : q[part.joint];
    if (part.prismatic) {
      t += r * (v * part.axis);
    } else if (part.axis.z() == 1.0) {  // the common case: about z
      const double c = std::cos(v), s = std::sin(v);
      const Eigen::Vector3d x = r.col(0), y = r.col(1);
      r.col(0) = c * x + s * y;
      r.col(1) = c * y - s * x;
    } else {
      r = r * Eigen::AngleAxisd(v, part.axis).toRotationMatrix();
    }
    rot[p] = r;
    pos[p] = t;
  }
}

Pose CapsuleModel::tcpFrom(const std::vector<Eigen::Matrix3d>& rot,
                           const std::vector<Eigen::Vector3d>& pos, const Pose& tcp_offset) const {
  const int tp = tcp_frame_;
  Pose part = Pose::Identity();
  part.linear() = rot[tp];
  part.translation() = pos[tp];
  return part * tcp_in_part_ * tcp_offset;
}

Pose CapsuleModel::tcpPose(const JointVector& q, const Pose& tcp_offset) const {
  thread_local std::vector<Eigen::Matrix3d> rot;
  thread_local std::vector<Eigen::Vector3d> pos;
  partFrames(q, rot, pos);
  return tcpFrom(rot, pos, tcp_offset);
}

Eigen::MatrixXd CapsuleModel::tcpJacobian(const JointVector& q, const Pose& tcp_offset,
                                          Pose& tcp) const {
  thread_local std::vector<Eigen::Matrix3d> rot;
  thread_local std::vector<Eigen::Vector3d> pos;
  partFrames(q, rot, pos);
  tcp = tcpFrom(rot, pos, tcp_offset);
  const int tp = tcp_frame_;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(6, q.size());
  for (int p = tp; p >= 0 && parts_[p].parent >= 0; p = parts_[p].parent) {
    if (parts_[p].joint < 0) continue;  // a finger joint (a TCP on a finger)
    const Eigen::Vector3d axis = rot[p] * parts_[p].axis;
    if (parts_[p].prismatic) {
      j.col(parts_[p].joint).tail<3>() = axis;
    } else {
      j.col(parts_[p].joint).head<3>() = axis;
      j.col(parts_[p].joint).tail<3>() = axis.cross(tcp.translation() - pos[p]);
    }
  }
  return j;
}

std::vector<double> CapsuleModel::pointSpeeds(const Pose& tcp_offset, double radius) const {
  std::vector<double> speeds(dof_, 0.0);
  // From the TCP towards the root: `chain` is the longest the TCP can be from the current frame.
  double chain = (tcp_in_part_ * tcp_offset).translation().norm();
  for (int p = tcp_frame_; p >= 0 && parts_[p].parent >= 0; p = parts_[p].parent) {
    const Part& part = parts_[p];
    if (part.joint >= 0) speeds[part.joint] = part.prismatic ? 1.0 : chain + radius;
    if (part.prismatic) chain += part.travel;
    chain += part.fixed.translation().norm();
  }
  return speeds;
}

void CapsuleModel::pose(const JointVector& q, std::vector<Capsule>& out, Pose& tcp_body) const {
  thread_local std::vector<Eigen::Matrix3d> rot;
  thread_local std::vector<Eigen::Vector3d> pos;
  partFrames(q, rot, pos);
  out.resize(capsules_.size());
  for (std::size_t k = 0; k < capsules_.size(); ++k) {
    const int p = capsule_part_[k];
    out[k].a = rot[p] * capsules_[k].a + pos[p];
    out[k].b = rot[p] * capsules_[k].b + pos[p];
    out[k].radius = capsules_[k].radius;
  }
  tcp_body = tcpFrom(rot, pos, Pose::Identity());
}

JointVector randomConfiguration(const Robot& robot, std::mt19937_64& rng) {
  JointVector q(robot.dof());
  for (std::size_t i = 0; i < robot.dof(); ++i)
    q[i] =
        std::uniform_real_distribution<double>(robot.lowerLimits()[i], robot.upperLimits()[i])(rng);
  return q;
}

}  // namespace sast
