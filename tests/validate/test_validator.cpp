// SPDX-License-Identifier: BSD-3-Clause
// validatePlan() accepts a correct plan and rejects it corrupted in each way of issue 4, each
// by the check meant to catch that corruption.
#include <gtest/gtest.h>

#include <iostream>

#include "sast/io/problem_io.h"
#include "sast/validate/validator.h"
#include "support/hand_plan.h"

namespace sast {
namespace {

using test::densify;
using test::raised;

const Problem& problem() {
  static const Problem p = loadProblem(std::string(SAST_TEST_DATA) + "/validate_cubes.yaml");
  return p;
}

constexpr int kC0 = 0, kC1 = 1;

/// Start, c1 moved to its goal, goal (c0 stacked on c1).
std::vector<Arrangement> arrangements() {
  Arrangement middle = problem().start();
  middle[kC1] = problem().goal()[kC1];
  return {problem().start(), middle, problem().goal()};
}

/// Step 0 moves c1 over to (0.55, -0.05), step 1 stacks c0 on it.
const Plan& validPlan() {
  static const Plan plan = test::handPlan(problem(), arrangements());
  return plan;
}

/// validatePlan(), its verdict logged for the test's output.
ValidationResult validate(const Plan& plan, const ValidateParams& params = {}) {
  const ValidationResult r = validatePlan(problem(), plan, params);
  std::cout << (r.valid ? "valid" : r.message) << "\n";
  return r;
}

Pose shifted(const Pose& p, const Eigen::Vector3d& by) {
  Pose out = p;
  out.translation() += by;
  return out;
}

/// IK helpers over the test problem's robot, seeded.
struct Arm {
  Robot robot{problem().robot()};
  std::mt19937_64 rng{7};
  JointVector ik(const Pose& tcp, const JointVector& near) {
    return test::ikNear(robot, tcp, near, rng);
  }
};

/// The TCP at `step`'s pick in the valid plan.
Pose pickTcp(int step) {
  const PlanStep& s = validPlan().steps[step];
  return validPlan().arrangements[step][s.object] * s.grasp;
}

/// Step 0's transit turned into a sweep of the open hand, top-down, low along c0's side: from
/// 10 cm before c0 to 10 cm past it along the fingers' closing direction, so that a finger runs
/// through c0. `max_step` spaces the waypoints (0: the bare via points).
JointPath sweepThroughC0(double max_step) {
  Arm arm;
  const Pose tcp_at_c0 = problem().start()[kC0] * validPlan().steps[0].grasp;
  const Eigen::Vector3d closing = tcp_at_c0.linear().col(1);
  const Pose low = shifted(tcp_at_c0, Eigen::Vector3d(0, 0, 0.045 - tcp_at_c0.translation().z()));
  const JointPath& transit = validPlan().steps[0].transit;
  const JointVector above = arm.ik(raised(shifted(low, -0.1 * closing), 0.15), transit.front());
  const JointVector before = arm.ik(shifted(low, -0.1 * closing), above);
  const JointVector after = arm.ik(shifted(low, 0.1 * closing), before);
  const JointVector above_pick = arm.ik(raised(pickTcp(0), 0.15), after);
  const std::vector<JointVector> via{transit.front(), above,      before,
                                     after,           above_pick, transit.back()};
  return max_step > 0 ? densify(via, max_step) : JointPath(via);
}

TEST(Validator, AcceptsACorrectPlan) {
  const ValidationResult r = validate(validPlan());
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.check, Check::None);
  EXPECT_EQ(r.step, -1);
}

TEST(Validator, AnInterruptStopsTheChecksWithoutAVerdict) {
  std::atomic<bool> interrupt{true};
  const ValidationResult r = validatePlan(problem(), validPlan(), {}, &interrupt);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.check, Check::Interrupted);
  EXPECT_EQ(r.message.rfind("interrupted: ", 0), 0u) << r.message;
  interrupt = false;
  EXPECT_TRUE(validatePlan(problem(), validPlan(), {}, &interrupt).valid);
}

