// SPDX-License-Identifier: BSD-3-Clause
#include "sast/motion/motion_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <exception>
#include <mutex>

#include "sast/core/error.h"

namespace sast {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

JointVector toJoints(const ob::State* s, std::size_t dof) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const JointVector>(v, static_cast<Eigen::Index>(dof));
}

// Number of equal steps from a to b so that no joint moves more than `step` in one.
int stepsBetween(const JointVector& a, const JointVector& b, double step) {
  return std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
}

std::nullopt_t fail(MotionFailure* why, MotionStatus status, std::string reason) {
  if (why) *why = {status, std::move(reason)};
  return std::nullopt;
}

std::string describe(const JointVector& q) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? ", " : "") + std::to_string(q[i]);
  return s + "]";
}

}  // namespace

const char* motionStatusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::Ok:
      return "Ok";
    case MotionStatus::OutOfLimits:
      return "OutOfLimits";
    case MotionStatus::StartInCollision:
      return "StartInCollision";
    case MotionStatus::GoalInCollision:
      return "GoalInCollision";
    case MotionStatus::Timeout:
      return "Timeout";
    case MotionStatus::NoGrasp:
      return "NoGrasp";
    case MotionStatus::Unreachable:
      return "Unreachable";
    case MotionStatus::GraspInCollision:
      return "GraspInCollision";
    case MotionStatus::PlannerError:
      return "PlannerError";
  }
  return "?";
}

void seedMotionPlanning(std::uint64_t seed) {
  silenceOmpl();
  const auto folded = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  ompl::RNG::setSeed(folded == 0 ? 1 : folded);
}

struct MotionPlanner::Impl {
  // OMPL's view of the collision scene.
  struct Checker : ob::StateValidityChecker {
    Checker(const ob::SpaceInformationPtr& si, Impl* p) : ob::StateValidityChecker(si), impl(p) {}
    bool isValid(const ob::State* s) const override {
      return impl->scene.valid(toJoints(s, impl->robot.dof()));
    }
    Impl* impl;
  };

