// SPDX-License-Identifier: BSD-3-Clause
// SampleArrangement of the paper (Sec. IV-B, Fig. 3): uniform random object poses inside the
// workspace bounds, rejection of intersecting poses, then the simulator settles the objects until
// they rest. ArrangementSampler runs it in a pool of threads that feeds the planner's main loop.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "sast/core/params.h"
#include "sast/core/pose.h"
#include "sast/core/problem.h"
#include "sast/sim/simulator.h"

namespace sast {

/// How SampleArrangement draws object orientations.
enum class SampleOrientation {
  /// The paper's uniform poses: orientation uniform over SO(3).
  Uniform,
  /// The object's resting poses, each turned by a uniform angle about the world's vertical: with
  /// probability SamplerParams::reference_share its start or goal orientation (either, at
  /// random), with SamplerParams::uniform_share uniform over SO(3), otherwise a resting pose
  /// drawn uniformly (a box: one of its 6 faces down; a cylinder: an end down, either, or lying
  /// on its side, rolled uniformly about its axis; a sphere: any orientation).
  Resting,
};

/// Parameters of SampleArrangement. Each field is described (unit, range, meaning) once, in
/// Described<SamplerParams> below.
struct SamplerParams {
  int threads = 1;
  SampleOrientation orientation = SampleOrientation::Resting;
  double reference_share = 0.5;
  double uniform_share = 0.05;
  double settle_time = 1.0;
  int pose_attempts = 1000;
  std::size_t queue_size = 4;
  bool search_samples = true;
};

template <>
struct ParamChoices<SampleOrientation> {
  static constexpr std::pair<SampleOrientation, const char*> values[] = {
      {SampleOrientation::Uniform, "uniform"}, {SampleOrientation::Resting, "resting"}};
};

template <>
struct Described<SamplerParams> {
  static constexpr const char* name = "SamplerParams";
  template <class V>
  static void fields(V& v) {
    using P = SamplerParams;
    v(&P::threads,
      ParamInfo("threads", "", 1, 64, "sampling threads, each with its own Simulator"));
    v(&P::orientation,
      ParamInfo("orientation",
                "object orientations drawn: resting poses, or uniform over SO(3) as in the paper "
                "(`--uniform-orientations`)"));
    v(&P::reference_share,
      ParamInfo("reference_share", "", 0, 1, "resting: share of start or goal orientations"));
    v(&P::uniform_share,
      ParamInfo("uniform_share", "", 0, 1, "resting: share of uniform orientations"));
    v(&P::settle_time, ParamInfo("settle_time", "s", 1e-3, limits::kMaxSettleTime,
                                 "simulated time allowed for a sample to come to rest"));
    v(&P::pose_attempts,
      ParamInfo("pose_attempts", "", 1, 1e7,
                "pose redraws allowed to remove intersections before a round restarts"));
    v(&P::queue_size, ParamInfo("queue_size", "", 1, 1000, "samples kept ready per thread"));
    // The samples are the same, only sooner.
    v(&P::search_samples,
      ParamInfo("search_samples",
                "the search runs sampling rounds itself while it waits for a sample"));
  }
};

/// A generator for random stream `stream` of a run seeded with `seed`: distinct streams are
/// independent, the same (seed, stream) always gives the same sequence.
std::mt19937_64 makeRng(std::uint64_t seed, std::uint64_t stream);

/// A pose uniformly distributed over the workspace bounds (object centre) and SO(3).
Pose uniformPose(const Workspace& workspace, std::mt19937_64& rng);

/// A pose of object `o` for SampleArrangement: centre uniform over the workspace bounds,
/// orientation drawn as params.orientation says.
Pose samplePose(const Problem& problem, int o, const SamplerParams& params, std::mt19937_64& rng);

/// One round of SampleArrangement with the caller's simulator: draws uniform poses, redraws an
/// object of each intersecting pair (objects vs objects and obstacles) until none intersect,
/// and settles the result. nullopt when the poses could not be separated within
/// params.pose_attempts redraws or the objects did not come to rest (or fell off), and as soon
/// as `stop` (if given; checked at every redraw and simulation step) returns true.
std::optional<Arrangement> sampleArrangement(Simulator& sim, std::mt19937_64& rng,
                                             const SamplerParams& params,
                                             const std::function<bool()>& stop = {});

/// SampleArrangement's rounds 0, 1, 2, ... run by a pool of params.threads threads, each with its
/// own Simulator, and (params.search_samples) by the caller of next() while it waits. Round r
/// draws from its own generator, makeRng(seed, 1 + r), and starts from a freshly placed world,
/// so its sample is a function of the seed and r alone, whichever thread runs it; next() gives
/// the successful rounds' samples in the order of r. The sequence of samples is therefore the
/// same for any number of threads, with or without the caller's help.
class ArrangementSampler {
 public:
  ArrangementSampler(const Problem& problem, SamplerParams params, std::uint64_t seed);
  /// Stops and joins the threads: a thread inside sampleArrangement() gives up within one
  /// simulation step (or pose redraw).
  ~ArrangementSampler();
  ArrangementSampler(const ArrangementSampler&) = delete;
  ArrangementSampler& operator=(const ArrangementSampler&) = delete;

  /// The next sample in the order of rounds; waits for it, meanwhile running rounds itself when
  /// params.search_samples. nullopt as soon as `ptc` holds. Called by one thread at a time.
  std::optional<Arrangement> next(const ompl::base::PlannerTerminationCondition& ptc);

  /// Rounds of sampleArrangement() finished so far (successful or not), by all threads.
  std::size_t rounds() const;
  /// Of which run by the caller of next().
  std::size_t callerRounds() const;

 private:
  void run();
  /// Whether a thread may start another round: fewer successful samples wait than capacity_.
  bool roomForRound() const { return ready_ < capacity_; }
  /// Runs round r with `sim` (no lock held) and files its result (under the lock).
  void runRound(Simulator& sim, std::size_t r, const std::function<bool()>& stop,
                std::unique_lock<std::mutex>& lock);

  const Problem problem_;
  SamplerParams params_;
  std::uint64_t seed_;
  mutable std::mutex mutex_;
  std::condition_variable ready_cv_;                        ///< a round finished
  std::condition_variable space_;                           ///< a sample was taken
  std::map<std::size_t, std::optional<Arrangement>> done_;  ///< finished rounds not yet passed
  std::size_t next_round_ = 0;   ///< the first round no thread has started
  std::size_t next_sample_ = 0;  ///< the round next() looks at next
  std::size_t ready_ = 0;        ///< successful rounds in done_
  std::size_t capacity_ = 0;     ///< ready_ at which threads wait
  std::size_t rounds_ = 0;
  std::size_t caller_rounds_ = 0;
  std::optional<Simulator> caller_sim_;  ///< next()'s own, built when it first runs a round
  std::atomic<bool> stop_{false};  ///< set under mutex_, read without it by sampleArrangement()
  std::vector<std::thread> threads_;
};

}  // namespace sast