TEST(Validator, RejectsAStartThatIsNotTheProblems) {
  Plan plan = validPlan();
  plan.arrangements[0][kC0] = shifted(plan.arrangements[0][kC0], {0.01, 0, 0});
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::Start) << r.message;
  EXPECT_EQ(r.object, kC0);
  EXPECT_NEAR(r.amount, 0.01, 1e-9);
}

TEST(Validator, RejectsALastArrangementThatIsNotTheGoal) {
  Plan plan = validPlan();
  plan.steps.pop_back();
  plan.arrangements.pop_back();
  const ValidationResult r = validate(plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.check, Check::Goal) << r.message;
  EXPECT_EQ(r.arrangement, 1);
  EXPECT_EQ(r.object, kC0);
  EXPECT_NE(r.message.find("c0 is"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAnArrangementInCollision) {
  Plan plan = validPlan();
  // c1 put down 3 cm beside c0's centre: the cubes overlap by 2 cm.
  plan.arrangements[1][kC1] = shifted(problem().start()[kC0], {0.03, 0, 0});
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::ArrangementCollision) << r.message;
  EXPECT_EQ(r.arrangement, 1);
  EXPECT_NE(r.message.find("c0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("c1"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAnUnstableArrangement) {
  Plan plan = validPlan();
  // c1 left floating 3 cm above the table: collision-free, but it falls.
  plan.arrangements[1][kC1] = shifted(problem().goal()[kC1], {0, 0, 0.03});
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::ArrangementStability) << r.message;
  EXPECT_EQ(r.arrangement, 1);
  EXPECT_EQ(r.object, kC1);
  EXPECT_GT(r.amount, problem().physics().displacement_tolerance);
}

TEST(Validator, RejectsAStepThatMovesTwoObjects) {
  Plan plan = validPlan();
  // c0 also slides 5 cm during step 0 (a valid arrangement, but not one step's work).
  plan.arrangements[1][kC0] = shifted(problem().start()[kC0], {-0.05, 0, 0});
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::StepObjects) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.object, kC0);
  EXPECT_NEAR(r.amount, 0.05, 1e-9);
}

TEST(Validator, RejectsAStepWhoseObjectIsNotTheOneThatMoves) {
  Plan plan = validPlan();
  plan.steps[0].object = kC0;  // c1 is the object that moves from arrangement 0 to 1
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::StepObjects) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.object, kC1);
}

TEST(Validator, RejectsAWaypointOutsideTheJointLimits) {
  Plan plan = validPlan();
  const Robot robot(problem().robot());
  JointVector& q = plan.steps[1].transfer[5];
  q[3] = robot.upperLimits()[3] + 0.01;
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::JointLimits) << r.message;
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.phase, Phase::Transfer);
  EXPECT_EQ(r.waypoint, 5);
  EXPECT_NE(r.message.find("panda_joint4"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAJumpBetweenWaypoints) {
  Plan plan = validPlan();
  JointPath& transfer = plan.steps[0].transfer;
  for (std::size_t i = 6; i < transfer.size(); ++i) transfer[i][0] += 0.3;
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::Continuity) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.phase, Phase::Transfer);
  EXPECT_EQ(r.waypoint, 6);
  EXPECT_GT(r.amount, 0.2);
}

TEST(Validator, RejectsAPathThatStartsAwayFromTheArm) {
  Plan plan = validPlan();
  plan.steps[1].transit[0][1] += 0.05;  // not where step 0's place left the arm
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::Continuity) << r.message;
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.phase, Phase::Transit);
  EXPECT_EQ(r.waypoint, 0);
  EXPECT_NEAR(r.amount, 0.05, 1e-9);
}

