// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/sast.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "sast/core/stopwatch.h"
#include "sast/planner/parameters.h"

namespace sast {

namespace {

double now() { return monotonicSeconds(); }

JointPath reversed(JointPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

/// m and rad: poses this close, up to the object's symmetry, are the same (an object there needs
/// no move; trees whose arrangements agree to it are joined).
constexpr double kSamePose = 1e-9;

}  // namespace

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
      "grasps {:.2f}, motion {:.2f}; {} stability checks ({} from memory); {} samples of {} "
      "rounds ({} by the search), {} extends, {} moves: {} "
      "collide, {} unstable, {} without grasp ({} without IK, {} without straight segments), {} "
      "without motion, {} edges",
      p.sample_wait, p.nearest, p.collision, p.stability, p.grasps, p.motion, p.stability_checks,
      p.stability_reused, p.samples, p.sample_rounds, p.search_rounds, p.extends, p.moves,
      p.collisions, p.unstable, p.no_grasp, p.no_ik, p.no_straight, p.no_motion, p.edges);
}

std::vector<std::pair<std::string, double>> profileTimes(const SastProfile& p) {
  return {{"sample wait", p.sample_wait}, {"nearest", p.nearest}, {"collision", p.collision},
          {"stability", p.stability},     {"grasps", p.grasps},   {"motion", p.motion}};
}

std::vector<std::pair<std::string, std::size_t>> profileCounts(const SastProfile& p) {
  return {{"stability_checks", p.stability_checks},
          {"stability_reused", p.stability_reused},
          {"samples", p.samples},
          {"sample_rounds", p.sample_rounds},
          {"search_rounds", p.search_rounds},
          {"extends", p.extends},
          {"moves", p.moves},
          {"collisions", p.collisions},
          {"unstable", p.unstable},
          {"no_grasp", p.no_grasp},
          {"no_ik", p.no_ik},
          {"no_straight", p.no_straight},
          {"no_motion", p.no_motion},
          {"edges", p.edges}};
}

Sast::Sast(const Problem& problem, SastParams params)
    : problem_(problem),
      symmetries_(problem.symmetries()),
      params_((checkParams(params, "search parameters"), std::move(params))),
      sim_(problem_),
      motion_(problem_, params_.motion, params_.seed),
      rng_(makeRng(params_.seed, 0)) {}

Sast::~Sast() = default;

std::optional<std::string> Sast::invalidity(const Arrangement& a) {
  // `sast check`'s judgement (judgeArrangement()): the same verdict as every vertex the search
  // adds gets, and the same displacement as `check` reports.
  const ArrangementJudgement j = judgeArrangement(problem_, a, sim_.options());
  if (!j.collision_free) {
    return fmt::format("{} and {} intersect ({:.1f} mm deep)", j.collision.a, j.collision.b,
                       j.collision.depth * 1e3);
  }
  if (!j.stable) {
    return fmt::format("not stable: {} moves {:.1f} mm within {} s",
                       problem_.objects()[static_cast<std::size_t>(j.moved.object)].name,
                       j.moved.displacement * 1e3, problem_.physics().settle_time);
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
  signed char& memo = tree[cur].stable_without[static_cast<std::size_t>(o)];
  if (memo < 0) memo = sim_.stableWithoutGivenStable(tree[cur].arrangement, o) ? 1 : 0;
  return memo == 1 && sim_.stableGivenStableWithout(next, o);
}

// Algorithm 3: grows `tree` from vertex `from` towards `target` (α'), moving one object after
// the other in a random order; with a ConnectTarget, `target` is the arrangement of its vertex
// α' and the move that reaches it joins the two trees instead of adding a vertex.
Sast::ExtendResult Sast::extend(ArrangementTree& tree, int from, const Arrangement& target,
                                const std::optional<ConnectTarget>& connect_target) {
  ++profile_.extends;
  std::vector<int> order(problem_.objects().size());  // o_1, ..., o_k <- RandomObjectOrder()
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng_);

  int cur = from;  // α_cur <- Copy(α): always a vertex of `tree`
  for (const int o : order) {
    if (*ptc_) break;
    const std::size_t io = static_cast<std::size_t>(o);
    // An object already at its target pose (up to its symmetry) needs no move (the paper would
    // add a null move, which its simplification's third case removes again).
    if (approxEqual(symmetries_[io], tree[cur].arrangement[io], target[io], kSamePose)) continue;
    // α_next <- (α_cur[o_i] <- α'[o_i]), α'[o_i] written as the turn of its symmetry nearest to
    // o's current orientation (a cube turned a quarter about the vertical is where it was, and a
    // grasp from above stays one).
    Arrangement next = tree[cur].arrangement;
    next[io] = turned(target[io], nearestSymmetry(symmetries_[io], next[io], target[io]));
    const bool connecting = connect_target && approxEqual(symmetries_, next, target, kSamePose);
    const std::optional<JointVector> q_next =  // PrecedingConf(α')
        connecting ? connect_target->tree.precedingConf(connect_target->vertex) : std::nullopt;

    Move move = moveObject(tree, cur, o, next, q_next);
    count(move.outcome);
    if (move.outcome != MoveOutcome::Edge) continue;
    if (connecting) {  // AddEdge(α_cur, α', (q_i, o_i, q'_i)); return α'
      return {ExtendStatus::Reached, cur,
              Connection{&tree, cur, connect_target->vertex, std::move(move.edge),
                         std::move(move.link), std::move(next)}};
    }
    cur = tree.add(std::move(next), cur, std::move(move.edge));  // AddVertex, AddEdge, α_cur
    reportProgress();
  }
  return {cur == from ? ExtendStatus::Trapped : ExtendStatus::Advanced, cur, std::nullopt};
}

