// SPDX-License-Identifier: BSD-3-Clause
// The generic IK of URDF arms: the serial chain of the arm joints to the TCP (forward
// kinematics and Jacobian computed here, not through DART), a table of seed configurations, and
// damped least squares from the seeds nearest the target with walks along the self-motion of
// redundant arms. Internal to the robot module (Robot::inverseKinematics).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <random>
#include <vector>

#include "sast/core/joints.h"
#include "sast/core/pose.h"

namespace sast::chain {

/// One joint of the chain: the fixed transform before it (from the previous joint's frame after
/// its motion; the first: from the world), its unit axis in its own frame.
struct Joint {
  Joint(const Pose& before, const Eigen::Vector3d& axis, bool prismatic, std::size_t index);
  Pose before;
  Eigen::Vector3d axis;
  bool prismatic;
  std::size_t index;  ///< the arm joint it is (JointVector index)
  /// Revolute: the fixed rotation and the joint's turn by v in one, b + sin(v) bk + (1 - cos(v))
  /// bk2 (Rodrigues: b = before's rotation, k = the axis' cross-product matrix).
  Eigen::Matrix3d b, bk, bk2;
};

/// The arm joints on the path from the root to the TCP, base to tip, and the TCP after the last.
/// Arm joints off the path do not move the TCP (the solver leaves them at their start).
struct Chain {
  std::vector<Joint> joints;
  Pose tcp = Pose::Identity();
  std::size_t dof = 0;  ///< number of arm joints (JointVector size)

  /// The TCP in the world at the arm configuration q[0 .. dof); with `axes` and `origins`, each
  /// chain joint's axis and origin in the world too (one per chain joint, in chain order).
  Pose forward(const double* q, Eigen::Vector3d* axes = nullptr,
               Eigen::Vector3d* origins = nullptr) const;
};

/// The solver's settings (RobotParams documents them).
struct Settings {
  int restarts = 80;
  int iterations = 50;
  int stall_window = 5;
  int self_motion_steps = 3;
  double self_motion_step = 0.3;  ///< rad (m): the largest joint change of one walk step
  double converged = 1e-8;        ///< m and rad: the pose error at which a descent stops
};

/// Configurations sampled once, uniformly within the limits, with their TCP poses, indexed by a
/// grid over the TCP positions; a query starts from those whose TCP is nearest its target.
class SeedTable {
 public:
  SeedTable() = default;
  /// `size` configurations from a fixed seed (the same table for every copy and run).
  SeedTable(const Chain& chain, const JointVector& lower, const JointVector& upper, int size);
  std::size_t size() const { return static_cast<std::size_t>(confs_.cols()); }
  auto conf(std::size_t k) const { return confs_.col(static_cast<Eigen::Index>(k)); }

  /// The seeds near `target` in increasing distance (squared position distance plus 0.05 m^2
  /// times the squared Frobenius norm of the rotation difference, ~0.1 m^2 per rad^2), found on
  /// demand, a few per search: among the seeds whose TCP lies in the 0.1 m cells within one cell
  /// of the target's (further rings while those have too few).
  class Nearest {
   public:
    Nearest(const SeedTable& table, const Pose& target);
    /// The index of the next nearest seed, or size() when every seed was given.
    std::size_t next();

   private:
    void refill();
    const SeedTable& table_;
    Eigen::Matrix<float, 12, 1> key_;
    Eigen::Vector3i cell_;                              ///< the target's (clamped to the grid)
    std::vector<std::pair<float, std::size_t>> batch_;  ///< the next ones, nearest last
    std::pair<float, std::size_t> last_{-1.0f, 0};      ///< the farthest one given so far
    std::size_t given_ = 0;
  };

 private:
  Eigen::Matrix<float, 12, 1> key(const Pose& p) const;
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
  Eigen::MatrixXd confs_;                             ///< one configuration per column, by cell
  Eigen::Matrix<float, 12, Eigen::Dynamic> keys_;     ///< position, then scaled rotation, by cell
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();  ///< the grid's lowest corner
  Eigen::Vector3i cells_ = Eigen::Vector3i::Zero();   ///< cells along x, y, z
  std::vector<std::size_t> start_;  ///< the first seed of each cell (x fastest), then size()
};

/// IK: damped least squares on the 6-D pose error (world frame; damping min(0.01, |error|),
/// steps clamped to 0.3 rad or m, iterates to the limits) from settings.restarts starts, the
/// first half the seeds nearest the target, the rest uniformly random. A descent that reaches the
/// target is offered to `accept`; when accepted and the chain has more than 6 joints, the solver
/// walks along the arm's self-motion (the Jacobian's null space) both ways in turn, each step
/// re-converged by the same descent and offered to `accept` too, up to settings.self_motion_steps
/// solutions more. Stops once `accept` has taken max_solutions.
void solve(const Chain& chain, const SeedTable& seeds, const JointVector& lower,
           const JointVector& upper, const Settings& settings, const Pose& target,
           std::mt19937_64& rng, int max_solutions,
           const std::function<bool(const JointVector&)>& accept);

}  // namespace sast::chain
