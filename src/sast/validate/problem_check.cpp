// SPDX-License-Identifier: BSD-3-Clause
#include "sast/validate/problem_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <future>
#include <random>

#include "sast/core/symmetry.h"
#include "sast/motion/motion_planner.h"

namespace sast {
namespace {

std::string metres(double v) { return fmt::format("{:.3g} m", v); }

std::string message(const ArrangementVerdict& v, const Problem& problem) {
  if (!v.collision_free)
    return "invalid: " + v.collision.a + " collides with " + v.collision.b + " (depth " +
           metres(v.collision.depth) + ")";
  if (!v.stable)
    return "invalid: " + problem.objects()[v.moved.object].name + " moved " +
           metres(v.moved.displacement) + " (tolerance " + metres(v.tolerance) + ")";
  return "valid";
}

/// Empty when `p` is inside the workspace box, else which bound it passes.
std::string outside(const Workspace& w, const Eigen::Vector3d& p) {
  const char* axis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (p[i] < w.min[i])
      return fmt::format("{} {:.3g} m below the workspace's {:.3g}", axis[i], p[i], w.min[i]);
    if (p[i] > w.max[i])
      return fmt::format("{} {:.3g} m beyond the workspace's {:.3g}", axis[i], p[i], w.max[i]);
  }
  return "";
}

/// The hand's approach direction in the world: the TCP's z axis at `object_pose * grasp`.
std::string approach(const Pose& object_pose, const Pose& grasp) {
  const double down = -(object_pose * grasp).linear().col(2).z();
  return down > 0.5 ? "from above" : down < -0.5 ? "from below" : "from the side";
}

// Sizes a tabletop arm handles are centimetres to a metre, masses grams to kilograms: beyond
// these a number was most likely typed in millimetres or grams (the problem file's ranges,
// docs/formats.md, allow them).
constexpr double kLargestPlausibleSize = 2.0;   // m
constexpr double kLargestPlausibleMass = 50.0;  // kg

std::vector<std::string> unitWarnings(const Object& o) {
  std::vector<std::string> out;
  const Shape& s = o.shape;
  double size = 0;
  const char* what = "size";
  switch (s.type) {
    case Shape::Type::Box:
      size = s.size.maxCoeff();
      break;
    case Shape::Type::Sphere:
      size = s.radius;
      what = "radius";
      break;
    case Shape::Type::Cylinder:
      size = std::max(s.radius, s.length);
      what = s.radius >= s.length ? "radius" : "length";
      break;
  }
  if (size > kLargestPlausibleSize)
    out.push_back(fmt::format("{} {:g} m: millimetres? ({:g} m)", what, size, size / 1000));
  if (o.mass > kLargestPlausibleMass)
    out.push_back(fmt::format("mass {:g} kg: grams? ({:g} kg)", o.mass, o.mass / 1000));
  return out;
}

/// Whether object `o` can be grasped at `pose`, by the planner's own SampleGraspConfs (pick and
/// place both there: reachable, clear of the obstacles, executable). The other objects are
/// parked out of the world, as the simulator parks them: the planner may move them away first.
PlacementVerdict placement(MotionPlanner& planner, const Problem& problem, int o, const Pose& pose,
                           std::mt19937_64& rng) {
  PlacementVerdict v;
  v.outside = outside(problem.workspace(), pose.translation());
  v.inside_workspace = v.outside.empty();
  Arrangement alone(problem.objects().size());
  for (std::size_t i = 0; i < alone.size(); ++i)
    alone[i] = poseFromXyzRpy({10.0 * static_cast<double>(i), 0, -1000}, Eigen::Vector3d::Zero());
  alone[static_cast<std::size_t>(o)] = pose;
  MotionFailure why;
  if (const auto confs = planner.sampleGraspConfs(alone, o, pose, rng, &why)) {
    v.graspable = true;
    v.grasp = confs->grasp;
    v.approach = approach(pose, confs->grasp);
  } else {
    v.why = why.reason.empty() ? motionStatusName(why.status) : why.reason;
  }
  return v;
}

}  // namespace

std::string ObjectVerdict::message() const {
  std::vector<std::string> reasons;
  if (moves && grasps == 0) reasons.push_back("no grasp of its shape fits the gripper");
  for (const auto& [where, p] :
       {std::pair<const char*, const PlacementVerdict&>{"start", start}, {"goal", goal}}) {
    if (!p.inside_workspace) reasons.push_back(std::string("at ") + where + ": " + p.outside);
    if (moves && grasps > 0 && !p.graspable)
      reasons.push_back(std::string("no grasp at ") + where + ": " + p.why);
  }
  if (!reasons.empty()) {
    std::string out = "invalid: ";
    for (const std::string& r : reasons) out += (&r == &reasons.front() ? "" : "; ") + r;
    return out;
  }
  if (!moves) return "ok: stays where it is";
  if (start.approach == goal.approach)
    return "ok: grasped " + start.approach + " at start and goal";
  return "ok: grasped " + start.approach + " at start, " + goal.approach + " at goal";
}

ArrangementVerdict checkArrangement(const Problem& problem, const Arrangement& a) {
  const ArrangementJudgement j = judgeArrangement(problem, a);
  ArrangementVerdict v;
  v.tolerance = problem.physics().displacement_tolerance;
  v.collision_free = j.collision_free;
  v.collision = j.collision;
  v.stable = j.stable;
  v.moved = j.moved;
  v.message = message(v, problem);
  return v;
}

std::vector<ObjectVerdict> checkObjects(const Problem& problem) {
  MotionPlanner planner(problem);
  std::mt19937_64 rng(1);
  const std::vector<Symmetry> symmetries = problem.symmetries();
  std::vector<ObjectVerdict> out;
  for (std::size_t i = 0; i < problem.objects().size(); ++i) {
    const Object& object = problem.objects()[i];
    const int o = static_cast<int>(i);
    ObjectVerdict v;
    v.name = object.name;
    const Pose &from = problem.start()[i], &to = problem.goal()[i];
    v.moves = (from.translation() - to.translation()).norm() > 1e-9 ||
              rotationAngle(symmetries[i], from, to) > 1e-9;
    v.grasps = static_cast<int>(planner.robot().grasps(object.shape).size());
    v.start = placement(planner, problem, o, from, rng);
    v.goal = placement(planner, problem, o, to, rng);
    v.warnings = unitWarnings(object);
    out.push_back(std::move(v));
  }
  return out;
}

ProblemVerdict checkProblem(const Problem& problem) {
  std::future<ArrangementVerdict> start =
      std::async(std::launch::async, [&] { return checkArrangement(problem, problem.start()); });
  std::future<ArrangementVerdict> goal =
      std::async(std::launch::async, [&] { return checkArrangement(problem, problem.goal()); });
  ProblemVerdict v;
  v.objects = checkObjects(problem);
  v.start = start.get();
  v.goal = goal.get();
  return v;
}

}  // namespace sast