  // Checks a straight segment at states no more than `resolution` apart in any joint (the
  // endpoint included, the start assumed valid); the plain check visits them in bisection order
  // so that a collision is found early.
  struct Validator : ob::MotionValidator {
    Validator(ob::SpaceInformation* si, Impl* p) : ob::MotionValidator(si), impl(p) {}
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
      const JointVector a = toJoints(s1, impl->robot.dof()), b = toJoints(s2, impl->robot.dof());
      const int n = stepsBetween(a, b, impl->params.resolution);
      bool ok = impl->scene.valid(b);
      int top = 1;
      while (2 * top < n) top *= 2;
      for (int step = top; ok && step >= 1; step /= 2)
        for (int i = step; ok && i < n; i += step)
          if (step == top || (i / step) % 2 == 1) ok = impl->scene.valid(a + (b - a) * i / n);
      ok ? ++valid_ : ++invalid_;
      return ok;
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& last_valid) const override {
      const JointVector a = toJoints(s1, impl->robot.dof()), b = toJoints(s2, impl->robot.dof());
      const int n = stepsBetween(a, b, impl->params.resolution);
      for (int i = 1; i <= n; ++i) {
        if (impl->scene.valid(a + (b - a) * i / n)) continue;
        last_valid.second = static_cast<double>(i - 1) / n;
        if (last_valid.first)
          si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        ++invalid_;
        return false;
      }
      ++valid_;
      return true;
    }
    Impl* impl;
  };

  Impl(const Problem& p, MotionParams mp)
      : problem(p), params(mp), robot(p.robot()), scene(problem, robot, params.held_tolerance) {
    silenceOmpl();
    const auto dof = static_cast<unsigned>(robot.dof());
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    ob::RealVectorBounds bounds(dof);
    for (unsigned i = 0; i < dof; ++i)
      bounds.setLow(i, robot.lowerLimits()[i]), bounds.setHigh(i, robot.upperLimits()[i]);
    space->setBounds(bounds);
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<Checker>(si, this));
    si->setMotionValidator(std::make_shared<Validator>(si.get(), this));
    si->setup();
    rrt = std::make_shared<og::RRTConnect>(si);
    simplifier = std::make_shared<og::PathSimplifier>(si);
  }

  // Waypoints every waypoint_step along the given ones.
  JointPath densify(const JointPath& path) const {
    JointPath out{path.front()};
    for (std::size_t k = 1; k < path.size(); ++k) {
      const int n = stepsBetween(path[k - 1], path[k], params.waypoint_step);
      for (int i = 1; i <= n; ++i) out.push_back(path[k - 1] + (path[k] - path[k - 1]) * i / n);
    }
    return out;
  }

  // Every segment checked as a reader of the path would: from its start, states at most
  // `resolution` apart, its end included.
  bool pathValid(const JointPath& path, std::string* why) {
    for (std::size_t k = 1; k < path.size(); ++k) {
      const JointVector& a = path[k - 1];
      const JointVector& b = path[k];
      const int n = stepsBetween(a, b, params.resolution);
      for (int i = 1; i <= n; ++i)
        if (!scene.valid(a + (b - a) * i / n, why)) return false;
    }
    return true;
  }

  // RRTConnect from `from` to `to` in the current scene: checks the endpoints, tries the straight
  // segment first, then plans, shortcuts, densifies and re-checks the result.
  std::optional<JointPath> plan(const JointVector& from, const JointVector& to, double timeout,
                                MotionFailure* why) {
    ++plans;
    for (const JointVector* q : {&from, &to})
      if (q->size() != static_cast<Eigen::Index>(robot.dof()))
        throw InputError("motion query: configuration has " + std::to_string(q->size()) +
                         " values for " + std::to_string(robot.dof()) + " joints");
    if (!robot.withinLimits(from))
      return fail(why, MotionStatus::OutOfLimits,
                  "start " + describe(from) + " is outside the joint limits");
    if (!robot.withinLimits(to))
      return fail(why, MotionStatus::OutOfLimits,
                  "goal " + describe(to) + " is outside the joint limits");
    std::string pair;
    if (!scene.valid(from, &pair))
      return fail(why, MotionStatus::StartInCollision, "start configuration collides: " + pair);
    if (!scene.valid(to, &pair))
      return fail(why, MotionStatus::GoalInCollision, "goal configuration collides: " + pair);

    JointPath straight = densify({from, to});
    if (pathValid(straight, nullptr)) return straight;

    JointPath path;
    try {
      ob::ScopedState<ob::RealVectorStateSpace> start(si->getStateSpace()),
          goal(si->getStateSpace());
      for (std::size_t i = 0; i < robot.dof(); ++i) start[i] = from[i], goal[i] = to[i];
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      pdef->setStartAndGoalStates(start, goal);
      rrt->clear();
      rrt->setProblemDefinition(pdef);
      if (!rrt->isSetup()) rrt->setup();
      rrt->solve(ob::timedPlannerTerminationCondition(timeout));
      if (!pdef->hasExactSolution())
        return fail(why, MotionStatus::Timeout,
                    "RRTConnect found no path in " + std::to_string(timeout) + " s");
      og::PathGeometric result(*pdef->getSolutionPath()->as<og::PathGeometric>());
      if (params.shortcut) {
        simplifier->reduceVertices(result);
        simplifier->shortcutPath(result);
      }
      for (std::size_t k = 0; k < result.getStateCount(); ++k)
        path.push_back(toJoints(result.getState(k), robot.dof()));
    } catch (const std::exception& e) {
      return fail(why, MotionStatus::PlannerError, std::string("OMPL: ") + e.what());
    }
    path.front() = from;  // exact endpoints, whatever OMPL copied
    path.back() = to;
    path = densify(path);
    if (!pathValid(path, &pair))
      return fail(why, MotionStatus::PlannerError, "planned path fails its re-check: " + pair);
    return path;
  }

  Problem problem;
  MotionParams params;
  Robot robot;
  CollisionScene scene;
  ob::SpaceInformationPtr si;
  std::shared_ptr<og::RRTConnect> rrt;
  std::shared_ptr<og::PathSimplifier> simplifier;
  std::size_t plans = 0;
};

