// SPDX-License-Identifier: BSD-3-Clause
#include "sast/validate/validator.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/robot/robot.h"
#include "sast/sim/simulator.h"
#include "sast/validate/replay.h"
#include "sast/validate/scene.h"

namespace sast {
namespace {

const char* phaseName(Phase phase) { return phase == Phase::Transit ? "transit" : "transfer"; }

ValidationResult failure(Check check, std::string message) {
  ValidationResult r;
  r.valid = false;
  r.check = check;
  r.message = std::string(checkName(check)) + ": " + message;
  return r;
}

/// Index of the joint that differs most between a and b.
Eigen::Index largestJointChange(const JointVector& a, const JointVector& b) {
  Eigen::Index j = 0;
  (a - b).cwiseAbs().maxCoeff(&j);
  return j;
}

/// "0.01230 m, 0.04000 rad": how far pose b is from pose a.
std::string poseOffset(const Pose& a, const Pose& b) {
  return fmt::format("{:.5f} m, {:.5f} rad", (a.translation() - b.translation()).norm(),
                     rotationAngle(a, b));
}

double poseError(const Pose& a, const Pose& b) {
  return std::max((a.translation() - b.translation()).norm(), rotationAngle(a, b));
}

/// The static checks of one plan, in the order validatePlan() documents.
class Validator {
 public:
  Validator(const Problem& problem, const Plan& plan, const ValidateParams& params,
            const std::atomic<bool>* interrupt)
      : problem_(problem),
        plan_(plan),
        p_(params),
        interrupt_(interrupt),
        robot_(problem.robot()),
        scene_(problem, robot_, params.contact_tolerance, params.held_tolerance) {
    requireShape();
  }

  ValidationResult run() {
    if (auto r = jointNames()) return *r;
    if (auto r = startAndGoal()) return *r;
    if (auto r = arrangements()) return *r;
    if (auto r = stepObjects()) return *r;
    if (auto r = motions()) return *r;
    if (auto r = timing()) return *r;
    if (p_.execute) return replayPlan(problem_, robot_, plan_, p_, interrupt_);
    return {};
  }

 private:
  using Result = std::optional<ValidationResult>;

  Result stopped() const {
    if (interrupt_ && *interrupt_) return interruptedResult();
    return std::nullopt;
  }

  /// Misuse, not an invalid plan: a plan that does not even fit the problem.
  void requireShape() const {
    const std::size_t n = problem_.objects().size();
    if (plan_.arrangements.size() != plan_.steps.size() + 1)
      throw InputError("plan: arrangements: expected one more than steps");
    for (std::size_t k = 0; k < plan_.arrangements.size(); ++k)
      if (plan_.arrangements[k].size() != n)
        throw InputError(fmt::format("plan: arrangements[{}]: {} poses for {} objects", k,
                                     plan_.arrangements[k].size(), n));
    for (std::size_t k = 0; k < plan_.steps.size(); ++k) {
      const PlanStep& s = plan_.steps[k];
      if (s.object < 0 || s.object >= static_cast<int>(n))
        throw InputError(fmt::format("plan: steps[{}].object: no object {}", k, s.object));
      for (const JointPath* path : {&s.transit, &s.transfer})
        for (const JointVector& q : *path)
          if (static_cast<std::size_t>(q.size()) != robot_.dof())
            throw InputError(fmt::format("plan: steps[{}]: a waypoint of {} values for {} joints",
                                         k, q.size(), robot_.dof()));
    }
    if (!plan_.timing.empty() && plan_.timing.size() != plan_.steps.size())
      throw InputError(fmt::format("plan: timing: {} entries for {} steps", plan_.timing.size(),
                                   plan_.steps.size()));
    for (std::size_t k = 0; k < plan_.timing.size(); ++k)
      for (const TimedPath* path : {&plan_.timing[k].transit, &plan_.timing[k].transfer})
        for (const TrajectoryPoint& p : *path)
          for (const JointVector* v : {&p.position, &p.velocity, &p.acceleration})
            if (static_cast<std::size_t>(v->size()) != robot_.dof())
              throw InputError(fmt::format("plan: timing[{}]: a point of {} values for {} joints",
                                           k, v->size(), robot_.dof()));
  }

  const std::string& name(int object) const { return problem_.objects()[object].name; }

  Result jointNames() const {
    if (plan_.joint_names == robot_.jointNames()) return std::nullopt;
    std::string expected;
    for (const std::string& n : robot_.jointNames()) expected += (expected.empty() ? "" : ", ") + n;
    return failure(Check::JointNames,
                   "the plan's joint names are not the robot's arm joints (" + expected + ")");
  }

