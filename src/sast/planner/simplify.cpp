// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/simplify.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sast/core/stopwatch.h"
#include "sast/planner/parameters.h"
#include "sast/planner/sampler.h"

namespace sast {

namespace {

/// The random stream of makeRng() the simplifier draws grasps from (0 is the search's, 1 + r
/// SampleArrangement's round r, whichever thread runs it: apart from these while fewer than
/// 2^32 - 1 rounds are run).
constexpr std::uint64_t kSimplifyStream = 1ull << 32;
/// The stream of the aside poses' draws: grasps are drawn as before wherever no aside pose is.
constexpr std::uint64_t kAsideStream = kSimplifyStream + 1;

/// Poses closer than this (m and rad) are the same (the paper: pick and place "exactly the
/// same"); arrangements too, pose by pose.
constexpr double kSame = 1e-9;

/// Joint values closer than this (rad) are the same configuration: where a TRANSIT may start.
constexpr double kSameConf = 1e-9;

}  // namespace

std::string simplifySummary(const SimplifyReport& r) {
  return fmt::format(
      "simplify time (s): {:.2f} in all, collision {:.2f}, stability {:.2f}, grasps and motion "
      "{:.2f}; {} changes tried, {} kept: {} collide, {} unstable, {} without motion; {} "
      "Stable() calls ({} physics steps), {} memoised verdicts, {} motion plans, {} steps "
      "replanned between their "
      "own confs; {} aside poses drawn, {} changes to one tried, {} kept{}",
      r.time, r.collision_time, r.stability_time, r.motion_time, r.tried, r.kept, r.collide,
      r.unstable, r.no_motion, r.stability_checks, r.stability_steps, r.memo_hits, r.motion_plans,
      r.reused_steps, r.aside_draws, r.aside_tried, r.aside_kept,
      r.stopped ? "; stopped early" : "");
}

/// A shortened plan: its arrangements, and for each of its steps the plan's step it stems from.
/// Every arrangement is one of the plan's (`base`) with at most one object (`object`) moved.
struct PlanSimplifier::Candidate {
  int object = -1;     ///< the object whose moves changed
  int removed = 0;     ///< moves fewer than the plan
  bool aside = false;  ///< `object` goes to a pose drawn for it (PlanSimplifier::asides())
  std::vector<Arrangement> arrangements;
  std::vector<std::size_t> base;    ///< per arrangement: the plan's arrangement it differs from
  std::vector<bool> changed;        ///< per arrangement: differs from its base (in `object`)
  std::vector<std::size_t> source;  ///< per step: the plan's step (for the merged move: its first)
  std::vector<bool> merged;         ///< per step: the merged move (no counterpart in the plan)

  /// Appends arrangement `a`, derived from the plan's arrangement `b`.
  void push(const Plan& plan, Arrangement a, std::size_t b) {
    changed.push_back(!approxEqual(a, plan.arrangements[b], kSame));
    arrangements.push_back(std::move(a));
    base.push_back(b);
  }
  std::size_t changes() const {
    return static_cast<std::size_t>(std::count(changed.begin(), changed.end(), true));
  }
};

PlanSimplifier::PlanSimplifier(const Problem& problem, SimplifyParams params)
    : problem_(problem),
      params_((checkParams(params, "simplify parameters"), std::move(params))),
      sim_(problem_),
      motion_(problem_, params_.motion) {}

PlanSimplifier::MemoKey PlanSimplifier::key(const Arrangement& a, int o) {
  MemoKey k{o, {}};
  k.second.reserve(a.size() * 16);
  for (const Pose& p : a) {
    k.second.insert(k.second.end(), p.matrix().data(), p.matrix().data() + 16);
  }
  return k;
}

template <class Check>
bool PlanSimplifier::memoised(std::map<MemoKey, bool>& memo, MemoKey key, double& time,
                              const Check& check) {
  Stopwatch watch(time);
  const auto [it, fresh] = memo.try_emplace(std::move(key), false);
  if (fresh)
    it->second = check();
  else
    ++report_.memo_hits;
  return it->second;
}

bool PlanSimplifier::collisionFree(const Arrangement& a) {
  return memoised(collision_memo_, key(a, -1), report_.collision_time,
                  [&] { return sim_.collisionFree(a); });
}

bool PlanSimplifier::stableGivenStableWithout(const Arrangement& a, int o) {
  return memoised(stable_memo_, key(a, o), report_.stability_time,
                  [&] { return sim_.stableGivenStableWithout(a, o); });
}

bool PlanSimplifier::stableWithoutGivenStable(const Arrangement& a, int o) {
  return memoised(without_memo_, key(a, o), report_.stability_time,
                  [&] { return sim_.stableWithoutGivenStable(a, o); });
}

// Null moves; then, for each object o and each run of its moves a..b in a row (a < b, the plan's
// steps m_a < .. < m_b), the merged move P -> Q (P: o's pose before m_a, Q: after m_b) after
// each slot: before the other objects' moves between m_a and m_b, or after any of them. When
// P = Q the merged move is a null move and goes too.
std::vector<PlanSimplifier::Candidate> PlanSimplifier::changes(const Plan& plan) {
  std::vector<Candidate> out;
  const std::size_t n = plan.steps.size();
  // The plan without step k (a null move).
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t o = static_cast<std::size_t>(plan.steps[k].object);
    if (!approxEqual(plan.arrangements[k][o], plan.arrangements[k + 1][o], kSame)) continue;
    Candidate c;
    c.object = static_cast<int>(o);
    c.removed = 1;
    for (std::size_t m = 0; m <= n; ++m)
      if (m != k + 1) c.push(plan, plan.arrangements[m], m);
    for (std::size_t m = 0; m < n; ++m) {
      if (m == k) continue;
      c.source.push_back(m);
      c.merged.push_back(false);
    }
    out.push_back(std::move(c));
  }