// Algorithm 3, lines 5-12 (and 14 when connecting, q_next set) for object o: SampleGraspConfs,
// CollisionFree(α_next), Stable(α_cur \ o) and Stable(α_next \ o), TRANSIT and TRANSFER, up to
// move_attempts rounds of grasps and motions. Deviation from the paper's order: CollisionFree
// first and SampleGraspConfs before the stability checks, cheapest first (docs/planner.md).
Sast::Move Sast::moveObject(ArrangementTree& tree, int cur, int o, const Arrangement& next,
                            const std::optional<JointVector>& q_next) {
  const Arrangement& current = tree[cur].arrangement;
  if (!sim_.collisionFree(next)) return {MoveOutcome::Collides, {}, {}};
  const std::optional<JointVector> q_prev = tree.precedingConf(cur);  // PrecedingConf(α_cur)
  MoveOutcome failure = MoveOutcome::Stopped;
  bool stable = false;
  for (int attempt = 0; attempt < params_.move_attempts && !*ptc_; ++attempt) {
    MotionFailure why;
    const std::optional<GraspConfs> confs =
        motion_.sampleGraspConfs(current, o, next[static_cast<std::size_t>(o)], rng_, &why, *ptc_);
    if (!confs) {
      if (why.status == MotionStatus::Stopped) break;
      failure = why.status == MotionStatus::Unreachable          ? MoveOutcome::NoIk
                : why.status == MotionStatus::StraightInfeasible ? MoveOutcome::NoStraight
                                                                 : MoveOutcome::NoGrasp;
      continue;
    }
    if (!stable && !stableMove(tree, cur, o, next)) return {MoveOutcome::Unstable, {}, {}};
    stable = true;
    Move move{MoveOutcome::Edge, {o, confs->grasp, confs->pick, confs->place, {}, {}}, {}};
    if (!params_.motion_checks ||
        planEdgeMotions(current, next, q_prev, q_next, move.edge, move.link)) {
      return move;
    }
    if (*ptc_) break;
    failure = MoveOutcome::NoMotion;
  }
  return {*ptc_ ? MoveOutcome::Stopped : failure, {}, {}};
}

void Sast::count(MoveOutcome outcome) {
  ++profile_.moves;
  switch (outcome) {
    case MoveOutcome::Edge:
      ++profile_.edges;
      break;
    case MoveOutcome::Collides:
      ++profile_.collisions;
      break;
    case MoveOutcome::Unstable:
      ++profile_.unstable;
      break;
    case MoveOutcome::NoIk:
      ++profile_.no_ik;
      ++profile_.no_grasp;
      break;
    case MoveOutcome::NoStraight:
      ++profile_.no_straight;
      ++profile_.no_grasp;
      break;
    case MoveOutcome::NoGrasp:
      ++profile_.no_grasp;
      break;
    case MoveOutcome::NoMotion:
      ++profile_.no_motion;
      break;
    case MoveOutcome::Stopped:
      break;
  }
}

