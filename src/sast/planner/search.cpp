// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/search.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "sast/core/stopwatch.h"
#include "sast/planner/sampler.h"

namespace sast {

namespace {

JointPath reversed(JointPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

Search::Search(const Arrangement& start, const JointVector& q_start, const Arrangement& goal,
               const std::vector<Symmetry>& symmetries, SearchChecks& checks,
               SearchSettings settings, const ompl::base::PlannerTerminationCondition& stop)
    : symmetries_(symmetries),
      checks_(checks),
      settings_(settings),
      stop_(stop),
      rng_(makeRng(settings.seed, 0)),
      start_tree_(start, q_start, symmetries),  // T_a
      goal_tree_(goal, std::nullopt, symmetries) {}

void Search::reportProgress() const {
  if (progress_) progress_(start_tree_.size(), goal_tree_.size());
}

// Algorithm 1.
bool Search::run(const Sampler& sample, const ProgressFn& progress) {
  progress_ = progress;
  bool a = true;  // T_a is the start tree; Swap(T_a, T_b) flips it
  while (!stop_) {
    std::optional<Arrangement> rand;  // SampleArrangement
    {
      Stopwatch watch(counts_.sample_wait);
      rand = sample(stop_);
    }
    if (!rand) break;
    ++counts_.samples;
    reportProgress();
    int nearest;  // GetNearest(T_a, α_rand)
    {
      Stopwatch watch(counts_.nearest);
      nearest = tree(a).nearest(*rand);
    }
    const ExtendResult extended = extend(a, nearest, *rand, std::nullopt);  // α_new
    if (extended.status != ExtendStatus::Trapped) {
      connection_ = connect(!a, extended.vertex);
      if (connection_) return true;  // Connect(T_b, α_new) = α_new
    }
    a = !a;  // Swap(T_a, T_b)
  }
  return false;
}

// Stable(α_cur \ o), memoised per vertex and object. α_next \ o is the same arrangement (α_next
// differs from α_cur only in o), so this is also the paper's check Stable(α_next \ o). Then
// Stable(α_next): o must rest at its new pose too, so that every vertex is a valid arrangement.
// Both are incremental checks: α_cur is stable (every vertex is), and the second runs only once
// Stable(α_next \ o) holds.
bool Search::stableMove(ArrangementTree& tree, int cur, int o, const Arrangement& next) {
  signed char& memo = tree[cur].stable_without[static_cast<std::size_t>(o)];
  if (memo < 0) memo = checks_.stableWithout(tree[cur].arrangement, o) ? 1 : 0;
  return memo == 1 && checks_.stableWith(next, o);
}

// Algorithm 3: grows the tree from vertex `from` towards `target` (α'), moving one object after
// the other in a random order; with a ConnectTarget, `target` is the arrangement of its vertex
// α' and the move that reaches it joins the two trees instead of adding a vertex.
Search::ExtendResult Search::extend(bool start_tree, int from, const Arrangement& target,
                                    const std::optional<ConnectTarget>& connect_target) {
  ArrangementTree& t = tree(start_tree);
  ++counts_.extends;
  std::vector<int> order(target.size());  // o_1, ..., o_k <- RandomObjectOrder()
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng_);

  int cur = from;  // α_cur <- Copy(α): always a vertex of the tree
  for (const int o : order) {
    if (stop_) break;
    const std::size_t io = static_cast<std::size_t>(o);
    // An object already at its target pose (up to its symmetry) needs no move (the paper would
    // add a null move, which its simplification's third case removes again).
    if (approxEqual(symmetries_[io], t[cur].arrangement[io], target[io], kSamePose)) continue;
    // α_next <- (α_cur[o_i] <- α'[o_i]), α'[o_i] written as the turn of its symmetry nearest to
    // o's current orientation (a cube turned a quarter about the vertical is where it was, and a
    // grasp from above stays one).
    Arrangement next = t[cur].arrangement;
    next[io] = turned(target[io], nearestSymmetry(symmetries_[io], next[io], target[io]));
    const bool connecting = connect_target && approxEqual(symmetries_, next, target, kSamePose);
    const std::optional<JointVector> q_next =  // PrecedingConf(α')
        connecting ? connect_target->tree.precedingConf(connect_target->vertex) : std::nullopt;

    Move move = moveObject(t, cur, o, next, q_next);
    count(move.outcome);
    if (move.outcome != MoveOutcome::Edge) continue;
    if (connecting) {  // AddEdge(α_cur, α', (q_i, o_i, q'_i)); return α'
      return {ExtendStatus::Reached, cur,
              Connection{&t, cur, connect_target->vertex, std::move(move.edge),
                         std::move(move.link), std::move(next)}};
    }
    cur = t.add(std::move(next), cur, std::move(move.edge));  // AddVertex, AddEdge, α_cur
    reportProgress();
  }
  return {cur == from ? ExtendStatus::Trapped : ExtendStatus::Advanced, cur, std::nullopt};
}

// Algorithm 3, lines 5-12 (and 14 when connecting, q_next set) for object o: SampleGraspConfs,
// CollisionFree(α_next), Stable(α_cur \ o) and Stable(α_next \ o), TRANSIT and TRANSFER, up to
// move_attempts rounds of grasps and motions. Deviation from the paper's order: CollisionFree
// first and SampleGraspConfs before the stability checks, cheapest first (docs/planner.md).
Search::Move Search::moveObject(ArrangementTree& tree, int cur, int o, const Arrangement& next,
                                const std::optional<JointVector>& q_next) {
  const Arrangement& current = tree[cur].arrangement;
  if (!checks_.collisionFree(next)) return {MoveOutcome::Collides, {}, {}};
  const std::optional<JointVector> q_prev = tree.precedingConf(cur);  // PrecedingConf(α_cur)
  MoveOutcome failure = MoveOutcome::Stopped;
  bool stable = false;
  for (int attempt = 0; attempt < settings_.move_attempts && !stop_; ++attempt) {
    MotionFailure why;
    const std::optional<GraspConfs> confs =
        checks_.sampleGraspConfs(current, o, next[static_cast<std::size_t>(o)], rng_, &why, stop_);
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
    if (!settings_.motion_checks ||
        planEdgeMotions(current, next, q_prev, q_next, move.edge, move.link)) {
      return move;
    }
    if (stop_) break;
    failure = MoveOutcome::NoMotion;
  }
  return {stop_ ? MoveOutcome::Stopped : failure, {}, {}};
}

void Search::count(MoveOutcome outcome) {
  ++counts_.moves;
  switch (outcome) {
    case MoveOutcome::Edge:
      ++counts_.edges;
      break;
    case MoveOutcome::Collides:
      ++counts_.collisions;
      break;
    case MoveOutcome::Unstable:
      ++counts_.unstable;
      break;
    case MoveOutcome::NoIk:
      ++counts_.no_ik;
      ++counts_.no_grasp;
      break;
    case MoveOutcome::NoStraight:
      ++counts_.no_straight;
      ++counts_.no_grasp;
      break;
    case MoveOutcome::NoGrasp:
      ++counts_.no_grasp;
      break;
    case MoveOutcome::NoMotion:
      ++counts_.no_motion;
      break;
    case MoveOutcome::Stopped:
      break;
  }
}

// Alg. 3 lines 10-11 and 14-15: TRANSIT(α_cur, q'_prev, q) and TRANSFER(α_cur, o, q, q',
// α_next) into `e`; when connecting, TRANSIT(α_next, q', q'_next) into `link`. Each query ends
// early when the search's termination condition holds.
bool Search::planEdgeMotions(const Arrangement& cur, const Arrangement& next,
                             const std::optional<JointVector>& q_prev,
                             const std::optional<JointVector>& q_next, TreeEdge& e,
                             JointPath& link) {
  if (q_prev) {
    std::optional<JointPath> transit = checks_.transit(cur, *q_prev, e.pick, nullptr, stop_);
    if (!transit) return false;
    e.transit = std::move(*transit);
  }
  std::optional<JointPath> transfer =
      checks_.transfer(cur, e.object, e.grasp, e.pick, e.place, nullptr, stop_);
  if (!transfer) return false;
  e.transfer = std::move(*transfer);
  if (q_next) {
    std::optional<JointPath> joined = checks_.transit(next, e.place, *q_next, nullptr, stop_);
    if (!joined) return false;
    link = std::move(*joined);
  }
  return true;
}

// Algorithm 2: extend the tree towards vertex `target_vertex` of the other until it is reached
// (the joining edge) or an extension makes no progress (nullopt).
std::optional<Search::Connection> Search::connect(bool start_tree, int target_vertex) {
  const ArrangementTree& other = tree(!start_tree);
  const Arrangement& target = other[target_vertex].arrangement;
  for (;;) {
    if (stop_) return std::nullopt;
    int nearest;
    {
      Stopwatch watch(counts_.nearest);
      nearest = tree(start_tree).nearest(target);
    }
    ExtendResult next = extend(start_tree, nearest, target, ConnectTarget{other, target_vertex});
    if (next.status == ExtendStatus::Reached) return std::move(next.connection);
    if (next.status == ExtendStatus::Trapped) return std::nullopt;
  }
}

// Path: the start tree's branch from the root to the connection, the connecting edge, and the
// goal tree's branch from the connection to the goal, in the direction of execution. An edge
// (q, o, q') of the goal tree is executed backwards: TRANSIT to q', TRANSFER q' -> q. The
// TRANSIT that leads to it is the one planned when the tree grew from that vertex towards the
// connection (from q of that child edge to PrecedingConf of the vertex), reversed.
Plan Search::path(std::vector<StepEnds>& ends) const {
  const Connection& c = *connection_;
  const bool from_start = c.tree == &start_tree_;
  std::vector<int> s = start_tree_.pathToRoot(from_start ? c.from : c.target);
  std::reverse(s.begin(), s.end());
  const std::vector<int> g = goal_tree_.pathToRoot(from_start ? c.target : c.from);

  Plan plan;
  ends.clear();
  for (std::size_t k = 0; k < s.size(); ++k) {
    const TreeEdge& e = start_tree_[s[k]].edge;
    plan.arrangements.push_back(start_tree_[s[k]].arrangement);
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
    const TreeVertex& v = goal_tree_[g[j]];
    plan.arrangements.push_back(v.arrangement);
    if (j + 1 == g.size()) break;  // the goal root
    JointPath transit = j == 0 ? handover : reversed(goal_tree_[g[j - 1]].edge.transit);
    plan.steps.push_back(
        {v.edge.object, v.edge.grasp, std::move(transit), reversed(v.edge.transfer)});
    ends.push_back({v.edge.place, v.edge.pick});
  }
  // Where the trees meet, an object's pose may be the same on both sides only up to its
  // symmetry S (Connect takes such poses as reached). The goal tree's poses of that object are
  // written turned by S (the same physical poses) and its grasps by S^-1 (the same TCP poses),
  // so that the plan's poses run on unbroken. The goal side starts with the connecting step when
  // it is an edge of the goal tree.
  const Arrangement& start_side = from_start ? c.next : start_tree_[c.target].arrangement;
  const Arrangement& goal_side = from_start ? goal_tree_[c.target].arrangement : c.next;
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

}  // namespace sast