  for (int object = 0; object < static_cast<int>(plan.arrangements[0].size()); ++object) {
    const std::size_t o = static_cast<std::size_t>(object);
    std::vector<std::size_t> moves;
    for (std::size_t k = 0; k < n; ++k)
      if (plan.steps[k].object == object) moves.push_back(k);
    for (std::size_t a = 0; a < moves.size(); ++a) {
      for (std::size_t b = a + 1; b < moves.size(); ++b) {
        const std::size_t first = moves[a], last = moves[b];
        const Pose& from = plan.arrangements[first][o];
        const Pose& to = plan.arrangements[last + 1][o];
        const bool null = approxEqual(from, to, kSame);
        // The other objects' moves between first and last.
        std::vector<std::size_t> between;
        for (std::size_t k = first + 1; k < last; ++k)
          if (plan.steps[k].object != object) between.push_back(k);
        // slot s: the merged move after the first s of them.
        const std::size_t slots = null ? 1 : between.size() + 1;
        for (std::size_t s = 0; s < slots; ++s) {
          Candidate c;
          c.object = object;
          c.removed = static_cast<int>(b - a) + (null ? 1 : 0);
          for (std::size_t m = 0; m <= first; ++m) {
            c.push(plan, plan.arrangements[m], m);
            if (m < first) {
              c.source.push_back(m);
              c.merged.push_back(false);
            }
          }
          Arrangement cur = plan.arrangements[first];  // o at `from`
          for (std::size_t i = 0; i <= between.size(); ++i) {
            if (i == s && !null) {  // the merged move
              c.source.push_back(first);
              c.merged.push_back(true);
              cur[o] = to;
              c.push(plan, cur, i < between.size() ? between[i] : last + 1);
            }
            if (i == between.size()) break;
            const std::size_t k = between[i];
            const std::size_t p = static_cast<std::size_t>(plan.steps[k].object);
            c.source.push_back(k);
            c.merged.push_back(false);
            cur[p] = plan.arrangements[k + 1][p];
            c.push(plan, cur, i + 1 < between.size() ? between[i + 1] : last + 1);
          }
          for (std::size_t m = last + 1; m < n; ++m) {
            c.source.push_back(m);
            c.merged.push_back(false);
            c.push(plan, plan.arrangements[m + 1], m + 1);
          }
          out.push_back(std::move(c));
        }
      }
    }
  }
  // The most moves removed first, then the fewest arrangements changed (fewest checks and
  // replanned steps, and the likeliest to be valid).
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    if (x.removed != y.removed) return x.removed > y.removed;
    return x.changes() < y.changes();
  });
  return out;
}

