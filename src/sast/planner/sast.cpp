// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/sast.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>

namespace sast {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Adds the wall time of its scope to `total`.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), begin_(now()) {}
  ~Stopwatch() { total_ += now() - begin_; }

 private:
  double& total_;
  double begin_;
};

JointPath reversed(JointPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

/// The edge Connect found from vertex `from` of `tree` (T_b) to vertex `target` of the other
/// tree (α'), and the TRANSIT in α' from q' to PrecedingConf(α') that joins the two trees.
struct Sast::Connection {
  const ArrangementTree* tree = nullptr;
  int from = -1;
  int target = -1;
  TreeEdge edge;
  JointPath link;  ///< empty when α' has no PrecedingConf or motions are not checked
};

const char* statusName(SastStatus status) {
  switch (status) {
    case SastStatus::Solved:
      return "solved";
    case SastStatus::Timeout:
      return "timeout";
    case SastStatus::InvalidStart:
      return "invalid start";
    case SastStatus::InvalidGoal:
      return "invalid goal";
    case SastStatus::Interrupted:
      return "interrupted";
    case SastStatus::MotionsInfeasible:
      return "motions infeasible";
  }
  return "?";
}

std::string profileSummary(const SastProfile& p) {
  return fmt::format(
      "time (s): sample wait {:.2f}, nearest {:.3f}, collision {:.2f}, stability {:.2f}, "
      "grasps {:.2f}, motion {:.2f}; {} samples of {} rounds, {} extends, {} moves: {} "
      "collide, {} unstable, {} without grasp ({} without IK), {} without motion, {} edges",
      p.sample_wait, p.nearest, p.collision, p.stability, p.grasps, p.motion, p.samples,
      p.sample_rounds, p.extends, p.moves, p.collisions, p.unstable, p.no_grasp, p.no_ik,
      p.no_motion, p.edges);
}

Sast::Sast(const Problem& problem, SastParams params)
    : problem_(problem),
      params_(std::move(params)),
      sim_(problem),
      motion_(problem, params_.motion),
      rng_(makeRng(params_.seed, 0)) {}

Sast::~Sast() = default;

std::optional<std::string> Sast::invalidity(const Arrangement& a) {
  CollisionReport collision;
  if (!sim_.collisionFree(a, &collision)) {
    return fmt::format("{} and {} intersect ({:.1f} mm deep)", collision.a, collision.b,
                       collision.depth * 1e3);
  }
  StabilityReport stability;
  if (!sim_.stable(a, &stability)) {
    return fmt::format("not stable: {} moves {:.1f} mm within {} s",
                       problem_.objects()[static_cast<std::size_t>(stability.object)].name,
                       stability.displacement * 1e3, problem_.physics().settle_time);
  }
  return std::nullopt;
}

void Sast::reportProgress() {
  if (progress_) progress_({now() - started_, start_tree_->size(), goal_tree_->size()});
}

// Stable(α_cur \ o), memoised per vertex and object. α_next \ o is the same arrangement (α_next
// differs from α_cur only in o), so this is also the paper's check Stable(α_next \ o). Then
// Stable(α_next): o must rest at its new pose too, so that every vertex is a valid arrangement.
// Both are the simulator's incremental checks: α_cur is stable (every vertex is), and the second
// runs only once Stable(α_next \ o) holds.
bool Sast::stableMove(ArrangementTree& tree, int cur, int o, const Arrangement& next) {
  Stopwatch watch(profile_.stability);
  signed char& memo = tree[cur].stable_without[static_cast<std::size_t>(o)];
  if (memo < 0) memo = sim_.stableWithoutGivenStable(tree[cur].arrangement, o) ? 1 : 0;
  return memo == 1 && sim_.stableGivenStableWithout(next, o);
}

// Algorithm 3. `other` and `target_vertex` are set for connectTarget = true: `target` is then
// the arrangement of vertex `target_vertex` of the other tree.
Sast::ExtendResult Sast::extend(ArrangementTree& tree, int from, const Arrangement& target,
                                const ArrangementTree* other, int target_vertex) {
  ++profile_.extends;
  // RandomObjectOrder
  std::vector<int> order(problem_.objects().size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng_);

  int cur = from;  // α_cur, always a vertex of `tree`
  for (const int o : order) {
    if (*ptc_) break;
    const std::size_t io = static_cast<std::size_t>(o);
    // An object already at its target pose needs no move (the paper would add a null move,
    // which its simplification's third case removes again).
    if (approxEqual(tree[cur].arrangement[io], target[io], 0.0)) continue;
    ++profile_.moves;
    // α_next = α_cur with o at α'[o]
    Arrangement next = tree[cur].arrangement;
    next[io] = target[io];
    const bool reaches_target = approxEqual(next, target, 0.0);
    const bool connecting = other != nullptr && reaches_target;

    // CollisionFree(α_next)
    {
      Stopwatch watch(profile_.collision);
      if (!sim_.collisionFree(next)) {
        ++profile_.collisions;
        continue;
      }
    }
    const std::optional<JointVector> q_prev = tree.precedingConf(cur);  // PrecedingConf(α_cur)
    const std::optional<JointVector> q_next =
        connecting ? other->precedingConf(target_vertex) : std::nullopt;  // PrecedingConf(α')
    std::optional<TreeEdge> edge;
    JointPath link;
    bool stable = false;
    for (int attempt = 0; attempt < params_.move_attempts && !edge && !*ptc_; ++attempt) {
      // SampleGraspConfs: before the stability checks, which cost far more.
      std::optional<GraspConfs> confs;
      MotionFailure why;
      {
        Stopwatch watch(profile_.grasps);
        confs = motion_.sampleGraspConfs(tree[cur].arrangement, o, target[io], rng_, &why);
      }
      if (!confs) {
        ++profile_.no_grasp;
        if (why.status == MotionStatus::Unreachable) ++profile_.no_ik;
        continue;
      }
      if (*ptc_) break;
      if (!stable) {
        if (!stableMove(tree, cur, o, next)) {
          ++profile_.unstable;
          break;
        }
        stable = true;
      }
      TreeEdge e{o, confs->grasp, confs->pick, confs->place, {}, {}};
      if (params_.motion_checks &&
          !planEdgeMotions(tree[cur].arrangement, next, q_prev, q_next, e, link)) {
        if (*ptc_) break;
        ++profile_.no_motion;
        continue;
      }
      edge = std::move(e);
    }
    if (!edge) continue;
    ++profile_.edges;

    if (connecting) {
      // The edge joins α_cur to the other tree's α'.
      connection_ = std::make_unique<Connection>(
          Connection{&tree, cur, target_vertex, std::move(*edge), std::move(link)});
      return {cur, true};
    }
    cur = tree.add(std::move(next), cur, std::move(*edge));
    reportProgress();
  }
  return {cur, false};
}

// Alg. 3 lines 10-11 and 14-15: TRANSIT(α_cur, q'_prev, q) and TRANSFER(α_cur, o, q, q',
// α_next) into `e`; when connecting, TRANSIT(α_next, q', q'_next) into `link`. false also when
// the termination condition holds before a query: none is started after the deadline.
bool Sast::planEdgeMotions(const Arrangement& cur, const Arrangement& next,
                           const std::optional<JointVector>& q_prev,
                           const std::optional<JointVector>& q_next, TreeEdge& e, JointPath& link) {
  Stopwatch watch(profile_.motion);
  if (q_prev) {
    if (*ptc_) return false;
    std::optional<JointPath> transit = motion_.transit(cur, *q_prev, e.pick);
    if (!transit) return false;
    e.transit = std::move(*transit);
  }
  if (*ptc_) return false;
  std::optional<JointPath> transfer = motion_.transfer(cur, e.object, e.grasp, e.pick, e.place);
  if (!transfer) return false;
  e.transfer = std::move(*transfer);
  if (q_next) {
    if (*ptc_) return false;
    std::optional<JointPath> joined = motion_.transit(next, e.place, *q_next);
    if (!joined) return false;
    link = std::move(*joined);
  }
  return true;
}

// Algorithm 2: extend `tree` towards vertex `target_vertex` of `other` until it is reached or
// an extension makes no progress.
bool Sast::connect(ArrangementTree& tree, const ArrangementTree& other, int target_vertex) {
  const Arrangement& target = other[target_vertex].arrangement;
  for (;;) {
    if (*ptc_) return false;
    int nearest;
    {
      Stopwatch watch(profile_.nearest);
      nearest = tree.nearest(target);
    }
    const ExtendResult next = extend(tree, nearest, target, &other, target_vertex);
    if (next.reached) return true;
    if (next.vertex == nearest) return false;
  }
}

// Path: the start tree's branch from the root to the connection, the connecting edge, and the
// goal tree's branch from the connection to the goal, in the direction of execution. An edge
// (q, o, q') of the goal tree is executed backwards: TRANSIT to q', TRANSFER q' -> q. The
// TRANSIT that leads to it is the one planned when the tree grew from that vertex towards the
// connection (from q of that child edge to PrecedingConf of the vertex), reversed.
Plan Sast::path(const ArrangementTree& start_tree, const ArrangementTree& goal_tree,
                std::vector<StepEnds>& ends) const {
  const Connection& c = *connection_;
  const bool from_start = c.tree == &start_tree;
  std::vector<int> s = start_tree.pathToRoot(from_start ? c.from : c.target);
  std::reverse(s.begin(), s.end());
  const std::vector<int> g = goal_tree.pathToRoot(from_start ? c.target : c.from);

  Plan plan;
  ends.clear();
  for (std::size_t k = 0; k < s.size(); ++k) {
    const TreeEdge& e = start_tree[s[k]].edge;
    plan.arrangements.push_back(start_tree[s[k]].arrangement);
    if (k == 0) continue;
    plan.steps.push_back({e.object, e.grasp, e.transit, e.transfer});
    ends.push_back({e.pick, e.place});
  }
  // The connecting step, and the TRANSIT that hands over to the goal tree's first edge.
  const TreeEdge& e = c.edge;
  JointPath handover;
  if (from_start) {
    plan.steps.push_back({e.object, e.grasp, e.transit, e.transfer});
    ends.push_back({e.pick, e.place});
    handover = c.link;
  } else {
    plan.steps.push_back({e.object, e.grasp, reversed(c.link), reversed(e.transfer)});
    ends.push_back({e.place, e.pick});
    handover = reversed(e.transit);
  }
  for (std::size_t j = 0; j < g.size(); ++j) {
    const TreeVertex& v = goal_tree[g[j]];
    plan.arrangements.push_back(v.arrangement);
    if (j + 1 == g.size()) break;  // the goal root
    JointPath transit = j == 0 ? handover : reversed(goal_tree[g[j - 1]].edge.transit);
    plan.steps.push_back(
        {v.edge.object, v.edge.grasp, std::move(transit), reversed(v.edge.transfer)});
    ends.push_back({v.edge.place, v.edge.pick});
  }
  return plan;
}

// --no-motion-checks: plans the TRANSIT and TRANSFER of every step in the order of execution,
// between the grasp configurations the search sampled.
std::optional<std::string> Sast::planMotions(Plan& plan, const std::vector<StepEnds>& ends,
                                             const JointVector& q_start) {
  Stopwatch watch(profile_.motion);
  JointVector q = q_start;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    PlanStep& step = plan.steps[k];
    const Arrangement& before = plan.arrangements[k];
    const std::string& name = problem_.objects()[static_cast<std::size_t>(step.object)].name;
    std::optional<JointPath> transit = motion_.transit(before, q, ends[k].pick);
    if (!transit) return fmt::format("step {} ({}): no TRANSIT to the pick configuration", k, name);
    std::optional<JointPath> transfer =
        motion_.transfer(before, step.object, step.grasp, ends[k].pick, ends[k].place);
    if (!transfer)
      return fmt::format("step {} ({}): no TRANSFER to the place configuration", k, name);
    step.transit = std::move(*transit);
    step.transfer = std::move(*transfer);
    q = ends[k].place;
  }
  return std::nullopt;
}

