// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <chrono>
#include <map>

#include "sast/io/problem_io.h"
#include "sast/planner/sampler.h"
#include "sast/problems/generators.h"

namespace sast {
namespace {

const std::string kData = std::string(SAST_TEST_DATA) + "/planner/";

TEST(SampleArrangement, ReturnsValidArrangementsInsideTheWorkspace) {
  const Problem problem = loadProblem(kData + "reverse3.yaml");
  Simulator sim(problem);
  std::mt19937_64 rng(5);
  int found = 0;
  for (int round = 0; round < 30 && found < 5; ++round) {
    const std::optional<Arrangement> a = sampleArrangement(sim, rng, SamplerParams{});
    if (!a) continue;
    ++found;
    EXPECT_TRUE(sim.collisionFree(*a));
    EXPECT_TRUE(sim.stable(*a));
    for (const Pose& p : *a) {
      for (int k = 0; k < 2; ++k) {
        EXPECT_GE(p.translation()[k], problem.workspace().min[k]);
        EXPECT_LE(p.translation()[k], problem.workspace().max[k]);
      }
      EXPECT_GT(p.translation().z(), 0.0);  // above the table top, not fallen through
    }
  }
  EXPECT_EQ(found, 5);
}

// The world's vertical seen from an object with pose `p`.
Eigen::Vector3d upInObject(const Pose& p) {
  return p.linear().transpose() * Eigen::Vector3d::UnitZ();
}

TEST(SamplePose, ReferenceOrientationsKeepAFaceUpThatTheProblemShows) {
  // rotate: every cube is turned 45 degrees about the vertical in start and goal.
  const Problem problem = generate("rotate", 3);
  std::mt19937_64 rng(7);
  SamplerParams only_references;
  only_references.reference_share = 1;
  only_references.uniform_share = 0;
  double largest_yaw_change = 0;
  for (int k = 0; k < 200; ++k) {
    const int o = k % 6;
    const std::size_t i = static_cast<std::size_t>(o);
    const Pose p = samplePose(problem, o, only_references, rng);
    const Eigen::Vector3d up = upInObject(p);
    EXPECT_TRUE(up.isApprox(upInObject(problem.start()[i]), 1e-12) ||
                up.isApprox(upInObject(problem.goal()[i]), 1e-12))
        << "sample " << k;
    const Eigen::Vector3d x = p.linear().col(0), x0 = problem.start()[i].linear().col(0);
    largest_yaw_change = std::max(largest_yaw_change, std::acos(std::clamp(x.dot(x0), -1.0, 1.0)));
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(p.translation()[a], problem.workspace().min[a]);
      EXPECT_LE(p.translation()[a], problem.workspace().max[a]);
    }
  }
  EXPECT_GT(largest_yaw_change, 2.5) << "yaw is drawn over the whole circle";
}

TEST(SamplePose, UniformTurnsObjectsOverSo3) {
  const Problem problem = generate("reverse", 1);
  std::mt19937_64 rng(7);
  SamplerParams uniform;
  uniform.orientation = SampleOrientation::Uniform;
  int upright = 0;
  for (int k = 0; k < 200; ++k)
    upright += upInObject(samplePose(problem, 0, uniform, rng)).z() > 0.99;
  EXPECT_LT(upright, 20) << "about 1 in 200 uniform rotations is within 8 degrees of upright";
}

// The default draws resting poses: every face of a box down (any yaw), both ends of a can and
// its side, start and goal orientations among them, and a few uniform ones.
TEST(SamplePose, RestingPosesShowEveryFaceDown) {
  Problem::Data d = loadProblem(kData + "standup.yaml").data();
  d.objects.push_back({"can", Shape::cylinder(0.03, 0.08), 0.2});
  d.start.push_back(poseFromXyzRpy({0.4, 0.2, 0.04}, {0, 0, 0}));
  d.goal.push_back(d.start.back());
  const Problem problem(d);
  std::mt19937_64 rng(3);
  const SamplerParams params;             // Resting, 50 % references, 5 % uniform
  std::map<int, int> box_down, can_down;  // local axis (1-3, signed) pointing down: count
  int tilted = 0;
  for (int k = 0; k < 600; ++k) {
    for (int o : {0, 1}) {
      const Eigen::Vector3d down = -upInObject(samplePose(problem, o, params, rng));
      int axis = 0;
      for (int a = 0; a < 3; ++a)
        if (std::abs(down[a]) > 1 - 1e-9) axis = (a + 1) * (down[a] > 0 ? 1 : -1);
      if (o == 1 && axis == 0 && std::abs(down.z()) < 1e-9) axis = 9;  // lying on its side
      if (axis == 0)
        ++tilted;
      else
        ++(o == 0 ? box_down : can_down)[axis];
    }
  }
  EXPECT_EQ(box_down.size(), 6u) << "every face of the box down";
  EXPECT_GT(box_down[1], box_down[2]) << "its start face (+x down) preferred";
  EXPECT_GT(box_down[-3], box_down[2]) << "its goal face (-z down) preferred";
  EXPECT_EQ(can_down.size(), 3u) << "both ends and the side of the can";
  EXPECT_GT(tilted, 20) << "about 5 % uniform";
  EXPECT_LT(tilted, 110);
}

std::vector<Arrangement> firstSamples(const Problem& problem, const SamplerParams& params,
                                      std::uint64_t seed, int n) {
  ArrangementSampler sampler(problem, params, seed);
  const auto never = ompl::base::plannerNonTerminatingCondition();
  std::vector<Arrangement> samples;
  for (int i = 0; i < n; ++i) samples.push_back(*sampler.next(never));
  return samples;
}

TEST(ArrangementSampler, OneThreadIsReproducibleFromTheSeed) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const std::vector<Arrangement> a = firstSamples(problem, SamplerParams{}, 42, 3);
  const std::vector<Arrangement> b = firstSamples(problem, SamplerParams{}, 42, 3);
  const std::vector<Arrangement> c = firstSamples(problem, SamplerParams{}, 43, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(approxEqual(a[i], b[i], 0.0)) << i;
    EXPECT_FALSE(approxEqual(a[i], c[i], 1e-6)) << i;
  }
}

