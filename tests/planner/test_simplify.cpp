// SPDX-License-Identifier: BSD-3-Clause
// Plan simplification on plans with redundant moves (built by hand, and by the planner), each
// result checked by the independent validator.
#include <gtest/gtest.h>

#include <iostream>
#include <utility>

#include "sast/io/problem_io.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/validate/validator.h"
#include "support/hand_plan.h"

namespace sast {
namespace {

const Problem& problem() {
  static const Problem p = loadProblem(std::string(SAST_TEST_DATA) + "/simplify/stack_swap.yaml");
  return p;
}

constexpr int kC0 = 0, kC1 = 1;

Pose at(double x, double y, double z) { return poseFromXyzRpy({x, y, z}, {0, 0, 0}); }

const Pose kBottom = at(0.50, 0.00, 0.025), kTop = at(0.50, 0.00, 0.075);
const Pose kT1 = at(0.45, 0.15, 0.025), kT2 = at(0.45, -0.15, 0.025), kT3 = at(0.58, 0.15, 0.025);

/// The arrangements of `p` from its start through each move (object, new pose) in turn.
std::vector<Arrangement> chain(const Problem& p, const std::vector<std::pair<int, Pose>>& moves) {
  std::vector<Arrangement> out{p.start()};
  for (const auto& [object, pose] : moves) {
    out.push_back(out.back());
    out.back()[static_cast<std::size_t>(object)] = pose;
  }
  return out;
}

/// The fewest moves: c1 aside, c0 aside, c1 to the bottom, c0 on top.
const std::vector<std::pair<int, Pose>> kShortest = {
    {kC1, kT3}, {kC0, kT2}, {kC1, kBottom}, {kC0, kTop}};

std::vector<int> objects(const Plan& plan) {
  std::vector<int> out;
  for (const PlanStep& s : plan.steps) out.push_back(s.object);
  return out;
}

/// The validator's full verdict, physics replay included: for the hand-made inputs and the
/// simplified plans, whose replanned motions come from the motion planner.
void expectValid(const Plan& plan, const Problem& p = problem()) {
  const ValidationResult v = validatePlan(p, plan);
  EXPECT_TRUE(v.valid) << v.message;
}

Plan simplify(const Plan& plan, SimplifyReport& report, const Problem& p = problem()) {
  PlanSimplifier simplifier(p);
  Plan out = simplifier.simplify(plan, 1, &report);
  std::cout << simplifySummary(report) << "\n";
  return out;
}

TEST(Simplify, MergesTwoMovesOfAnObjectInARow) {
  // c1 is put down twice on its way aside.
  const Plan plan = test::handPlan(
      problem(),
      chain(problem(), {{kC1, kT1}, {kC1, kT3}, {kC0, kT2}, {kC1, kBottom}, {kC0, kTop}}));
  expectValid(plan);
  SimplifyReport report;
  const Plan out = simplify(plan, report);
  EXPECT_EQ(objects(out), (std::vector<int>{kC1, kC0, kC1, kC0}));
  ASSERT_EQ(out.arrangements.size(), 5u);
  EXPECT_TRUE(approxEqual(out.arrangements[1][kC1], kT3));  // straight to the second place
  EXPECT_TRUE(approxEqual(out.arrangements.front(), problem().start()));
  EXPECT_TRUE(approxEqual(out.arrangements.back(), problem().goal()));
  EXPECT_EQ(out.stats.raw_length, 5);
  EXPECT_EQ(out.stats.length, 4);
  EXPECT_GT(out.stats.simplify_time, 0);
  EXPECT_EQ(report.kept, 1);
  // Tried first, as they remove two moves: c1 straight from the top to the bottom, before c0
  // leaves (a collision) or after (c1 floats). Then c1 straight to T3 (one arrangement changed).
  // The four-move plan's own changes were all tried and refused: c1 cannot stay on c0 while c0
  // moves, nor go to the bottom before c0 leaves; c0 cannot stay while c1 comes down on it, nor
  // float on top before c1 is under it.
  EXPECT_EQ(report.tried, 3 + 4);
  EXPECT_EQ(report.collide + report.unstable + report.no_motion, report.tried - report.kept);
  EXPECT_GT(report.stability_checks, 0u);
  EXPECT_GT(report.motion_plans, 0u);
  expectValid(out);
}

TEST(Simplify, AMoveThereAndBackGoesEntirely) {
  // c1 goes to T1 and back onto c0 (a null move once merged), then on as in the shortest plan.
  std::vector<std::pair<int, Pose>> moves = {{kC1, at(0.40, 0.10, 0.025)}, {kC1, kTop}};
  moves.insert(moves.end(), kShortest.begin(), kShortest.end());
  const Plan plan = test::handPlan(problem(), chain(problem(), moves));
  expectValid(plan);
  SimplifyReport report;
  const Plan out = simplify(plan, report);
  EXPECT_EQ(objects(out), (std::vector<int>{kC1, kC0, kC1, kC0}));
  EXPECT_EQ(out.stats.length, 4);
  EXPECT_EQ(report.kept, 1);  // both moves in one change
  expectValid(out);
}

TEST(Simplify, RemovesAMoveThatPlacesWhereItPicks) {
  const Plan shortest = test::handPlan(problem(), chain(problem(), kShortest));
  // After step 0 the hand still holds c1 at T3: pick it there and put it back.
  Plan plan = shortest;
  const JointVector q = shortest.steps[0].transfer.back();
  plan.steps.insert(plan.steps.begin() + 1, PlanStep{kC1, shortest.steps[0].grasp, {q}, {q}});
  plan.arrangements.insert(plan.arrangements.begin() + 1, plan.arrangements[1]);
  SimplifyReport report;
  const Plan out = simplify(plan, report);
  EXPECT_EQ(report.kept, 1);
  ASSERT_EQ(out.steps.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {  // nothing else changed, nothing was replanned
    EXPECT_EQ(out.steps[k].transit, shortest.steps[k].transit) << k;
    EXPECT_EQ(out.steps[k].transfer, shortest.steps[k].transfer) << k;
  }
  expectValid(out);
}

TEST(Simplify, KeepsAPlanWithoutRedundantMoves) {
  const Plan plan = test::handPlan(problem(), chain(problem(), kShortest));
  SimplifyReport report;
  const Plan out = simplify(plan, report);
  EXPECT_EQ(report.kept, 0);
  EXPECT_EQ(report.tried, 4);
  ASSERT_EQ(out.arrangements.size(), plan.arrangements.size());
  for (std::size_t k = 0; k < out.arrangements.size(); ++k) {
    EXPECT_TRUE(approxEqual(out.arrangements[k], plan.arrangements[k], 0.0)) << k;
  }
  ASSERT_EQ(out.steps.size(), plan.steps.size());
  for (std::size_t k = 0; k < out.steps.size(); ++k) {
    EXPECT_EQ(out.steps[k].transit, plan.steps[k].transit) << k;
  }
}

TEST(Simplify, StopsAtItsTimeLimitWithTheBestPlanSoFar) {
  const Plan plan = test::handPlan(
      problem(),
      chain(problem(), {{kC1, kT1}, {kC1, kT3}, {kC0, kT2}, {kC1, kBottom}, {kC0, kTop}}));
  SimplifyParams params;
  params.time_limit = 1e-9;  // over before the first change is tried
  PlanSimplifier simplifier(problem(), params);
  SimplifyReport report;
  const Plan out = simplifier.simplify(plan, 1, &report);
  EXPECT_TRUE(report.stopped);
  EXPECT_EQ(report.tried, 0);
  EXPECT_EQ(out.stats.length, 5);
  expectValid(out);
}

// A move that takes a third place: c2 (on top) goes aside to A, then onto c1 set aside at B, then
// to the bottom. No change between the plan's own poses is valid: c2 cannot go straight onto
// c1 at B before c1 is there, nor stay at A, where c0 goes; c0 cannot go straight to the top
// (nothing under it, or c2 still coming to the bottom where c0 is); c1 cannot stay under c2
// and on c0. One new pose for c2, clear of A and B, gives the fewest moves: every cube twice.
TEST(Simplify, APlanThatNeedsAThirdPlaceGetsOneAndBecomesTheShortest) {
  const Problem reverse3 = loadProblem(std::string(SAST_TEST_DATA) + "/planner/reverse3.yaml");
  constexpr int kC2 = 2;
  const Pose kA = at(0.50, 0.15, 0.025), kB = at(0.50, -0.15, 0.025);
  const Plan plan = test::handPlan(reverse3, chain(reverse3, {{kC2, kA},
                                                              {kC1, kB},
                                                              {kC2, at(0.50, -0.15, 0.075)},
                                                              {kC0, kA},
                                                              {kC2, at(0.50, 0.00, 0.025)},
                                                              {kC1, at(0.50, 0.00, 0.075)},
                                                              {kC0, at(0.50, 0.00, 0.125)}}));
  expectValid(plan, reverse3);

  SimplifyParams without;
  without.aside_draws = 0;
  SimplifyReport report;
  EXPECT_EQ(PlanSimplifier(reverse3, without).simplify(plan, 1, &report).stats.length, 7);
  EXPECT_EQ(report.kept, 0);
  EXPECT_EQ(report.aside_draws, 0u);

  const Plan out = simplify(plan, report, reverse3);
  EXPECT_EQ(objects(out), (std::vector<int>{kC2, kC1, kC0, kC2, kC1, kC0}));
  EXPECT_EQ(report.aside_kept, 1);
  EXPECT_EQ(report.kept, 1);
  EXPECT_GE(report.aside_tried, 1);
  EXPECT_GT(report.aside_draws, 0u);
  ASSERT_EQ(out.arrangements.size(), 7u);
  const Pose& x = out.arrangements[1][kC2];  // the new place, on the table clear of A and B
  EXPECT_NEAR(x.translation().z(), 0.025, 1e-3);
  EXPECT_GT((x.translation() - kA.translation()).head<2>().norm(), 0.05);
  EXPECT_GT((x.translation() - kB.translation()).head<2>().norm(), 0.05);
  EXPECT_TRUE(approxEqual(out.arrangements.back(), reverse3.goal()));
  expectValid(out, reverse3);
}

// Issue 12's properties on plans of the planner: the shortest plan (reverse3: every cube moves
// twice, docs/problems.md) and valid, replay included.
TEST(Simplify, APlannerMadeReverse3PlanBecomesTheShortest) {
  const Problem reverse3 = loadProblem(std::string(SAST_TEST_DATA) + "/planner/reverse3.yaml");
  SastParams params;
  params.seed = 5;
  params.time_limit = 120;
  params.sampler.threads = 1;
  Sast planner(reverse3, params);
  const SastResult result = planner.solve();
  ASSERT_EQ(result.status, SastStatus::Solved) << result.reason;
  const ValidationResult raw = validatePlan(reverse3, result.plan);
  EXPECT_TRUE(raw.valid) << raw.message;
  PlanSimplifier simplifier(reverse3);
  SimplifyReport report;
  const Plan out = simplifier.simplify(result.plan, params.seed, &report);
  EXPECT_EQ(out.stats.length, 6) << "from " << result.plan.stats.length;
  EXPECT_FALSE(report.stopped);
  const ValidationResult v = validatePlan(reverse3, out);
  EXPECT_TRUE(v.valid) << v.message;
}

// A plan of the planner itself, with the validator's checks of what simplification decides.
TEST(Simplify, APlannerMadePlanStaysValid) {
  const Problem swap = loadProblem(std::string(SAST_TEST_DATA) + "/planner/swap2.yaml");
  SastParams params;
  params.seed = 2;
  params.time_limit = 120;
  params.sampler.threads = 1;
  Sast planner(swap, params);
  const SastResult result = planner.solve();
  ASSERT_EQ(result.status, SastStatus::Solved) << result.reason;
  PlanSimplifier simplifier(swap);
  const Plan out = simplifier.simplify(result.plan, params.seed);
  EXPECT_GE(out.stats.length, 3);  // a swap needs a third place
  EXPECT_LE(out.stats.length, result.plan.stats.length);
  EXPECT_EQ(out.stats.raw_length, result.plan.stats.length);
  EXPECT_EQ(out.stats.nodes, result.plan.stats.nodes);
  EXPECT_EQ(out.stats.solve_time, result.plan.stats.solve_time);

  const ValidationResult v = validatePlan(swap, out);
  EXPECT_TRUE(v.valid) << v.message;
}

}  // namespace
}  // namespace sast
