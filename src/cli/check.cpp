// SPDX-License-Identifier: BSD-3-Clause
#include <cstdio>
#include <iostream>
#include <memory>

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

/// "valid", or "invalid: " and why (the colliding pair, or the object that moved and how far).
std::string verdict(Simulator& sim, const Arrangement& a) {
  CollisionReport collision;
  if (!sim.collisionFree(a, &collision))
    return "invalid: " + collision.a + " collides with " + collision.b + " (depth " +
           metres(collision.depth) + ")";
  StabilityReport moved;
  if (!sim.stable(a, &moved))
    return "invalid: " + sim.problem().objects()[moved.object].name + " moved " +
           metres(moved.displacement) + " (tolerance " +
           metres(sim.problem().physics().displacement_tolerance) + ")";
  return "valid";
}

}  // namespace

void addCheck(CLI::App& app, int& status) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Check that the start and goal arrangements are collision-free and stable");
  cmd->add_option("problem", *path, "problem file (YAML)")->required();
  cmd->callback([path, &status] {
    const Problem problem = loadProblem(*path);
    // The whole settle time even after an object moved too far, to tell how far it goes.
    SimulatorOptions options;
    options.early_exit = false;
    Simulator sim(problem, options);
    status = kOk;
    for (const auto& [name, arrangement] :
         {std::pair{"start", &problem.start()}, std::pair{"goal", &problem.goal()}}) {
      const std::string v = verdict(sim, *arrangement);
      std::cout << name << ": " << v << "\n";
      if (v != "valid") status = kInvalid;
    }
  });
}

}  // namespace sast::cli
