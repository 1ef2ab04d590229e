// SPDX-License-Identifier: BSD-3-Clause
// Every shape pair judged right by the default detector, and the same answer from a second one:
// stacks of cans and cubes rest, overhangs and a can on a slope fall (docs/simulator.md).
#include <gtest/gtest.h>

#include "sast/sim/simulator.h"
#include "shape_scenes.h"

namespace sast {
namespace {

using test::ShapeCase;

class ShapeCases : public ::testing::TestWithParam<std::size_t> {};

/// The case's verdict with `backend`, without early exit so that the whole settle time counts:
/// a resting case drifts less than `rest_drift` (m), a falling one moves beyond the tolerance.
void expectRight(const ShapeCase& c, CollisionBackend backend, double rest_drift) {
  SimulatorOptions o;
  o.collision = backend;
  o.early_exit = false;
  Simulator sim(c.problem, o);
  const double tolerance = c.problem.physics().displacement_tolerance;
  EXPECT_TRUE(sim.collisionFree(c.problem.start())) << c.name;
  StabilityReport r;
  EXPECT_EQ(sim.stable(c.problem.start(), &r), c.rests) << c.name;
  if (c.rests)
    EXPECT_LT(r.displacement, rest_drift) << c.name;
  else
    EXPECT_GT(r.displacement, tolerance) << c.name;
}

TEST_P(ShapeCases, DefaultDetectorIsRight) {
  const ShapeCase c = test::shapeCases().at(GetParam());
  Simulator sim(c.problem);
  EXPECT_EQ(sim.collisionBackend(), CollisionBackend::Ode);
  expectRight(c, CollisionBackend::Auto, 0.5e-3);  // issue 11's bound; ODE drifts <= 0.03 mm
}

INSTANTIATE_TEST_SUITE_P(Simulator, ShapeCases,
                         ::testing::Range<std::size_t>(0, test::shapeCases().size()));

// The cross-check: a second, independent implementation of the pairs' contacts gives the same
// verdicts (Bullet, which drifts more: up to 0.86 mm; none is right for a can on a cube, see
// shapeCases()).
class CrossChecked : public ::testing::TestWithParam<std::size_t> {};

std::vector<std::size_t> crossChecked() {
  std::vector<std::size_t> cases;
  for (std::size_t i = 0; i < test::shapeCases().size(); ++i)
    if (test::shapeCases()[i].cross_check) cases.push_back(i);
  return cases;
}

TEST_P(CrossChecked, SecondDetectorAgrees) {
  const ShapeCase c = test::shapeCases().at(GetParam());
  expectRight(c, *c.cross_check, c.problem.physics().displacement_tolerance);
}

INSTANTIATE_TEST_SUITE_P(Simulator, CrossChecked, ::testing::ValuesIn(crossChecked()));

// The incremental checks give the same verdicts on the same scenes (the top object moved there).
TEST(ShapeCasesIncremental, AgreeWithTheFullCheck) {
  for (const ShapeCase& c : test::shapeCases()) {
    Simulator sim(c.problem);
    const int top = static_cast<int>(c.problem.objects().size()) - 1;
    EXPECT_EQ(sim.stableGivenStableWithout(c.problem.start(), top), c.rests) << c.name;
  }
}

// A stack of cubes and cans is stable, and stays so after checks that topple and settle (ODE;
// Bullet and FCL let this stack fall, docs/simulator.md; tests/sim/test_simulator.cpp checks
// them all on cubes).
TEST(ShapeCases, ReusedWorldCarriesNoState) {
  const Problem p = test::stackOfSix(true);
  Arrangement toppling = p.start();
  toppling[5].translation().x() += 0.7 * 2 * test::kCanRadius;
  SimulatorOptions o;
  o.early_exit = false;
  StabilityReport fresh, after;
  Simulator first(p, o);
  ASSERT_TRUE(first.stable(p.start(), &fresh));
  Simulator sim(p, o);
  EXPECT_FALSE(sim.stable(toppling));
  ASSERT_TRUE(sim.settle(toppling).has_value());
  EXPECT_TRUE(sim.stable(p.start(), &after));
  EXPECT_EQ(after.object, fresh.object);
  EXPECT_NEAR(after.displacement, fresh.displacement, 1e-9);
}

}  // namespace
}  // namespace sast
