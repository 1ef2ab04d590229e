// SPDX-License-Identifier: BSD-3-Clause
// SAST, Stable Arrangement Search Trees: Lee, Thomason, Kingston, Kavraki, "Object
// Reconfiguration with Simulation-Derived Feasible Actions", ICRA 2023. Algorithms 1-3.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"
#include "sast/planner/plan.h"
#include "sast/planner/sampler.h"
#include "sast/planner/tree.h"
#include "sast/sim/simulator.h"

namespace sast {

/// Parameters of a SAST run. Stable() itself (settle time, displacement tolerance, time step,
/// friction) is the problem's `physics:` block, so that `sast validate` judges plans alike.
struct SastParams {
  double time_limit = 300.0;  ///< s, the search stops then (the paper's limit)
  MotionParams motion;        ///< TRANSIT / TRANSFER timeouts and motion-planner settings
  SamplerParams sampler;      ///< SampleArrangement: threads, settle time, pose redraws
  std::uint64_t seed = 1;     ///< every random generator of the run derives from it
  /// false: the paper's ablation (Table III): the search plans no TRANSIT / TRANSFER (grasp
  /// configurations are still sampled); the motions of the found plan are planned afterwards.
  bool motion_checks = true;
  /// SampleGraspConfs + motion-planning rounds per object move in Extend before it gives up on
  /// the object (the paper: 1).
  int move_attempts = 1;
};

/// How a run ended.
enum class SastStatus {
  Solved,        ///< plan holds a complete, solved plan
  Timeout,       ///< no plan within the time limit
  InvalidStart,  ///< the start arrangement (or q_start) is invalid; no search was run
  InvalidGoal,   ///< the goal arrangement is invalid; no search was run
  Interrupted,   ///< stopped by the caller's interrupt flag (Ctrl-C)
  /// motion_checks == false only: an arrangement plan was found, but planning its motions
  /// afterwards failed (reason names the step); plan holds the arrangements and grasps only.
  MotionsInfeasible,
};

/// The name of a status ("solved", "timeout", ...).
const char* statusName(SastStatus status);

/// Where the time of a run went (s, wall clock of the planner's thread) and how often.
struct SastProfile {
  double sample_wait = 0;         ///< waiting for SampleArrangement
  double nearest = 0;             ///< GetNearest
  double collision = 0;           ///< CollisionFree
  double stability = 0;           ///< Stable
  double grasps = 0;              ///< SampleGraspConfs (IK)
  double motion = 0;              ///< TRANSIT / TRANSFER planning
  std::size_t samples = 0;        ///< arrangements taken from the sampler
  std::size_t sample_rounds = 0;  ///< sampling rounds run by the sampler threads
  std::size_t extends = 0;        ///< Extend calls
  std::size_t moves = 0;          ///< object moves attempted in Extend
  std::size_t collisions = 0;     ///< moves rejected by CollisionFree(α_next)
  std::size_t unstable = 0;       ///< moves rejected by Stable(α_cur \ o) or Stable(α_next)
  std::size_t no_grasp = 0;       ///< SampleGraspConfs failures
  /// of which no IK solution at the pick or the place pose for any grasp tried (Unreachable);
  /// the others had IK solutions that all collided (GraspInCollision)
  std::size_t no_ik = 0;
  std::size_t no_motion = 0;  ///< TRANSIT / TRANSFER failures (connecting TRANSIT included)
  std::size_t edges = 0;      ///< moves that became edges
};

/// One line: where the time went and how the moves fared.
std::string profileSummary(const SastProfile& profile);

/// Progress of a running search, for display.
struct SastProgress {
  double elapsed = 0;          ///< s since solve() started
  std::size_t start_tree = 0;  ///< vertices of the tree rooted at the start
  std::size_t goal_tree = 0;   ///< vertices of the tree rooted at the goal
};

/// The outcome of Sast::solve(): a value, never an exception for an unsolved problem.
struct SastResult {
  SastStatus status = SastStatus::Timeout;
  std::string reason;  ///< one line: why it is not Solved (empty when Solved)
  Plan plan;           ///< complete when status == Solved; stats filled in every case
  SastProfile profile;
};

/// SAST (Algorithm 1): two arrangement trees, T_a rooted at the start and T_b at the goal, grown
/// towards sampled stable arrangements by Extend (Algorithm 3) and joined by Connect
/// (Algorithm 2). Collision and stability come from an embedded Simulator, TRANSIT / TRANSFER
/// from a MotionPlanner; both live on the calling thread, samples come from a thread pool.
class Sast {
 public:
  /// Throws InputError when the robot cannot be built from the problem.
  Sast(const Problem& problem, SastParams params = {});
  ~Sast();
  Sast(const Sast&) = delete;
  Sast& operator=(const Sast&) = delete;

  /// Called with the tree sizes and elapsed time whenever a tree grows or a sample is taken.
  using ProgressFn = std::function<void(const SastProgress&)>;

  /// Runs the search until a plan is found, the time limit passes or `*interrupt` becomes true.
  /// Start and goal are checked first (InvalidStart / InvalidGoal, no search).
  SastResult solve(const std::atomic<bool>* interrupt = nullptr, ProgressFn progress = {});

 private:
  struct Connection;
  struct ExtendResult {
    int vertex;    ///< the last vertex reached in the extended tree
    bool reached;  ///< connectTarget: the target vertex of the other tree was reached
  };

  std::optional<std::string> invalidity(const Arrangement& a);
  ExtendResult extend(ArrangementTree& tree, int from, const Arrangement& target,
                      const ArrangementTree* other, int target_vertex);
  bool planEdgeMotions(const Arrangement& cur, const Arrangement& next,
                       const std::optional<JointVector>& q_prev,
                       const std::optional<JointVector>& q_next, TreeEdge& e, JointPath& link);
  bool connect(ArrangementTree& tree, const ArrangementTree& other, int target_vertex);
  bool stableMove(ArrangementTree& tree, int cur, int o, const Arrangement& next);
  /// The pick and place configurations of a plan step, in the direction of execution.
  struct StepEnds {
    JointVector pick, place;
  };
  Plan path(const ArrangementTree& start_tree, const ArrangementTree& goal_tree,
            std::vector<StepEnds>& ends) const;
  std::optional<std::string> planMotions(Plan& plan, const std::vector<StepEnds>& ends,
                                         const JointVector& q_start);
  void reportProgress();

  const Problem& problem_;
  SastParams params_;
  Simulator sim_;
  MotionPlanner motion_;
  std::mt19937_64 rng_;
  // State of the current solve() call.
  std::unique_ptr<ompl::base::PlannerTerminationCondition> ptc_;
  std::unique_ptr<ArrangementTree> start_tree_, goal_tree_;
  std::unique_ptr<Connection> connection_;
  ProgressFn progress_;
  double started_ = 0;
  SastProfile profile_;
};

}  // namespace sast
