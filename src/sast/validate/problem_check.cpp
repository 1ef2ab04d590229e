// SPDX-License-Identifier: BSD-3-Clause
#include "sast/validate/problem_check.h"

#include <cstdio>
#include <future>

namespace sast {
namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g m", v);
  return buf;
}

std::string message(const ArrangementVerdict& v, const Problem& problem) {
  if (!v.collision_free)
    return "invalid: " + v.collision.a + " collides with " + v.collision.b + " (depth " +
           metres(v.collision.depth) + ")";
  if (!v.stable)
    return "invalid: " + problem.objects()[v.moved.object].name + " moved " +
           metres(v.moved.displacement) + " (tolerance " + metres(v.tolerance) + ")";
  return "valid";
}

}  // namespace

ArrangementVerdict checkArrangement(const Problem& problem, const Arrangement& a) {
  SimulatorOptions options;
  options.early_exit = false;
  Simulator sim(problem, options);
  ArrangementVerdict v;
  v.tolerance = problem.physics().displacement_tolerance;
  v.collision_free = sim.collisionFree(a, &v.collision);
  if (v.collision_free) v.stable = sim.stable(a, &v.moved);
  v.message = message(v, problem);
  return v;
}

ProblemVerdict checkProblem(const Problem& problem) {
  std::future<ArrangementVerdict> goal =
      std::async(std::launch::async, [&] { return checkArrangement(problem, problem.goal()); });
  ProblemVerdict v;
  v.start = checkArrangement(problem, problem.start());
  v.goal = goal.get();
  return v;
}

}  // namespace sast
