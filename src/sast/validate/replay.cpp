// SPDX-License-Identifier: BSD-3-Clause
#include "sast/validate/replay.h"

#include <fmt/format.h>

#include <cmath>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>
#include <limits>
#include <set>

#include "sast/core/contacts.h"
#include "sast/core/limits.h"
#include "sast/sim/simulator.h"
#include "sast/validate/scene.h"

namespace sast {
namespace {

namespace dc = dart::collision;
namespace dd = dart::dynamics;

/// Contacts between two bodies that the solver cannot move (robot links and the held object,
/// driven kinematically, and the fixed obstacles) carry no information: skip them. The rest is
/// DART's default filter.
class KinematicPairFilter : public dc::BodyNodeCollisionFilter {
 public:
  bool ignoresCollision(const dc::CollisionObject* a, const dc::CollisionObject* b) const override {
    const auto body = [](const dc::CollisionObject* o) {
      return o->getShapeFrame()->asShapeNode()->getBodyNodePtr();
    };
    return (!body(a)->isReactive() && !body(b)->isReactive()) ||
           dc::BodyNodeCollisionFilter::ignoresCollision(a, b);
  }
};

/// The replay world and its state.
class Replay {
 public:
  Replay(const Problem& problem, const Robot& robot, const Plan& plan, const ValidateParams& p,
         const std::atomic<bool>* interrupt)
      : problem_(problem),
        plan_(plan),
        p_(p),
        interrupt_(interrupt),
        world_(dart::simulation::World::create("replay")) {
    const PhysicsParams& ph = problem.physics();
    dt_ = ph.time_step;
    world_->setTimeStep(dt_);
    world_->setGravity(Eigen::Vector3d(0, 0, -9.81));
    // The simulator's detector: the replay judges contacts as the planner's checks did.
    world_->getConstraintSolver()->setCollisionDetector(
        makeCollisionDetector(CollisionBackend::Auto));
    world_->getConstraintSolver()->getCollisionOption().collisionFilter = filter_;
    world_->getConstraintSolver()->getCollisionOption().maxNumContacts =
        contactBound(problem.objects().size() + robot.skeleton()->getNumBodyNodes());

    for (const Obstacle& o : problem.obstacles()) {
      auto skel = dd::Skeleton::create("obstacle " + o.name);
      auto [joint, body] = skel->createJointAndBodyNodePair<dd::WeldJoint>();
      joint->setTransformFromParentBodyNode(o.pose);
      body->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(dartShape(o.shape))
          ->getDynamicsAspect()
          ->setFrictionCoeff(ph.friction);
      world_->addSkeleton(skel);
    }
    for (std::size_t i = 0; i < problem.objects().size(); ++i) {
      const Object& o = problem.objects()[i];
      auto skel = dd::Skeleton::create("object " + o.name);
      auto [joint, body] = skel->createJointAndBodyNodePair<dd::FreeJoint>();
      const dd::ShapePtr shape = dartShape(o.shape);
      body->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(shape)
          ->getDynamicsAspect()
          ->setFrictionCoeff(ph.friction);
      body->setInertia(dd::Inertia(o.mass, Eigen::Vector3d::Zero(), shape->computeInertia(o.mass)));
      joint->setTransform(plan.arrangements[0][i]);
      objects_.push_back(joint);
      world_->addSkeleton(skel);
    }
    reference_ = plan.arrangements[0];

    // The arm: a copy of the robot's skeleton whose arm joints follow velocity commands exactly
    // and whose other joints (fingers) are locked.
    robot_ = fclRobotCopy(robot);
    robot_->setName("robot");
    for (std::size_t j = 0; j < robot_->getNumJoints(); ++j)
      if (robot_->getJoint(j)->getNumDofs() > 0)
        robot_->getJoint(j)->setActuatorType(dd::Joint::LOCKED);
    for (const std::string& name : robot.jointNames()) {
      dd::Joint* joint = robot_->getJoint(name);
      joint->setActuatorType(dd::Joint::VELOCITY);
      joint->setVelocityLowerLimit(0, -std::numeric_limits<double>::infinity());
      joint->setVelocityUpperLimit(0, std::numeric_limits<double>::infinity());
      dofs_.push_back(joint->getDof(0)->getIndexInSkeleton());
    }
    for (std::size_t b = 0; b < robot_->getNumBodyNodes(); ++b)
      for (dd::ShapeNode* node : robot_->getBodyNode(b)->getShapeNodesWith<dd::CollisionAspect>())
        node->getDynamicsAspect()->setFrictionCoeff(ph.friction);
    tcp_body_ = robot_->getBodyNode(robot.tcpBody()->getName());
    tcp_offset_ = robot.tcpOffset();
    for (const std::string& name : robot.handBodies()) hand_.insert(robot_->getBodyNode(name));
    robot_model_ = &robot;
    setFingers(robot.gripper().max_opening);
    q_ = Eigen::Map<const Eigen::VectorXd>(problem.robot().start.data(),
                                           problem.robot().start.size());
    robot_->setPositions(dofs_, q_);
    world_->addSkeleton(robot_);
  }

  ValidationResult run() {
    for (std::size_t k = 0; k < plan_.steps.size(); ++k) {
      const PlanStep& s = plan_.steps[k];
      if (auto r = follow(static_cast<int>(k), Phase::Transit, s.transit)) return *r;
      hold(s.object, s.grasp);
      if (auto r = follow(static_cast<int>(k), Phase::Transfer, s.transfer)) return *r;
      release(plan_.arrangements[k + 1][s.object]);
    }
    // The world after the last step must be at rest where the plan says.
    const long settle_steps = stepsUp(problem_.physics().settle_time / dt_);
    for (long i = 0; i < settle_steps; ++i)
      if (auto r = advance(q_, static_cast<int>(plan_.steps.size()) - 1, Phase::None, -1))
        return *r;
    return {};
  }

