// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/simplify.h"

#include <chrono>

#include "sast/planner/sampler.h"

namespace sast {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The random stream of makeRng() the simplifier draws grasps from (0 is the search's, 1 + t
/// its sampler threads').
constexpr std::uint64_t kSimplifyStream = 1ull << 32;

/// Poses closer than this (m and rad) are the same (the paper: pick and place "exactly the
/// same"); arrangements too, pose by pose.
constexpr double kSame = 1e-9;

/// Joint values closer than this (rad) are the same configuration: where a TRANSIT may start.
constexpr double kSameConf = 1e-9;

}  // namespace

/// A shortened plan: its arrangements, and which step of the plan each of its steps stems from.
struct PlanSimplifier::Candidate {
  std::vector<Arrangement> arrangements;
  std::vector<std::size_t> source;  ///< per step: the plan's step it stems from (and its object)
  std::vector<bool> changed;        ///< per arrangement: made by the change, to be checked

  explicit Candidate(const Plan& plan)
      : arrangements(plan.arrangements), changed(plan.arrangements.size(), false) {
    for (std::size_t k = 0; k < plan.steps.size(); ++k) source.push_back(k);
  }

  std::size_t object(const Plan& plan, std::size_t k) const {
    return static_cast<std::size_t>(plan.steps[source[k]].object);
  }

  /// Whether step k picks and places its object at the same pose.
  bool nullMove(const Plan& plan, std::size_t k) const {
    const std::size_t o = object(plan, k);
    return approxEqual(arrangements[k][o], arrangements[k + 1][o], kSame);
  }

  /// Step k goes, and with it arrangement `a` (k or k + 1; they are equal without step k).
  void erase(std::size_t k, std::size_t a) {
    arrangements.erase(arrangements.begin() + static_cast<std::ptrdiff_t>(a));
    changed.erase(changed.begin() + static_cast<std::ptrdiff_t>(a));
    source.erase(source.begin() + static_cast<std::ptrdiff_t>(k));
  }

