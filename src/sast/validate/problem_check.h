// SPDX-License-Identifier: BSD-3-Clause
// `sast check`: are a problem's start and goal arrangements collision-free and stable?
#pragma once

#include <string>

#include "sast/core/problem.h"
#include "sast/sim/simulator.h"

namespace sast {

/// The verdict on one arrangement: collision-free, then (only when it is) stable.
struct ArrangementVerdict {
  bool collision_free = true;
  CollisionReport collision;  ///< when not collision_free: the deepest colliding pair
  bool stable = true;
  StabilityReport moved;  ///< when not stable: the object that moved most, and how far (m)
  double tolerance = 0;   ///< m, the problem's physics.displacement_tolerance
  /// "valid", or "invalid: " and why: "c0 collides with c1 (depth 0.02 m)", "c2 moved 0.31 m
  /// (tolerance 0.01 m)" (what `sast check` prints after "start: " and "goal: ").
  std::string message;

  bool valid() const { return collision_free && stable; }
};

/// The verdicts on a problem's start and goal arrangements.
struct ProblemVerdict {
  ArrangementVerdict start;
  ArrangementVerdict goal;

  bool valid() const { return start.valid() && goal.valid(); }
};

/// Judges `a` with a simulator of its own, Stable() over the whole settle time even once an
/// object moved beyond the tolerance (to tell how far it goes).
ArrangementVerdict checkArrangement(const Problem& problem, const Arrangement& a);

/// checkArrangement() of the start and of the goal, each on a thread of its own (a stability
/// check of 1000 cubes is tens of seconds).
ProblemVerdict checkProblem(const Problem& problem);

}  // namespace sast
