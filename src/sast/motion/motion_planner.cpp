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
#include <spdlog/spdlog.h>

#include <exception>
#include <mutex>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/motion/motion_planner_impl.h"

namespace sast {

using motion_detail::fail;

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's messages go to the log (core/log.h): its warnings and errors at debug level, the rest
// at trace level. Every outcome of an OMPL call is handled and reported by the motion planner
// itself; OMPL's words are detail for `sast -v`. OMPL formats a message before the handler
// sees it, a few per query: negligible beside the query.
class OmplToLog : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    spdlog::log(level >= ompl::msg::LOG_WARN ? spdlog::level::debug : spdlog::level::trace,
                "ompl: {}", text);
  }
};

void routeOmplMessages() {
  static std::once_flag once;
  std::call_once(once, [] {
    static OmplToLog handler;
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
  });
}

// OMPL's RNGs take their seeds from one process-wide generator unless given a local seed; these
// take theirs from the planner's seed, so that a planner's paths depend on its seed alone.
// (RRTConnect's nearest-neighbour structure has a generator of its own that cannot be seeded;
// it only decides the structure's shape, not which neighbour is nearest.)
std::uint32_t localSeed(std::uint64_t seed, std::uint32_t stream) {
  const std::uint64_t mixed = (seed ^ (seed >> 32)) * 0x9E3779B97F4A7C15ull + stream;
  const auto folded = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return folded == 0 ? 1 : folded;
}

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

JointVector toJoints(const ob::State* s, std::size_t dof) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const JointVector>(v, static_cast<Eigen::Index>(dof));
}

}  // namespace

std::nullopt_t motion_detail::fail(MotionFailure* why, MotionStatus status, std::string reason) {
  if (why) *why = {status, std::move(reason)};
  return std::nullopt;
}

std::nullopt_t motion_detail::failStraight(MotionFailure* why, StraightSegment segment,
                                           StraightCause cause, std::string reason) {
  if (why) *why = {MotionStatus::StraightInfeasible, std::move(reason), segment, cause};
  return std::nullopt;
}

const char* straightSegmentName(StraightSegment segment) {
  switch (segment) {
    case StraightSegment::None:
      return "";
    case StraightSegment::Approach:
      return "approach";
    case StraightSegment::Retreat:
      return "retreat";
    case StraightSegment::Lift:
      return "lift";
    case StraightSegment::Descent:
      return "descent";
  }
  return "?";
}

const char* straightCauseName(StraightCause cause) {
  switch (cause) {
    case StraightCause::None:
      return "";
    case StraightCause::NoIk:
      return "no IK";
    case StraightCause::JointLimits:
      return "joint limits";
    case StraightCause::IkJump:
      return "IK jump";
    case StraightCause::OffTheLine:
      return "off the line";
    case StraightCause::Collision:
      return "collision";
  }
  return "?";
}

std::string motion_detail::describe(const JointVector& q) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? ", " : "") + std::to_string(q[i]);
  return s + "]";
}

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
    case MotionStatus::StraightInfeasible:
      return "StraightInfeasible";
    case MotionStatus::PlannerError:
      return "PlannerError";
    case MotionStatus::Stopped:
      return "Stopped";
  }
  return "?";
}

// OMPL's view of the collision scene.
struct MotionPlanner::Impl::Checker : ob::StateValidityChecker {
  Checker(const ob::SpaceInformationPtr& si, Impl* p) : ob::StateValidityChecker(si), impl(p) {}
  bool isValid(const ob::State* s) const override {
    return impl->scene.valid(toJoints(s, impl->robot.dof()));
  }
  Impl* impl;
};

// Checks a straight segment at states no more than `resolution` apart in any joint (the
// endpoint included, the start assumed valid); the plain check visits them in bisection order
// so that a collision is found early.
struct MotionPlanner::Impl::Validator : ob::MotionValidator {
  Validator(ob::SpaceInformation* si, Impl* p) : ob::MotionValidator(si), impl(p) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const JointVector a = toJoints(s1, impl->robot.dof()), b = toJoints(s2, impl->robot.dof());
    const int n = impl->checkSteps(a, b);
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
    const int n = impl->checkSteps(a, b);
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

MotionPlanner::Impl::Impl(const Problem& p, MotionParams mp, std::uint64_t seed)
    : problem(p),
      params((checkParams(mp, "motion parameters"), mp)),  // before anything uses them
      robot(p.robot(), params.robot),
      scene(problem, robot, params.held_tolerance, params.collision_model),
      kinematics(robot) {
  routeOmplMessages();
  const auto dof = static_cast<unsigned>(robot.dof());
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (unsigned i = 0; i < dof; ++i)
    bounds.setLow(i, robot.lowerLimits()[i]), bounds.setHigh(i, robot.upperLimits()[i]);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, localSeed(this->seed, ++samplers));
  });
  si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Checker>(si, this));
  si->setMotionValidator(std::make_shared<Validator>(si.get(), this));
  si->setup();
  rrt = std::make_shared<og::RRTConnect>(si);
  reseed(seed);
  hand_radius = handRadius();
  for (const Object& o : problem.objects()) grasps.push_back(robot.grasps(o.shape));
}

void MotionPlanner::Impl::reseed(std::uint64_t s) {
  seed = s;
  samplers = 0;
  rrt->clear();  // drops its sampler: the next one comes from the allocator, seeded anew
  simplifier = std::make_shared<SeededSimplifier>(si, localSeed(seed, 0));
}

std::optional<JointPath> MotionPlanner::Impl::plan(const JointVector& from, const JointVector& to,
                                                   double timeout, MotionFailure* why,
                                                   const ob::PlannerTerminationCondition& stop) {
  JointPath direct = densify({from, to});
  if (pathValid(direct, nullptr)) return direct;

  JointPath path;
  try {
    ob::ScopedState<ob::RealVectorStateSpace> start(si->getStateSpace()), goal(si->getStateSpace());
    for (std::size_t i = 0; i < robot.dof(); ++i) start[i] = from[i], goal[i] = to[i];
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    rrt->clear();
    rrt->setProblemDefinition(pdef);
    if (!rrt->isSetup()) rrt->setup();
    rrt->solve(
        ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(timeout), stop));
    if (!pdef->hasExactSolution() && stop)
      return fail(why, MotionStatus::Stopped, "stopped while RRTConnect was planning");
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
  std::string pair;
  if (!pathValid(path, &pair))
    return fail(why, MotionStatus::PlannerError, "planned path fails its re-check: " + pair);
  return path;
}

MotionPlanner::MotionPlanner(const Problem& problem, MotionParams params, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(problem, params, seed)) {}

MotionPlanner::~MotionPlanner() = default;

Robot& MotionPlanner::robot() { return impl_->robot; }
CollisionScene& MotionPlanner::scene() { return impl_->scene; }
const MotionParams& MotionPlanner::params() const { return impl_->params; }
std::size_t MotionPlanner::motionPlans() const { return impl_->plans; }
double MotionPlanner::motionTime() const { return impl_->motion_time; }
double MotionPlanner::graspTime() const { return impl_->grasp_time; }

void MotionPlanner::reseed(std::uint64_t seed) { impl_->reseed(seed); }

const ob::PlannerTerminationCondition& MotionPlanner::neverStop() {
  static const ob::PlannerTerminationCondition never = ob::plannerNonTerminatingCondition();
  return never;
}

}  // namespace sast
