// SPDX-License-Identifier: BSD-3-Clause
// Both arrangements of every generated problem (seeds 1-20 of each family) are valid with the
// real simulator: collision-free and stable, so `sast check` accepts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "sast/problems/generators.h"
#include "sast/sim/simulator.h"

namespace sast {
namespace {

constexpr int kSeeds = 20;
/// Stable() allows physics().displacement_tolerance (5 mm); generated structures must stay far
/// below it so that a small change of the simulator does not turn them invalid. Measured: under
/// 0.1 mm for stacks and tile pyramids; 0.9-1.15 mm for rotate's top cube, which DART's box-box
/// contacts let settle once on its two half-overlapping supports (docs/problems.md).
constexpr double kMaxDisplacement = 0.002;

/// One line per invalid arrangement of seeds 1-20 of `family`. Each check steps 1 s of physics,
/// so the seeds are spread over (at most two) threads, each with its own Simulator.
std::vector<std::string> invalidArrangements(const std::string& family) {
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  std::atomic<int> next{1};
  std::vector<std::vector<std::string>> failures(threads);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int seed = next++; seed <= kSeeds; seed = next++) {
        const Problem p = generate(family, seed);
        Simulator sim(p);
        for (const auto& [which, a] : {std::pair{"start", &p.start()}, {"goal", &p.goal()}}) {
          const std::string what = p.name() + " " + which + ": ";
          CollisionReport collision;
          StabilityReport moved;
          if (!sim.collisionFree(*a, &collision)) {
            failures[t].push_back(what + collision.a + " collides with " + collision.b +
                                  " (depth " + std::to_string(collision.depth) + " m)");
          } else if (!sim.stable(*a, &moved) || moved.displacement > kMaxDisplacement) {
            failures[t].push_back(what + "c" + std::to_string(moved.object) + " moved " +
                                  std::to_string(moved.displacement) + " m");
          }
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  std::vector<std::string> all;
  for (const auto& f : failures) all.insert(all.end(), f.begin(), f.end());
  return all;
}

class ValidFamily : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidFamily, StartAndGoalAreCollisionFreeAndStable) {
  const std::vector<std::string> failures = invalidArrangements(GetParam());
  for (const std::string& f : failures) ADD_FAILURE() << f;
  EXPECT_TRUE(failures.empty());
}

// The largest stacks problem: nine stacks on the table at once.
TEST(ValidStacks, TwentySevenCubesAreCollisionFreeAndStable) {
  const Problem p = generate("stacks", 1, kMaxStackObjects);
  Simulator sim(p);
  for (const Arrangement* a : {&p.start(), &p.goal()}) {
    CollisionReport collision;
    StabilityReport moved;
    EXPECT_TRUE(sim.collisionFree(*a, &collision)) << collision.a << " - " << collision.b;
    EXPECT_TRUE(sim.stable(*a, &moved)) << "c" << moved.object << " moved " << moved.displacement;
    EXPECT_LT(moved.displacement, kMaxDisplacement);
  }
}

INSTANTIATE_TEST_SUITE_P(Generators, ValidFamily, ::testing::ValuesIn(problemFamilies()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace sast
