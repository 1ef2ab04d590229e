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

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/core/stopwatch.h"
#include "sast/robot/capsules.h"

namespace sast {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// m and rad: a TRANSIT endpoint whose grasp (TCP in an object's frame) agrees with one of
// Robot::grasps within this is a grasp configuration (IK solutions agree within 1e-7).
constexpr double kAtGrasp = 1e-5;
// Local IK along straight segments: iterations, convergence (m and rad), damping (squared).
constexpr int kLocalIkIterations = 20;
constexpr double kLocalIkTolerance = 1e-7;
constexpr double kLocalIkDamping = 1e-6;
// Gain of the null-space motion towards the middle of the joint ranges, per iteration.
constexpr double kLimitAvoidance = 0.1;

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

// Number of equal steps from a to b so that no joint moves more than `step` in one.
int stepsBetween(const JointVector& a, const JointVector& b, double step) {
  return static_cast<int>(stepsUp((b - a).cwiseAbs().maxCoeff() / step));
}

std::nullopt_t fail(MotionFailure* why, MotionStatus status, std::string reason) {
  if (why) *why = {status, std::move(reason)};
  return std::nullopt;
}

JointPath reversed(JointPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

// `tail` appended to `head`, whose last waypoint is tail's first.
JointPath joined(JointPath head, const JointPath& tail) {
  head.insert(head.end(), tail.begin() + 1, tail.end());
  return head;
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
    case MotionStatus::StraightInfeasible:
      return "StraightInfeasible";
    case MotionStatus::PlannerError:
      return "PlannerError";
    case MotionStatus::Stopped:
      return "Stopped";
  }
  return "?";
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

  Impl(const Problem& p, MotionParams mp, std::uint64_t seed)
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

  void reseed(std::uint64_t s) {
    seed = s;
    samplers = 0;
    rrt->clear();  // drops its sampler: the next one comes from the allocator, seeded anew
    simplifier = std::make_shared<SeededSimplifier>(si, localSeed(seed, 0));
  }

  // The farthest any point of the capsules of the hand's bodies (Robot::handBodies(), the
  // fingers open) is from the TCP (m).
  double handRadius() const {
    const std::vector<std::string>& names = robot.handBodies();
    CapsuleModel hand(robot);
    hand.setFingers(robot.fingerPositions(robot.gripper().max_opening));
    std::vector<Capsule> caps;
    Pose body;
    const JointVector q = (robot.lowerLimits() + robot.upperLimits()) / 2;
    hand.pose(q, caps, body);
    const Eigen::Vector3d tcp = (body * robot.tcpOffset()).translation();
    double r = 0;
    for (std::size_t i = 0; i < caps.size(); ++i)
      if (std::count(names.begin(), names.end(),
                     hand.bodies()[static_cast<std::size_t>(hand.bodyOf(i))].name))
        r = std::max(r,
                     std::max((caps[i].a - tcp).norm(), (caps[i].b - tcp).norm()) + caps[i].radius);
    return r;
  }

  // Attaches o to the TCP at `grasp` (-1: the empty hand), as CollisionScene::setHeld.
  void hold(int o, const Pose& grasp = Pose::Identity()) {
    scene.setHeld(o, grasp);
    held_radius = 0;
    if (o >= 0)
      held_radius = grasp.inverse().translation().norm() +
                    problem.objects()[static_cast<std::size_t>(o)].shape.halfExtents().norm();
  }

  // The free part (`on`) of a TRANSFER (between its lift and descent) or of a TRANSIT (between
  // its retreat and approach), or their straight segments: the hand and the held object, if any,
  // at least transfer_clearance from the other objects, the held object where it is, and the
  // states checked along a motion close enough that none of their points moves more than
  // transfer_clearance from one to the next (docs/motion.md); else the held object's
  // resting-contact allowance, no clearance.
  void setFreePart(bool on) {
    const double clearance = on ? params.transfer_clearance : 0.0;
    scene.setHeldAllowance(!on);
    scene.setClearance(clearance);
    point_speeds.clear();
    if (clearance > 0)
      point_speeds = kinematics.pointSpeeds(robot.tcpOffset(), std::max(hand_radius, held_radius));
  }

  // Number of equal steps a motion from a to b is checked in: no joint moves more than
  // `resolution` in one, and in a free part no point of the hand or the held object moves more
  // than transfer_clearance (the bound of CapsuleModel::pointSpeeds).
  int checkSteps(const JointVector& a, const JointVector& b) const {
    int n = stepsBetween(a, b, params.resolution);
    if (point_speeds.empty()) return n;
    double travel = 0;
    for (std::size_t j = 0; j < point_speeds.size(); ++j)
      travel += std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]) *
                point_speeds[j];
    return std::max(n, static_cast<int>(stepsUp(travel / params.transfer_clearance)));
  }

  // True when the TCP at q is at one of the grasps of an object of `a`.
  bool atGrasp(const Arrangement& a, const JointVector& q) {
    const Pose tcp = tcpPose(q);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Pose grasp = a[i].inverse() * tcp;
      for (const Pose& g : grasps[i])
        if (approxEqual(grasp, g, kAtGrasp)) return true;
    }
    return false;
  }

  // The TCP's world pose at q (the robot's forward kinematics without a skeleton update).
  Pose tcpPose(const JointVector& q) const { return kinematics.tcpPose(q, robot.tcpOffset()); }

  // The TCP's 6D error (angular; linear, world frame) from `tcp` to `target`.
  static Eigen::Matrix<double, 6, 1> tcpError(const Pose& tcp, const Pose& target) {
    Eigen::Matrix<double, 6, 1> e;
    const Eigen::AngleAxisd turn(target.linear() * tcp.linear().transpose());
    e.head<3>() = turn.axis() * turn.angle();
    e.tail<3>() = target.translation() - tcp.translation();
    return e;
  }

  // IK near `seed`: damped least squares on the TCP's world Jacobian, from seed to `target`; in
  // the first iteration a redundant arm also moves in the Jacobian's null space towards the
  // middle of its joint ranges (the TCP keeps its pose to first order), away from the limits a
  // straight segment would run into; the later iterations converge onto the target.
  std::optional<JointVector> localIk(const JointVector& seed, const Pose& target) {
    const auto n = static_cast<Eigen::Index>(robot.dof());
    const JointVector middle = (robot.lowerLimits() + robot.upperLimits()) / 2;
    const JointVector half = (robot.upperLimits() - robot.lowerLimits()) / 2;
    JointVector q = seed;
    for (int iteration = 0; iteration < kLocalIkIterations; ++iteration) {
      Pose tcp;
      const Eigen::MatrixXd j = kinematics.tcpJacobian(q, robot.tcpOffset(), tcp);
      const Eigen::Matrix<double, 6, 1> e = tcpError(tcp, target);
      if (e.head<3>().norm() < kLocalIkTolerance && e.tail<3>().norm() < kLocalIkTolerance)
        return q;
      const Eigen::MatrixXd pinv =
          j.transpose() *
          (j * j.transpose() + kLocalIkDamping * Eigen::Matrix<double, 6, 6>::Identity()).inverse();
      q += pinv * e;
      if (iteration == 0)
        q += (Eigen::MatrixXd::Identity(n, n) - pinv * j) *
             (-kLimitAvoidance * (seed - middle).cwiseQuotient(half.cwiseProduct(half)));
    }
    return std::nullopt;
  }

  // The TCP's deviation at q from the line through `origin` along `offset` (m) and from
  // origin's orientation (rad), whichever is larger.
  double deviation(const JointVector& q, const Pose& origin, const Eigen::Vector3d& offset) {
    const Pose tcp = tcpPose(q);
    const Eigen::Vector3d d = tcp.translation() - origin.translation();
    const Eigen::Vector3d u = offset.normalized();
    const double off_line = (d - d.dot(u) * u).norm();
    const double turned = Eigen::AngleAxisd(tcp.linear() * origin.linear().transpose()).angle();
    return std::max(off_line, turned);
  }

  // The straight segment (Cartesian, docs/motion.md) that moves the TCP from its pose at `q0` by
  // `offset` (world frame), orientation fixed: waypoints every straight_step of travel, each
  // found by local IK from the one before, within the joint limits, no joint changing by more
  // than waypoint_step between two (no IK branch jump), the TCP within straight_tolerance of the
  // line at every waypoint and midway between two, collision-free in the current scene.
  std::optional<JointPath> straight(const JointVector& q0, const Eigen::Vector3d& offset,
                                    const char* what, MotionFailure* why) {
    const Pose origin = tcpPose(q0);
    const int n = static_cast<int>(stepsUp(offset.norm() / params.straight_step - 1e-9));
    JointPath path{q0};
    for (int i = 1; i <= n; ++i) {
      Pose target = origin;
      target.translation() += offset * i / n;
      const std::optional<JointVector> q = localIk(path.back(), target);
      const std::string at = std::string(what) + " at " + std::to_string(offset.norm() * i / n) +
                             " m of " + std::to_string(offset.norm()) + " m";
      if (!q) return fail(why, MotionStatus::StraightInfeasible, "no IK along the " + at);
      if (!robot.withinLimits(*q)) {
        Eigen::Index joint = 0;
        (q->cwiseMax(robot.lowerLimits()).cwiseMin(robot.upperLimits()) - *q)
            .cwiseAbs()
            .maxCoeff(&joint);
        return fail(why, MotionStatus::StraightInfeasible,
                    "the " + at + " takes " + robot.jointNames()[static_cast<std::size_t>(joint)] +
                        " out of its limits: " + describe(*q));
      }
      if ((*q - path.back()).cwiseAbs().maxCoeff() > params.waypoint_step)
        return fail(why, MotionStatus::StraightInfeasible, "IK jumps along the " + at);
      if (deviation(0.5 * (*q + path.back()), origin, offset) > params.straight_tolerance)
        return fail(why, MotionStatus::StraightInfeasible,
                    "the TCP leaves the line along the " + at);
      path.push_back(*q);
    }
    std::string pair;
    if (!pathValid(path, &pair))
      return fail(why, MotionStatus::StraightInfeasible,
                  std::string("the ") + what + " collides: " + pair);
    return path;
  }

  // A straight segment (or its failure) whose far end, where a free part starts or ends, must
  // also keep the clearance (`where`: "after the lift").
  std::optional<JointPath> clearAtEnd(std::optional<JointPath> path, const std::string& where,
                                      MotionFailure* why) {
    if (!path) return std::nullopt;
    std::string pair;
    setFreePart(true);
    const bool clear = scene.valid(path->back(), &pair);
    setFreePart(false);
    if (!clear)
      return fail(why, MotionStatus::StraightInfeasible,
                  where + " the hand or the held object collides or is within the transfer " +
                      "clearance: " + pair);
    return path;
  }

  // TRANSFER's straight lift from q (`lift`) or, reversed, its descent onto q, holding the
  // object as the scene is set; then the held object at full size at the top (TRANSFER's free
  // part starts and ends there).
  std::optional<JointPath> liftSegment(const JointVector& q, bool lift, MotionFailure* why) {
    return clearAtEnd(straight(q, Eigen::Vector3d::UnitZ() * params.lift_distance,
                               lift ? "lift" : "descent", why),
                      lift ? "after the lift" : "before the descent", why);
  }

  // TRANSIT's straight retreat from grasp configuration q or, reversed (`approach`), its
  // approach to q: back along the TCP's approach axis (its -z), in the scene as set; then the
  // hand at the clearance at its far end (TRANSIT's free part starts and ends there).
  std::optional<JointPath> retreatSegment(const JointVector& q, bool approach, MotionFailure* why) {
    return clearAtEnd(straight(q, -params.approach_distance * tcpPose(q).linear().col(2),
                               approach ? "approach" : "retreat", why),
                      approach ? "before the approach" : "after the retreat", why);
  }

  // The straight segments a plan executes at grasp configuration q of object o held with
  // `grasp`, as query() plans them: with the empty hand in `free_in` (o at its pose there), the
  // approach (`pick`) or the retreat; holding o in the scene of `held_in`, the lift or the
  // descent. Leaves the scene holding o in `held_in`.
  bool graspEndsFeasible(const Arrangement& held_in, const Arrangement& free_in, int o,
                         const Pose& grasp, const JointVector& q, bool pick, MotionFailure* why) {
    bool ok = true;
    if (params.approach_distance > 0) {
      scene.setArrangement(free_in);
      hold(-1);
      ok = retreatSegment(q, pick, why).has_value();
    }
    scene.setArrangement(held_in);
    hold(o, grasp);
    return ok && (params.lift_distance <= 0 || liftSegment(q, pick, why));
  }

  // Grasps of o ordered so that the likely ones come first, for the object at `pick` and at
  // `place`: grasps whose hand stays above the object's lowest point at both poses (else it
  // would reach into the object's support), then the more nearly top-down the approach at the
  // worse of the two poses; ties in a random order.
  std::vector<Pose> rankedGrasps(int o, const Pose& pick, const Pose& place, std::mt19937_64& rng) {
    const std::vector<Pose>& all = grasps[static_cast<std::size_t>(o)];
    const Eigen::Vector3d half = problem.objects()[static_cast<std::size_t>(o)].shape.halfExtents();
    const auto bottom = [&](const Pose& x) {
      return x.translation().z() - (x.linear().row(2).cwiseAbs() * half)(0);
    };
    std::uniform_real_distribution<double> jitter(0.0, 0.5);
    std::vector<std::pair<double, std::size_t>> keys;
    for (std::size_t i = 0; i < all.size(); ++i) {
      double key = 1e9;
      for (const Pose* x : {&pick, &place}) {
        const Pose tcp = *x * all[i];
        const bool clears = robot.handLowestZ(tcp) >= bottom(*x) - 1e-3;
        key = std::min(key, (clears ? 4.0 : 0.0) - tcp.linear()(2, 2));
      }
      keys.emplace_back(key + jitter(rng), i);
    }
    std::sort(keys.begin(), keys.end(), std::greater<>());
    std::vector<Pose> out;
    for (const auto& k : keys) out.push_back(all[k.second]);
    return out;
  }

  // The endpoints' checks, then the straight segments at both ends (`lift`: TRANSFER's lift
  // and descent, else TRANSIT's retreat and approach at the endpoints that are grasp
  // configurations of `a`), then plan() between them.
  std::optional<JointPath> query(const Arrangement& a, const JointVector& from,
                                 const JointVector& to, bool lift, MotionFailure* why,
                                 const ob::PlannerTerminationCondition& stop) {
    const Stopwatch watch(motion_time);
    ++plans;
    if (stop) return fail(why, MotionStatus::Stopped, "stopped before the query");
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

    std::optional<JointPath> head = JointPath{from}, tail = JointPath{to};
    const bool clear = lift ? params.lift_distance > 0 : params.approach_distance > 0;
    if (clear && lift) {
      head = liftSegment(from, true, why);
      if (head) tail = liftSegment(to, false, why);
    } else if (clear) {
      if (atGrasp(a, from)) head = retreatSegment(from, false, why);
      if (head && atGrasp(a, to)) tail = retreatSegment(to, true, why);
    }
    if (!head || !tail) return std::nullopt;
    // The free part, after a lift or a retreat, is planned with the held object at full size and
    // the hand and the held object at a clearance from the other objects: TRANSFER's is clear of
    // its supports there, TRANSIT's of the object it leaves or approaches. clearAtEnd has checked
    // the far end of each straight segment; an end without one (q_start) is in the free part too.
    if (clear) {
      setFreePart(true);
      for (const bool start : {true, false}) {
        const JointPath& end = start ? *head : *tail;
        if (end.size() == 1 && !scene.valid(end.back(), &pair)) {
          setFreePart(false);
          return fail(why, start ? MotionStatus::StartInCollision : MotionStatus::GoalInCollision,
                      std::string(start ? "start" : "goal") +
                          " of the free part within the transfer clearance: " + pair);
        }
      }
    }
    std::optional<JointPath> middle =
        plan(head->back(), tail->back(), lift ? params.transfer_timeout : params.transit_timeout,
             why, stop);
    setFreePart(false);
    if (!middle) return std::nullopt;
    return joined(joined(std::move(*head), *middle), reversed(std::move(*tail)));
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
      const int n = checkSteps(a, b);
      for (int i = 1; i <= n; ++i)
        if (!scene.valid(a + (b - a) * i / n, why)) return false;
    }
    return true;
  }

  // RRTConnect from `from` to `to` (both valid) in the current scene: tries the straight
  // segment first, then plans, shortcuts, densifies and re-checks the result.
  std::optional<JointPath> plan(const JointVector& from, const JointVector& to, double timeout,
                                MotionFailure* why, const ob::PlannerTerminationCondition& stop) {
    JointPath direct = densify({from, to});
    if (pathValid(direct, nullptr)) return direct;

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

  Problem problem;
  MotionParams params;
  Robot robot;
  CollisionScene scene;
  CapsuleModel kinematics;  // the robot's forward kinematics and TCP Jacobian
  ob::SpaceInformationPtr si;
  std::shared_ptr<og::RRTConnect> rrt;
  std::shared_ptr<og::PathSimplifier> simplifier;
  std::vector<std::vector<Pose>> grasps;  // Robot::grasps of each object
  double hand_radius = 0;                 // m: handRadius()
  double held_radius = 0;                 // m: the held object's farthest point from the TCP
  std::vector<double> point_speeds;       // TRANSFER's free part: CapsuleModel::pointSpeeds
  std::uint64_t seed = 1;
  std::uint32_t samplers = 0;  // samplers allocated since the last reseed
  std::size_t plans = 0;
  double motion_time = 0;  // s in query()
  double grasp_time = 0;   // s in sampleGraspConfs()
};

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

