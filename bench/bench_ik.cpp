// SPDX-License-Identifier: BSD-3-Clause
// IK per successful solve (docs/robot.md): the built-in Panda's closed form, the Panda-like URDF
// arm (tests/data/panda_like_description) in closed form and with the generic solver, and the
// generic solver on the 6-DOF mesh arm, the generic solver without its seed table and stall rule.
// Targets: FK of uniformly random in-limit configurations (every one reachable); range(0) =
// solutions asked for per query. Counters: `solved` (fraction of queries with a solution) and
// `s_per_solve` (seconds per query that found one).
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
                    int stall = RobotParams{}.ik_stall_window) {
  RobotParams p;
  p.closed_form_ik = false;
  p.ik_seed_table = seed_table;
  p.ik_stall_window = stall;
  return p;
}

void solve(benchmark::State& state, const RobotSpec& spec, const RobotParams& params) {
  Robot robot(spec, params);
  std::mt19937_64 rng(1);
  std::vector<Pose> targets;
  for (int k = 0; k < 256; ++k) {
    JointVector q(robot.dof());
    for (std::size_t i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    targets.push_back(robot.tcpPose(q));
  }
  const int n = static_cast<int>(state.range(0));
  std::size_t k = 0;
  double solved = 0;
  for (auto _ : state) {
    const auto solutions = robot.inverseKinematics(targets[k++ % targets.size()], rng, n);
    solved += solutions.empty() ? 0 : 1;
    benchmark::DoNotOptimize(solutions.data());
  }
  state.counters["solved"] = benchmark::Counter(solved, benchmark::Counter::kAvgIterations);
  state.counters["s_per_solve"] =
      benchmark::Counter(solved, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BuiltinPanda(benchmark::State& s) { solve(s, builtinPanda(), {}); }
void UrdfPandaClosedForm(benchmark::State& s) { solve(s, test::pandaLikeSpec(), {}); }
void UrdfPandaGeneric(benchmark::State& s) { solve(s, test::pandaLikeSpec(), generic()); }
void UrdfPandaGenericNoSeeds(benchmark::State& s) { solve(s, test::pandaLikeSpec(), generic(0)); }
void UrdfPandaGenericNoSeedsNoStall(benchmark::State& s) {
  solve(s, test::pandaLikeSpec(), generic(0, 0));
}
void Arm6Generic(benchmark::State& s) { solve(s, test::arm6MeshSpec(), {}); }

BENCHMARK(BuiltinPanda)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaClosedForm)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGeneric)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGenericNoSeeds)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(UrdfPandaGenericNoSeedsNoStall)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(Arm6Generic)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sast

BENCHMARK_MAIN();
