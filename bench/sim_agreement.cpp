// SPDX-License-Identifier: BSD-3-Clause
// How often the simulator's incremental stability checks disagree with the full ones, and what
// they cost, on planner-like queries (docs/simulator.md, "Incremental checks"). For each problem
// of the families and seeds given, and each stable arrangement α among its start, goal and
// `samples` settled random arrangements, for each object o:
//   without: stableWithoutGivenStable(α, o) against stableWithout(α, o);
//   move:    when α \ o is stable, stableGivenStableWithout(α', o) against stable(α') for α' = α
//            with o at its goal pose, at its pose in another sample, and set on top of another
//            object at a random offset of up to 70% of its side (to probe the knife edge).
//   build/bench/sim_agreement [samples=3] [seeds=2] [families=reverse,transform,rotate]
#include <cstdio>
#include <ctime>
#include <random>
#include <sstream>
#include <string>

#include "sast/planner/sampler.h"
#include "sast/problems/generators.h"
#include "sast/sim/simulator.h"

namespace sast {
namespace {

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Counts and costs of one kind of query.
struct Tally {
  int queries = 0, fast_true_full_false = 0, fast_false_full_true = 0, stable = 0;
  double full_cpu = 0, fast_cpu = 0;
  std::size_t full_steps = 0, fast_steps = 0;
  void print(const char* kind) const {
    std::printf(
        "%-8s %5d queries (%d stable): %d accepted wrongly, %d rejected wrongly; full %.1f s "
        "CPU %zu steps, incremental %.1f s CPU %zu steps: %.1fx less CPU\n",
        kind, queries, stable, fast_true_full_false, fast_false_full_true, full_cpu, full_steps,
        fast_cpu, fast_steps, fast_cpu > 0 ? full_cpu / fast_cpu : 0.0);
  }
};

/// Runs `full` and `fast` (each a check on `sim`), adds their costs and verdicts to `t`.
template <class Full, class Fast>
bool compare(Simulator& sim, Tally& t, const std::string& what, Full full, Fast fast) {
  double c = cpuSeconds();
  std::size_t s = sim.stabilitySteps();
  StabilityReport rf, ri;
  const bool f = full(&rf);
  t.full_cpu += cpuSeconds() - c;
  t.full_steps += sim.stabilitySteps() - s;
  c = cpuSeconds();
  s = sim.stabilitySteps();
  const bool i = fast(&ri);
  t.fast_cpu += cpuSeconds() - c;
  t.fast_steps += sim.stabilitySteps() - s;
  ++t.queries;
  t.stable += f;
  if (f != i) {
    (f ? t.fast_false_full_true : t.fast_true_full_false) += 1;
    std::printf("  disagreement %s: full %d (object %d, %.3f mm), incremental %d (%d, %.3f mm)\n",
                what.c_str(), f, rf.object, rf.displacement * 1e3, i, ri.object,
                ri.displacement * 1e3);
  }
  return f;
}

}  // namespace
}  // namespace sast

int main(int argc, char** argv) {
  using namespace sast;
  const int samples = argc > 1 ? std::stoi(argv[1]) : 3;
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 2;
  std::vector<std::string> families{"reverse", "transform", "rotate"};
  if (argc > 3) {
    families.clear();
    std::stringstream list(argv[3]);
    for (std::string f; std::getline(list, f, ',');) families.push_back(f);
  }
  Tally without, move;
  for (const std::string& family : families)
    for (int seed = 1; seed <= seeds; ++seed) {
      const Problem p = generate(family, static_cast<std::uint64_t>(seed));
      Simulator sim(p);
      std::mt19937_64 rng = makeRng(static_cast<std::uint64_t>(seed), 7);
      std::vector<Arrangement> arrangements{p.start(), p.goal()};
      while (static_cast<int>(arrangements.size()) < 2 + samples)
        if (auto a = sampleArrangement(sim, rng, SamplerParams{})) arrangements.push_back(*a);
      for (std::size_t k = 0; k < arrangements.size(); ++k) {
        const Arrangement& a = arrangements[k];
        if (!sim.stable(a)) continue;
        const Arrangement& other = arrangements[(k + 3) % arrangements.size()];
        for (int o = 0; o < static_cast<int>(a.size()); ++o) {
          const std::string at =
              p.name() + " arrangement " + std::to_string(k) + " object " + std::to_string(o);
          const bool without_o = compare(
              sim, without, at + " removed",
              [&](StabilityReport* r) { return sim.stableWithout(a, o, r); },
              [&](StabilityReport* r) { return sim.stableWithoutGivenStable(a, o, r); });
          if (!without_o) continue;
          const std::size_t io = static_cast<std::size_t>(o);
          std::vector<Pose> targets{p.goal()[io], other[io]};
          std::uniform_real_distribution<double> offset(-0.7, 0.7), yaw(-M_PI, M_PI);
          std::uniform_int_distribution<std::size_t> object(0, a.size() - 1);
          for (int n = 0; n < 2; ++n) {
            const std::size_t j = object(rng);
            if (j == io) continue;
            const double side = p.objects()[j].shape.halfExtents().z() * 2;
            const Eigen::Vector3d c = a[j].translation();
            targets.push_back(
                poseFromXyzRpy({c.x() + offset(rng) * side, c.y() + offset(rng) * side,
                                c.z() + side / 2 + p.objects()[io].shape.halfExtents().z()},
                               {0, 0, yaw(rng)}));
          }
          for (std::size_t n = 0; n < targets.size(); ++n) {
            Arrangement next = a;
            next[io] = targets[n];
            if (!sim.collisionFree(next)) continue;
            compare(
                sim, move, at + " target " + std::to_string(n),
                [&](StabilityReport* r) { return sim.stable(next, r); },
                [&](StabilityReport* r) { return sim.stableGivenStableWithout(next, o, r); });
          }
        }
      }
      std::printf("%s done\n", p.name().c_str());
      std::fflush(stdout);
    }
  without.print("without");
  move.print("move");
  Tally all = without;
  all.queries += move.queries;
  all.stable += move.stable;
  all.fast_true_full_false += move.fast_true_full_false;
  all.fast_false_full_true += move.fast_false_full_true;
  all.full_cpu += move.full_cpu;
  all.fast_cpu += move.fast_cpu;
  all.full_steps += move.full_steps;
  all.fast_steps += move.fast_steps;
  all.print("all");
}
