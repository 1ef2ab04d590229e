// SPDX-License-Identifier: BSD-3-Clause
// Time of TRANSIT and TRANSFER queries on a 6-cube scene (docs/motion.md). Not run by ctest:
//   build/bench/bench_motion --benchmark_repetitions=10
#include <benchmark/benchmark.h>

#include "motion/scenes.h"
#include "sast/problems/generators.h"
#include "sast/robot/capsules.h"

namespace sast {
namespace {

using test::cubeAt;
using test::topDown;

// A 3-stack in the middle, three cubes on the table around it.
std::vector<Pose> sixCubes() {
  return {cubeAt(0.5, 0.0),   cubeAt(0.5, 0.0, 1), cubeAt(0.5, 0.0, 2),
          cubeAt(0.45, -0.2), cubeAt(0.45, 0.2),   cubeAt(0.65, 0.15)};
}

// Times `query` (one motion-planning query) in the benchmark loop; the counters give its state
// checks, failures and waypoints per query.
template <typename Query>
void timeQueries(benchmark::State& state, MotionPlanner& planner, Query query) {
  const std::size_t checks = planner.scene().checks();
  std::size_t failures = 0, waypoints = 0;
  for (auto _ : state) {
    const std::optional<JointPath> path = query();
    failures += !path;
    waypoints += path ? path->size() : 0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["checks"] = static_cast<double>(planner.scene().checks() - checks) / n;
  state.counters["failures"] = static_cast<double>(failures) / n;
  state.counters["waypoints"] = static_cast<double>(waypoints) / n;
}

MotionParams withModel(CollisionModel model) {
  MotionParams params;
  params.collision_model = model;
  return params;
}

// From the hand pose `from_tcp` (nullopt: the ready configuration) to `to_tcp`, timing transit()
// alone.
void transit(benchmark::State& state, CollisionModel model, const std::optional<Pose>& from_tcp,
             const Pose& to_tcp) {
  const Problem problem = test::cubeProblem(sixCubes());
  MotionPlanner planner(problem, withModel(model));
  std::mt19937_64 rng(1);
  planner.scene().setArrangement(problem.start());
  planner.scene().setHeld(-1);
  const auto from = from_tcp ? test::validIk(planner, *from_tcp, rng) : test::startOf(problem);
  const auto to = test::validIk(planner, to_tcp, rng);
  if (!from || !to) {
    state.SkipWithError("no valid IK for the query");
    return;
  }
  timeQueries(state, planner, [&] { return planner.transit(problem.start(), *from, *to); });
}

// The ready configuration to just above the free cube at (0.45, -0.2): the straight segment.
void BM_TransitStraight(benchmark::State& state, CollisionModel model) {
  transit(state, model, std::nullopt, topDown(0.45, -0.2, 0.1));
}

// Low over the table on one side of the 3-stack to low on the other: RRTConnect and
// shortcutting.
void BM_TransitAroundStack(benchmark::State& state, CollisionModel model) {
  transit(state, model, topDown(0.5, -0.1, 0.06, M_PI / 2), topDown(0.5, 0.1, 0.06, M_PI / 2));
}

// A real pick and place of the free cube at (0.45, -0.2) to (0.65, -0.15) on the table: the
// grasp configurations from sampleGraspConfs (fixed seed), then TRANSIT from the ready
// configuration to the pick (`transfer` false) or TRANSFER from the pick to the place.
void pickAndPlace(benchmark::State& state, CollisionModel model, bool transfer) {
  const Problem problem = test::cubeProblem(sixCubes());
  MotionPlanner planner(problem, withModel(model));
  std::mt19937_64 rng(3);
  const auto confs = planner.sampleGraspConfs(problem.start(), 3, cubeAt(0.65, -0.15), rng);
  if (!confs) {
    state.SkipWithError("no grasp configurations for the query");
    return;
  }
  const JointVector start = test::startOf(problem);
  timeQueries(state, planner, [&] {
    return transfer ? planner.transfer(problem.start(), 3, confs->grasp, confs->pick, confs->place)
                    : planner.transit(problem.start(), start, confs->pick);
  });
}

void BM_TransitToPick(benchmark::State& state, CollisionModel model) {
  pickAndPlace(state, model, false);
}
void BM_TransferToPlace(benchmark::State& state, CollisionModel model) {
  pickAndPlace(state, model, true);
}

// One state check (CollisionScene::valid) on a family's scene, cycling through 1024
// configurations: half uniform in the joint limits, half at IK solutions of the objects' grasps
// (the hand among the objects, where most checks of a query are), every other one holding
// the object. Counter: share of the configurations in collision.
void BM_Check(benchmark::State& state, CollisionModel model, const std::string& family) {
  const Problem problem = generate(family, 1);
  MotionPlanner planner(problem, withModel(model));
  Robot& robot = planner.robot();
  CollisionScene& scene = planner.scene();
  scene.setArrangement(problem.start());
  std::mt19937_64 rng(1);
  struct Query {
    JointVector q;
    int held;
    Pose grasp;
  };
  std::vector<Query> queries;
  while (queries.size() < 512) {
    queries.push_back({randomConfiguration(robot, rng), -1, Pose::Identity()});
  }
  std::uniform_int_distribution<std::size_t> pick(0, problem.objects().size() - 1);
  while (queries.size() < 1024) {
    const std::size_t o = pick(rng);
    const std::vector<Pose> grasps = robot.grasps(problem.objects()[o].shape);
    const Pose& g = grasps[std::uniform_int_distribution<std::size_t>(0, grasps.size() - 1)(rng)];
    for (const JointVector& q : robot.inverseKinematics(problem.start()[o] * g, rng, 2))
      queries.push_back({q, queries.size() % 2 ? static_cast<int>(o) : -1, g});
  }
  std::size_t k = 0, collisions = 0;
  for (auto _ : state) {
    const Query& query = queries[k++ % queries.size()];
    scene.setHeld(query.held, query.grasp);
    collisions += !scene.valid(query.q);
  }
  state.counters["colliding"] =
      static_cast<double>(collisions) / static_cast<double>(state.iterations());
}

// Building a planner: the robot, the collision scene and its calibration, OMPL's setup.
void BM_Construct(benchmark::State& state, CollisionModel model) {
  const Problem problem = test::cubeProblem(sixCubes());
  for (auto _ : state)
    benchmark::DoNotOptimize(MotionPlanner(problem, withModel(model)).motionPlans());
}

// Each benchmark with both collision models, the exact shapes (FCL) and the capsules.
#define SAST_BOTH(bench, ...)                                                 \
  BENCHMARK_CAPTURE(bench, exact, CollisionModel::Exact, ##__VA_ARGS__)       \
      ->Unit(benchmark::kMillisecond);                                        \
  BENCHMARK_CAPTURE(bench, capsules, CollisionModel::Capsules, ##__VA_ARGS__) \
      ->Unit(benchmark::kMillisecond)

SAST_BOTH(BM_Construct);
SAST_BOTH(BM_TransitStraight);
SAST_BOTH(BM_TransitAroundStack);
SAST_BOTH(BM_TransitToPick);
SAST_BOTH(BM_TransferToPlace);
BENCHMARK_CAPTURE(BM_Check, exact_reverse, CollisionModel::Exact, std::string("reverse"))
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_Check, capsules_reverse, CollisionModel::Capsules, std::string("reverse"))
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_Check, exact_rotate, CollisionModel::Exact, std::string("rotate"))
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_Check, capsules_rotate, CollisionModel::Capsules, std::string("rotate"))
    ->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace sast

int main(int argc, char** argv) {  // OMPL is seeded by scenes.h
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