  Result startAndGoal() const {
    const auto compare = [&](Check check, int k, const Arrangement& expected,
                             const char* what) -> Result {
      for (std::size_t i = 0; i < expected.size(); ++i) {
        const Pose& pose = plan_.arrangements[k][i];
        // An object that looks the same turned (its symmetry) may show the goal turned.
        if (approxEqual(problem_.objects()[i].symmetry, pose, expected[i], p_.pose_tolerance))
          continue;
        ValidationResult r = failure(
            check, fmt::format("arrangement {}: {} is {} from its {} pose", k,
                               name(static_cast<int>(i)), poseOffset(pose, expected[i]), what));
        r.arrangement = k;
        r.object = static_cast<int>(i);
        r.amount = poseError(pose, expected[i]);
        return r;
      }
      return std::nullopt;
    };
    if (auto r = compare(Check::Start, 0, problem_.start(), "start")) return r;
    return compare(Check::Goal, static_cast<int>(plan_.steps.size()), problem_.goal(), "goal");
  }

  Result arrangements() {
    Simulator sim(problem_);
    for (std::size_t k = 0; k < plan_.arrangements.size(); ++k) {
      if (auto r = stopped()) return r;
      const Arrangement& a = plan_.arrangements[k];
      if (const auto pair = scene_.arrangementCollision(a)) {
        ValidationResult r = failure(Check::ArrangementCollision,
                                     fmt::format("arrangement {}: {} (penetration beyond {} m)", k,
                                                 *pair, p_.contact_tolerance));
        r.arrangement = static_cast<int>(k);
        return r;
      }
      StabilityReport report;
      if (!sim.stable(a, &report)) {
        ValidationResult r = failure(
            Check::ArrangementStability,
            fmt::format(
                "arrangement {}: {} moves {:.4g} m when simulated for {} s (tolerance {} m)", k,
                name(report.object), report.displacement, problem_.physics().settle_time,
                problem_.physics().displacement_tolerance));
        r.arrangement = static_cast<int>(k);
        r.object = report.object;
        r.amount = report.displacement;
        return r;
      }
    }
    return std::nullopt;
  }

  Result stepObjects() const {
    for (std::size_t k = 0; k < plan_.steps.size(); ++k) {
      const Arrangement& before = plan_.arrangements[k];
      const Arrangement& after = plan_.arrangements[k + 1];
      std::vector<int> moved;
      for (std::size_t i = 0; i < before.size(); ++i)
        if (!approxEqual(before[i], after[i], p_.pose_tolerance))
          moved.push_back(static_cast<int>(i));
      const int object = plan_.steps[k].object;
      if (moved.size() <= 1 && (moved.empty() || moved[0] == object)) continue;
      std::string names;
      for (int i : moved)
        names += fmt::format("{}{} ({})", names.empty() ? "" : ", ", name(i),
                             poseOffset(before[i], after[i]));
      const std::string what =
          moved.size() == 1 ? fmt::format("step {} names {} but moves {} from arrangement {} to {}",
                                          k, name(object), names, k, k + 1)
                            : fmt::format(
                                  "step {} moves {} objects from arrangement {} to {}: {}; a step "
                                  "moves only its object {}",
                                  k, moved.size(), k, k + 1, names, name(object));
      ValidationResult r = failure(Check::StepObjects, what);
      r.step = static_cast<int>(k);
      r.object = moved[0] == object ? moved[1] : moved[0];
      r.amount = poseError(before[r.object], after[r.object]);
      return r;
    }
    return std::nullopt;
  }

  Result motions() {
    JointVector q = Eigen::Map<const Eigen::VectorXd>(problem_.robot().start.data(),
                                                      problem_.robot().start.size());
    for (std::size_t k = 0; k < plan_.steps.size(); ++k) {
      if (auto r = stopped()) return r;
      const PlanStep& s = plan_.steps[k];
      const int step = static_cast<int>(k);
      const Arrangement& before = plan_.arrangements[k];
      const char* from = k == 0 ? "q_start" : "the previous step's place configuration";
      if (auto r = path(step, Phase::Transit, s.transit, q, from, before, -1, s.grasp)) return r;
      if (auto r = grasp(step, Phase::Transit, before[s.object] * s.grasp, s.object)) return r;
      if (auto r = path(step, Phase::Transfer, s.transfer, s.transit.back(),
                        "the pick configuration", before, s.object, s.grasp))
        return r;
      if (auto r =
              grasp(step, Phase::Transfer, plan_.arrangements[k + 1][s.object] * s.grasp, s.object))
        return r;
      q = s.transfer.back();
    }
    return std::nullopt;
  }

