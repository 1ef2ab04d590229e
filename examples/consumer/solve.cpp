// SPDX-License-Identifier: BSD-3-Clause
// Loads a problem, solves it with SAST, simplifies the plan, validates it and writes it:
//   solve PROBLEM.yaml PLAN.json [SEED]
#include <cstdlib>
#include <iostream>
#include <string>

#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/validate/validator.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: solve PROBLEM.yaml PLAN.json [SEED]\n";
    return 2;
  }
  try {
    const sast::Problem problem = sast::loadProblem(argv[1]);
    sast::SastParams params;
    params.seed = argc > 3 ? std::stoull(argv[3]) : 1;
    params.time_limit = 120;
    sast::SastResult result = sast::Sast(problem, params).solve();
    if (result.status != sast::SastStatus::Solved) {
      std::cerr << "no plan: " << result.reason << "\n";
      return 3;
    }
    sast::SimplifyParams simplify;
    simplify.motion = params.motion;
    const sast::Plan plan =
        sast::PlanSimplifier(problem, simplify).simplify(result.plan, params.seed);
    const sast::ValidationResult verdict = sast::validatePlan(problem, plan);
    if (!verdict.valid) {
      std::cerr << "invalid plan: " << verdict.message << "\n";
      return 1;
    }
    sast::savePlan(plan, problem, argv[2]);
    std::cout << "solved " << problem.name() << ": " << plan.steps.size() << " steps ("
              << result.plan.steps.size() << " before simplification), valid\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