// Alg. 3 lines 10-11 and 14-15: TRANSIT(α_cur, q'_prev, q) and TRANSFER(α_cur, o, q, q',
// α_next) into `e`; when connecting, TRANSIT(α_next, q', q'_next) into `link`. Each query ends
// early when the run's termination condition holds.
bool Sast::planEdgeMotions(const Arrangement& cur, const Arrangement& next,
                           const std::optional<JointVector>& q_prev,
                           const std::optional<JointVector>& q_next, TreeEdge& e, JointPath& link) {
  if (q_prev) {
    std::optional<JointPath> transit = motion_.transit(cur, *q_prev, e.pick, nullptr, *ptc_);
    if (!transit) return false;
    e.transit = std::move(*transit);
  }
  std::optional<JointPath> transfer =
      motion_.transfer(cur, e.object, e.grasp, e.pick, e.place, nullptr, *ptc_);
  if (!transfer) return false;
  e.transfer = std::move(*transfer);
  if (q_next) {
    std::optional<JointPath> joined = motion_.transit(next, e.place, *q_next, nullptr, *ptc_);
    if (!joined) return false;
    link = std::move(*joined);
  }
  return true;
}

// Algorithm 2: extend `tree` towards vertex `target_vertex` of `other` until it is reached (the
// joining edge) or an extension makes no progress (nullopt).
std::optional<Sast::Connection> Sast::connect(ArrangementTree& tree, const ArrangementTree& other,
                                              int target_vertex) {
  const Arrangement& target = other[target_vertex].arrangement;
  for (;;) {
    if (*ptc_) return std::nullopt;
    int nearest;
    {
      Stopwatch watch(profile_.nearest);
      nearest = tree.nearest(target);
    }
    ExtendResult next = extend(tree, nearest, target, ConnectTarget{other, target_vertex});
    if (next.status == ExtendStatus::Reached) return std::move(next.connection);
    if (next.status == ExtendStatus::Trapped) return std::nullopt;
  }
}

// Path: the start tree's branch from the root to the connection, the connecting edge, and the
// goal tree's branch from the connection to the goal, in the direction of execution. An edge
// (q, o, q') of the goal tree is executed backwards: TRANSIT to q', TRANSFER q' -> q. The
// TRANSIT that leads to it is the one planned when the tree grew from that vertex towards the
// connection (from q of that child edge to PrecedingConf of the vertex), reversed.
Plan Sast::path(const ArrangementTree& start_tree, const ArrangementTree& goal_tree,
                const Connection& c, std::vector<StepEnds>& ends) const {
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
  // Where the trees meet, an object's pose may be the same on both sides only up to its
  // symmetry S (Connect takes such poses as reached). The goal tree's poses of that object are
  // written turned by S (the same physical poses) and its grasps by S^-1 (the same TCP poses),
  // so that the plan's poses run on unbroken. The goal side starts with the connecting step when
  // it is an edge of the goal tree.
  const Arrangement& start_side = from_start ? c.next : start_tree[c.target].arrangement;
  const Arrangement& goal_side = from_start ? goal_tree[c.target].arrangement : c.next;
  std::vector<Eigen::Matrix3d> turn(start_side.size());
  for (std::size_t i = 0; i < turn.size(); ++i)
    turn[i] = nearestSymmetry(symmetries_[i], start_side[i], goal_side[i]);
  const std::size_t first_goal_step = s.size() - (from_start ? 0 : 1);
  for (std::size_t k = s.size(); k < plan.arrangements.size(); ++k)
    for (std::size_t i = 0; i < turn.size(); ++i)
      plan.arrangements[k][i] = turned(plan.arrangements[k][i], turn[i]);
  for (std::size_t k = first_goal_step; k < plan.steps.size(); ++k) {
    Pose inverse = Pose::Identity();
    inverse.linear() = turn[static_cast<std::size_t>(plan.steps[k].object)].transpose();
    plan.steps[k].grasp = inverse * plan.steps[k].grasp;
  }
  return plan;
}