// For each object o and each run of its moves m_a..m_b with at least one more of its moves
// between (a + 2 <= b): o goes to a drawn pose X in m_a and from X to its pose after m_b in m_b,
// its moves between gone, everything else as in the plan. This is not in the paper, whose
// simplification only removes moves between the plan's own poses: on reverse, 4 of 20 plans
// stayed above the 12 moves of docs/problems.md because one cube went to a first place, then a
// second, then home, where neither place serves for the whole time (the first blocks a later
// move, the second is taken until then), and the plan needs a third (journals
// 2026-12-15-simplify-speed and 2026-12-18-aside). X is drawn like SampleArrangement's poses
// (centre uniform over the workspace's x-y bounds, orientation turned by a uniform angle about
// the vertical), but from one of o's own poses between m_a and m_b: its height and the face it
// shows are those of a pose that rested in the plan, o was placed there and picked from there,
// so on a flat table X rests too and keeps o's grasps from above. SampleArrangement settles its
// draws instead; here the other objects must not move, and the checks of every change refuse
// an X that does not rest (a pose that was on another object, or one on an obstacle). Of the
// draws collision-free in every arrangement with o at X, the roomiest are tried first (the
// least gap between bounding spheres, to any other object in any of those arrangements, up to
// o's own bounding radius: room for the fingers at X and at its neighbours), then the nearest
// the robot's base; one whose two moves find no grasp configurations (SampleGraspConfs, P -> X
// in the plan's arrangement before m_a, X -> Q in the changed one before m_b) is passed over.
template <class Stop>
std::vector<PlanSimplifier::Candidate> PlanSimplifier::asides(const Plan& plan, const Stop& stop) {
  std::vector<Candidate> out;
  const std::size_t n = plan.steps.size();
  const Workspace& workspace = problem_.workspace();
  const Eigen::Vector3d base = problem_.robot().base.translation();
  std::vector<double> radius;
  for (const Object& object : problem_.objects())
    radius.push_back(object.shape.halfExtents().norm());
  std::uniform_real_distribution<double> unit(0.0, 1.0), yaw(-M_PI, M_PI);
  for (int object = 0; object < static_cast<int>(radius.size()); ++object) {
    const std::size_t o = static_cast<std::size_t>(object);
    std::vector<std::size_t> moves;
    for (std::size_t k = 0; k < n; ++k)
      if (plan.steps[k].object == object) moves.push_back(k);
    for (std::size_t a = 0; a + 2 < moves.size(); ++a) {
      for (std::size_t b = a + 2; b < moves.size(); ++b) {
        const std::size_t first = moves[a], last = moves[b];
        std::vector<const Pose*> rests;  // o's poses from m_a to m_b
        for (std::size_t j = a; j < b; ++j) rests.push_back(&plan.arrangements[moves[j] + 1][o]);
        struct Drawn {
          double room, reach;
          Candidate change;
          std::size_t back;  // the changed arrangement before m_b
        };
        std::vector<Drawn> drawn;
        for (int d = 0; d < params_.aside_draws && !stop(); ++d) {
          ++report_.aside_draws;
          const Pose& rest =
              *rests[std::uniform_int_distribution<std::size_t>(0, rests.size() - 1)(aside_rng_)];
          Pose x = rest;
          for (int i = 0; i < 2; ++i)
            x.translation()[i] =
                workspace.min[i] + unit(aside_rng_) * (workspace.max[i] - workspace.min[i]);
          x.linear() =
              Eigen::AngleAxisd(yaw(aside_rng_), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
              rest.linear();
          Drawn draw{std::numeric_limits<double>::infinity(),
                     (x.translation() - base).head<2>().norm(), Candidate{}, 0};
          Candidate& c = draw.change;
          c.object = object;
          c.removed = static_cast<int>(b - a) - 1;
          c.aside = true;
          c.push(plan, plan.arrangements[0], 0);
          for (std::size_t m = 0; m < n; ++m) {
            if (m > first && m < last && plan.steps[m].object == object) continue;
            if (m == last) draw.back = c.arrangements.size() - 1;
            c.source.push_back(m);
            c.merged.push_back(m == first || m == last);
            Arrangement next = plan.arrangements[m + 1];
            if (m >= first && m < last) {
              next[o] = x;
              for (std::size_t p = 0; p < next.size(); ++p)
                if (p != o)
                  draw.room = std::min(draw.room, (next[p].translation() - x.translation()).norm() -
                                                      radius[o] - radius[p]);
            }
            c.push(plan, std::move(next), m + 1);
          }
          bool free = true;
          for (std::size_t k = 0; k < c.arrangements.size() && free; ++k)
            free = !c.changed[k] || collisionFree(c.arrangements[k]);
          draw.room = std::min(draw.room, radius[o]);
          if (free) drawn.push_back(std::move(draw));
        }
        std::stable_sort(drawn.begin(), drawn.end(), [](const Drawn& x, const Drawn& y) {
          return x.room != y.room ? x.room > y.room : x.reach < y.reach;
        });
        int tries = 0;
        for (Drawn& draw : drawn) {
          if (tries == params_.aside_tries || stop()) break;
          const Candidate& c = draw.change;
          const Pose& x = c.arrangements[draw.back][o];
          Stopwatch watch(report_.motion_time);
          if (!motion_.sampleGraspConfs(plan.arrangements[first], object, x, aside_rng_) ||
              !motion_.sampleGraspConfs(c.arrangements[draw.back], object,
                                        plan.arrangements[last + 1][o], aside_rng_))
            continue;
          out.push_back(std::move(draw.change));
          ++tries;
        }
      }
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& x, const Candidate& y) { return x.removed > y.removed; });
  return out;
}

namespace {

// How many objects but `o` sit elsewhere in `a` than in the arrangement of `plan` closest to it
// among those with o where `a` has it: how far `a` is from an arrangement known to be stable
// with o there.
std::size_t novelty(const Plan& plan, const Arrangement& a, int o) {
  const std::size_t io = static_cast<std::size_t>(o);
  std::size_t best = a.size();
  for (const Arrangement& known : plan.arrangements) {
    if (!approxEqual(known[io], a[io], kSame)) continue;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (i != io && !approxEqual(known[i], a[i], kSame)) ++differ;
    best = std::min(best, differ);
  }
  return best;
}

}  // namespace

template <class Stop>
std::optional<Plan> PlanSimplifier::realize(const Plan& plan, const Candidate& c,
                                            const Stop& stop) {
  const std::size_t n = c.source.size();
  // Each changed arrangement α' is its base α (a stable arrangement of the plan) with c.object
  // moved. Cheapest and likeliest to refuse first: CollisionFree(α'), then Stable(α') given
  // Stable(α' \ o), the check that refuses changes (o no longer supported, or in the way of
  // what rests on it), from the arrangement least like a known stable one with o at its pose.
  // A false verdict refuses the change whatever Stable(α' \ o) is (checked after the motions).
  std::vector<std::size_t> changed;
  for (std::size_t k = 0; k <= n; ++k) {
    if (!c.changed[k]) continue;
    if (!collisionFree(c.arrangements[k])) {
      ++report_.collide;
      return std::nullopt;
    }
    changed.push_back(k);
  }
  std::vector<std::size_t> far(n + 1);
  for (const std::size_t k : changed) far[k] = novelty(plan, c.arrangements[k], c.object);
  std::stable_sort(changed.begin(), changed.end(),
                   [&](std::size_t x, std::size_t y) { return far[x] > far[y]; });
  for (const std::size_t k : changed) {
    if (!stableGivenStableWithout(c.arrangements[k], c.object)) {
      ++report_.unstable;
      return std::nullopt;
    }
  }

  std::optional<Plan> out = motions(plan, c, stop);
  if (!out) {
    ++report_.no_motion;
    return std::nullopt;
  }

  // The checks that nearly always hold, last: the precondition of those above, Stable(α' \ o)
  // = Stable(α \ o) given Stable(α); and Stable(α' \ p) of each step moving p out of a changed
  // arrangement (Algorithm 3's check; α' was found stable). Unchanged arrangements held in the
  // plan; the merged move picks o out of α', whose version without it is Stable(α \ o).
  for (const std::size_t k : changed) {
    const bool picks = k < n && !c.merged[k];
    if (!stableWithoutGivenStable(plan.arrangements[c.base[k]], c.object) ||
        (picks && !stableWithoutGivenStable(c.arrangements[k], plan.steps[c.source[k]].object))) {
      ++report_.unstable;
      return std::nullopt;
    }
  }
  return out;
}

template <class Stop>
std::optional<Plan> PlanSimplifier::motions(const Plan& plan, const Candidate& c,
                                            const Stop& stop) {
  // Grasps and motions, in the order of execution: each TRANSIT starts where the arm is.
  Stopwatch watch(report_.motion_time);
  const std::size_t n = c.source.size();
  const std::size_t plans = motion_.motionPlans();
  struct Count {  // the queries made, however this ends
    SimplifyReport& report;
    const MotionPlanner& motion;
    std::size_t plans;
    ~Count() { report.motion_plans += motion.motionPlans() - plans; }
  } count{report_, motion_, plans};
  Plan out = plan;
  out.arrangements = c.arrangements;
  out.steps.clear();
  const std::vector<double>& start = problem_.robot().start;
  JointVector q =
      Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  for (std::size_t k = 0; k < n; ++k) {
    if (stop()) return std::nullopt;
    const PlanStep& old = plan.steps[c.source[k]];
    const int o = old.object;
    const Arrangement& before = c.arrangements[k];
    const bool same = !c.merged[k] && approxEqual(before, plan.arrangements[c.source[k]], kSame) &&
                      approxEqual(c.arrangements[k + 1], plan.arrangements[c.source[k] + 1], kSame);
    std::optional<PlanStep> step;
    // A step that found no grasp or motion before (the same arrangements before and after, the
    // arm coming from the same configuration) fails again without the rounds of replanning.
    std::vector<double> failure;
    const bool planned = !same || (old.transit.front() - q).cwiseAbs().maxCoeff() > kSameConf;
    if (planned) {
      failure = key(before, -1).second;
      const std::vector<double> after = key(c.arrangements[k + 1], -1).second;
      failure.insert(failure.end(), after.begin(), after.end());
      failure.insert(failure.end(), q.data(), q.data() + q.size());
      if (motion_failures_.count(failure) != 0) {
        ++report_.memo_hits;
        return std::nullopt;
      }
    }
    if (same) {
      // The same move in the same surroundings: its grasp and TRANSFER stand, and its TRANSIT
      // when the arm comes from where it came from.
      if ((old.transit.front() - q).cwiseAbs().maxCoeff() <= kSameConf) {
        step = old;
      } else if (std::optional<JointPath> transit =
                     motion_.transit(before, q, old.transit.back())) {
        step = old;
        step->transit = std::move(*transit);
      }
    } else if (!c.merged[k]) {
      // The same move in changed surroundings: its own grasp configurations first.
      std::optional<JointPath> transit = motion_.transit(before, q, old.transfer.front());
      std::optional<JointPath> transfer;
      if (transit)
        transfer =
            motion_.transfer(before, o, old.grasp, old.transfer.front(), old.transfer.back());
      if (transfer) {
        step = PlanStep{o, old.grasp, std::move(*transit), std::move(*transfer)};
        ++report_.reused_steps;
      }
    }
    for (int attempt = 0; attempt < params_.attempts && !step && !stop(); ++attempt) {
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
    if (!step) {
      if (!stop()) motion_failures_.insert(std::move(failure));
      return std::nullopt;
    }
    q = step->transfer.back();
    out.steps.push_back(std::move(*step));
  }
  return out;
}

Plan PlanSimplifier::simplify(const Plan& plan, std::uint64_t seed, SimplifyReport* report,
                              const std::atomic<bool>* interrupt) {
  const double started = monotonicSeconds();
  const std::size_t checks = sim_.stabilityChecks(), steps = sim_.stabilitySteps();
  rng_ = makeRng(seed, kSimplifyStream);
  aside_rng_ = makeRng(seed, kAsideStream);
  motion_.reseed(seed);
  report_ = {};
  auto stop = [&] {
    return (interrupt != nullptr && interrupt->load()) ||
           (params_.time_limit > 0 && monotonicSeconds() - started >= params_.time_limit);
  };

  Plan cur = plan;
  for (bool changed = true; changed;) {
    changed = false;
    // The plan's own poses first; aside poses only when none of those changes is valid.
    for (const bool aside : {false, true}) {
      if (changed || report_.stopped) break;
      for (const Candidate& c : aside ? asides(cur, stop) : changes(cur)) {
        if (stop()) {
          report_.stopped = true;
          break;
        }
        ++report_.tried;
        if (c.aside) ++report_.aside_tried;
        if (std::optional<Plan> next = realize(cur, c, stop)) {
          cur = std::move(*next);
          ++report_.kept;
          if (c.aside) ++report_.aside_kept;
          changed = true;
          break;
        }
      }
      // A change or the aside draws cut short by the stop leave the plan as it was.
      if (!changed && stop()) report_.stopped = true;
    }
  }
  report_.time = monotonicSeconds() - started;
  report_.stability_checks = sim_.stabilityChecks() - checks;
  report_.stability_steps = sim_.stabilitySteps() - steps;
  cur.stats.length = static_cast<int>(cur.steps.size());
  cur.stats.simplify_time = report_.time;
  recordParameters(cur, runParameters(params_));
  if (report != nullptr) *report = report_;
  return cur;
}

}  // namespace sast