 private:
  /// Moves the arm along `path` at p_.execution_speed (fastest joint), stepping the world.
  std::optional<ValidationResult> follow(int step, Phase phase, const JointPath& path) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (interrupt_ && *interrupt_) return interruptedResult();
      const JointVector q0 = q_;
      const double longest = (path[i] - q0).cwiseAbs().maxCoeff();
      const long n = stepsUp(longest / (p_.execution_speed * dt_));
      for (long s = 1; s <= n; ++s)
        if (auto r = advance(q0 + (path[i] - q0) * (static_cast<double>(s) / n), step, phase,
                             static_cast<int>(i) - 1))
          return r;
    }
    return std::nullopt;
  }

  /// One world step that takes the arm from q_ to `target`, then the displacement check.
  std::optional<ValidationResult> advance(const JointVector& target, int step, Phase phase,
                                          int waypoint) {
    robot_->setPositions(dofs_, q_);
    const JointVector v = (target - q_) / dt_;
    robot_->setVelocities(dofs_, v);
    robot_->setCommands(dofs_, v);
    if (held_ >= 0) {
      // The held object's pose and velocity now, from the TCP's now and after this step.
      const Pose now = tcp_body_->getWorldTransform() * tcp_offset_ * grasp_inverse_;
      robot_->setPositions(dofs_, target);
      const Pose next = tcp_body_->getWorldTransform() * tcp_offset_ * grasp_inverse_;
      robot_->setPositions(dofs_, q_);
      dd::FreeJoint* joint = objects_[held_];
      joint->setTransform(now);
      const Eigen::AngleAxisd turn(next.linear() * now.linear().transpose());
      Eigen::Vector6d twist;
      twist << turn.angle() / dt_ * turn.axis(), (next.translation() - now.translation()) / dt_;
      joint->setSpatialVelocity(twist, dd::Frame::World(), dd::Frame::World());
      joint->setCommands(joint->getVelocities());
    }
    world_->step();
    q_ = target;
    ++steps_;
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (static_cast<int>(i) == held_) continue;
      const double d = objectDisplacement(problem_.objects()[i].shape, reference_[i],
                                          objects_[i]->getChildBodyNode()->getWorldTransform());
      if (d <= p_.execution_tolerance) continue;
      ValidationResult r;
      r.valid = false;
      r.check = Check::Execution;
      r.step = step;
      r.phase = phase;
      r.waypoint = waypoint;
      r.object = static_cast<int>(i);
      r.amount = d;
      const std::string where = phase == Phase::None
                                    ? "after the last step"
                                    : fmt::format("step {} {} between waypoints {} and {}", step,
                                                  phase == Phase::Transit ? "transit" : "transfer",
                                                  waypoint, waypoint + 1);
      r.message =
          fmt::format("{}: {} ({:.3f} s into the replay): {} moved {:.4g} m (tolerance {} m)",
                      checkName(Check::Execution), where, steps_ * dt_, problem_.objects()[i].name,
                      d, p_.execution_tolerance);
      return r;
    }
    return std::nullopt;
  }

  /// Object `o` becomes part of the hand: driven with the TCP, not colliding with the hand.
  void hold(int o, const Pose& grasp) {
    held_ = o;
    grasp_inverse_ = grasp.inverse();
    objects_[o]->setActuatorType(dd::Joint::VELOCITY);
    for (const dd::BodyNode* h : hand_)
      filter_->addBodyNodePairToBlackList(h, objects_[o]->getChildBodyNode());
    setFingers(robot_model_->graspWidth(problem_.objects()[o].shape, grasp));
  }

  /// The fingers at an opening of `width` (kinematically: their joints are locked).
  void setFingers(double width) {
    for (const auto& [dof, value] : robot_model_->fingerPositions(width))
      robot_->setPosition(dof, value);
  }

  /// The held object is let go at rest; from now on it must stay at `placed`.
  void release(const Pose& placed) {
    dd::FreeJoint* joint = objects_[held_];
    joint->setActuatorType(dd::Joint::FORCE);
    joint->setVelocities(Eigen::Vector6d::Zero());
    joint->setCommands(Eigen::Vector6d::Zero());
    setFingers(robot_model_->gripper().max_opening);
    for (const dd::BodyNode* h : hand_)
      filter_->removeBodyNodePairFromBlackList(h, joint->getChildBodyNode());
    reference_[held_] = placed;
    held_ = -1;
  }

  const Problem& problem_;
  const Plan& plan_;
  const ValidateParams& p_;
  const std::atomic<bool>* interrupt_;
  dart::simulation::WorldPtr world_;
  std::shared_ptr<KinematicPairFilter> filter_ = std::make_shared<KinematicPairFilter>();
  double dt_ = 0.001;
  std::vector<dd::FreeJoint*> objects_;
  Arrangement reference_;  ///< where each object should be now
  dd::SkeletonPtr robot_;
  std::vector<std::size_t> dofs_;
  dd::BodyNode* tcp_body_ = nullptr;
  Pose tcp_offset_ = Pose::Identity();
  const Robot* robot_model_ = nullptr;  ///< for the finger positions
  std::set<const dd::BodyNode*> hand_;  ///< Robot::handBodies()
  JointVector q_;
  int held_ = -1;
  Pose grasp_inverse_ = Pose::Identity();
  long steps_ = 0;
};

}  // namespace

ValidationResult replayPlan(const Problem& problem, const Robot& robot, const Plan& plan,
                            const ValidateParams& params, const std::atomic<bool>* interrupt) {
  return Replay(problem, robot, plan, params, interrupt).run();
}

}  // namespace sast
