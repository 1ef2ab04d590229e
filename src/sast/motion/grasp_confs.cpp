// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <functional>

#include "sast/core/stopwatch.h"
#include "sast/motion/motion_planner.h"
#include "sast/motion/motion_planner_impl.h"

namespace sast {

using motion_detail::fail;
using motion_detail::failStraight;

namespace ob = ompl::base;

bool MotionPlanner::Impl::graspEndsFeasible(const Arrangement& held_in, const Arrangement& free_in,
                                            int o, const Pose& grasp, const JointVector& q,
                                            bool pick, MotionFailure* why) {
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

std::vector<Pose> MotionPlanner::Impl::rankedGrasps(int o, const Pose& pick, const Pose& place,
                                                    std::mt19937_64& rng) {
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
      return failStraight(
          why, segment.segment, segment.cause,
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
  return failStraight(
      why, segment.segment, segment.cause,
      "no place of " + name + " has its straight segments, last: " + segment.reason + tried);
}

}  // namespace sast
