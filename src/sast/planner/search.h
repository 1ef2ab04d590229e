// SPDX-License-Identifier: BSD-3-Clause
// The search of SAST (Algorithms 1-3 of the paper) over an interface to its checks, so that it
// runs on the embedded simulator and motion planner (Sast) or on a scripted world (the unit
// tests of Extend, Connect and the path). One Search is one solve(): its trees, random stream,
// profile and termination condition live and die with it.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "sast/core/plan.h"
#include "sast/core/symmetry.h"
#include "sast/motion/motion_planner.h"
#include "sast/planner/tree.h"

namespace sast {

/// m and rad: poses this close, up to the object's symmetry, are the same (an object there needs
/// no move; trees whose arrangements agree to it are joined).
inline constexpr double kSamePose = 1e-9;

/// The checks the search asks of the world, by the paper's names. Every vertex the search adds
/// is collision-free and stable, so each stability question is asked of an arrangement of which
/// a part is known to be stable (the simulator's incremental checks).
class SearchChecks {
 public:
  virtual ~SearchChecks() = default;
  /// CollisionFree(α): no two objects, nor an object and an obstacle, intersect.
  virtual bool collisionFree(const Arrangement& a) = 0;
  /// Stable(α \ o), α being stable.
  virtual bool stableWithout(const Arrangement& a, int o) = 0;
  /// Stable(α), α \ o being stable.
  virtual bool stableWith(const Arrangement& a, int o) = 0;
  /// SampleGraspConfs(α_cur, o, pose): a grasp of o and the configurations that hold it at its
  /// pose in `cur` and at `target`; nullopt with `why` set when there is none (its status
  /// Stopped when `stop` ended the query).
  virtual std::optional<GraspConfs> sampleGraspConfs(
      const Arrangement& cur, int o, const Pose& target, std::mt19937_64& rng, MotionFailure* why,
      const ompl::base::PlannerTerminationCondition& stop) = 0;
  /// TRANSIT(α, from, to): the empty hand from `from` to `to` in arrangement `a`.
  virtual std::optional<JointPath> transit(const Arrangement& a, const JointVector& from,
                                           const JointVector& to, MotionFailure* why,
                                           const ompl::base::PlannerTerminationCondition& stop) = 0;
  /// TRANSFER(α, o, from, to): o held at `grasp` from `from` to `to`, the others as in `a`.
  virtual std::optional<JointPath> transfer(
      const Arrangement& a, int o, const Pose& grasp, const JointVector& from,
      const JointVector& to, MotionFailure* why,
      const ompl::base::PlannerTerminationCondition& stop) = 0;
};

/// What one search counted, and where the time went that the checks do not measure themselves
/// (s, wall clock of the searching thread). Every object move Extend attempts ends in exactly one
/// of collisions, unstable, no_grasp, no_motion, edges or (when the run is stopped meanwhile)
/// none of them.
struct SearchCounts {
  double sample_wait = 0;       ///< waiting for SampleArrangement
  double nearest = 0;           ///< GetNearest
  std::size_t samples = 0;      ///< arrangements taken from the sampler
  std::size_t extends = 0;      ///< Extend calls
  std::size_t moves = 0;        ///< object moves attempted in Extend
  std::size_t collisions = 0;   ///< moves rejected by CollisionFree(α_next)
  std::size_t unstable = 0;     ///< moves rejected by Stable(α_cur \ o) or Stable(α_next)
  std::size_t no_grasp = 0;     ///< moves whose SampleGraspConfs failed
  std::size_t no_ik = 0;        ///< of which Unreachable (no IK for any grasp tried)
  std::size_t no_straight = 0;  ///< of which StraightInfeasible on every grasp
  std::size_t no_motion = 0;    ///< TRANSIT / TRANSFER failures (connecting TRANSIT included)
  std::size_t edges = 0;        ///< moves that became edges
};

/// The settings of a search (SastParams' share of them).
struct SearchSettings {
  bool motion_checks = true;  ///< SastParams::motion_checks
  int move_attempts = 1;      ///< SastParams::move_attempts
  std::uint64_t seed = 1;     ///< Extend's random object order and grasps: stream 0 of the seed
};

/// Algorithms 1-3 for one problem: T_a rooted at the start, T_b at the goal, grown towards
/// sampled arrangements by Extend and joined by Connect, until a plan is found or `stop` holds.
class Search {
 public:
  /// SampleArrangement: the next sample, or nullopt when `stop` held first.
  using Sampler =
      std::function<std::optional<Arrangement>(const ompl::base::PlannerTerminationCondition&)>;
  /// Called whenever a tree grows or a sample is taken, with the two trees' sizes.
  using ProgressFn = std::function<void(std::size_t start_tree, std::size_t goal_tree)>;

