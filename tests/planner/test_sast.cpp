// SPDX-License-Identifier: BSD-3-Clause
// SAST end to end on small real problems with the Panda: real DART, real OMPL, fixed seeds.
#include <gtest/gtest.h>

#include "sast/io/problem_io.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/problems/generators.h"
#include "sast/validate/validator.h"

namespace sast {
namespace {

const std::string kData = std::string(SAST_TEST_DATA) + "/planner/";

/// The same seed repeats the same search (OMPL's generators included) unless a time limit cuts
/// it differently.
SastParams testParams(std::uint64_t seed, double time_limit) {
  SastParams params;
  params.seed = seed;
  params.time_limit = time_limit;
  return params;
}

/// The plan as the independent validator (`sast validate`) judges it, replay included.
void expectValidPlan(const Problem& problem, const Plan& plan) {
  ASSERT_TRUE(plan.solved);
  EXPECT_EQ(plan.stats.length, static_cast<int>(plan.steps.size()));
  const ValidationResult check = validatePlan(problem, plan);
  EXPECT_TRUE(check.valid) << check.message;
}

/// Solves `problem` with `params` and expects a plan of at least `min_steps` moves that the
/// validator accepts; the result is returned for the test's own expectations.
SastResult expectSolved(const Problem& problem, const SastParams& params, std::size_t min_steps) {
  SastResult result = Sast(problem, params).solve();
  EXPECT_EQ(result.status, SastStatus::Solved) << result.reason;
  if (result.status != SastStatus::Solved) return result;
  EXPECT_GE(result.plan.steps.size(), min_steps);
  expectValidPlan(problem, result.plan);
  return result;
}

TEST(Sast, SwapsTwoCubes) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const SastResult result = expectSolved(problem, testParams(1, 120), 3);  // a third place
  EXPECT_GT(result.plan.stats.nodes, 2);
  EXPECT_GT(result.plan.stats.stability_checks, 0u);
  EXPECT_GT(result.plan.stats.motion_plans, 0u);
  EXPECT_EQ(result.plan.seed, 1u);
}

TEST(Sast, ReversesAStackOfThree) {
  const Problem problem = loadProblem(kData + "reverse3.yaml");
  expectSolved(problem, testParams(2, 300), 6);  // the fewest moves that reverse three cubes
}

// transform-seed4's first two cubes of the pyramid's bottom row: c0 stays, c1 comes from
// beside the table's tiles to its place 3 mm from c0, with tile4 2.9 cm beyond both (2.3 cm
// high). The only grasp there is top-down, the fingers across x, their pads 3 mm above the tile;
// the capsules of the pads reach into it, so before the exact shapes confirmed the hand's
// collisions (motion/collision_scene.cpp) neither the pick of c1 nor its place existed and
// transform-seed4 and -seed11 timed out.
TEST(Sast, PlacesAPyramidCubeBesideATile) {
  Problem::Data d = generate("transform", 4).data();
  d.objects.resize(2);
  Pose parked = Pose::Identity();
  parked.translation() = Eigen::Vector3d(0.5, 0.33, 0.025);  // outside the tiles' area
  d.start = {d.goal[0], parked};
  d.goal.resize(2);
  const Problem problem(std::move(d));
  expectSolved(problem, testParams(1, 120), 1);
}

// A 3 cm plank lying across two cubes, onto the table with the cubes on it: the plank is held
// by the fingertips above its supports (robot/grasps.cpp), each cube placed on a 3 cm plank.
TEST(Sast, LaysAPlankOnTheTableWithTheCubesOnIt) {
  const Problem problem = generate("plank", 1);
  expectSolved(problem, testParams(1, 300), 3);  // the plank first, then each cube
}

// Three cans stacked on each other, rebuilt in reverse order: cans rest on cans (the simulator's
// cylinders, docs/simulator.md), and are picked from their top and side.
TEST(Sast, ReversesATowerOfCans) {
  const Problem problem = generate("cans", 1);
  expectSolved(problem, testParams(1, 300), 6);  // the fewest moves that reverse three objects
}

// A 2 cm tray carrying a can carrying a cube, moved with its load: unload, move, reload.
TEST(Sast, MovesATrayCarryingACanCarryingACube) {
  const Problem problem = generate("tray", 1);
  expectSolved(problem, testParams(1, 300), 5);  // cube, can, tray, can, cube
}

// A can picked upright by its side and set on another can's top: the simplest plan for
// cylinders (their contacts, grasps and the replay) is one move, and the simplified plan is it.
TEST(Sast, PutsACanOnACanInOneMove) {
  const Problem problem = loadProblem(kData + "can_on_can.yaml");
  const SastParams params = testParams(1, 300);
  const SastResult result = expectSolved(problem, params, 1);
  ASSERT_EQ(result.status, SastStatus::Solved);
  SimplifyParams simplify;
  simplify.motion = params.motion;
  const Plan plan = PlanSimplifier(problem, simplify).simplify(result.plan, params.seed);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].object, 1);
  expectValidPlan(problem, plan);
}

