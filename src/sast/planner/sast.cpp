// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/sast.h"

#include <fmt/format.h>

#include <algorithm>

#include "sast/core/stopwatch.h"
#include "sast/planner/parameters.h"

namespace sast {

namespace {

/// The search's checks asked of the embedded simulator and motion planner.
class WorldChecks final : public SearchChecks {
 public:
  WorldChecks(Simulator& sim, MotionPlanner& motion) : sim_(sim), motion_(motion) {}
  bool collisionFree(const Arrangement& a) override { return sim_.collisionFree(a); }
  bool stableWithout(const Arrangement& a, int o) override {
    return sim_.stableWithoutGivenStable(a, o);
  }
  bool stableWith(const Arrangement& a, int o) override {
    return sim_.stableGivenStableWithout(a, o);
  }
  std::optional<GraspConfs> sampleGraspConfs(
      const Arrangement& cur, int o, const Pose& target, std::mt19937_64& rng, MotionFailure* why,
      const ompl::base::PlannerTerminationCondition& stop) override {
    return motion_.sampleGraspConfs(cur, o, target, rng, why, stop);
  }
  std::optional<JointPath> transit(const Arrangement& a, const JointVector& from,
                                   const JointVector& to, MotionFailure* why,
                                   const ompl::base::PlannerTerminationCondition& stop) override {
    return motion_.transit(a, from, to, why, stop);
  }
  std::optional<JointPath> transfer(const Arrangement& a, int o, const Pose& grasp,
                                    const JointVector& from, const JointVector& to,
                                    MotionFailure* why,
                                    const ompl::base::PlannerTerminationCondition& stop) override {
    return motion_.transfer(a, o, grasp, from, to, why, stop);
  }