std::optional<JointPath> MotionPlanner::transit(const Arrangement& a, const JointVector& from,
                                                const JointVector& to, MotionFailure* why,
                                                const ob::PlannerTerminationCondition& stop) {
  impl_->scene.setArrangement(a);
  impl_->hold(-1);
  return impl_->query(a, from, to, false, why, stop);
}

std::optional<JointPath> MotionPlanner::transfer(const Arrangement& a, int o, const Pose& grasp,
                                                 const JointVector& from, const JointVector& to,
                                                 MotionFailure* why,
                                                 const ob::PlannerTerminationCondition& stop) {
  impl_->scene.setArrangement(a);
  impl_->hold(o, grasp);
  return impl_->query(a, from, to, true, why, stop);
}

std::optional<GraspConfs> MotionPlanner::sampleGraspConfs(
    const Arrangement& cur, int o, const Pose& target, std::mt19937_64& rng, MotionFailure* why,
    const ob::PlannerTerminationCondition& stop) {
  const Stopwatch watch(impl_->grasp_time);
  Impl& m = *impl_;
  CollisionScene& scene = m.scene;
  Robot& robot = m.robot;
  scene.setArrangement(cur);
  scene.setHeld(o, Pose::Identity());  // validates o
  const std::string& name = m.problem.objects()[o].name;
  if (m.grasps[static_cast<std::size_t>(o)].empty())
    return fail(why, MotionStatus::NoGrasp,
                "object " + name + " has no grasp that fits the gripper");
  Arrangement next = cur;  // where the arm retreats from the place
  next[static_cast<std::size_t>(o)] = target;
  // With o attached, the pick and the place scene are the same: robot + o vs cur \ o. The
  // failure reported is that of the attempt that got furthest.
  enum Stage {
    kNoPickIk,
    kPickCollides,
    kNoPlaceIk,
    kPlaceCollides,
    kPickSegment,
    kPlaceSegment
  } furthest = kNoPickIk;
  std::string collision;
  MotionFailure segment;
  const std::vector<Pose> ranked = m.rankedGrasps(o, cur[o], target, rng);
  const int attempts = std::min(m.params.grasp_attempts, static_cast<int>(ranked.size()));
  // The collision-free IK solutions at TCP pose `tcp` (the scene holding o at the grasp).
  const auto validIk = [&](const Pose& tcp, Stage reached) {
    std::vector<JointVector> valid;
    for (const JointVector& q : robot.inverseKinematics(tcp, rng, m.params.ik_solutions)) {
      furthest = std::max(furthest, reached);
      if (scene.valid(q, &collision)) valid.push_back(q);
    }
    return valid;
  };
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (stop) return fail(why, MotionStatus::Stopped, "stopped while sampling grasps of " + name);
    const Pose& grasp = ranked[static_cast<std::size_t>(attempt)];
    m.hold(o, grasp);
    // Both ends' IK first; the straight segments, which cost more, only when both have some.
    const std::vector<JointVector> picks = validIk(cur[o] * grasp, kPickCollides);
    if (picks.empty()) continue;
    furthest = std::max(furthest, kNoPlaceIk);
    std::vector<JointVector> places = validIk(target * grasp, kPlaceCollides);
    if (places.empty()) continue;
    furthest = std::max(furthest, kPickSegment);
    std::optional<JointVector> pick;
    for (const JointVector& q : picks)
      if (m.graspEndsFeasible(cur, cur, o, grasp, q, true, &segment)) {
        pick = q;
        break;
      }
    if (!pick) continue;
    furthest = kPlaceSegment;
    // The place solutions nearest the pick first.
    std::sort(places.begin(), places.end(), [&](const JointVector& a, const JointVector& b) {
      return (a - *pick).norm() < (b - *pick).norm();
    });
    for (const JointVector& q : places)
      if (m.graspEndsFeasible(cur, next, o, grasp, q, false, &segment))
        return GraspConfs{grasp, *pick, q};
  }
  const std::string tried = " (" + std::to_string(attempts) + " grasps tried)";
  switch (furthest) {
    case kNoPickIk:
      return fail(why, MotionStatus::Unreachable, "no IK solution grasping " + name + tried);
    case kPickCollides:
      return fail(why, MotionStatus::GraspInCollision,
                  "every IK solution grasping " + name + " collides, last: " + collision + tried);
    case kPickSegment:
      return fail(
          why, MotionStatus::StraightInfeasible,
          "no pick of " + name + " has its straight segments, last: " + segment.reason + tried);
    case kNoPlaceIk:
      return fail(why, MotionStatus::Unreachable,
                  "no IK solution placing " + name + " at the target" + tried);
    case kPlaceCollides:
      return fail(why, MotionStatus::GraspInCollision,
                  "every IK solution placing " + name + " collides, last: " + collision + tried);
    case kPlaceSegment:
      break;
  }
  return fail(
      why, MotionStatus::StraightInfeasible,
      "no place of " + name + " has its straight segments, last: " + segment.reason + tried);
}

}  // namespace sast