SastResult Sast::solve(const std::atomic<bool>* interrupt, ProgressFn progress) {
  started_ = now();
  profile_ = {};
  progress_ = std::move(progress);
  connection_.reset();

  SastResult result;
  Plan& plan = result.plan;
  auto finish = [&](SastStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    plan.problem = problem_.name();
    plan.seed = params_.seed;
    plan.joint_names = motion_.robot().jointNames();
    plan.solved = status == SastStatus::Solved;
    plan.stats.solve_time = now() - started_;
    plan.stats.raw_length = plan.stats.length = static_cast<int>(plan.steps.size());
    plan.stats.nodes = start_tree_ ? static_cast<int>(start_tree_->size() + goal_tree_->size()) : 0;
    plan.stats.stability_checks = sim_.stabilityChecks();
    plan.stats.motion_plans = motion_.motionPlans();
    result.profile = profile_;
    return result;
  };

  if (std::optional<std::string> why = invalidity(problem_.start())) {
    return finish(SastStatus::InvalidStart, "start arrangement: " + *why);
  }
  const std::vector<double>& start = problem_.robot().start;
  const JointVector q_start =
      Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  if (!motion_.robot().withinLimits(q_start)) {
    return finish(SastStatus::InvalidStart, "robot.start: outside the joint limits");
  }
  if (std::optional<std::string> why = invalidity(problem_.goal())) {
    return finish(SastStatus::InvalidGoal, "goal arrangement: " + *why);
  }

  ptc_ = std::make_unique<ompl::base::PlannerTerminationCondition>(
      ompl::base::plannerOrTerminationCondition(
          // The limit counts from the start of solve(), the start and goal checks included.
          ompl::base::timedPlannerTerminationCondition(params_.time_limit - (now() - started_)),
          ompl::base::PlannerTerminationCondition(
              [interrupt] { return interrupt != nullptr && interrupt->load(); })));
  start_tree_ = std::make_unique<ArrangementTree>(problem_.start(), q_start);     // T_a
  goal_tree_ = std::make_unique<ArrangementTree>(problem_.goal(), std::nullopt);  // T_b
  if (approxEqual(problem_.start(), problem_.goal(), 0.0)) {
    plan.arrangements = {problem_.start()};
    return finish(SastStatus::Solved, "");
  }

  // Algorithm 1.
  bool solved = false;
  {
    ArrangementSampler sampler(problem_, params_.sampler, params_.seed);
    ArrangementTree* a = start_tree_.get();
    ArrangementTree* b = goal_tree_.get();
    while (!*ptc_) {
      std::optional<Arrangement> rand;  // SampleArrangement
      {
        Stopwatch watch(profile_.sample_wait);
        rand = sampler.next(*ptc_);
      }
      if (!rand) break;
      ++profile_.samples;
      reportProgress();
      int nearest;  // GetNearest(T_a, α_rand)
      {
        Stopwatch watch(profile_.nearest);
        nearest = a->nearest(*rand);
      }
      const ExtendResult extended = extend(*a, nearest, *rand, nullptr, -1);
      if (extended.vertex != nearest && connect(*b, *a, extended.vertex)) {
        solved = true;
        break;
      }
      std::swap(a, b);  // Swap(T_a, T_b)
    }
    profile_.sample_rounds = sampler.rounds();
  }
  if (!solved) {
    if (interrupt != nullptr && interrupt->load()) {
      return finish(SastStatus::Interrupted, "interrupted");
    }
    return finish(SastStatus::Timeout,
                  fmt::format("no plan within the time limit of {} s", params_.time_limit));
  }
  std::vector<StepEnds> ends;
  plan = path(*start_tree_, *goal_tree_, ends);
  if (!params_.motion_checks) {
    if (std::optional<std::string> why = planMotions(plan, ends, q_start)) {
      return finish(SastStatus::MotionsInfeasible, *why);
    }
  }
  return finish(SastStatus::Solved, "");
}

}  // namespace sast
