// SPDX-License-Identifier: BSD-3-Clause
// SAST, Stable Arrangement Search Trees: Lee, Thomason, Kingston, Kavraki, "Object
// Reconfiguration with Simulation-Derived Feasible Actions", ICRA 2023. Algorithms 1-3.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sast/core/plan.h"
#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"
#include "sast/planner/sampler.h"
#include "sast/planner/search.h"
#include "sast/sim/simulator.h"

namespace sast {

/// Parameters of a SAST run. Stable() itself (settle time, displacement tolerance, time step,
/// friction) is the problem's `physics:` block, so that `sast validate` judges plans alike. Each
/// field is described (unit, range, meaning) once, in Described<SastParams> below.
struct SastParams {
  double time_limit = 300.0;
  MotionParams motion;
  SamplerParams sampler;
  std::uint64_t seed = 1;
  bool motion_checks = true;
  int move_attempts = 1;
};

template <>
struct Described<SastParams> {
  static constexpr const char* name = "SastParams";
  template <class V>
  static void fields(V& v) {
    using P = SastParams;
    v(&P::time_limit,
      ParamInfo("time_limit", "s", 1e-3, 1e6, "the search stops then (the paper: 300)"));
    v(&P::motion, ParamInfo("motion", "TRANSIT / TRANSFER planning (MotionParams)"));
    v(&P::sampler, ParamInfo("sampler", "SampleArrangement (SamplerParams)"));
    // With one sampler thread, the same seed gives the same search; the plan file has it as its
    // own `seed`.
    v(&P::seed, ParamInfo("seed", "", 0, 1.8446744073709552e19,
                          "every random generator of the run derives from it")
                    .unrecorded());
    // false is the paper's ablation (Table III): grasp configurations are still sampled.
    v(&P::motion_checks,
      ParamInfo("motion_checks",
                "plan TRANSIT / TRANSFER in the search; false: plan the found plan's motions "
                "afterwards (`--no-motion-checks`)"));
    v(&P::move_attempts,
      ParamInfo("move_attempts", "", 1, 1000,
                "SampleGraspConfs + motion rounds per object move in Extend before it gives up "
                "on the object (the paper: 1)"));
  }
};

/// How a run ended.
enum class SastStatus {
  Solved,        ///< plan holds a complete, solved plan
  Timeout,       ///< no plan within the time limit
  InvalidStart,  ///< the start arrangement (or q_start) is invalid; no search was run
  InvalidGoal,   ///< the goal arrangement is invalid; no search was run
  Interrupted,   ///< stopped by the caller's interrupt flag (Ctrl-C)
  /// motion_checks == false only: an arrangement plan was found, but planning its motions
  /// afterwards failed (reason: the step, the query, then the motion planner's status and
  /// reason, "step 3 (c2): no TRANSFER ...: StraightInfeasible: the descent ..."); plan holds
  /// the arrangements and grasps only.
  MotionsInfeasible,
};

/// The name of a status ("solved", "timeout", ...).
const char* statusName(SastStatus status);

/// Where the time of a run went (s, wall clock of the planner's thread) and how the moves fared.
/// The times of the checks and queries are those the Simulator and the MotionPlanner measure.
/// Every object move Extend attempts ends in exactly one of collisions, unstable, no_grasp,
/// no_motion, edges or (when the run is stopped meanwhile) none of them.
struct SastProfile {
  double sample_wait = 0;            ///< waiting for SampleArrangement
  double nearest = 0;                ///< GetNearest
  double collision = 0;              ///< CollisionFree
  double stability = 0;              ///< Stable
  double grasps = 0;                 ///< SampleGraspConfs (IK)
  double motion = 0;                 ///< TRANSIT / TRANSFER planning
  std::size_t stability_checks = 0;  ///< Stable() questions asked (start and goal included)
  /// of which answered from the simulator's memory of verdicts (SimulatorOptions::reuse_verdicts)
  std::size_t stability_reused = 0;
  std::size_t samples = 0;  ///< arrangements taken from the sampler
  std::size_t sample_rounds =
      0;  ///< sampling rounds finished, by the sampler threads and the search
  /// of which run by the search itself while it waited for a sample (SamplerParams::search_samples)
  std::size_t search_rounds = 0;
  std::size_t extends = 0;     ///< Extend calls
  std::size_t moves = 0;       ///< object moves attempted in Extend
  std::size_t collisions = 0;  ///< moves rejected by CollisionFree(α_next)
  std::size_t unstable = 0;    ///< moves rejected by Stable(α_cur \ o) or Stable(α_next)
  std::size_t no_grasp = 0;    ///< moves whose SampleGraspConfs failed
  /// of which no IK solution at the pick or the place pose for any grasp tried (Unreachable);
  /// the others had IK solutions that all collided (GraspInCollision) or all failed on a
  /// straight segment (no_straight)
  std::size_t no_ik = 0;
  /// of which every grasp with collision-free IK solutions failed on a straight segment (an
  /// approach, lift, descent or retreat: StraightInfeasible)
  std::size_t no_straight = 0;
  std::size_t no_motion = 0;  ///< TRANSIT / TRANSFER failures (connecting TRANSIT included)
  std::size_t edges = 0;      ///< moves that became edges
};

/// One line: where the time went and how the moves fared.
std::string profileSummary(const SastProfile& profile);
/// The profile's times by activity (s), named as in profileSummary(): "sample wait", "nearest",
/// "collision", "stability", "grasps", "motion".
std::vector<std::pair<std::string, double>> profileTimes(const SastProfile& profile);
/// The profile's counts, named after SastProfile's fields ("samples", ..., "edges").
std::vector<std::pair<std::string, std::size_t>> profileCounts(const SastProfile& profile);

/// Progress of a running search, for display.
struct SastProgress {
  double elapsed = 0;          ///< s since solve() started
  std::size_t start_tree = 0;  ///< vertices of the tree rooted at the start
  std::size_t goal_tree = 0;   ///< vertices of the tree rooted at the goal
};

/// The check or query a run that is not Solved failed on.
enum class SastCheck {
  None,         ///< Solved, Timeout, Interrupted
  Collision,    ///< InvalidStart / InvalidGoal: two bodies of the arrangement intersect
  Stability,    ///< InvalidStart / InvalidGoal: an object of the arrangement moves
  JointLimits,  ///< InvalidStart: robot.start is outside the joint limits
  Transit,      ///< MotionsInfeasible: no TRANSIT to a step's pick configuration
  Transfer,     ///< MotionsInfeasible: no TRANSFER to a step's place configuration
};

/// The name of a check ("collision", "transit", ...; "" for None).
const char* checkName(SastCheck check);

/// Why a run is not Solved, as values (SastResult::reason says the same in one line).
struct SastFailure {
  SastCheck check = SastCheck::None;
  int step = -1;  ///< Transit / Transfer: the plan step (from 0) whose motion failed
  /// Collision: the two bodies; Stability: the object that moves; Transit / Transfer: the step's
  std::vector<std::string> objects;
  double amount = 0;     ///< m: Collision: the depth; Stability: the displacement
  MotionFailure motion;  ///< Transit / Transfer: the motion planner's status, reason, segment
};

/// The outcome of Sast::solve(): a value, never an exception for an unsolved problem.
struct SastResult {
  SastStatus status = SastStatus::Timeout;
  std::string reason;   ///< one line: why it is not Solved (empty when Solved)
  SastFailure failure;  ///< the same as values
  Plan plan;            ///< complete when status == Solved; stats filled in every case
  SastProfile profile;
};

/// SAST (Algorithm 1): two arrangement trees, T_a rooted at the start and T_b at the goal, grown
/// towards sampled stable arrangements by Extend (Algorithm 3) and joined by Connect
/// (Algorithm 2): a Search (planner/search.h) whose checks are an embedded Simulator and a
/// MotionPlanner, both on the calling thread; samples come from a thread pool. Each solve() is
/// a search of its own: its trees, random streams (reseeded from params.seed), statistics and
/// termination condition are those of that call alone.
class Sast {
 public:
  /// Throws InputError when the robot cannot be built from the problem or a parameter is outside
  /// its range (Described<SastParams>). Keeps its own copy of the problem. Every random
  /// generator of a run (the sampler's, Extend's, OMPL's in the motion planner) is seeded from
  /// params.seed: with one sampler thread, the same seed gives the same search, in every call.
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
  /// Why `a` is not a valid arrangement (collision or stability), or nullopt.
  std::optional<std::pair<std::string, SastFailure>> invalidity(const Arrangement& a);
  /// --no-motion-checks: the TRANSIT and TRANSFER of every step planned afterwards, in the order
  /// of execution between the search's grasp configurations; the failure, or nullopt.
  std::optional<std::pair<std::string, SastFailure>> planMotions(
      Plan& plan, const std::vector<Search::StepEnds>& ends, const JointVector& q_start);

  const Problem problem_;
  const std::vector<Symmetry> symmetries_;  ///< problem_.symmetries()
  const SastParams params_;
  Simulator sim_;
  MotionPlanner motion_;
};

}  // namespace sast
