// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "sast/core/pose.h"
#include "sast/core/problem.h"

namespace dart::collision {
class CollisionDetector;
}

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
  Auto,    ///< the default for every problem, whatever its shapes: Ode
  Dart,    ///< DART's own analytic detector (boxes and spheres only)
  Fcl,     ///< FCL with analytic primitives (DART's own routines for box and sphere pairs)
  Bullet,  ///< Bullet; a fresh detector is installed before every check (Bullet caches contacts)
  Ode,     ///< ODE's analytic colliders (boxes, spheres, cylinders, capsules, meshes)
};

/// SimulatorOptions::contacts_per_pair by default.
constexpr std::size_t kDefaultContactsPerPair = 4;

/// The boxed LCP solvers DART offers for contact constraints.
enum class LcpSolver {
  Dantzig,  ///< exact pivoting (DART's default), PGS as fallback
  Pgs,      ///< projected Gauss-Seidel only
};

/// A new DART collision detector of kind `backend` (Auto: the default, Ode), set up as the
/// simulator uses it (`contacts_per_pair`: SimulatorOptions::contacts_per_pair). The validator's
/// replay takes its detector from here too, so that both judge contacts alike. Safe to call
/// from any thread.
std::shared_ptr<dart::collision::CollisionDetector> makeCollisionDetector(
    CollisionBackend backend, std::size_t contacts_per_pair = kDefaultContactsPerPair);

/// Implementation choices of the simulator; the physics itself comes from the Problem.
struct SimulatorOptions {
  CollisionBackend collision = CollisionBackend::Auto;  ///< collision detector
  LcpSolver lcp = LcpSolver::Dantzig;                   ///< contact LCP solver
  /// Ode only: contacts kept per pair of touching shapes, spread over the contact patch (ODE
  /// reports 8 for a can standing on a box, 9 between cans; 0 keeps all; docs/simulator.md).
  std::size_t contacts_per_pair = kDefaultContactsPerPair;
  double contact_tolerance = 1e-3;  ///< m, penetration up to this is resting contact
  bool early_exit = true;           ///< stable() stops once an object exceeds the tolerance
  double rest_interval = 0.1;       ///< s, settle() checks for rest at this period
  double rest_epsilon = 1e-4;       ///< m, max motion within one interval that counts as rest
  /// The incremental checks (stableGivenStableWithout(), stableWithoutGivenStable()) answer
  /// true before physics().settle_time once every simulated object has been at rest for
  /// rest_window and moved at most half the displacement tolerance. At rest: slower than
  /// restSpeed() all along the window, or its largest displacement so far grown by at most
  /// restSpeed() times each half of the window, in the later half no more than in the earlier.
  /// stable() and stableWithout() always simulate the whole settle time.
  bool accept_at_rest = true;
  double rest_window = 0.1;  ///< s, how long objects must be at rest for accept_at_rest
  /// m, the incremental checks simulate only the objects transitively within this distance of
  /// the moved or removed object (their bounding boxes, obstacles not counted); negative: twice
  /// physics().displacement_tolerance, the least that is exact (docs/simulator.md).
  double island_margin = -1;
  /// The incremental checks and stableUntilRest() remember their verdicts, keyed by the objects
  /// they simulate and
  /// those objects' exact poses, and answer a repeated question from memory: the simulation is
  /// a function of exactly that (the others are parked, the obstacles fixed), so the memory
  /// gives the verdict the simulation would give again (docs/simulator.md).
  bool reuse_verdicts = true;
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
  /// It assumes nothing about `a` and takes no shortcut: every object is simulated for the
  /// whole settle time when stable (with options().early_exit it stops at the first object
  /// beyond the tolerance, which cannot change the answer). The shortcuts, and what they
  /// assume, are those of stableGivenStableWithout() and stableWithoutGivenStable().
  bool stable(const Arrangement& a, StabilityReport* report = nullptr);

  /// stable() with the early acceptance of options().accept_at_rest and nothing else assumed:
  /// every object simulated, true once all have rested for options().rest_window (or the settle
  /// time passed with none beyond the tolerance). The criterion the incremental checks apply to
  /// every arrangement they accept, for callers that know nothing about `a` (the planner's start
  /// and goal). It can differ from stable() only for an instability that starts slower than
  /// restSpeed() (docs/simulator.md).
  bool stableUntilRest(const Arrangement& a, StabilityReport* report = nullptr);

  /// stable(α \ o): the same with object `removed` taken out of the world.
  bool stableWithout(const Arrangement& a, int removed, StabilityReport* report = nullptr);

