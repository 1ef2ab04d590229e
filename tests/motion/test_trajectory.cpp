// SPDX-License-Identifier: BSD-3-Clause
// timePath() and timePlan(): exact durations of the speed profiles, stops exactly where the path
// turns, the points on the path, and the limits held, cross-checked by integrating the motion.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sast/core/error.h"
#include "sast/io/problem_io.h"
#include "sast/motion/trajectory.h"
#include "support/hand_plan.h"

namespace sast {
namespace {

JointVector vec(std::initializer_list<double> v) {
  JointVector q(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double x : v) q[i++] = x;
  return q;
}

/// Two joints: 2 rad/s and 1 rad/s, 4 rad/s^2 and 8 rad/s^2.
const JointVector kV = vec({2, 1}), kA = vec({4, 8});

/// The motion's own consistency: each point reached from the one before at its constant
/// acceleration, at rest at both ends, velocities and accelerations within (v, a).
void expectConsistent(const TimedPath& p, const JointVector& v, const JointVector& a) {
  ASSERT_FALSE(p.empty());
  EXPECT_LE(p.front().velocity.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE(p.back().velocity.cwiseAbs().maxCoeff(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE((p[i].velocity.cwiseAbs().array() <= v.array() * (1 + 1e-12)).all()) << i;
    EXPECT_TRUE((p[i].acceleration.cwiseAbs().array() <= a.array() * (1 + 1e-12)).all()) << i;
    if (i == 0) continue;
    const double dt = p[i].time - p[i - 1].time;
    EXPECT_GE(dt, 0) << i;
    const JointVector q =
        p[i - 1].position + p[i - 1].velocity * dt + 0.5 * dt * dt * p[i - 1].acceleration;
    EXPECT_LT((q - p[i].position).cwiseAbs().maxCoeff(), 1e-9) << i;
    EXPECT_LT(
        (p[i - 1].velocity + dt * p[i - 1].acceleration - p[i].velocity).cwiseAbs().maxCoeff(),
        1e-9)
        << i;
  }
}

// Joint 0 moves 3 rad, joint 1 0.5 rad: joint 0 limits the line (v 2, a 4): 0.5 s up to
// speed over 0.5 rad, 1 s at 2 rad/s over 2 rad, 0.5 s down; start, two switching points, end.
TEST(TimePath, LongSegmentIsTrapezoidal) {
  const TimedPath p = timePath({vec({0, 0}), vec({3, 0.5})}, kV, kA, 10.0);
  expectConsistent(p, kV, kA);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0].time, 10.0);
  EXPECT_NEAR(p[1].time, 10.5, 1e-12);
  EXPECT_NEAR(p[2].time, 11.5, 1e-12);
  EXPECT_NEAR(p[3].time, 12.0, 1e-12);
  EXPECT_NEAR(p[1].velocity[0], 2.0, 1e-12);
  EXPECT_NEAR(p[1].position[0], 0.5, 1e-12);
  EXPECT_EQ(p[3].position, vec({3, 0.5}));
}

// 0.25 rad of joint 0 never reaches 2 rad/s: 2 * sqrt(0.25 / 4) = 0.5 s, one switching point.
TEST(TimePath, ShortSegmentIsTriangular) {
  const TimedPath p = timePath({vec({0, 0}), vec({0.25, 0})}, kV, kA, 0.0);
  expectConsistent(p, kV, kA);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p.back().time, 0.5, 1e-12);
  EXPECT_NEAR(p[1].velocity[0], 1.0, 1e-12);
}

// Joint 1 alone: its own limits (v 1, a 8).
TEST(TimePath, TheTightestJointLimitsTheLine) {
  const TimedPath p = timePath({vec({0, 0}), vec({0, 2})}, kV, kA, 0.0);
  EXPECT_NEAR(p.back().time, 2.0 + 1.0 / 8, 1e-12);  // L / v + v / a
}

// Densified collinear waypoints are one line (no stop at them, the same duration), and each
// waypoint is a point of the motion, in order.
TEST(TimePath, CollinearWaypointsAreOneLine) {
  const JointPath dense = test::densify({vec({0, 0}), vec({3, 0.5})}, 0.1);
  ASSERT_GT(dense.size(), 20u);
  const TimedPath p = timePath(dense, kV, kA, 0.0);
  expectConsistent(p, kV, kA);
  EXPECT_NEAR(p.back().time, 2.0, 1e-9);
  std::size_t w = 0;
  for (const TrajectoryPoint& point : p) {
    if (w < dense.size() && point.position == dense[w]) ++w;
    if (&point != &p.front() && &point != &p.back()) {
      EXPECT_GT(point.velocity.norm(), 0) << "no stop inside the line at " << point.time;
    }
  }
  EXPECT_EQ(w, dense.size());
}

// A corner: the arm stops there, each side timed on its own; a repeated waypoint is one more
// point at the same time.
TEST(TimePath, StopsAtCornersAndRepeatsRepeatedWaypoints) {
  const TimedPath p = timePath({vec({0, 0}), vec({3, 0}), vec({3, 0}), vec({3, 2})}, kV, kA, 0.0);
  expectConsistent(p, kV, kA);
  EXPECT_NEAR(p.back().time, 2.0 + 2.125, 1e-12);
  int at_corner = 0;
  for (const TrajectoryPoint& point : p)
    if (point.position == vec({3, 0})) {
      ++at_corner;
      EXPECT_NEAR(point.time, 2.0, 1e-12);
      EXPECT_EQ(point.velocity.norm(), 0);
    }
  EXPECT_EQ(at_corner, 2);
}

TEST(TimePath, OneWaypointIsOnePoint) {
  const TimedPath p = timePath({vec({1, 2})}, kV, kA, 3.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].time, 3.0);
}