TEST(Validator, RejectsAPathThroughAnObstacle) {
  Plan plan = validPlan();
  // On the way to the pick, the hand dips with its TCP 5 mm under the table top.
  Arm arm;
  const Pose tcp = pickTcp(0);
  const Pose dip = shifted(tcp, {0, -0.1, -0.005 - tcp.translation().z()});
  const JointPath& transit = validPlan().steps[0].transit;
  const JointVector above = arm.ik(raised(dip, 0.15), transit.front());
  const JointVector low = arm.ik(dip, above);
  plan.steps[0].transit = densify({transit.front(), above, low, above, transit.back()}, 0.1);
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::PathCollision) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.phase, Phase::Transit);
  EXPECT_NE(r.message.find("vs table"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAPathOfTheHandThroughAnObject) {
  Plan plan = validPlan();
  plan.steps[0].transit = sweepThroughC0(0.1);
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::PathCollision) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.phase, Phase::Transit);
  EXPECT_NE(r.message.find("finger vs c0"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAHeldObjectCarriedThroughAnother) {
  Plan plan = validPlan();
  // Step 1 carries c0 down into c1's place (TCP at c1's grasp) before stacking it.
  Arm arm;
  const PlanStep& step = validPlan().steps[1];
  const Pose into_c1 = validPlan().arrangements[1][kC1] * step.grasp;
  const JointVector above = arm.ik(raised(into_c1, 0.15), step.transfer.front());
  const JointVector low = arm.ik(into_c1, above);
  plan.steps[1].transfer =
      densify({step.transfer.front(), above, low, above, step.transfer.back()}, 0.1);
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::PathCollision) << r.message;
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.phase, Phase::Transfer);
  EXPECT_EQ(r.object, kC0);
  EXPECT_NE(r.message.find("c0 vs c1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("holding c0"), std::string::npos) << r.message;
}

TEST(Validator, RejectsAPickConfigurationAwayFromTheGrasp) {
  Plan plan = validPlan();
  plan.steps[0].grasp = shifted(plan.steps[0].grasp, {0, 0, 0.01});
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::Grasp) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.phase, Phase::Transit);
  EXPECT_EQ(r.waypoint, static_cast<int>(plan.steps[0].transit.size()) - 1);
  EXPECT_NEAR(r.amount, 0.01, 1e-6);
}

TEST(Validator, RejectsAPlaceConfigurationAwayFromTheTarget) {
  Plan plan = validPlan();
  // Step 1 puts c0 down 1 cm off the pose arrangement 2 gives it.
  Arm arm;
  const PlanStep& step = validPlan().steps[1];
  const Pose place = shifted(problem().goal()[kC0] * step.grasp, {0.01, 0, 0});
  const JointVector above = arm.ik(raised(place, 0.15), step.transfer.front());
  plan.steps[1].transfer = densify({step.transfer.front(), above, arm.ik(place, above)}, 0.1);
  const ValidationResult r = validate(plan);
  EXPECT_EQ(r.check, Check::Grasp) << r.message;
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.phase, Phase::Transfer);
  EXPECT_NEAR(r.amount, 0.01, 1e-6);
  EXPECT_NE(r.message.find("place configuration"), std::string::npos) << r.message;
}

TEST(Validator, ExecutionCatchesAKnockedObjectTheStaticChecksMiss) {
  Plan plan = validPlan();
  plan.steps[0].transit = sweepThroughC0(0);
  // Checked only at its waypoints, the sweep looks fine ...
  ValidateParams coarse;
  coarse.max_joint_step = 10;
  coarse.resolution = 10;
  coarse.execute = false;
  EXPECT_TRUE(validate(plan, coarse).valid);
  // ... but replayed in physics, the finger pushes c0 away.
  coarse.execute = true;
  const ValidationResult r = validate(plan, coarse);
  EXPECT_EQ(r.check, Check::Execution) << r.message;
  EXPECT_EQ(r.step, 0);
  EXPECT_EQ(r.phase, Phase::Transit);
  EXPECT_EQ(r.waypoint, 2);  // between `before` and `after`
  EXPECT_EQ(r.object, kC0);
  EXPECT_GT(r.amount, coarse.execution_tolerance);
}

}  // namespace
}  // namespace sast