  /// The planner's incremental checks. Each answers the same question as stable() or
  /// stableWithout() but assumes what the caller knows about a closely related arrangement,
  /// and is only right under that assumption:
  /// - only the objects in the island of the changed object `o` (those transitively within
  ///   options().island_margin of it, by bounding boxes; obstacles do not link) are simulated;
  ///   the others are parked out of the world. They behave as in the known-stable arrangement
  ///   (islands more than twice the displacement tolerance apart cannot touch before one of
  ///   them has moved beyond it), so they cannot change the answer;
  /// - with options().accept_at_rest the check ends with true once every simulated object has
  ///   rested for options().rest_window (speed, or the growth of its largest displacement,
  ///   below restSpeed(); displacement at most half the tolerance). It misses instabilities that
  ///   start slower than that: a cube whose centre of mass lies less than ~10 µm beyond its
  ///   supporting edge (docs/simulator.md).
  /// `report` covers the simulated objects only (object -1 when none was simulated).
  ///
  /// Stable(α) given that Stable(α \ o) holds (e.g. α = α_cur with o moved, where α_cur \ o
  /// was found stable): simulates the island of o in α.
  bool stableGivenStableWithout(const Arrangement& a, int o, StabilityReport* report = nullptr);
  /// Stable(α \ o) given that Stable(α) holds (e.g. α a vertex of the planner's tree): simulates
  /// the island of o in α without o, and answers true at once when no object is near o.
  bool stableWithoutGivenStable(const Arrangement& a, int o, StabilityReport* report = nullptr);

  /// m/s, the corner speed below which options().accept_at_rest counts an object as at rest:
  /// D·W / (2T(T + W)) for tolerance D, settle time T and window W, so that an object slower
  /// than that all along the window, moving on with the acceleration the window allows
  /// (speed change up to twice this over W), travels less than D/2 in the remaining time.
  double restSpeed() const;

  /// Simulates `a` from rest until no object moves more than options().rest_epsilon within
  /// options().rest_interval; returns the resting arrangement, or nullopt when that takes
  /// longer than `max_time` (s) or an object's centre leaves the workspace's x-y bounds or
  /// drops below its lowest z (falls off the table), or as soon as `stop` (if given, called
  /// before every time step) returns true. Used by SampleArrangement.
  std::optional<Arrangement> settle(const Arrangement& a, double max_time = 3.0,
                                    const std::function<bool()>& stop = {});

  /// Number of stability checks (stable(), stableWithout() and the incremental ones) so far.
  std::size_t stabilityChecks() const { return stability_checks_; }
  /// Of stabilityChecks(), those answered from memory (options().reuse_verdicts).
  std::size_t stabilityReused() const { return stability_reused_; }
  /// Number of physics steps all stability checks simulated so far.
  std::size_t stabilitySteps() const { return stability_steps_; }
  /// s of wall clock spent in collisionFree() so far.
  double collisionTime() const { return collision_time_; }
  /// s of wall clock spent in the stability checks so far.
  double stabilityTime() const { return stability_time_; }

 private:
  struct World;
  /// Simulates the objects i with simulated[i] (the others parked) and judges them.
  bool runStability(const Arrangement& a, const std::vector<bool>& simulated, bool accept_at_rest,
                    StabilityReport* report);
  /// runStability() with accept_at_rest as the options say (the incremental checks and
  /// stableUntilRest()): from memory when the same objects at the same poses were simulated
  /// before with it.
  bool runMemoised(const Arrangement& a, const std::vector<bool>& simulated,
                   StabilityReport* report);
  /// A verdict of runMemoised() and its report.
  struct Verdict {
    bool stable = false;
    StabilityReport report;
  };
  /// The objects transitively within options().island_margin of object `o` in `a`, o included
  std::vector<bool> island(const Arrangement& a, int o) const;

  Problem problem_;
  SimulatorOptions options_;
  std::unique_ptr<World> world_;
  std::size_t stability_checks_ = 0;
  std::size_t stability_reused_ = 0;
  std::size_t stability_steps_ = 0;
  /// Keyed by the simulated objects' indices and their poses' bits (verdictKey()).
  std::unordered_map<std::string, Verdict> verdicts_;
  double collision_time_ = 0;
  double stability_time_ = 0;
};

/// The one judgement of a whole arrangement, shared by `sast check` (checkArrangement(),
/// validate/problem_check.h) and the planner's start and goal (Sast::solve()): collision-free,
/// then (only when it is) stable as the planner judges every vertex of its trees
/// (stableUntilRest(): early acceptance at rest), simulated without the early exit, so that an
/// unstable arrangement's `moved` is how far its object that moved most went within the whole
/// settle time, the same number wherever it is reported.
struct ArrangementJudgement {
  bool collision_free = true;
  CollisionReport collision;  ///< when not collision_free: the deepest colliding pair
  bool stable = true;
  StabilityReport moved;  ///< when not stable: the object that moved most, and how far (m)
};

/// judges `a` with a simulator of its own, of `options` but for the early exit (see above).
ArrangementJudgement judgeArrangement(const Problem& problem, const Arrangement& a,
                                      SimulatorOptions options = {});

}  // namespace sast