// --no-motion-checks: plans the TRANSIT and TRANSFER of every step in the order of execution,
// between the grasp configurations the search sampled.
std::optional<std::string> Sast::planMotions(Plan& plan, const std::vector<StepEnds>& ends,
                                             const JointVector& q_start) {
  JointVector q = q_start;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    PlanStep& step = plan.steps[k];
    const Arrangement& before = plan.arrangements[k];
    const std::string& name = problem_.objects()[static_cast<std::size_t>(step.object)].name;
    MotionFailure why;
    std::optional<JointPath> transit = motion_.transit(before, q, ends[k].pick, &why);
    if (!transit)
      return fmt::format("step {} ({}): no TRANSIT to the pick configuration: {}: {}", k, name,
                         motionStatusName(why.status), why.reason);
    std::optional<JointPath> transfer =
        motion_.transfer(before, step.object, step.grasp, ends[k].pick, ends[k].place, &why);
    if (!transfer)
      return fmt::format("step {} ({}): no TRANSFER to the place configuration: {}: {}", k, name,
                         motionStatusName(why.status), why.reason);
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
  const double collision_time = sim_.collisionTime(), stability_time = sim_.stabilityTime();
  const double grasp_time = motion_.graspTime(), motion_time = motion_.motionTime();
  const std::size_t checks = sim_.stabilityChecks(), reused = sim_.stabilityReused();

  SastResult result;
  Plan& plan = result.plan;
  auto finish = [&](SastStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    plan.problem = problem_.name();
    plan.seed = params_.seed;
    plan.parameters = runParameters(params_);
    plan.joint_names = motion_.robot().jointNames();
    plan.solved = status == SastStatus::Solved;
    plan.stats.solve_time = now() - started_;
    plan.stats.raw_length = plan.stats.length = static_cast<int>(plan.steps.size());
    plan.stats.nodes = start_tree_ ? static_cast<int>(start_tree_->size() + goal_tree_->size()) : 0;
    plan.stats.stability_checks = sim_.stabilityChecks();
    plan.stats.motion_plans = motion_.motionPlans();
    profile_.collision = sim_.collisionTime() - collision_time;
    profile_.stability = sim_.stabilityTime() - stability_time;
    profile_.stability_checks = sim_.stabilityChecks() - checks;
    profile_.stability_reused = sim_.stabilityReused() - reused;
    profile_.grasps = motion_.graspTime() - grasp_time;
    profile_.motion = motion_.motionTime() - motion_time;
    result.profile = profile_;
    return result;
  };

  // SampleArrangement's threads start before the start and goal checks: building their
  // simulators and drawing the first samples overlaps those checks, which the search would
  // otherwise wait for (the samples are the same: each round draws from its own seeded stream).
  std::optional<ArrangementSampler> sampler;
  sampler.emplace(problem_, params_.sampler, params_.seed);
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
  start_tree_ = std::make_unique<ArrangementTree>(problem_.start(), q_start, symmetries_);  // T_a
  goal_tree_ =
      std::make_unique<ArrangementTree>(problem_.goal(), std::nullopt, symmetries_);  // T_b
  if (approxEqual(symmetries_, problem_.start(), problem_.goal(), kSamePose)) {
    plan.arrangements = {problem_.start()};
    return finish(SastStatus::Solved, "");
  }

  // Algorithm 1.
  std::optional<Connection> connection;
  {
    ArrangementTree* a = start_tree_.get();
    ArrangementTree* b = goal_tree_.get();
    while (!*ptc_) {
      std::optional<Arrangement> rand;  // SampleArrangement
      {
        Stopwatch watch(profile_.sample_wait);
        rand = sampler->next(*ptc_);
      }
      if (!rand) break;
      ++profile_.samples;
      reportProgress();
      int nearest;  // GetNearest(T_a, α_rand)
      {
        Stopwatch watch(profile_.nearest);
        nearest = a->nearest(*rand);
      }
      const ExtendResult extended = extend(*a, nearest, *rand, std::nullopt);  // α_new
      if (extended.status != ExtendStatus::Trapped) {
        connection = connect(*b, *a, extended.vertex);
        if (connection) break;  // Connect(T_b, α_new) = α_new
      }
      std::swap(a, b);  // Swap(T_a, T_b)
    }
    profile_.sample_rounds = sampler->rounds();
    profile_.search_rounds = sampler->callerRounds();
    sampler.reset();  // its threads stop
  }
  if (!connection) {
    if (interrupt != nullptr && interrupt->load()) {
      return finish(SastStatus::Interrupted, "interrupted");
    }
    return finish(SastStatus::Timeout,
                  fmt::format("no plan within the time limit of {} s", params_.time_limit));
  }
  std::vector<StepEnds> ends;
  plan = path(*start_tree_, *goal_tree_, *connection, ends);
  if (!params_.motion_checks) {
    if (std::optional<std::string> why = planMotions(plan, ends, q_start)) {
      return finish(SastStatus::MotionsInfeasible, *why);
    }
  }
  return finish(SastStatus::Solved, "");
}

}  // namespace sast