TEST(ArrangementSampler, SeveralThreadsProduceDistinctSamples) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  SamplerParams params;
  params.threads = 2;
  const std::vector<Arrangement> s = firstSamples(problem, params, 1, 4);
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) EXPECT_FALSE(approxEqual(s[i], s[j], 1e-6));
  }
}

// Round r's sample depends on the seed and r alone, so any number of threads, with or without
// the caller running rounds while it waits, gives the same samples in the same order, to the
// bit. reverse3's rounds settle three cubes dropped from random heights (chaotic: any
// difference in a simulator's state would show), and some fail.
TEST(ArrangementSampler, ThreadsAndTheCallersHelpDoNotChangeTheSamples) {
  const Problem problem = loadProblem(kData + "reverse3.yaml");
  constexpr int kSamples = 12;
  SamplerParams alone;
  alone.search_samples = false;
  const std::vector<Arrangement> reference = firstSamples(problem, alone, 7, kSamples);
  for (int threads : {1, 2, 3}) {
    for (bool help : {false, true}) {
      SamplerParams params;
      params.threads = threads;
      params.search_samples = help;
      params.queue_size = 1;  // the caller waits often, so it runs rounds too
      const std::vector<Arrangement> s = firstSamples(problem, params, 7, kSamples);
      for (int i = 0; i < kSamples; ++i)
        EXPECT_TRUE(approxEqual(s[i], reference[i], 0.0))
            << threads << " thread(s), help " << help << ", sample " << i;
    }
  }
}

TEST(ArrangementSampler, TheCallerRunsRoundsWhileItWaits) {
  const Problem problem = loadProblem(kData + "reverse3.yaml");
  SamplerParams params;
  params.queue_size = 1;
  ArrangementSampler sampler(problem, params, 3);
  const auto never = ompl::base::plannerNonTerminatingCondition();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(sampler.next(never).has_value());
  EXPECT_GT(sampler.callerRounds(), 0u);
  EXPECT_GE(sampler.rounds(), 10u);
  params.search_samples = false;
  ArrangementSampler waiting(problem, params, 3);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(waiting.next(never).has_value());
  EXPECT_EQ(waiting.callerRounds(), 0u);
}

TEST(ArrangementSampler, NextReturnsNothingOnceTerminated) {
  const Problem problem = loadProblem(kData + "swap2.yaml");
  ArrangementSampler sampler(problem, SamplerParams{}, 1);
  EXPECT_FALSE(sampler.next(ompl::base::plannerAlwaysTerminatingCondition()).has_value());
}

TEST(SampleArrangement, StopsAsSoonAsAsked) {
  const Problem problem = loadProblem(kData + "reverse3.yaml");
  Simulator sim(problem);
  std::mt19937_64 rng(5);
  int calls = 0;
  const auto stop = [&] { return ++calls > 10; };  // within the settle's first steps
  EXPECT_FALSE(sampleArrangement(sim, rng, SamplerParams{}, stop).has_value());
  EXPECT_EQ(calls, 11);
}

// On rotate-seed1, with 3 s of settle time, the second thread's first sample takes minutes to
// settle on the bumps; the destructor must not wait for it. A behavioural bound with a generous
// margin, not a timing.
TEST(ArrangementSampler, StopsThreadsInsideALongSettle) {
  const Problem problem = generate("rotate", 1);
  SamplerParams params;
  params.threads = 2;
  params.settle_time = 3.0;
  auto sampler = std::make_unique<ArrangementSampler>(problem, params, 1);
  sampler->next(ompl::base::timedPlannerTerminationCondition(0.5));
  const auto begin = std::chrono::steady_clock::now();
  sampler.reset();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 2.0);
}

}  // namespace
}  // namespace sast