// The goal shows the box on another face than the start: the resting-pose sampler reaches it.
TEST(Sast, StandsALyingBoxUp) {
  const Problem problem = loadProblem(kData + "standup.yaml");
  expectSolved(problem, testParams(1, 300), 1);
}

// The paper's uniform orientations on cubes that declare their symmetry: the goal test, Connect
// and the distance take a cube on any face as the same cube, so its plans pass the validator.
TEST(Sast, UniformOrientationsWithSymmetricCubes) {
  Problem::Data d = loadProblem(kData + "swap2.yaml").data();
  for (Object& o : d.objects) o.symmetry = Symmetry::Cube;
  const Problem problem(d);
  SastParams params = testParams(2, 300);
  params.sampler.orientation = SampleOrientation::Uniform;
  expectSolved(problem, params, 1);
}

TEST(Sast, WithoutMotionChecksPlansTheMotionsAfterwards) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  SastParams params = testParams(3, 120);
  params.motion_checks = false;
  Sast planner(problem, params);
  const SastResult result = planner.solve();
  ASSERT_TRUE(result.status == SastStatus::Solved || result.status == SastStatus::MotionsInfeasible)
      << statusName(result.status) << ": " << result.reason;
  EXPECT_GT(result.plan.stats.motion_plans, 0u);
  if (result.status == SastStatus::Solved) expectValidPlan(problem, result.plan);
}

TEST(Sast, ASecondSolveIsASearchOfItsOwn) {
  // Each call reseeds every stream and counts for itself: the same plan and the same statistics.
  const Problem problem = loadProblem(kData + "swap2.yaml");
  Sast planner(problem, testParams(1, 120));
  const SastResult first = planner.solve();
  const SastResult second = planner.solve();
  ASSERT_EQ(first.status, SastStatus::Solved) << first.reason;
  ASSERT_EQ(second.status, SastStatus::Solved) << second.reason;
  expectValidPlan(problem, second.plan);
  ASSERT_EQ(first.plan.steps.size(), second.plan.steps.size());
  for (std::size_t k = 0; k < first.plan.steps.size(); ++k) {
    EXPECT_EQ(first.plan.steps[k].object, second.plan.steps[k].object);
    EXPECT_EQ(first.plan.steps[k].transfer, second.plan.steps[k].transfer);
  }
  EXPECT_EQ(first.plan.stats.nodes, second.plan.stats.nodes);
  EXPECT_EQ(first.plan.stats.motion_plans, second.plan.stats.motion_plans);
  EXPECT_EQ(first.profile.moves, second.profile.moves);
  EXPECT_EQ(first.profile.samples, second.profile.samples);
}