  ValidationResult pathFailure(Check check, int step, Phase phase, int waypoint,
                               const std::string& what) const {
    ValidationResult r = failure(
        check, fmt::format("step {} {} waypoint {}: {}", step, phaseName(phase), waypoint, what));
    r.step = step;
    r.phase = phase;
    r.waypoint = waypoint;
    return r;
  }

  /// Continuity, joint limits and collisions of one TRANSIT (held < 0) or TRANSFER.
  Result path(int step, Phase phase, const JointPath& path, const JointVector& from,
              const char* from_name, const Arrangement& a, int held, const Pose& grasp) {
    if (path.empty()) {
      ValidationResult r = pathFailure(Check::Continuity, step, phase, 0, "the path is empty");
      r.waypoint = -1;
      return r;
    }
    const std::vector<std::string>& joints = robot_.jointNames();
    const double start_gap = (path[0] - from).cwiseAbs().maxCoeff();
    if (start_gap > p_.joint_tolerance) {
      const Eigen::Index j = largestJointChange(path[0], from);
      ValidationResult r = pathFailure(
          Check::Continuity, step, phase, 0,
          fmt::format("starts {:.4g} rad ({}) away from {}", start_gap, joints[j], from_name));
      r.amount = start_gap;
      return r;
    }
    for (std::size_t i = 0; i < path.size(); ++i) {
      const JointVector& q = path[i];
      if (!robot_.withinLimits(q, p_.joint_tolerance)) {
        Eigen::Index j = 0;
        const JointVector below = robot_.lowerLimits() - q, above = q - robot_.upperLimits();
        below.cwiseMax(above).maxCoeff(&j);
        ValidationResult r =
            pathFailure(Check::JointLimits, step, phase, static_cast<int>(i),
                        fmt::format("{} = {:.6g} is outside its limits [{:.6g}, {:.6g}]", joints[j],
                                    q[j], robot_.lowerLimits()[j], robot_.upperLimits()[j]));
        r.amount = q[j];
        return r;
      }
      if (i == 0) continue;
      const double jump = (q - path[i - 1]).cwiseAbs().maxCoeff();
      if (jump > p_.max_joint_step) {
        ValidationResult r =
            pathFailure(Check::Continuity, step, phase, static_cast<int>(i),
                        fmt::format("{} jumps {:.4g} rad from waypoint {} (max_joint_step {} rad)",
                                    joints[largestJointChange(q, path[i - 1])], jump, i - 1,
                                    p_.max_joint_step));
        r.amount = jump;
        return r;
      }
    }
    scene_.setMotion(a, held, grasp);
    const auto collision = [&](int waypoint, const JointVector& q,
                               const std::string& where) -> Result {
      const auto pair = scene_.motionCollision(q);
      if (!pair) return std::nullopt;
      ValidationResult r =
          pathFailure(Check::PathCollision, step, phase, waypoint,
                      *pair + where + (held >= 0 ? ", holding " + name(held) : ""));
      r.object = held;
      return r;
    };
    if (auto r = collision(0, path[0], "")) return r;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const JointVector& q0 = path[i - 1];
      const JointVector& q1 = path[i];
      const long n = stepsUp((q1 - q0).cwiseAbs().maxCoeff() / p_.resolution);
      for (long s = 1; s <= n; ++s) {
        const double t = static_cast<double>(s) / n;
        const std::string where =
            s == n ? ""
                   : fmt::format(" on the way to waypoint {} (at {:.3f} of the segment)", i, t);
        if (auto r = collision(static_cast<int>(s == n ? i : i - 1), q0 + t * (q1 - q0), where))
          return r;
      }
    }
    return std::nullopt;
  }

  /// The timing of a timed plan: events in order, each motion within the limits and along its
  /// path (timingFailure() says what is wrong where).
  Result timing() {
    double end = 0;  // of the event before
    for (std::size_t k = 0; k < plan_.timing.size(); ++k) {
      const StepTiming& t = plan_.timing[k];
      const PlanStep& s = plan_.steps[k];
      const int step = static_cast<int>(k);
      if (auto r = timedPath(step, Phase::Transit, t.transit, s.transit, end)) return r;
      if (auto r = gripper(step, "close", t.close, t.transit.back().time)) return r;
      const double width = robot_.graspWidth(problem_.objects()[s.object].shape, s.grasp);
      if (std::abs(t.close.width - width) > 1e-6)
        return timingFailure(
            step, Phase::Transit, -1,
            fmt::format(
                "the gripper closes to {:.6g} m, {}'s width between the fingers is {:.6g} m",
                t.close.width, name(s.object), width),
            t.close.width);
      if (auto r = timedPath(step, Phase::Transfer, t.transfer, s.transfer, t.close.end)) return r;
      if (auto r = gripper(step, "open", t.open, t.transfer.back().time)) return r;
      if (t.open.width < t.close.width - 1e-9 || t.open.width > robot_.gripper().max_opening + 1e-9)
        return timingFailure(
            step, Phase::Transfer, -1,
            fmt::format("the gripper opens to {:.6g} m, outside [{:.6g}, {:.6g}] m", t.open.width,
                        t.close.width, robot_.gripper().max_opening),
            t.open.width);
      end = t.open.end;
    }
    return std::nullopt;
  }