// Random paths on the Panda's limits: the motion sampled finely by stateAt() stays within
// them and on the path (an integration independent of the points' own bookkeeping).
TEST(TimePath, RandomPandaPathsStayWithinTheLimitsAndOnThePath) {
  const Problem problem = loadProblem(std::string(SAST_TEST_DATA) + "/two_cubes.yaml");
  const Robot robot(problem.robot());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    JointPath path{JointVector::Zero(7)};
    for (int k = 0; k < 4; ++k) {
      JointVector q(7);
      for (int j = 0; j < 7; ++j) q[j] = u(rng);
      path.push_back(q);
    }
    const JointPath dense = test::densify(path, 0.1);
    const TimedPath p = timePath(dense, robot.velocityLimits(), robot.accelerationLimits(), 0.0);
    expectConsistent(p, robot.velocityLimits(), robot.accelerationLimits());
    const double dt = 1e-3;
    for (double t = dt; t < p.back().time; t += dt) {
      const TrajectoryPoint s = stateAt(p, t);
      EXPECT_TRUE(
          (s.velocity.cwiseAbs().array() <= robot.velocityLimits().array() * (1 + 1e-9)).all());
      // On one of the path's segments.
      double off = INFINITY;
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const JointVector d = path[i + 1] - path[i];
        const double x = std::clamp((s.position - path[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        off = std::min(off, (s.position - path[i] - x * d).norm());
      }
      ASSERT_LT(off, 1e-9) << "trial " << trial << " t " << t;
    }
  }
}

TEST(TimingParams, OutOfRangeIsAnInputError) {
  TimingParams p;
  p.velocity_scale = 0;
  EXPECT_THROW(checkParams(p, "timing"), InputError);
  p = {};
  p.acceleration_scale = 1.5;
  EXPECT_THROW(checkParams(p, "timing"), InputError);
  p = {};
  p.gripper_time = -1;
  EXPECT_THROW(checkParams(p, "timing"), InputError);
  EXPECT_NO_THROW(checkParams(TimingParams{}, "timing"));
}

}  // namespace
}  // namespace sast
