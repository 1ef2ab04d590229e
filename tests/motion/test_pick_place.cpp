// SPDX-License-Identifier: BSD-3-Clause
// Ordinary objects picked from the table and placed on another object by the Panda: one move,
// its grasp configurations from SampleGraspConfs, its TRANSIT and TRANSFER from the motion
// planner (real DART, real OMPL), the plan judged by the validator, physics replay included.
#include <gtest/gtest.h>

#include <cmath>

#include "sast/core/plan.h"
#include "sast/validate/validator.h"
#include "scenes.h"

namespace sast {
namespace {

using test::at;

// The Panda, the table, `mover` at `from` and `support` at (0.5, 0.15) on the table; the goal:
// mover centred on the support.
Problem placeOnSupport(const Shape& mover, const Pose& from, const Shape& support) {
  Problem::Data d;
  d.name = "pick-place-test";
  d.robot.model = "panda";
  d.robot.start = test::pandaReady();
  d.obstacles.push_back({"table", Shape::box({1.0, 1.2, 0.1}), at(0.5, 0, -0.05)});
  d.objects.push_back({"mover", mover, 0.1});
  d.objects.push_back({"support", support, 0.2});
  const double support_top = 2 * support.halfExtents().z();
  const Pose base = at(0.5, 0.15, support_top / 2);
  Pose goal = from;
  goal.translation() = Eigen::Vector3d(0.5, 0.15, support_top + mover.halfExtents().z());
  d.start = {from, base};
  d.goal = {goal, base};
  return Problem(d);
}

// Plans the one move of object 0 from the start to the goal and validates the plan.
void expectPickAndPlace(const Problem& p, std::uint64_t seed) {
  MotionPlanner planner(p, test::generous());
  std::mt19937_64 rng(seed);
  MotionFailure why;
  const auto confs = planner.sampleGraspConfs(p.start(), 0, p.goal()[0], rng, &why);
  ASSERT_TRUE(confs) << why.reason;
  const auto transit = planner.transit(p.start(), test::startOf(p), confs->pick, &why);
  ASSERT_TRUE(transit) << why.reason;
  const auto transfer =
      planner.transfer(p.start(), 0, confs->grasp, confs->pick, confs->place, &why);
  ASSERT_TRUE(transfer) << why.reason;
  Plan plan;
  plan.problem = p.name();
  plan.solved = true;
  plan.joint_names = planner.robot().jointNames();
  plan.arrangements = {p.start(), p.goal()};
  plan.steps = {{0, confs->grasp, *transit, *transfer}};
  plan.stats.length = plan.stats.raw_length = 1;
  const ValidationResult v = validatePlan(p, plan);
  EXPECT_TRUE(v.valid) << v.message;
}

struct BoxCase {
  double across;  // m, along world y: the width across the fingers
  double along;   // m, along world x
  double height;  // m
};

class BoxOnTheTable : public ::testing::TestWithParam<BoxCase> {};

TEST_P(BoxOnTheTable, IsPickedAndPlacedOnAnotherBox) {
  const BoxCase c = GetParam();
  const Problem p = placeOnSupport(Shape::box({c.along, c.across, c.height}),
                                   at(0.45, -0.15, c.height / 2), Shape::box({0.08, 0.08, 0.04}));
  expectPickAndPlace(p, 1);
}

std::string caseName(const ::testing::TestParamInfo<BoxCase>& info) {
  const auto mm = [](double m) { return std::to_string(std::lround(m * 1000)); };
  return mm(info.param.across) + "x" + mm(info.param.along) + "x" + mm(info.param.height) + "mm";
}

// 1.5 to 7 cm across the fingers, from 1.5 cm tall up, square or 12 cm long (too long to be
// grasped across).
INSTANTIATE_TEST_SUITE_P(Sizes, BoxOnTheTable,
                         ::testing::Values(BoxCase{0.015, 0.015, 0.015},
                                           BoxCase{0.015, 0.12, 0.015}, BoxCase{0.03, 0.12, 0.015},
                                           BoxCase{0.05, 0.12, 0.015}, BoxCase{0.07, 0.12, 0.015},
                                           BoxCase{0.07, 0.07, 0.015}, BoxCase{0.03, 0.03, 0.03},
                                           BoxCase{0.05, 0.16, 0.03}, BoxCase{0.07, 0.12, 0.03},
                                           BoxCase{0.015, 0.12, 0.05}, BoxCase{0.05, 0.05, 0.05},
                                           BoxCase{0.07, 0.12, 0.07}, BoxCase{0.03, 0.03, 0.10}),
                         caseName);

}  // namespace
}  // namespace sast