  ValidationResult timingFailure(int step, Phase phase, int point, const std::string& what,
                                 double amount) const {
    ValidationResult r = failure(
        Check::Timing,
        point < 0 ? fmt::format("step {}: {}", step, what)
                  : fmt::format("step {} {} point {}: {}", step, phaseName(phase), point, what));
    r.step = step;
    r.phase = phase;
    r.waypoint = point;
    r.amount = amount;
    return r;
  }

  /// A gripper event after a motion that ends at `after`.
  Result gripper(int step, const char* what, const GripperEvent& e, double after) const {
    if (e.start >= after - p_.timing_tolerance && e.end >= e.start) return std::nullopt;
    return timingFailure(step, Phase::None, -1,
                         fmt::format("the gripper's {} runs from {:.6g} s to {:.6g} s, after the "
                                     "motion ending at {:.6g} s",
                                     what, e.start, e.end, after),
                         e.start);
  }

  /// One timed motion against its path: it starts at rest no earlier than `after`, its times
  /// never decrease, its velocities and accelerations stay within the robot's limits (the
  /// velocity is linear between points: its extremes are at the points), each point follows
  /// from the one before at constant acceleration, the points run through every waypoint in
  /// order and between them along the straight segment (velocity and acceleration along it).
  Result timedPath(int step, Phase phase, const TimedPath& points, const JointPath& path,
                   double after) const {
    const double tol = p_.timing_tolerance;
    const std::vector<std::string>& joints = robot_.jointNames();
    const auto fail = [&](std::size_t i, const std::string& what, double amount) -> Result {
      return timingFailure(step, phase, static_cast<int>(i), what, amount);
    };
    if (points.front().time < after - tol)
      return fail(0,
                  fmt::format("starts at {:.6g} s, before the event before it ends ({:.6g} s)",
                              points.front().time, after),
                  points.front().time);
    if (points.front().velocity.cwiseAbs().maxCoeff() > tol ||
        points.back().velocity.cwiseAbs().maxCoeff() > tol)
      return fail(points.front().velocity.cwiseAbs().maxCoeff() > tol ? 0 : points.size() - 1,
                  "a motion starts and ends at rest (velocity 0)", 0);
    const JointVector& vmax = robot_.velocityLimits();
    const JointVector& amax = robot_.accelerationLimits();
    std::size_t w = 0;  // the last waypoint passed
    if ((points[0].position - path[0]).cwiseAbs().maxCoeff() > tol)
      return fail(0, "does not start at the path's first waypoint",
                  (points[0].position - path[0]).cwiseAbs().maxCoeff());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const TrajectoryPoint& p = points[i];
      for (Eigen::Index j = 0; j < p.velocity.size(); ++j) {
        if (std::abs(p.velocity[j]) > vmax[j] * (1 + 1e-9))
          return fail(i,
                      fmt::format("{} moves at {:.6g} rad/s, beyond its limit {:.6g} rad/s",
                                  joints[j], p.velocity[j], vmax[j]),
                      p.velocity[j]);
        if (i + 1 < points.size() && std::abs(p.acceleration[j]) > amax[j] * (1 + 1e-9))
          return fail(i,
                      fmt::format("{} accelerates at {:.6g} rad/s^2, beyond its limit {:.6g} "
                                  "rad/s^2",
                                  joints[j], p.acceleration[j], amax[j]),
                      p.acceleration[j]);
      }
      if (i == 0) continue;
      const TrajectoryPoint& b = points[i - 1];
      const double dt = p.time - b.time;
      if (!(dt >= 0))
        return fail(
            i, fmt::format("at {:.6g} s, before point {} ({:.6g} s)", p.time, i - 1, b.time), dt);
      const JointVector q = b.position + b.velocity * dt + 0.5 * dt * dt * b.acceleration;
      const double off = (q - p.position).cwiseAbs().maxCoeff();
      const double dv = (b.velocity + b.acceleration * dt - p.velocity).cwiseAbs().maxCoeff();
      if (off > tol || dv > tol)
        return fail(i,
                    fmt::format("is {:.4g} rad and {:.4g} rad/s from where point {} leads at its "
                                "velocity and acceleration (tolerance {})",
                                off, dv, i - 1, tol),
                    std::max(off, dv));
      // From point i - 1 the arm moves along the segment from waypoint w to w + 1.
      if (w + 1 >= path.size())
        return fail(i, "continues past the path's last waypoint",
                    (p.position - path.back()).cwiseAbs().maxCoeff());
      const JointVector d = path[w + 1] - path[w];
      const double length = d.norm();
      const JointVector u = length > 0 ? JointVector(d / length) : JointVector(d);
      const double along = std::clamp((p.position - path[w]).dot(u), 0.0, length);
      const double from_line = (p.position - (path[w] + along * u)).cwiseAbs().maxCoeff();
      const double v_across = (b.velocity - b.velocity.dot(u) * u).cwiseAbs().maxCoeff();
      const double a_across = (b.acceleration - b.acceleration.dot(u) * u).cwiseAbs().maxCoeff();
      if (from_line > tol || v_across > tol * (1 + b.velocity.norm()) ||
          a_across > tol * (1 + b.acceleration.norm()) || b.velocity.dot(u) < -tol)
        return fail(i,
                    fmt::format("leaves the path's segment from waypoint {} to {} ({:.4g} rad "
                                "away, velocity {:.4g} rad/s and acceleration {:.4g} rad/s^2 "
                                "across it)",
                                w, w + 1, from_line, v_across, a_across),
                    from_line);
      // Point i reaches waypoint w + 1 when it is there and the next point is no nearer.
      const auto gap = [&](std::size_t k) {
        return (points[k].position - path[w + 1]).cwiseAbs().maxCoeff();
      };
      if (gap(i) <= tol && (i + 1 == points.size() || gap(i + 1) >= gap(i))) ++w;
    }
    if (w + 1 < path.size())
      return fail(points.size() - 1,
                  fmt::format("ends before the path's waypoint {} of {}", w + 1, path.size()),
                  static_cast<double>(w + 1));
    return std::nullopt;
  }