TEST(Sast, InvalidStartIsReportedBeforeAnySearch) {
  const Problem base = loadProblem(kData + "swap2.yaml");
  Problem::Data overlapping = base.data();
  overlapping.start[1] = poseFromXyzRpy({0.52, -0.1, 0.025}, {0, 0, 0});  // into c0
  const Problem problem(overlapping);
  Sast planner(problem, testParams(1, 60));
  const SastResult result = planner.solve();
  EXPECT_EQ(result.status, SastStatus::InvalidStart);
  EXPECT_NE(result.reason.find("c0"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("c1"), std::string::npos) << result.reason;
  EXPECT_EQ(result.failure.check, SastCheck::Collision);
  EXPECT_EQ(result.failure.objects.size(), 2u);
  EXPECT_GT(result.failure.amount, 0);
  EXPECT_FALSE(result.plan.solved);
  EXPECT_TRUE(result.plan.steps.empty());
  EXPECT_EQ(result.plan.stats.nodes, 0);
  EXPECT_EQ(result.plan.stats.motion_plans, 0u);
}

TEST(Sast, FloatingGoalCubeIsAnInvalidGoal) {
  const Problem base = loadProblem(kData + "swap2.yaml");
  Problem::Data floating = base.data();
  floating.goal[0] = poseFromXyzRpy({0.5, 0.1, 0.2}, {0, 0, 0});
  const Problem problem(floating);
  Sast planner(problem, testParams(1, 60));
  const SastResult result = planner.solve();
  EXPECT_EQ(result.status, SastStatus::InvalidGoal);
  EXPECT_NE(result.reason.find("not stable"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("c0"), std::string::npos) << result.reason;
  EXPECT_EQ(result.failure.check, SastCheck::Stability);
  EXPECT_EQ(result.failure.objects, std::vector<std::string>{"c0"});
  EXPECT_EQ(result.plan.stats.nodes, 0);
}

/// swap2 with c1's goal on the table but beyond the Panda's reach (0.855 m): unsolvable.
Problem unreachableGoal() {
  Problem::Data d = loadProblem(kData + "swap2.yaml").data();
  d.obstacles[0].shape.size = {1.6, 1.0, 0.1};  // x from 0.2 to 1.8
  d.obstacles[0].pose.translation().x() = 1.0;
  d.goal[1] = poseFromXyzRpy({1.3, 0.0, 0.025}, {0, 0, 0});
  return Problem(d);
}

TEST(Sast, TimeoutReturnsNoPlan) {
  const Problem problem = unreachableGoal();
  Sast planner(problem, testParams(1, 3));
  const SastResult result = planner.solve();
  EXPECT_EQ(result.status, SastStatus::Timeout);
  EXPECT_FALSE(result.plan.solved);
  EXPECT_TRUE(result.plan.steps.empty());
  EXPECT_TRUE(result.plan.arrangements.empty());
  EXPECT_GE(result.plan.stats.nodes, 2);
  EXPECT_GE(result.plan.stats.solve_time, 3.0);
}

// The search ends within a small margin of its time limit (docs/planner.md: one Stable() pair
// and one motion query). A behavioural bound with a generous margin, not a timing.
TEST(Sast, ATimeoutEndsWithinAMarginOfTheLimit) {
  const Problem problem = unreachableGoal();
  SastParams params = testParams(1, 2.0);
  params.sampler.threads = 2;
  Sast planner(problem, params);
  const SastResult result = planner.solve();
  EXPECT_EQ(result.status, SastStatus::Timeout) << result.reason;
  EXPECT_GE(result.plan.stats.solve_time, 2.0);
  EXPECT_LT(result.plan.stats.solve_time, 2.0 + 3.0);
}

TEST(Sast, InterruptStopsTheSearch) {
  const Problem problem = unreachableGoal();
  Sast planner(problem, testParams(2, 300));
  std::atomic<bool> interrupt{true};
  const SastResult result = planner.solve(&interrupt);
  EXPECT_EQ(result.status, SastStatus::Interrupted);
  EXPECT_TRUE(result.plan.steps.empty());
}

TEST(Sast, ProgressReportsTreeSizes) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  Sast planner(problem, testParams(1, 120));
  std::size_t calls = 0, largest = 0;
  const SastResult result = planner.solve(nullptr, [&](const SastProgress& p) {
    ++calls;
    EXPECT_GE(p.start_tree, 1u);
    EXPECT_GE(p.goal_tree, 1u);
    largest = std::max(largest, p.start_tree + p.goal_tree);
  });
  ASSERT_EQ(result.status, SastStatus::Solved) << result.reason;
  EXPECT_GT(calls, 0u);
  EXPECT_LE(largest, static_cast<std::size_t>(result.plan.stats.nodes));
}

}  // namespace
}  // namespace sast
