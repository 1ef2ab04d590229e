// SPDX-License-Identifier: BSD-3-Clause
// Robot: inverse kinematics, the Panda's closed form or the generic numeric IK of a chain.
#include <algorithm>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "sast/core/error.h"
#include "sast/robot/chain.h"
#include "sast/robot/panda.h"
#include "sast/robot/robot.h"

namespace sast {

std::vector<JointVector> Robot::inverseKinematics(const Pose& tcp_world, std::mt19937_64& rng,
                                                  int max_solutions) {
  if (max_solutions <= 0 || !tcp_world.matrix().allFinite()) return {};
  return panda_chain_ ? pandaIk(tcp_world, rng, max_solutions)
                      : numericIk(tcp_world, rng, max_solutions);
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
  const Pose flange = panda_base_.inverse() * tcp_world * panda_flange_in_tcp_;
  const int n = std::max(1, params_.panda_q7_samples);
  std::vector<int> bins(n);
  for (int i = 0; i < n; ++i) bins[i] = i;
  std::shuffle(bins.begin(), bins.end(), rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double lo = lower_[6], span = upper_[6] - lower_[6];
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

void Robot::findChain() {
  // The arm joints on the path from the TCP body up to the root, base to tip; the joints between
  // them are fixed or not planned (at rest where the constructor left them).
  std::vector<const dart::dynamics::Joint*> path;
  for (const auto* b = tcp_body_; b; b = b->getParentBodyNode())
    if (std::count(spec_.arm_joints.begin(), spec_.arm_joints.end(),
                   b->getParentJoint()->getName()))
      path.insert(path.begin(), b->getParentJoint());
  auto chain = std::make_shared<chain::Chain>();
  chain->dof = dof();
  // The fixed transforms between consecutive joints, from the skeleton at its current
  // configuration (the bodies between are moved by no arm joint).
  Pose previous = Pose::Identity();  // frame after the previous joint's motion, in the world
  for (const auto* j : path) {
    const auto* parent = j->getParentBodyNode();
    const Pose joint_world = (parent ? parent->getWorldTransform() : Pose::Identity()) *
                             j->getTransformFromParentBodyNode();
    const std::size_t index =
        std::find(spec_.arm_joints.begin(), spec_.arm_joints.end(), j->getName()) -
        spec_.arm_joints.begin();
    // URDF's movable 1-DOF joints are revolute (continuous too) or prismatic in DART.
    const auto* prismatic = dynamic_cast<const dart::dynamics::PrismaticJoint*>(j);
    const auto* revolute = dynamic_cast<const dart::dynamics::RevoluteJoint*>(j);
    if (!prismatic && !revolute)
      throw InputError(spec_.urdf + ": joint '" + j->getName() +
                       "' is neither revolute nor prismatic");
    chain->joints.emplace_back(Pose(previous.inverse() * joint_world),
                               prismatic ? prismatic->getAxis() : revolute->getAxis(),
                               prismatic != nullptr, index);
    previous = j->getChildBodyNode()->getWorldTransform() * j->getTransformFromChildBodyNode();
  }
  chain->tcp = previous.inverse() * tcp_body_->getWorldTransform() * tcp_offset_;
  chain_ = chain;
  // Closed form: 7 revolute joints in arm_joints order with the Panda's joint origins and axes.
  panda_chain_ = false;
  if (!params_.closed_form_ik || dof() != static_cast<std::size_t>(panda::kDof) ||
      chain->joints.size() != dof())
    return;
  for (std::size_t k = 0; k < dof(); ++k) {
    const chain::Joint& c = chain->joints[k];
    if (c.prismatic || c.index != k || !c.axis.isApprox(Eigen::Vector3d::UnitZ())) return;
    if (k > 0 && !approxEqual(c.before, panda::jointOrigin(static_cast<int>(k)), 1e-9)) return;
  }
  panda_chain_ = true;
  panda_base_ = chain->joints[0].before * panda::jointOrigin(0).inverse();
  panda_flange_in_tcp_ = chain->tcp.inverse() * panda::flangeInLink7();
}

std::vector<JointVector> Robot::numericIk(const Pose& tcp_world, std::mt19937_64& rng,
                                          int max_solutions) {
  chain::Settings settings;
  settings.restarts = params_.ik_restarts;
  settings.iterations = params_.ik_iterations;
  settings.stall_window = params_.ik_stall_window;
  settings.self_motion_steps = params_.ik_self_motion_steps;
  settings.self_motion_step = params_.ik_self_motion_step;
  settings.converged = params_.ik_tolerance * 0.1;  // a margin for DART's FK check
  std::vector<JointVector> solutions;
  chain::solve(
      *chain_, *seeds_, lower_, upper_, settings, tcp_world, rng, max_solutions,
      [&](const JointVector& q) { return acceptSolution(*this, q, tcp_world, solutions); });
  return solutions;
}

}  // namespace sast