  /// Object o rests at `pose` in arrangements first..last.
  void place(std::size_t o, const Pose& pose, std::size_t first, std::size_t last) {
    for (std::size_t m = first; m <= last; ++m) {
      arrangements[m][o] = pose;
      changed[m] = true;
    }
  }
};

PlanSimplifier::PlanSimplifier(const Problem& problem, SimplifyParams params)
    : problem_(problem),
      params_(std::move(params)),
      sim_(problem_),
      motion_(problem_, params_.motion) {}

// Null moves first, then for each object moved twice in a row (moves i < j, none of it in
// between): without move i, then without move j. A merged move that ends where it starts goes
// as well.
std::vector<PlanSimplifier::Candidate> PlanSimplifier::changes(const Plan& plan) {
  std::vector<Candidate> out;
  const std::size_t n = plan.steps.size();
  const Candidate whole(plan);
  for (std::size_t k = 0; k < n; ++k) {
    if (!whole.nullMove(plan, k)) continue;
    Candidate c = whole;
    c.erase(k, k + 1);
    out.push_back(std::move(c));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int object = plan.steps[i].object;
    const std::size_t o = static_cast<std::size_t>(object);
    std::size_t j = i + 1;
    while (j < n && plan.steps[j].object != object) ++j;
    if (j == n) continue;
    // Without move i: o stays where it was before i until move j takes it from there.
    Candidate first = whole;
    first.place(o, plan.arrangements[i][o], i + 1, j);
    first.erase(i, i + 1);  // arrangement i + 1 now equals i
    if (first.nullMove(plan, j - 1)) first.erase(j - 1, j - 1);
    out.push_back(std::move(first));
    // Without move j: move i takes o straight to where j put it.
    Candidate second = whole;
    second.place(o, plan.arrangements[j + 1][o], i + 1, j);
    second.erase(j, j);  // arrangement j now equals j + 1
    if (second.nullMove(plan, i)) second.erase(i, i + 1);
    out.push_back(std::move(second));
  }
  return out;
}

std::optional<Plan> PlanSimplifier::realize(const Plan& plan, const Candidate& c) {
  // The arrangements the change made: collision-free (cheap) first, then stable.
  const std::size_t n = c.source.size();
  for (std::size_t k = 0; k <= n; ++k) {
    if (c.changed[k] && !sim_.collisionFree(c.arrangements[k])) return std::nullopt;
  }
  for (std::size_t k = 0; k <= n; ++k) {
    if (c.changed[k] && !sim_.stable(c.arrangements[k])) return std::nullopt;
  }
  // Stable(α_cur \ o) (= Stable(α_next \ o)) of each step not moving its object out of the same
  // arrangement as in the plan.
  std::vector<bool> same_start(n), same(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t s = c.source[k];
    same_start[k] = approxEqual(c.arrangements[k], plan.arrangements[s], kSame);
    same[k] = same_start[k] && approxEqual(c.arrangements[k + 1], plan.arrangements[s + 1], kSame);
    if (!same_start[k] &&
        !sim_.stableWithout(c.arrangements[k], static_cast<int>(c.object(plan, k)))) {
      return std::nullopt;
    }
  }

  // Grasps and motions, in the order of execution: each TRANSIT starts where the arm is.
  Plan out = plan;
  out.arrangements = c.arrangements;
  out.steps.clear();
  const std::vector<double>& start = problem_.robot().start;
  JointVector q =
      Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  for (std::size_t k = 0; k < n; ++k) {
    const int o = static_cast<int>(c.object(plan, k));
    const Arrangement& before = c.arrangements[k];
    std::optional<PlanStep> step;
    if (same[k]) {
      // The same move in the same surroundings: its grasp and TRANSFER stand, and its TRANSIT
      // when the arm comes from where it came from.
      const PlanStep& old = plan.steps[c.source[k]];
      if ((old.transit.front() - q).cwiseAbs().maxCoeff() <= kSameConf) {
        step = old;
      } else if (std::optional<JointPath> transit =
                     motion_.transit(before, q, old.transit.back())) {
        step = old;
        step->transit = std::move(*transit);
      }
    }
    for (int attempt = 0; attempt < params_.attempts && !step; ++attempt) {
      const Pose& target = c.arrangements[k + 1][static_cast<std::size_t>(o)];
      const std::optional<GraspConfs> confs = motion_.sampleGraspConfs(before, o, target, rng_);
      if (!confs) continue;
      std::optional<JointPath> transit = motion_.transit(before, q, confs->pick);
      if (!transit) continue;
      std::optional<JointPath> transfer =
          motion_.transfer(before, o, confs->grasp, confs->pick, confs->place);
      if (!transfer) continue;
      step = PlanStep{o, confs->grasp, std::move(*transit), std::move(*transfer)};
    }
    if (!step) return std::nullopt;
    q = step->transfer.back();
    out.steps.push_back(std::move(*step));
  }
  return out;
}

Plan PlanSimplifier::simplify(const Plan& plan, std::uint64_t seed, SimplifyReport* report,
                              const std::atomic<bool>* interrupt) {
  const double started = now();
  const std::size_t checks = sim_.stabilityChecks();
  const std::size_t plans = motion_.motionPlans();
  rng_ = makeRng(seed, kSimplifyStream);
  motion_.reseed(seed);
  SimplifyReport r;
  auto stop = [&] {
    return (interrupt != nullptr && interrupt->load()) ||
           (params_.time_limit > 0 && now() - started >= params_.time_limit);
  };

  Plan cur = plan;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Candidate& c : changes(cur)) {
      if (stop()) {
        r.stopped = true;
        break;
      }
      ++r.tried;
      if (std::optional<Plan> next = realize(cur, c)) {
        cur = std::move(*next);
        ++r.kept;
        changed = true;
        break;
      }
    }
  }
  r.time = now() - started;
  r.stability_checks = sim_.stabilityChecks() - checks;
  r.motion_plans = motion_.motionPlans() - plans;
  cur.stats.length = static_cast<int>(cur.steps.size());
  cur.stats.simplify_time = r.time;
  if (report != nullptr) *report = r;
  return cur;
}

}  // namespace sast
