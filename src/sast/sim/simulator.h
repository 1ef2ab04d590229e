// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sast/core/pose.h"
#include "sast/core/problem.h"

namespace sast {

/// The colliding pair found by Simulator::collisionFree(): object or obstacle names and the
/// deepest penetration between them (m).
struct CollisionReport {
  std::string a, b;
  double depth = 0;
};

/// The object that moved most in a stability check (index into Problem::objects(), -1 when
/// there is none) and its displacement (m, see Simulator::stable()).
struct StabilityReport {
  int object = -1;
  double displacement = 0;
};

/// How far `shape` moved from pose `from` to pose `to`: the largest distance any corner of its
/// bounding box travelled (m), so that rotation counts as well as translation.
double objectDisplacement(const Shape& shape, const Pose& from, const Pose& to);

/// Collision detectors of DART the simulator can run on (measurements in docs/simulator.md).
enum class CollisionBackend {
  Auto,    ///< Dart when every shape is a box or a sphere, Fcl otherwise (Dart lacks cylinders)
  Dart,    ///< DART's own analytic detector (boxes and spheres only)
  Fcl,     ///< FCL with analytic primitives (DART's own routines for box and sphere pairs)
  Bullet,  ///< Bullet; a fresh detector is installed before every check (Bullet caches contacts)
};

/// The boxed LCP solvers DART offers for contact constraints.
enum class LcpSolver {
  Dantzig,  ///< exact pivoting (DART's default), PGS as fallback
  Pgs,      ///< projected Gauss-Seidel only
};

/// Implementation choices of the simulator; the physics itself comes from the Problem.
struct SimulatorOptions {
  CollisionBackend collision = CollisionBackend::Auto;  ///< collision detector
  LcpSolver lcp = LcpSolver::Dantzig;                   ///< contact LCP solver
  double contact_tolerance = 1e-3;  ///< m, penetration up to this is resting contact
  bool early_exit = true;           ///< stable() stops once an object exceeds the tolerance
  double rest_interval = 0.1;       ///< s, settle() checks for rest at this period
  double rest_epsilon = 1e-4;       ///< m, max motion within one interval that counts as rest
};

/// Embedded physics (DART 6.12). One per thread, never shared. Built from a Problem: obstacles are
/// fixed bodies, objects free bodies with the problem's mass and friction, gravity -z, the
/// problem's time step. The world is built once and reused: every check starts from the given
/// poses at rest, and its answer does not depend on the checks before it.
class Simulator {
 public:
  explicit Simulator(const Problem& problem, SimulatorOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// The problem the world was built from.
  const Problem& problem() const { return problem_; }
  /// The options in use.
  const SimulatorOptions& options() const { return options_; }
  /// The detector in use (Auto resolved).
  CollisionBackend collisionBackend() const;

  /// Objects vs objects and vs obstacles (obstacles among themselves are ignored). Contact with
  /// penetration up to options().contact_tolerance is resting contact, not a collision. On a
  /// collision, `report` gets the pair with the deepest penetration.
  bool collisionFree(const Arrangement& a, CollisionReport* report = nullptr);

  /// Definition 2 of the paper: from `a` at rest, step physics().settle_time; true when every
  /// object's displacement (objectDisplacement() from its pose in `a`) stays below
  /// physics().displacement_tolerance all along. `report` gets the object that moved most.
  bool stable(const Arrangement& a, StabilityReport* report = nullptr);

  /// stable(α \ o): the same with object `removed` taken out of the world.
  bool stableWithout(const Arrangement& a, int removed, StabilityReport* report = nullptr);

  /// Simulates `a` from rest until no object moves more than options().rest_epsilon within
  /// options().rest_interval; returns the resting arrangement, or nullopt when that takes
  /// longer than `max_time` (s) or an object's centre leaves the workspace's x-y bounds or
  /// drops below its lowest z (falls off the table), or as soon as `stop` (if given, called
  /// before every time step) returns true. Used by SampleArrangement.
  std::optional<Arrangement> settle(const Arrangement& a, double max_time = 3.0,
                                    const std::function<bool()>& stop = {});

  /// Number of stable() and stableWithout() calls so far.
  std::size_t stabilityChecks() const { return stability_checks_; }

 private:
  struct World;
  bool runStability(const Arrangement& a, int removed, StabilityReport* report);

  Problem problem_;
  SimulatorOptions options_;
  std::unique_ptr<World> world_;
  std::size_t stability_checks_ = 0;
};

}  // namespace sast
