// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/sampler.h"

#include <chrono>
#include <cmath>

namespace sast {

std::mt19937_64 makeRng(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{seed, stream};
  return std::mt19937_64(seq);
}

Pose uniformPose(const Workspace& workspace, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d xyz;
  for (int i = 0; i < 3; ++i) {
    xyz[i] = workspace.min[i] + unit(rng) * (workspace.max[i] - workspace.min[i]);
  }
  // Shoemake's subgroup algorithm: a quaternion uniformly distributed over SO(3).
  const double u1 = unit(rng), u2 = 2.0 * M_PI * unit(rng), u3 = 2.0 * M_PI * unit(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2),
                             b * std::sin(u3));
  return poseFromXyzQuat(xyz, q);
}

namespace {

/// A resting orientation of `shape` drawn uniformly (see SampleOrientation::Resting), before the
/// turn about the vertical; nullopt for a sphere, which rests in any orientation.
std::optional<Eigen::Matrix3d> restingOrientation(const Shape& shape, std::mt19937_64& rng) {
  const int side = std::uniform_int_distribution<int>(0, 5)(rng);
  switch (shape.type) {
    case Shape::Type::Sphere:
      return std::nullopt;
    case Shape::Type::Box: {
      // The face whose outward normal is ±axis `side % 3` turned to face down.
      const Eigen::Vector3d normal = (side < 3 ? 1.0 : -1.0) * Eigen::Vector3d::Unit(side % 3);
      return Eigen::Quaterniond::FromTwoVectors(normal, -Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
    }
    case Shape::Type::Cylinder: {
      if (side < 2)
        return side == 0 ? Eigen::Matrix3d::Identity()
                         : Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
      const double roll = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
      return (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
    }
  }
  return std::nullopt;
}

}  // namespace

Pose samplePose(const Problem& problem, int o, const SamplerParams& params, std::mt19937_64& rng) {
  Pose pose = uniformPose(problem.workspace(), rng);
  if (params.orientation == SampleOrientation::Uniform) return pose;
  const std::size_t i = static_cast<std::size_t>(o);
  const double kind = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  Eigen::Matrix3d rest;
  if (kind < params.reference_share) {
    rest = std::bernoulli_distribution(0.5)(rng) ? problem.start()[i].linear()
                                                 : problem.goal()[i].linear();
  } else if (kind < params.reference_share + params.uniform_share) {
    return pose;
  } else {
    const std::optional<Eigen::Matrix3d> r = restingOrientation(problem.objects()[i].shape, rng);
    if (!r) return pose;
    rest = *r;
  }
  const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rest;
  return pose;
}

std::optional<Arrangement> sampleArrangement(Simulator& sim, std::mt19937_64& rng,
                                             const SamplerParams& params,
                                             const std::function<bool()>& stop) {
  const Problem& problem = sim.problem();
  Arrangement a(problem.objects().size());
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = samplePose(problem, static_cast<int>(i), params, rng);
  CollisionReport report;
  int redraws = 0;
  while (!sim.collisionFree(a, &report)) {
    if (++redraws > params.pose_attempts || (stop && stop())) return std::nullopt;
    const int ia = problem.objectIndex(report.a), ib = problem.objectIndex(report.b);
    int redraw = ia >= 0 ? ia : ib;
    if (ia >= 0 && ib >= 0 && std::bernoulli_distribution(0.5)(rng)) redraw = ib;
    a[static_cast<std::size_t>(redraw)] = samplePose(problem, redraw, params, rng);
  }
  return sim.settle(a, params.settle_time, stop);
}

ArrangementSampler::ArrangementSampler(const Problem& problem, SamplerParams params,
                                       std::uint64_t seed)
    : problem_(problem), params_(params), seed_(seed) {
  const int n = std::max(1, params_.threads);
  capacity_ = params_.queue_size * static_cast<std::size_t>(n);
  for (int i = 0; i < n; ++i) threads_.emplace_back(&ArrangementSampler::run, this);
}

ArrangementSampler::~ArrangementSampler() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  space_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ArrangementSampler::runRound(Simulator& sim, std::size_t r, const std::function<bool()>& stop,
                                  std::unique_lock<std::mutex>& lock) {
  lock.unlock();
  std::mt19937_64 rng = makeRng(seed_, 1 + static_cast<std::uint64_t>(r));
  std::optional<Arrangement> sample = sampleArrangement(sim, rng, params_, stop);
  lock.lock();
  ++rounds_;
  if (sample) ++ready_;
  done_.emplace(r, std::move(sample));
  ready_cv_.notify_one();
}

void ArrangementSampler::run() {
  Simulator sim(problem_);
  const std::function<bool()> stop = [this] { return stop_.load(); };
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    space_.wait(lock, [&] { return stop_ || roomForRound(); });
    if (stop_) return;
    runRound(sim, next_round_++, stop, lock);
  }
}

std::optional<Arrangement> ArrangementSampler::next(
    const ompl::base::PlannerTerminationCondition& ptc) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (ptc) return std::nullopt;
    // Past the failed rounds at the front, to the next successful one.
    for (auto it = done_.begin(); it != done_.end() && it->first == next_sample_;
         it = done_.begin()) {
      ++next_sample_;
      std::optional<Arrangement> sample = std::move(it->second);
      done_.erase(it);
      if (!sample) continue;
      --ready_;
      space_.notify_one();
      return sample;
    }
    if (params_.search_samples && roomForRound()) {
      // Round next_sample_ is still running on a thread (or not begun): rather than idle, run
      // the first round nobody has begun.
      if (!caller_sim_) caller_sim_.emplace(problem_);
      ++caller_rounds_;
      runRound(
          *caller_sim_, next_round_++, [&] { return ptc(); }, lock);
      continue;
    }
    ready_cv_.wait_for(lock, std::chrono::milliseconds(20));
  }
}

std::size_t ArrangementSampler::rounds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rounds_;
}

std::size_t ArrangementSampler::callerRounds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return caller_rounds_;
}

}  // namespace sast
