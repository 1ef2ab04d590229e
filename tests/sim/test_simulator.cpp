// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/problems/generators.h"
#include "sast/sim/simulator.h"

namespace sast {
namespace {

constexpr double kSide = 0.05;  // cube edge, m

Pose at(double x, double y, double z, double yaw = 0) {
  return poseFromXyzRpy({x, y, z}, {0, 0, yaw});
}

/// A table top at z = 0 and `n` 5 cm cubes c0..c{n-1}, start = goal = `a` (or a stack at
/// (0.5, 0) when `a` is empty).
Problem cubes(int n, Arrangement a = {}) {
  Problem::Data d;
  d.name = "cubes";
  d.robot.model = "panda";
  d.robot.start = std::vector<double>(7, 0.0);
  d.obstacles.push_back({"table", Shape::box({1.0, 1.2, 0.1}), at(0.5, 0, -0.05)});
  for (int i = 0; i < n; ++i) {
    d.objects.push_back(
        {"c" + std::to_string(i), Shape::box(Eigen::Vector3d::Constant(kSide)), 0.1});
    if (static_cast<int>(a.size()) < n) a.push_back(at(0.5, 0, kSide / 2 + i * kSide));
  }
  d.start = d.goal = a;
  return Problem(d);
}

TEST(Simulator, SixCubeStackIsStable) {
  const Problem p = cubes(6);
  Simulator sim(p);
  EXPECT_EQ(sim.collisionBackend(), CollisionBackend::Ode);
  StabilityReport r;
  EXPECT_TRUE(sim.collisionFree(p.start()));
  EXPECT_TRUE(sim.stable(p.start(), &r));
  EXPECT_LT(r.displacement, 0.1 * p.physics().displacement_tolerance);
  EXPECT_EQ(sim.stabilityChecks(), 1u);
}

// The lowest documented displacement_tolerance and friction (docs/formats.md, issue 33: 1e-6 m
// made a cube resting on the table unstable; friction 0.001 made the replay's LCP NaN): a cube
// on the table and the 6-cube stack are stable at both.
TEST(Simulator, RestingCubesAreStableAtTheLowestToleranceAndFriction) {
  for (int n : {1, 6}) {
    Problem::Data d = cubes(n).data();
    d.physics.displacement_tolerance = limits::kMinDisplacementTolerance;
    d.physics.friction = limits::kMinFriction;
    const Problem p(d);
    Simulator sim(p);
    StabilityReport r;
    EXPECT_TRUE(sim.stable(p.start(), &r)) << n << " cubes: " << r.displacement << " m";
    RecordProperty("displacement_" + std::to_string(n), std::to_string(r.displacement));
  }
}

TEST(Simulator, CubeHalfOffTheStackTopples) {
  Problem stack = cubes(3);
  Arrangement a = stack.start();
  a[2] = at(0.5 + 0.6 * kSide, 0, 2.5 * kSide);  // centre of mass beyond the supporting edge
  Simulator sim(cubes(3, a));
  StabilityReport r;
  EXPECT_TRUE(sim.collisionFree(a));
  EXPECT_FALSE(sim.stable(a, &r));
  EXPECT_EQ(r.object, 2);
  EXPECT_GE(r.displacement, sim.problem().physics().displacement_tolerance);
  // Without early exit the fall shows in full: the cube ends well away.
  SimulatorOptions full;
  full.early_exit = false;
  Simulator all(cubes(3, a), full);
  EXPECT_FALSE(all.stable(a, &r));
  EXPECT_EQ(r.object, 2);
  EXPECT_GT(r.displacement, kSide);
}

TEST(Simulator, SlightOverhangIsStable) {
  Arrangement a = cubes(2).start();
  a[1] = at(0.5 + 0.3 * kSide, 0, 1.5 * kSide);  // centre of mass still over the support
  Simulator sim(cubes(2, a));
  EXPECT_TRUE(sim.stable(a));
}

TEST(Simulator, CollidingPairIsNamed) {
  Arrangement a = cubes(3).start();
  a[2] = at(0.5 + 0.8 * kSide, 0, kSide / 2 + 0.005);  // overlaps c0 by 1 cm along x
  a[1] = at(0.5, 0.3, kSide / 2);
  Simulator sim(cubes(3, a));
  CollisionReport r;
  EXPECT_FALSE(sim.collisionFree(a, &r));
  EXPECT_EQ(r.a, "c0");
  EXPECT_EQ(r.b, "c2");
  EXPECT_NEAR(r.depth, 0.2 * kSide, 2e-3);
}

TEST(Simulator, ObjectInObstacleIsNamed) {
  Arrangement a = cubes(1).start();
  a[0] = at(0.5, 0, kSide / 2 - 0.01);  // sunk 1 cm into the table
  Simulator sim(cubes(1, a));
  CollisionReport r;
  EXPECT_FALSE(sim.collisionFree(a, &r));
  EXPECT_EQ(r.a, "c0");
  EXPECT_EQ(r.b, "table");
  EXPECT_NEAR(r.depth, 0.01, 2e-3);
}

TEST(Simulator, RestingContactIsNoCollision) {
  Arrangement a = cubes(2).start();
  a[1].translation().z() -= 0.0005;  // 0.5 mm into c0: below the 1 mm tolerance
  Simulator sim(cubes(2, a));
  EXPECT_TRUE(sim.collisionFree(a));
  a[1].translation().z() -= 0.002;
  EXPECT_FALSE(sim.collisionFree(a));
  // Touching side by side is no collision either.
  a[1] = at(0.5 + kSide, 0, kSide / 2);
  EXPECT_TRUE(sim.collisionFree(a));
}

TEST(Simulator, RemovingTheSupportMakesTheRestUnstable) {
  const Problem p = cubes(3);
  Simulator sim(p);
  StabilityReport r;
  EXPECT_TRUE(sim.stableWithout(p.start(), 2, &r));  // taking the top cube off is fine
  EXPECT_NE(r.object, 2);
  EXPECT_FALSE(sim.stableWithout(p.start(), 0, &r));  // the bottom one is not
  EXPECT_NE(r.object, 0);
  EXPECT_TRUE(sim.stable(p.start()));  // and the removal did not persist
  EXPECT_EQ(sim.stabilityChecks(), 3u);
  EXPECT_THROW(sim.stableWithout(p.start(), 3), InputError);
}

// The incremental checks. A stable stack at rest is accepted long before the settle time, and
// the full simulation agrees.
TEST(SimulatorIncremental, RestingStackIsAcceptedEarly) {
  const Problem p = cubes(6);
  Simulator sim(p);
  StabilityReport r;
  EXPECT_TRUE(sim.stableGivenStableWithout(p.start(), 5, &r));
  const std::size_t fast = sim.stabilitySteps();
  EXPECT_LT(fast, 300u);
  EXPECT_LT(r.displacement, 0.1 * p.physics().displacement_tolerance);
  EXPECT_TRUE(sim.stableWithoutGivenStable(p.start(), 5));
  const std::size_t incremental = sim.stabilitySteps();
  EXPECT_TRUE(sim.stable(p.start()));  // the full check runs the whole settle time
  EXPECT_EQ(sim.stabilitySteps() - incremental, 1000u);
  EXPECT_EQ(sim.stabilityChecks(), 3u);
  // Without accept_at_rest the incremental check runs the whole settle time.
  SimulatorOptions full;
  full.accept_at_rest = false;
  Simulator slow(p, full);
  EXPECT_TRUE(slow.stableGivenStableWithout(p.start(), 5));
  EXPECT_EQ(slow.stabilitySteps(), 1000u);
}

TEST(SimulatorIncremental, OverhangingCubeFallsInBoth) {
  Arrangement a = cubes(6).start();
  a[5] = at(0.5 + 0.6 * kSide, 0, 5.5 * kSide);
  Simulator sim(cubes(6, a));
  StabilityReport r;
  EXPECT_FALSE(sim.stable(a));
  EXPECT_FALSE(sim.stableGivenStableWithout(a, 5, &r));
  EXPECT_EQ(r.object, 5);
  EXPECT_GE(r.displacement, sim.problem().physics().displacement_tolerance);
}

// A cube whose centre of mass lies just beyond the edge of its support starts tipping slowly:
// early acceptance must not take it for resting. kTipMargin is the least overhang beyond the
// edge (in m) the fast path is documented to catch (docs/simulator.md).
TEST(SimulatorIncremental, SlowlyTippingCubeIsRejected) {
  constexpr double kTipMargin = 1e-4;
  Arrangement a = cubes(2).start();
  a[1] = at(0.5 + kSide / 2 + kTipMargin, 0, 1.5 * kSide);
  Simulator sim(cubes(2, a));
  EXPECT_FALSE(sim.stable(a));
  EXPECT_FALSE(sim.stableGivenStableWithout(a, 1));
  // Just inside the edge it rests, and is accepted early.
  a[1] = at(0.5 + kSide / 2 - 10 * kTipMargin, 0, 1.5 * kSide);
  const std::size_t before = sim.stabilitySteps();
  EXPECT_TRUE(sim.stableGivenStableWithout(a, 1));
  EXPECT_LT(sim.stabilitySteps() - before, 1000u);
  EXPECT_TRUE(sim.stable(a));
}

// Taken off the top of rotate's pyramid, c5 leaves c3 and c4 settling onto the cubes below
// them for about half a second, their corner speed decaying but above restSpeed(): the speed
// alone accepts after 500-900 steps. The growth of their largest displacement slows from the
// start, and the envelope test accepts within 300 steps; the full check agrees.
TEST(SimulatorIncremental, SlowingSettleIsAcceptedEarly) {
  for (const std::uint64_t seed : {1, 2}) {
    const Problem p = generate("rotate", seed);
    for (const Arrangement& a : {p.start(), p.goal()}) {
      Simulator sim(p);
      StabilityReport r;
      EXPECT_TRUE(sim.stableWithoutGivenStable(a, 5, &r));
      EXPECT_LT(sim.stabilitySteps(), 300u);
      EXPECT_LT(r.displacement, p.physics().displacement_tolerance / 2);
      EXPECT_TRUE(sim.stableWithout(a, 5));
    }
  }
}

TEST(SimulatorIncremental, RemovingASupportIsUnstable) {
  const Problem p = cubes(3);
  Simulator sim(p);
  StabilityReport r;
  EXPECT_FALSE(sim.stableWithoutGivenStable(p.start(), 1, &r));
  EXPECT_EQ(r.object, 2);
  EXPECT_TRUE(sim.stableWithoutGivenStable(p.start(), 2));
  EXPECT_THROW(sim.stableWithoutGivenStable(p.start(), 3), InputError);
  EXPECT_THROW(sim.stableGivenStableWithout(p.start(), -1), InputError);
}

TEST(SimulatorIncremental, RemovingAFreeCubeNeedsNoSimulation) {
  Arrangement a = cubes(3).start();
  a[2] = at(0.7, 0.2, kSide / 2);  // alone on the table, far from the stack c0, c1
  Simulator sim(cubes(3, a));
  StabilityReport r;
  EXPECT_TRUE(sim.stableWithoutGivenStable(a, 2, &r));
  EXPECT_EQ(sim.stabilitySteps(), 0u);
  EXPECT_EQ(r.object, -1);
  EXPECT_EQ(sim.stabilityChecks(), 1u);
  // A cube 1 cm beside it (within twice the 5 mm tolerance) is simulated.
  a[1] = at(0.7 + kSide + 0.009, 0.2, kSide / 2);
  EXPECT_TRUE(sim.stableWithoutGivenStable(a, 2, &r));
  EXPECT_EQ(r.object, 1);
  EXPECT_GT(sim.stabilitySteps(), 0u);
}

TEST(SimulatorIncremental, UnstablePlacementIsRejectedWithFarObjectsParked) {
  Arrangement a = cubes(4).start();  // c0, c1 stacked at (0.5, 0)
  a[2] = at(0.7, 0.2, kSide / 2);
  a[3] = at(0.7 + 0.6 * kSide, 0.2, 1.5 * kSide);  // moved onto c2, overhanging 60%
  Simulator sim(cubes(4, a));
  StabilityReport r;
  EXPECT_FALSE(sim.stableGivenStableWithout(a, 3, &r));
  EXPECT_EQ(r.object, 3);
  EXPECT_FALSE(sim.stable(a));
  // Placed squarely, it is stable; the stack far away was not simulated (its cubes are not
  // reported even though they drift a little).
  a[3] = at(0.7, 0.2, 1.5 * kSide);
  EXPECT_TRUE(sim.stableGivenStableWithout(a, 3, &r));
  EXPECT_TRUE(r.object == 2 || r.object == 3);
}

// An island simulated before, at the same poses, is answered from memory, with the verdict and
// report a fresh simulation gives; a far object's move does not change the island, any change
// of an island object's pose does.
TEST(SimulatorIncremental, RepeatedIslandIsAnsweredFromMemory) {
  Arrangement a = cubes(4).start();  // c0, c1 stacked at (0.5, 0)
  a[2] = at(0.7, 0.2, kSide / 2);
  a[3] = at(0.7, 0.2, 1.5 * kSide);  // on c2
  const Problem p = cubes(4, a);
  SimulatorOptions fresh_options;
  fresh_options.reuse_verdicts = false;
  Simulator sim(p), fresh(p, fresh_options);
  StabilityReport r, rf;
  EXPECT_TRUE(sim.stableGivenStableWithout(a, 3, &r));
  const std::size_t steps = sim.stabilitySteps();
  EXPECT_GT(steps, 0u);
  Arrangement far = a;
  far[1] = at(0.3, -0.2, kSide / 2);  // c1 off the stack, far from c2, c3
  StabilityReport again;
  EXPECT_TRUE(sim.stableGivenStableWithout(far, 3, &again));
  EXPECT_EQ(sim.stabilitySteps(), steps);
  EXPECT_EQ(sim.stabilityReused(), 1u);
  EXPECT_EQ(sim.stabilityChecks(), 2u);
  EXPECT_EQ(again.object, r.object);
  EXPECT_EQ(again.displacement, r.displacement);
  EXPECT_TRUE(fresh.stableGivenStableWithout(far, 3, &rf));
  EXPECT_EQ(rf.object, r.object);
  EXPECT_NEAR(rf.displacement, r.displacement, 1e-9);
  // Taking c3 off is another question (c2 alone), and so is c3 placed 1e-12 m away.
  EXPECT_TRUE(sim.stableWithoutGivenStable(a, 3));
  EXPECT_GT(sim.stabilitySteps(), steps);
  const std::size_t more = sim.stabilitySteps();
  Arrangement nudged = a;
  nudged[3].translation().x() += 1e-12;
  EXPECT_TRUE(sim.stableGivenStableWithout(nudged, 3));
  EXPECT_GT(sim.stabilitySteps(), more);
  EXPECT_EQ(sim.stabilityReused(), 1u);
  // An unstable verdict is remembered as well.
  Arrangement over = a;
  over[3] = at(0.7 + 0.6 * kSide, 0.2, 1.5 * kSide);
  EXPECT_FALSE(sim.stableGivenStableWithout(over, 3, &r));
  EXPECT_FALSE(sim.stableGivenStableWithout(over, 3, &again));
  EXPECT_EQ(sim.stabilityReused(), 2u);
  EXPECT_EQ(again.object, 3);
  EXPECT_EQ(again.displacement, r.displacement);
  EXPECT_FALSE(fresh.stableGivenStableWithout(over, 3, &rf));
  EXPECT_EQ(rf.object, 3);
  EXPECT_EQ(fresh.stabilityReused(), 0u);
}

// stableUntilRest(): every object simulated, accepted once at rest; the full check agrees.
TEST(Simulator, StableUntilRestAcceptsARestingStackEarly) {
  const Problem p = cubes(6);
  Simulator sim(p);
  StabilityReport r;
  EXPECT_TRUE(sim.stableUntilRest(p.start(), &r));
  EXPECT_LT(sim.stabilitySteps(), 300u);
  EXPECT_LT(r.displacement, 0.1 * p.physics().displacement_tolerance);
  EXPECT_TRUE(sim.stable(p.start()));
  Arrangement a = p.start();
  a[5] = at(0.5 + 0.6 * kSide, 0, 5.5 * kSide);
  EXPECT_FALSE(sim.stableUntilRest(a, &r));
  EXPECT_EQ(r.object, 5);
  EXPECT_FALSE(sim.stable(a));
  EXPECT_THROW(sim.stableUntilRest(Arrangement(5, Pose::Identity())), InputError);
}

TEST(Simulator, DroppedCubeSettlesOnTheTable) {
  Arrangement a = {at(0.5, 0.1, 0.2, 0.3)};
  Simulator sim(cubes(1, a));
  const std::optional<Arrangement> rest = sim.settle(a);
  ASSERT_TRUE(rest.has_value());
  EXPECT_NEAR((*rest)[0].translation().z(), kSide / 2, 1e-3);
  EXPECT_NEAR((*rest)[0].translation().x(), 0.5, 0.01);
  EXPECT_TRUE(sim.collisionFree(*rest));
  EXPECT_TRUE(sim.stable(*rest));
}

TEST(Simulator, CubeOffTheTableDoesNotSettle) {
  Arrangement a = {at(1.2, 0.0, 0.1)};  // beyond the table and the workspace
  Simulator sim(cubes(1, a));
  EXPECT_FALSE(sim.settle(a).has_value());
  // Too little time to come to rest.
  a = {at(0.5, 0.0, 0.3)};
  EXPECT_FALSE(sim.settle(a, 0.05).has_value());
}

TEST(Simulator, ChecksDoNotDependOnThePreviousOnes) {
  const Problem p = cubes(6);
  Arrangement toppling = p.start();
  toppling[5] = at(0.5 + 0.7 * kSide, 0, 5.5 * kSide);
  for (CollisionBackend b : {CollisionBackend::Dart, CollisionBackend::Fcl,
                             CollisionBackend::Bullet, CollisionBackend::Ode}) {
    SimulatorOptions o;
    o.collision = b;
    o.early_exit = false;
    StabilityReport fresh, after;
    Simulator first(p, o);
    ASSERT_TRUE(first.stable(p.start(), &fresh)) << static_cast<int>(b);
    Simulator sim(p, o);
    EXPECT_FALSE(sim.stable(toppling));
    ASSERT_TRUE(sim.settle(toppling).has_value());
    EXPECT_TRUE(sim.stable(p.start(), &after)) << static_cast<int>(b);
    EXPECT_EQ(after.object, fresh.object);
    EXPECT_NEAR(after.displacement, fresh.displacement, 1e-9) << static_cast<int>(b);
  }
}

TEST(Simulator, DisplacementIsTheFarthestCornerMotion) {
  const Shape cube = Shape::box(Eigen::Vector3d::Constant(kSide));
  const Pose from = at(0.5, 0, 0.025);
  EXPECT_NEAR(objectDisplacement(cube, from, at(0.5, 0.003, 0.029)), 0.005, 1e-12);
  // A 0.2 rad turn about the centre: the centre stays, the corners (at kSide/sqrt(2) from the
  // vertical axis) sweep a chord of 2 r sin(0.1).
  const double r = kSide / std::sqrt(2.0);
  EXPECT_NEAR(objectDisplacement(cube, from, at(0.5, 0, 0.025, 0.2)), 2 * r * std::sin(0.1), 1e-12);
  EXPECT_GT(objectDisplacement(cube, from, at(0.5, 0, 0.025, 0.2)), 0.005);
}

TEST(Simulator, RotationCountsAsDisplacement) {
  // A seesaw: a 30 cm plank on a 2 cm ball, 2 cm off centre, tips until its end touches the
  // table. Its centre stays near the ball (well under the 2 cm tolerance) but its ends drop
  // 4 cm: only counting rotation makes it unstable.
  Problem::Data d = cubes(1).data();
  d.physics.displacement_tolerance = 0.02;
  d.obstacles.push_back({"ball", Shape::sphere(0.02), at(0.5, 0, 0.02)});
  d.objects[0] = {"plank", Shape::box({0.3, 0.04, 0.01}), 0.1};
  d.start = d.goal = {at(0.52, 0, 0.045)};
  const Problem p(d);
  Simulator sim(p);
  ASSERT_TRUE(sim.collisionFree(p.start()));
  StabilityReport r;
  EXPECT_FALSE(sim.stable(p.start(), &r));
  const std::optional<Arrangement> rest = sim.settle(p.start());
  ASSERT_TRUE(rest.has_value());
  EXPECT_LT(((*rest)[0].translation() - p.start()[0].translation()).norm(), 0.01);
  EXPECT_GT(objectDisplacement(d.objects[0].shape, p.start()[0], (*rest)[0]), 0.03);
}

TEST(Simulator, CylinderStandsOnTheTable) {
  Problem::Data d = cubes(1).data();
  d.objects[0] = {"can", Shape::cylinder(0.03, 0.1), 0.2};
  d.start = d.goal = {at(0.5, 0, 0.05)};
  const Problem p(d);
  Simulator sim(p);
  EXPECT_EQ(sim.collisionBackend(), CollisionBackend::Ode);
  EXPECT_TRUE(sim.collisionFree(p.start()));
  EXPECT_TRUE(sim.stable(p.start()));
  SimulatorOptions dart;
  dart.collision = CollisionBackend::Dart;
  EXPECT_THROW(Simulator(p, dart), InputError);
}

TEST(Simulator, WrongArrangementSizeIsAnError) {
  Simulator sim(cubes(2));
  EXPECT_THROW(sim.collisionFree({at(0, 0, 0)}), InputError);
  EXPECT_THROW(sim.stable({}), InputError);
}

}  // namespace
}  // namespace sast
