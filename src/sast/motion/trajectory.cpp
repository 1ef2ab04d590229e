// SPDX-License-Identifier: BSD-3-Clause
#include "sast/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sast/core/error.h"

namespace sast {
namespace {

/// Segments shorter than this (in the joint space's Euclidean norm) are repeated waypoints.
constexpr double kZeroLength = 1e-12;
/// Unit directions closer than this belong to one straight line (densified segments of one
/// straight move differ by rounding only).
constexpr double kCollinear = 1e-9;

/// The fastest rest-to-rest motion over a distance `length` along a line with speed at most
/// `v` and acceleration at most `a` (bang-coast-bang; without the coast when too short to reach
/// v): distance, speed and acceleration as functions of the time since its start.
class SpeedProfile {
 public:
  SpeedProfile(double length, double v, double a) : length_(length), a_(a) {
    peak_ = std::min(v, std::sqrt(length * a));  // triangular when v is out of reach
    ramp_time_ = peak_ / a;
    ramp_length_ = 0.5 * peak_ * ramp_time_;
    total_ = 2 * ramp_time_ + (length - 2 * ramp_length_) / peak_;
  }

  double duration() const { return total_; }
  /// Where the speed stops rising and starts falling (equal for a triangular profile).
  double rampLength() const { return ramp_length_; }

  /// The time at which the distance travelled is s (in [0, length]).
  double timeAt(double s) const {
    if (s <= ramp_length_) return std::sqrt(2 * s / a_);
    if (s <= length_ - ramp_length_) return ramp_time_ + (s - ramp_length_) / peak_;
    return total_ - std::sqrt(2 * std::max(0.0, length_ - s) / a_);
  }
  double speedAt(double t) const {
    return std::clamp(std::min({a_ * t, peak_, a_ * (total_ - t)}), 0.0, peak_);
  }
  /// The acceleration from time t on (until the next switching point).
  double accelerationAfter(double t) const {
    constexpr double kEps = 1e-12;
    if (t < ramp_time_ - kEps) return a_;
    if (t < total_ - ramp_time_ - kEps) return 0;
    return t < total_ - kEps ? -a_ : 0;
  }

 private:
  double length_, a_, peak_, ramp_time_, ramp_length_, total_;
};

TrajectoryPoint restPoint(const JointVector& q, double time) {
  const JointVector zero = JointVector::Zero(q.size());
  return {time, q, zero, zero};
}

/// The last waypoint index j > i such that segments i..j-1 are one straight line.
std::size_t runEnd(const JointPath& path, std::size_t i, const JointVector& direction) {
  std::size_t j = i + 1;
  while (j + 1 < path.size()) {
    const JointVector d = path[j + 1] - path[j];
    const double n = d.norm();
    if (n <= kZeroLength || (d / n - direction).norm() > kCollinear) break;
    ++j;
  }
  return j;
}

}  // namespace

TimedPath timePath(const JointPath& path, const JointVector& max_velocity,
                   const JointVector& max_acceleration, double start_time) {
  TimedPath points{restPoint(path.front(), start_time)};
  double t = start_time;
  for (std::size_t i = 0; i + 1 < path.size();) {
    const JointVector first = path[i + 1] - path[i];
    if (first.norm() <= kZeroLength) {  // a repeated waypoint: the same point again
      points.push_back(restPoint(path[++i], t));
      continue;
    }
    const std::size_t j = runEnd(path, i, first.normalized());
    const JointVector delta = path[j] - path[i];
    const double length = delta.norm();
    const JointVector u = delta / length;
    // The line's speed and acceleration bounds: the tightest joint's.
    double v = INFINITY, a = INFINITY;
    for (Eigen::Index k = 0; k < u.size(); ++k) {
      if (std::abs(u[k]) == 0) continue;
      v = std::min(v, max_velocity[k] / std::abs(u[k]));
      a = std::min(a, max_acceleration[k] / std::abs(u[k]));
    }
    const SpeedProfile profile(length, v, a);
    // The points of this line: its waypoints after path[i] and the switching points, by distance.
    struct Stop {
      double s;
      const JointVector* waypoint;  ///< nullptr: a switching point
    };
    std::vector<Stop> stops;
    for (std::size_t k = i + 1; k <= j; ++k)
      stops.push_back({(path[k] - path[i]).dot(u), &path[k]});
    for (const double s : {profile.rampLength(), length - profile.rampLength()}) {
      const bool at_waypoint = std::any_of(stops.begin(), stops.end(), [&](const Stop& w) {
        return w.waypoint && std::abs(w.s - s) <= 1e-12 * length;
      });
      const bool twice = std::any_of(stops.begin(), stops.end(), [&](const Stop& w) {
        return !w.waypoint && std::abs(w.s - s) <= 1e-12 * length;
      });
      if (!at_waypoint && !twice && s > 0 && s < length) stops.push_back({s, nullptr});
    }
    std::sort(stops.begin(), stops.end(), [](const Stop& x, const Stop& y) { return x.s < y.s; });
    points.back().acceleration = a * u;
    for (const Stop& stop : stops) {
      const double local = stop.waypoint == &path[j] ? profile.duration() : profile.timeAt(stop.s);
      points.push_back({t + local,
                        stop.waypoint ? *stop.waypoint : JointVector(path[i] + stop.s * u),
                        profile.speedAt(local) * u, profile.accelerationAfter(local) * u});
    }
    points.back().velocity.setZero();
    points.back().acceleration.setZero();
    t += profile.duration();
    i = j;
  }
  return points;
}

std::vector<StepTiming> timePlan(const Problem& problem, const Robot& robot, const Plan& plan,
                                 const TimingParams& params) {
  checkParams(params, "timing parameters");
  const JointVector v = robot.velocityLimits() * params.velocity_scale;
  const JointVector a = robot.accelerationLimits() * params.acceleration_scale;
  std::vector<StepTiming> timing;
  double t = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    const std::string key = "plan: steps[" + std::to_string(k) + "]";
    if (step.object < 0 || step.object >= static_cast<int>(problem.objects().size()))
      throw InputError(key + ".object: no object " + std::to_string(step.object));
    for (const JointPath* path : {&step.transit, &step.transfer}) {
      const char* name = path == &step.transit ? ".transit" : ".transfer";
      if (path->empty()) throw InputError(key + name + ": the path is empty");
      for (const JointVector& q : *path)
        if (static_cast<std::size_t>(q.size()) != robot.dof() || !q.allFinite())
          throw InputError(key + name + ": expected " + std::to_string(robot.dof()) +
                           " finite joint values per waypoint");
    }
    StepTiming s;
    s.transit = timePath(step.transit, v, a, t);
    s.close = {s.transit.back().time, s.transit.back().time + params.gripper_time,
               robot.graspWidth(problem.objects()[step.object].shape, step.grasp)};
    s.transfer = timePath(step.transfer, v, a, s.close.end);
    s.open = {s.transfer.back().time, s.transfer.back().time + params.gripper_time,
              robot.gripper().max_opening};
    t = s.open.end;
    timing.push_back(std::move(s));
  }
  return timing;
}

std::vector<StepTiming> timePlan(const Problem& problem, const Plan& plan,
                                 const TimingParams& params) {
  checkParams(params, "timing parameters");
  return timePlan(problem, Robot(problem.robot()), plan, params);
}

Plan timedPlan(const Problem& problem, Plan plan, const TimingParams& params) {
  if (plan.timing.empty()) plan.timing = timePlan(problem, plan, params);
  return plan;
}

}  // namespace sast