MotionPlanner::MotionPlanner(const Problem& problem, MotionParams params)
    : impl_(std::make_unique<Impl>(problem, params)) {}

MotionPlanner::~MotionPlanner() = default;

Robot& MotionPlanner::robot() { return impl_->robot; }
CollisionScene& MotionPlanner::scene() { return impl_->scene; }
const MotionParams& MotionPlanner::params() const { return impl_->params; }
std::size_t MotionPlanner::motionPlans() const { return impl_->plans; }

std::optional<JointPath> MotionPlanner::transit(const Arrangement& a, const JointVector& from,
                                                const JointVector& to, MotionFailure* why) {
  impl_->scene.setArrangement(a);
  impl_->scene.setHeld(-1);
  return impl_->plan(from, to, impl_->params.transit_timeout, why);
}

std::optional<JointPath> MotionPlanner::transfer(const Arrangement& a, int o, const Pose& grasp,
                                                 const JointVector& from, const JointVector& to,
                                                 MotionFailure* why) {
  impl_->scene.setArrangement(a);
  impl_->scene.setHeld(o, grasp);
  return impl_->plan(from, to, impl_->params.transfer_timeout, why);
}

std::optional<GraspConfs> MotionPlanner::sampleGraspConfs(const Arrangement& cur, int o,
                                                          const Pose& target, std::mt19937_64& rng,
                                                          MotionFailure* why) {
  CollisionScene& scene = impl_->scene;
  Robot& robot = impl_->robot;
  scene.setArrangement(cur);
  scene.setHeld(o, Pose::Identity());  // validates o
  const std::string& name = impl_->problem.objects()[o].name;
  const std::vector<Pose> grasps = robot.grasps(impl_->problem.objects()[o].shape);
  if (grasps.empty())
    return fail(why, MotionStatus::NoGrasp,
                "object " + name + " has no grasp that fits the gripper");
  // With o attached, the pick and the place scene are the same: robot + o vs cur \ o. The
  // failure reported is that of the attempt that got furthest.
  enum Stage { kNoPickIk, kPickCollides, kNoPlaceIk, kPlaceCollides } furthest = kNoPickIk;
  std::string collision;
  std::uniform_int_distribution<std::size_t> pick_grasp(0, grasps.size() - 1);
  const int solutions = impl_->params.ik_solutions;
  for (int attempt = 0; attempt < impl_->params.grasp_attempts; ++attempt) {
    const Pose& grasp = grasps[pick_grasp(rng)];
    scene.setHeld(o, grasp);
    std::optional<JointVector> pick;
    for (const JointVector& q : robot.inverseKinematics(cur[o] * grasp, rng, solutions)) {
      furthest = std::max(furthest, kPickCollides);
      if (scene.valid(q, &collision)) {
        pick = q;
        break;
      }
    }
    if (!pick) continue;
    furthest = std::max(furthest, kNoPlaceIk);
    std::optional<JointVector> place;
    for (const JointVector& q : robot.inverseKinematics(target * grasp, rng, solutions)) {
      furthest = kPlaceCollides;
      const bool nearer = !place || (q - *pick).norm() < (*place - *pick).norm();
      if (nearer && scene.valid(q, &collision)) place = q;
    }
    if (place) return GraspConfs{grasp, *pick, *place};
  }
  const std::string tried = " (" + std::to_string(impl_->params.grasp_attempts) + " grasps tried)";
  switch (furthest) {
    case kNoPickIk:
      return fail(why, MotionStatus::Unreachable, "no IK solution grasping " + name + tried);
    case kPickCollides:
      return fail(why, MotionStatus::GraspInCollision,
                  "every IK solution grasping " + name + " collides, last: " + collision + tried);
    case kNoPlaceIk:
      return fail(why, MotionStatus::Unreachable,
                  "no IK solution placing " + name + " at the target" + tried);
    case kPlaceCollides:
      break;
  }
  return fail(why, MotionStatus::GraspInCollision,
              "every IK solution placing " + name + " collides, last: " + collision + tried);
}

}  // namespace sast
