// SPDX-License-Identifier: BSD-3-Clause
#include <cstdio>
#include <future>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "sast/io/problem_io.h"
#include "sast/sim/simulator.h"

namespace sast::cli {

namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g m", v);
  return buf;
}

/// The verdict on one arrangement: collision-free, then stable.
struct Verdict {
  bool collision_free = true;
  CollisionReport collision;  ///< when not collision_free
  bool stable = true;
  StabilityReport moved;  ///< when not stable
  double tolerance = 0;   ///< m, the displacement tolerance

  bool valid() const { return collision_free && stable; }
};

Verdict judge(Simulator& sim, const Arrangement& a) {
  Verdict v;
  v.tolerance = sim.problem().physics().displacement_tolerance;
  v.collision_free = sim.collisionFree(a, &v.collision);
  if (v.collision_free) v.stable = sim.stable(a, &v.moved);
  return v;
}

/// "valid", or "invalid: " and why (the colliding pair, or the object that moved and how far).
std::string text(const Verdict& v, const Problem& problem) {
  if (!v.collision_free)
    return "invalid: " + v.collision.a + " collides with " + v.collision.b + " (depth " +
           metres(v.collision.depth) + ")";
  if (!v.stable)
    return "invalid: " + problem.objects()[v.moved.object].name + " moved " +
           metres(v.moved.displacement) + " (tolerance " + metres(v.tolerance) + ")";
  return "valid";
}

/// The same as JSON (docs/formats.md, machine-readable output).
nlohmann::json json(const Verdict& v, const Problem& problem) {
  nlohmann::json j{{"valid", v.valid()}, {"message", text(v, problem)}};
  if (!v.collision_free)
    j["collision"] = {{"a", v.collision.a}, {"b", v.collision.b}, {"depth", v.collision.depth}};
  else if (!v.stable)
    j["moved"] = {{"object", problem.objects()[v.moved.object].name},
                  {"displacement", v.moved.displacement},
                  {"tolerance", v.tolerance}};
  return j;
}

struct CheckOptions {
  std::string problem;
  bool json = false;
};

}  // namespace

void addCheck(CLI::App& app, int& status) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Check that the start and goal arrangements are collision-free and stable");
  cmd->add_option("problem", opts->problem, "problem file (YAML)")->required();
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->callback([opts, &status] {
    const Problem problem = loadProblem(opts->problem);
    // The whole settle time even after an object moved too far, to tell how far it goes.
    SimulatorOptions options;
    options.early_exit = false;
    // Start and goal are independent: each is judged by a simulator of its own (one per
    // thread, as Simulator requires) on a thread of its own, which halves the wait on two cores
    // for large problems (a stability check of 1000 cubes is tens of seconds).
    const auto run = [&](const Arrangement& a) {
      Simulator sim(problem, options);
      return judge(sim, a);
    };
    std::future<Verdict> goal_verdict = std::async(std::launch::async, run, problem.goal());
    const Verdict start = run(problem.start());
    const Verdict goal = goal_verdict.get();
    status = start.valid() && goal.valid() ? kOk : kInvalid;
    if (opts->json) {
      std::cout << nlohmann::json{{"problem", problem.name()},
                                  {"valid", status == kOk},
                                  {"start", json(start, problem)},
                                  {"goal", json(goal, problem)}}
                       .dump(2)
                << "\n";
      return;
    }
    std::cout << "start: " << text(start, problem) << "\n";
    std::cout << "goal: " << text(goal, problem) << "\n";
  });
}

}  // namespace sast::cli
