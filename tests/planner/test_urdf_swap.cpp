// SPDX-License-Identifier: BSD-3-Clause
// SAST with the URDF test arms (mesh links, package:// URIs, fingers that open and close): the
// swap of two 2-cube stacks, the plan checked by the validator with its replay.
#include <gtest/gtest.h>

#include "sast/io/problem_io.h"
#include "sast/planner/sast.h"
#include "sast/validate/validator.h"

namespace sast {
namespace {

void expectSwapSolved(const std::string& file, std::uint64_t seed) {
  const Problem problem = loadProblem(std::string(SAST_TEST_DATA) + "/" + file);
  SastParams params;
  params.seed = seed;
  params.time_limit = 300;
  Sast planner(problem, params);
  const SastResult result = planner.solve();
  ASSERT_EQ(result.status, SastStatus::Solved) << result.reason;
  EXPECT_GE(result.plan.steps.size(), 7u);  // both top cubes twice (off, then on), a0 or b0 twice
  const ValidationResult check = validatePlan(problem, result.plan);
  EXPECT_TRUE(check.valid) << check.message;
}

TEST(UrdfSwap, PandaLikeArmSwapsTwoStacks) { expectSwapSolved("swap_panda_like.yaml", 1); }

TEST(UrdfSwap, SixJointMeshArmSwapsTwoStacks) { expectSwapSolved("swap_arm6.yaml", 1); }

}  // namespace
}  // namespace sast
