// SPDX-License-Identifier: BSD-3-Clause
// IK per successful solve (docs/robot.md, bench/results/2026-12-18-8e4610f/URDF.md): the
// built-in Panda's closed form, the Panda-like URDF arm (tests/data/panda_like_description) in
// closed form and with the generic solver (and the generic solver without its seed table,
// without its self-motion walks), and the generic solver on the 6-DOF mesh arm. range(0) =
// solutions asked for per query.
//
// Targets: 256 TCP poses, FK of uniformly random in-limit configurations (every one reachable)
// drawn with seed 2, not 1: the seed table draws its configurations with seed 1, and targets
// drawn alike would be the table's own poses. The Panda-like arm has the built-in Panda's
// kinematics, limits and TCP: both are asked the same poses (FK of the built-in Panda).
//
// Counters: `solved` (fraction of queries with a solution), `solutions` (returned per query),
// `s_per_solve` (CPU s per query that found one), `s_per_solution` (CPU s per returned
// solution: each converged, within limits and verified by DART's FK to ik_tolerance), `spread`
// (mean over queries of the mean max-joint distance between two of its solutions, rad; untimed).
//   build/bench/bench_ik [--benchmark_filter=Generic]
#include <benchmark/benchmark.h>

#include <random>

#include "sast/robot/robot.h"
#include "support/test_arms.h"

namespace sast {
namespace {

RobotSpec builtinPanda() {
  RobotSpec spec;
  spec.model = "panda";
  return spec;
}

RobotParams generic(int seed_table = RobotParams{}.ik_seed_table,
                    int self_motion_steps = RobotParams{}.ik_self_motion_steps) {
  RobotParams p;
  p.closed_form_ik = false;
  p.ik_seed_table = seed_table;
  p.ik_self_motion_steps = self_motion_steps;
  return p;
}

// FK of 256 uniformly random in-limit configurations of `spec`'s robot (seed 2).
std::vector<Pose> targets(const RobotSpec& spec) {
  Robot robot(spec);
  std::mt19937_64 rng(2);
  std::vector<Pose> out;
  for (int k = 0; k < 256; ++k) {
    JointVector q(robot.dof());
    for (std::size_t i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    out.push_back(robot.tcpPose(q));
  }
  return out;
}

const std::vector<Pose>& pandaTargets() {
  static const std::vector<Pose> t = targets(builtinPanda());
  return t;
}

void solve(benchmark::State& state, const RobotSpec& spec, const RobotParams& params,
           const std::vector<Pose>& poses) {
  Robot robot(spec, params);
  std::mt19937_64 rng(7);
  const int n = static_cast<int>(state.range(0));
  std::size_t k = 0;
  double solved = 0, solutions = 0;
  for (auto _ : state) {
    const auto found = robot.inverseKinematics(poses[k++ % poses.size()], rng, n);
    solved += found.empty() ? 0 : 1;
    solutions += static_cast<double>(found.size());
    benchmark::DoNotOptimize(found.data());
  }
  double spread = 0;
  int spread_queries = 0;
  for (const Pose& pose : poses) {
    const auto found = robot.inverseKinematics(pose, rng, n);
    double sum = 0;
    int pairs = 0;
    for (std::size_t a = 0; a < found.size(); ++a)
      for (std::size_t b = a + 1; b < found.size(); ++b, ++pairs)
        sum += (found[a] - found[b]).cwiseAbs().maxCoeff();
    if (pairs > 0) spread += sum / pairs, ++spread_queries;
  }
  using benchmark::Counter;
  state.counters["solved"] = Counter(solved, Counter::kAvgIterations);
  state.counters["solutions"] = Counter(solutions, Counter::kAvgIterations);
  state.counters["s_per_solve"] = Counter(solved, Counter::kIsRate | Counter::kInvert);
  state.counters["s_per_solution"] = Counter(solutions, Counter::kIsRate | Counter::kInvert);
  state.counters["spread"] = spread_queries > 0 ? spread / spread_queries : 0;
}

void BuiltinPanda(benchmark::State& s) { solve(s, builtinPanda(), {}, pandaTargets()); }
void UrdfPandaClosedForm(benchmark::State& s) {
  solve(s, test::pandaLikeSpec(), {}, pandaTargets());
}
void UrdfPandaGeneric(benchmark::State& s) {
  solve(s, test::pandaLikeSpec(), generic(), pandaTargets());
}
void UrdfPandaGenericNoSeeds(benchmark::State& s) {
  solve(s, test::pandaLikeSpec(), generic(0), pandaTargets());
}
void UrdfPandaGenericNoSelfMotion(benchmark::State& s) {
  solve(s, test::pandaLikeSpec(), generic(RobotParams{}.ik_seed_table, 0), pandaTargets());
}
void Arm6Generic(benchmark::State& s) {
  static const std::vector<Pose> poses = targets(test::arm6MeshSpec());
  solve(s, test::arm6MeshSpec(), {}, poses);
}

BENCHMARK(BuiltinPanda)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaClosedForm)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGeneric)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGenericNoSeeds)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGenericNoSelfMotion)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(Arm6Generic)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sast

BENCHMARK_MAIN();