 private:
  Simulator& sim_;
  MotionPlanner& motion_;
};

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

const char* checkName(SastCheck check) {
  switch (check) {
    case SastCheck::None:
      return "";
    case SastCheck::Collision:
      return "collision";
    case SastCheck::Stability:
      return "stability";
    case SastCheck::JointLimits:
      return "joint limits";
    case SastCheck::Transit:
      return "transit";
    case SastCheck::Transfer:
      return "transfer";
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
      motion_(problem_, params_.motion, params_.seed) {}

Sast::~Sast() = default;

std::optional<std::pair<std::string, SastFailure>> Sast::invalidity(const Arrangement& a) {
  // `sast check`'s judgement (judgeArrangement()): the same verdict as every vertex the search
  // adds gets, and the same displacement as `check` reports.
  const ArrangementJudgement j = judgeArrangement(problem_, a, sim_.options());
  SastFailure f;
  if (!j.collision_free) {
    f.check = SastCheck::Collision;
    f.objects = {j.collision.a, j.collision.b};
    f.amount = j.collision.depth;
    return std::pair{fmt::format("{} and {} intersect ({:.1f} mm deep)", j.collision.a,
                                 j.collision.b, j.collision.depth * 1e3),
                     f};
  }
  if (!j.stable) {
    const std::string& name = problem_.objects()[static_cast<std::size_t>(j.moved.object)].name;
    f.check = SastCheck::Stability;
    f.objects = {name};
    f.amount = j.moved.displacement;
    return std::pair{fmt::format("not stable: {} moves {:.1f} mm within {} s", name,
                                 j.moved.displacement * 1e3, problem_.physics().settle_time),
                     f};
  }
  return std::nullopt;
}

std::optional<std::pair<std::string, SastFailure>> Sast::planMotions(
    Plan& plan, const std::vector<Search::StepEnds>& ends, const JointVector& q_start) {
  JointVector q = q_start;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    PlanStep& step = plan.steps[k];
    const Arrangement& before = plan.arrangements[k];
    const std::string& name = problem_.objects()[static_cast<std::size_t>(step.object)].name;
    SastFailure f;
    f.step = static_cast<int>(k);
    f.objects = {name};
    std::optional<JointPath> transit = motion_.transit(before, q, ends[k].pick, &f.motion);
    if (!transit) {
      f.check = SastCheck::Transit;
      return std::pair{fmt::format("step {} ({}): no TRANSIT to the pick configuration: {}: {}", k,
                                   name, motionStatusName(f.motion.status), f.motion.reason),
                       f};
    }
    std::optional<JointPath> transfer =
        motion_.transfer(before, step.object, step.grasp, ends[k].pick, ends[k].place, &f.motion);
    if (!transfer) {
      f.check = SastCheck::Transfer;
      return std::pair{fmt::format("step {} ({}): no TRANSFER to the place configuration: {}: {}",
                                   k, name, motionStatusName(f.motion.status), f.motion.reason),
                       f};
    }
    step.transit = std::move(*transit);
    step.transfer = std::move(*transfer);
    q = ends[k].place;
  }
  return std::nullopt;
}

SastResult Sast::solve(const std::atomic<bool>* interrupt, ProgressFn progress) {
  const double started = monotonicSeconds();
  // Every stream of this call from the seed: the same seed gives the same search in every call.
  motion_.reseed(params_.seed);
  const double collision_time = sim_.collisionTime(), stability_time = sim_.stabilityTime();
  const double grasp_time = motion_.graspTime(), motion_time = motion_.motionTime();
  const std::size_t checks = sim_.stabilityChecks(), reused = sim_.stabilityReused();
  const std::size_t motion_plans = motion_.motionPlans();
  std::optional<Search> search;

  SastResult result;
  Plan& plan = result.plan;
  SastProfile& profile = result.profile;
  auto finish = [&](SastStatus status, std::string reason, SastFailure failure = {}) {
    result.status = status;
    result.reason = std::move(reason);
    result.failure = std::move(failure);
    plan.problem = problem_.name();
    plan.seed = params_.seed;
    plan.parameters = runParameters(params_);
    plan.joint_names = motion_.robot().jointNames();
    plan.solved = status == SastStatus::Solved;
    plan.stats.solve_time = monotonicSeconds() - started;
    plan.stats.raw_length = plan.stats.length = static_cast<int>(plan.steps.size());
    plan.stats.nodes = search ? static_cast<int>(search->nodes()) : 0;
    plan.stats.stability_checks = sim_.stabilityChecks() - checks;
    plan.stats.motion_plans = motion_.motionPlans() - motion_plans;
    if (search) {
      const SearchCounts& c = search->counts();
      profile.sample_wait = c.sample_wait;
      profile.nearest = c.nearest;
      profile.samples = c.samples;
      profile.extends = c.extends;
      profile.moves = c.moves;
      profile.collisions = c.collisions;
      profile.unstable = c.unstable;
      profile.no_grasp = c.no_grasp;
      profile.no_ik = c.no_ik;
      profile.no_straight = c.no_straight;
      profile.no_motion = c.no_motion;
      profile.edges = c.edges;
    }
    profile.collision = sim_.collisionTime() - collision_time;
    profile.stability = sim_.stabilityTime() - stability_time;
    profile.stability_checks = sim_.stabilityChecks() - checks;
    profile.stability_reused = sim_.stabilityReused() - reused;
    profile.grasps = motion_.graspTime() - grasp_time;
    profile.motion = motion_.motionTime() - motion_time;
    return result;
  };

  // SampleArrangement's threads start before the start and goal checks: building their
  // simulators and drawing the first samples overlaps those checks, which the search would
  // otherwise wait for (the samples are the same: each round draws from its own seeded stream).
  std::optional<ArrangementSampler> sampler;
  sampler.emplace(problem_, params_.sampler, params_.seed);
  if (auto why = invalidity(problem_.start())) {
    return finish(SastStatus::InvalidStart, "start arrangement: " + why->first, why->second);
  }
  const std::vector<double>& start = problem_.robot().start;
  const JointVector q_start =
      Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  if (!motion_.robot().withinLimits(q_start)) {
    SastFailure f;
    f.check = SastCheck::JointLimits;
    return finish(SastStatus::InvalidStart, "robot.start: outside the joint limits", f);
  }
  if (auto why = invalidity(problem_.goal())) {
    return finish(SastStatus::InvalidGoal, "goal arrangement: " + why->first, why->second);
  }

  const ompl::base::PlannerTerminationCondition stop = ompl::base::plannerOrTerminationCondition(
      // The limit counts from the start of solve(), the start and goal checks included.
      ompl::base::timedPlannerTerminationCondition(params_.time_limit -
                                                   (monotonicSeconds() - started)),
      ompl::base::PlannerTerminationCondition(
          [interrupt] { return interrupt != nullptr && interrupt->load(); }));
  WorldChecks world(sim_, motion_);
  search.emplace(problem_.start(), q_start, problem_.goal(), symmetries_, world,
                 SearchSettings{params_.motion_checks, params_.move_attempts, params_.seed}, stop);
  if (approxEqual(symmetries_, problem_.start(), problem_.goal(), kSamePose)) {
    plan.arrangements = {problem_.start()};
    return finish(SastStatus::Solved, "");
  }

  const auto report = [&](std::size_t start_tree, std::size_t goal_tree) {
    if (progress) progress({monotonicSeconds() - started, start_tree, goal_tree});
  };
  const bool connected = search->run(
      [&sampler](const ompl::base::PlannerTerminationCondition& ptc) { return sampler->next(ptc); },
      report);
  profile.sample_rounds = sampler->rounds();
  profile.search_rounds = sampler->callerRounds();
  sampler.reset();  // its threads stop
  if (!connected) {
    if (interrupt != nullptr && interrupt->load()) {
      return finish(SastStatus::Interrupted, "interrupted");
    }
    return finish(SastStatus::Timeout,
                  fmt::format("no plan within the time limit of {} s", params_.time_limit));
  }
  std::vector<Search::StepEnds> ends;
  plan = search->path(ends);
  if (!params_.motion_checks) {
    if (auto why = planMotions(plan, ends, q_start)) {
      return finish(SastStatus::MotionsInfeasible, why->first, why->second);
    }
  }
  return finish(SastStatus::Solved, "");
}

}  // namespace sast