  /// The TCP at the end of the step's `phase` path against `target` (object pose * grasp).
  Result grasp(int step, Phase phase, const Pose& target, int object) {
    const JointPath& path =
        phase == Phase::Transit ? plan_.steps[step].transit : plan_.steps[step].transfer;
    const Pose tcp = robot_.tcpPose(path.back());
    if (approxEqual(tcp, target, p_.tcp_tolerance)) return std::nullopt;
    ValidationResult r = pathFailure(
        Check::Grasp, step, phase, static_cast<int>(path.size()) - 1,
        fmt::format("the {} configuration puts the TCP {} from {}'s grasp pose (tolerance {})",
                    phase == Phase::Transit ? "pick" : "place", poseOffset(tcp, target),
                    name(object), p_.tcp_tolerance));
    r.object = object;
    r.amount = poseError(tcp, target);
    return r;
  }

  const Problem& problem_;
  const Plan& plan_;
  const ValidateParams& p_;
  const std::atomic<bool>* interrupt_;
  Robot robot_;
  ValidationScene scene_;
};

}  // namespace

const char* checkName(Check check) {
  switch (check) {
    case Check::None:
      return "valid";
    case Check::JointNames:
      return "joint names";
    case Check::Start:
      return "start";
    case Check::Goal:
      return "goal";
    case Check::ArrangementCollision:
      return "arrangement collision";
    case Check::ArrangementStability:
      return "arrangement stability";
    case Check::StepObjects:
      return "step objects";
    case Check::JointLimits:
      return "joint limits";
    case Check::Continuity:
      return "continuity";
    case Check::PathCollision:
      return "path collision";
    case Check::Grasp:
      return "grasp";
    case Check::Timing:
      return "timing";
    case Check::Execution:
      return "execution";
    case Check::Interrupted:
      return "interrupted";
  }
  return "?";
}

ValidationResult interruptedResult() {
  return failure(Check::Interrupted, "stopped by the caller before the checks ended");
}

ValidationResult validatePlan(const Problem& problem, const Plan& plan,
                              const ValidateParams& params, const std::atomic<bool>* interrupt) {
  checkParams(params, "validation parameters");
  return Validator(problem, plan, params, interrupt).run();
}

}  // namespace sast