  /// `start` with the robot at `q_start`, `goal` with the robot anywhere; both valid (checked
  /// by the caller). `checks`, `symmetries` (one per object) and `stop` must outlive the search.
  Search(const Arrangement& start, const JointVector& q_start, const Arrangement& goal,
         const std::vector<Symmetry>& symmetries, SearchChecks& checks, SearchSettings settings,
         const ompl::base::PlannerTerminationCondition& stop);
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;

  /// Algorithm 1 until the trees are joined (true; path() then gives the plan) or `stop` holds
  /// or `sample` gives no sample (false).
  bool run(const Sampler& sample, const ProgressFn& progress = {});

  /// The pick and place configurations of a plan step, in the direction of execution.
  struct StepEnds {
    JointVector pick, place;
  };
  /// After run() returned true: the plan from the start to the goal through the connection
  /// (arrangements and steps; their motions when motion_checks), and each step's ends.
  Plan path(std::vector<StepEnds>& ends) const;

  std::size_t nodes() const { return start_tree_.size() + goal_tree_.size(); }
  const SearchCounts& counts() const { return counts_; }
  const ArrangementTree& startTree() const { return start_tree_; }
  const ArrangementTree& goalTree() const { return goal_tree_; }

  /// How Extend ended, as the GrowState of OMPL's RRTConnect.
  enum class ExtendStatus {
    Trapped,   ///< no object moved: the last vertex is the one Extend started from
    Advanced,  ///< at least one edge was added
    Reached,   ///< the ConnectTarget was joined: `connection` holds the joining edge
  };
  /// connectTarget of Algorithm 3: vertex α' of the other tree, to be joined when reached.
  struct ConnectTarget {
    const ArrangementTree& tree;
    int vertex;
  };
  /// The edge Extend found from vertex `from` of `tree` to the ConnectTarget's vertex α', and
  /// the TRANSIT in α' from q' to PrecedingConf(α') that joins the two trees.
  struct Connection {
    const ArrangementTree* tree = nullptr;
    int from = -1;
    int target = -1;
    TreeEdge edge;
    JointPath link;    ///< empty when α' has no PrecedingConf or motions are not checked
    Arrangement next;  ///< α_cur with the edge's object moved: α' up to the objects' symmetries
  };
  struct ExtendResult {
    ExtendStatus status;
    int vertex;  ///< α_cur at the end: the last vertex reached in the extended tree
    std::optional<Connection> connection;
  };

  /// Algorithm 3: grows `tree` (startTree() or goalTree()) from vertex `from` towards `target`.
  ExtendResult extend(bool start_tree, int from, const Arrangement& target,
                      const std::optional<ConnectTarget>& connect_target);
  /// Algorithm 2: extends `tree` towards vertex `target_vertex` of the other tree until it is
  /// reached (the joining edge, which run() keeps for path()) or an Extend makes no progress.
  std::optional<Connection> connect(bool start_tree, int target_vertex);

 private:
  /// The outcome of moving one object (Algorithm 3, lines 5-12).
  enum class MoveOutcome { Edge, Collides, Unstable, NoGrasp, NoIk, NoStraight, NoMotion, Stopped };
  struct Move {
    MoveOutcome outcome;
    TreeEdge edge;   ///< outcome == Edge: (q, o, q') with its motions
    JointPath link;  ///< outcome == Edge and connecting: TRANSIT(α_next, q', q'_next)
  };

  ArrangementTree& tree(bool start) { return start ? start_tree_ : goal_tree_; }
  Move moveObject(ArrangementTree& tree, int cur, int o, const Arrangement& next,
                  const std::optional<JointVector>& q_next);
  void count(MoveOutcome outcome);
  bool planEdgeMotions(const Arrangement& cur, const Arrangement& next,
                       const std::optional<JointVector>& q_prev,
                       const std::optional<JointVector>& q_next, TreeEdge& e, JointPath& link);
  bool stableMove(ArrangementTree& tree, int cur, int o, const Arrangement& next);
  void reportProgress() const;

  const std::vector<Symmetry>& symmetries_;
  SearchChecks& checks_;
  const SearchSettings settings_;
  const ompl::base::PlannerTerminationCondition& stop_;
  std::mt19937_64 rng_;
  ArrangementTree start_tree_, goal_tree_;  // T_a and T_b of the first iteration
  std::optional<Connection> connection_;
  ProgressFn progress_;
  SearchCounts counts_;
};

}  // namespace sast
