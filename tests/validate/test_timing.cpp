// SPDX-License-Identifier: BSD-3-Clause
// A real plan (SAST on a real problem, real DART and OMPL) timed by timePlan() passes the
// validator, replay included, also after a round trip through its file; its timing corrupted in
// each way the timing check exists for fails with Check::Timing and says why.
#include <gtest/gtest.h>

#include <functional>
#include <iostream>

#include "sast/core/error.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/motion/trajectory.h"
#include "sast/planner/sast.h"
#include "sast/validate/validator.h"

namespace sast {
namespace {

const Problem& problem() {
  static const Problem p = loadProblem(std::string(SAST_TEST_DATA) + "/planner/swap2.yaml");
  return p;
}

/// The swap of two cubes, planned with a fixed seed and timed.
const Plan& timedPlan() {
  static const Plan plan = [] {
    SastParams params;
    params.seed = 1;
    params.time_limit = 120;
    params.sampler.threads = 1;
    SastResult result = Sast(problem(), params).solve();
    EXPECT_EQ(result.status, SastStatus::Solved) << result.reason;
    result.plan.timing = timePlan(problem(), result.plan);
    return result.plan;
  }();
  return plan;
}

ValidationResult validate(const Plan& plan, bool execute = false) {
  ValidateParams params;
  params.execute = execute;
  const ValidationResult r = validatePlan(problem(), plan, params);
  std::cout << (r.valid ? "valid" : r.message) << "\n";
  return r;
}

TEST(Timing, RealPlanIsValidWithReplayAndAfterItsFile) {
  const Plan& plan = timedPlan();
  ASSERT_EQ(plan.timing.size(), plan.steps.size());
  const ValidationResult r = validate(plan, true);
  EXPECT_TRUE(r.valid) << r.message;
  const Plan loaded = parsePlan(planToJson(plan, problem()), "timed.json", problem());
  ASSERT_EQ(loaded.timing.size(), plan.steps.size());
  EXPECT_TRUE(validate(loaded, true).valid);
  // The events follow each other: transit, close, transfer, open.
  double t = 0;
  for (const StepTiming& s : plan.timing) {
    EXPECT_DOUBLE_EQ(s.transit.front().time, t);
    EXPECT_DOUBLE_EQ(s.close.start, s.transit.back().time);
    EXPECT_DOUBLE_EQ(s.close.end - s.close.start, TimingParams{}.gripper_time);
    EXPECT_DOUBLE_EQ(s.transfer.front().time, s.close.end);
    EXPECT_DOUBLE_EQ(s.open.start, s.transfer.back().time);
    t = s.open.end;
  }
  EXPECT_DOUBLE_EQ(duration(plan.timing), t);
}

// Half the speed limits and accelerations: longer, still valid; the limits themselves are used
// at scale 1 (some joint at its limit somewhere).
TEST(Timing, ScalesSlowTheMotionDown) {
  const Robot robot(problem().robot());
  TimingParams slow;
  slow.velocity_scale = 0.5;
  slow.acceleration_scale = 0.25;
  Plan plan = timedPlan();
  const double fast = duration(plan.timing);
  plan.timing = timePlan(problem(), plan, slow);
  EXPECT_GT(duration(plan.timing), 1.5 * fast);
  EXPECT_TRUE(validate(plan).valid);
  double peak = 0;
  for (const StepTiming& s : timedPlan().timing)
    for (const TrajectoryPoint& p : s.transit)
      peak = std::max(
          peak,
          (p.acceleration.cwiseAbs().array() / robot.accelerationLimits().array()).maxCoeff());
  EXPECT_NEAR(peak, 1.0, 1e-9);
}

/// validate() of the timed plan with `edit` applied to its timing, expecting Check::Timing
/// with `what` in the message.
void expectTimingFailure(const std::function<void(Plan&)>& edit, const std::string& what) {
  Plan plan = timedPlan();
  edit(plan);
  const ValidationResult r = validate(plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.check, Check::Timing) << r.message;
  EXPECT_NE(r.message.find(what), std::string::npos) << r.message;
}

/// The middle point of step 0's transfer.
TrajectoryPoint& middle(Plan& plan) {
  TimedPath& p = plan.timing[0].transfer;
  return p[p.size() / 2];
}

TEST(Timing, BadTimingIsRejected) {
  // Twice as fast everywhere: consistent, but beyond the limits.
  expectTimingFailure(
      [](Plan& plan) {
        for (StepTiming& s : plan.timing) {
          for (TimedPath* path : {&s.transit, &s.transfer})
            for (TrajectoryPoint& p : *path) {
              p.time /= 2;
              p.velocity *= 2;
              p.acceleration *= 4;
            }
          for (GripperEvent* e : {&s.close, &s.open}) {
            e->start /= 2;
            e->end /= 2;
          }
        }
      },
      "beyond its limit");
  expectTimingFailure([](Plan& plan) { middle(plan).time = 0; }, "before point");
  expectTimingFailure([](Plan& plan) { middle(plan).position[0] += 1e-3; }, "where point");
  expectTimingFailure([](Plan& plan) { plan.timing[0].transit.front().velocity[1] = 0.1; },
                      "at rest");
  // Dropping a waypoint's point: the motion runs past the waypoint (every waypoint is a point).
  expectTimingFailure(
      [](Plan& plan) {
        TimedPath& p = plan.timing[0].transfer;
        p.erase(p.begin() + static_cast<long>(p.size() / 2));
      },
      "leaves the path's segment");
  // The motion ends short of the path's last waypoint.
  expectTimingFailure([](Plan& plan) { plan.timing[1].transit.pop_back(); }, "at rest");
  expectTimingFailure([](Plan& plan) { plan.timing[1].close.start -= 0.1; }, "gripper's close");
  expectTimingFailure([](Plan& plan) { plan.timing[0].close.width = 0.01; }, "closes to");
  expectTimingFailure([](Plan& plan) { plan.timing[2].open.width = 0.5; }, "opens to");
  // The transfer starting while the gripper still closes.
  expectTimingFailure(
      [](Plan& plan) {
        const double early = plan.timing[0].close.end - 0.2;
        for (TrajectoryPoint& p : plan.timing[0].transfer) p.time -= 0.2;
        ASSERT_LT(plan.timing[0].transfer.front().time, early + 1e-9);
      },
      "before the event before it ends");
}

// A timing that follows its own velocities and stays within the limits but leaves the path:
// a point moved along with the velocity of the point before it, off the segment.
TEST(Timing, LeavingThePathIsRejected) {
  expectTimingFailure(
      [](Plan& plan) {
        TimedPath& p = plan.timing[0].transit;
        // A detour in joint 6 between points 0 and 1 (at rest, then moving across the segment).
        const double dt = p[1].time - p[0].time;
        p[0].acceleration[6] += 1e-2;
        p[1].position[6] += 0.5e-2 * dt * dt;
        p[1].velocity[6] += 1e-2 * dt;
      },
      "leaves the path's segment");
}

TEST(Timing, TimingOfTheWrongSizeIsMisuse) {
  Plan plan = timedPlan();
  plan.timing.pop_back();
  EXPECT_THROW(validatePlan(problem(), plan), InputError);
}

}  // namespace
}  // namespace sast
