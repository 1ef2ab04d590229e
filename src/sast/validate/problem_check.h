// SPDX-License-Identifier: BSD-3-Clause
// `sast check`: would the problem be solvable? Its start and goal arrangements collision-free
// and stable (the planner's own judgement, judgeArrangement()), and each object inside the
// workspace, graspable with a reachable, collision-free and executable grasp at its start and
// its goal (the motion planner's own SampleGraspConfs), with sizes and a mass that look like
// metres and kilograms.
#pragma once

#include <string>
#include <vector>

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

/// One object at its start or its goal pose, the other objects taken away (the planner may move
/// them first), the obstacles where they are.
struct PlacementVerdict {
  bool inside_workspace = true;  ///< its centre within the problem's workspace box
  std::string outside;           ///< when not inside: which bound ("x 1.3 m beyond the ...")
  /// A grasp with an IK solution that is collision-free (the other objects where they are) and
  /// executable (its straight approach, lift, descent and retreat), as the planner needs.
  bool graspable = false;
  Pose grasp = Pose::Identity();  ///< when graspable: the TCP pose in the object's frame
  std::string approach;           ///< when graspable: "from above", "from the side", "from below"
  /// When not graspable: why, the furthest any grasp got ("no IK solution for any tried grasp").
  std::string why;
};

/// One object: where it can be grasped, whether it is inside the workspace, plausible units.
struct ObjectVerdict {
  std::string name;
  bool moves = true;  ///< its goal pose is not its start pose
  int grasps = 0;     ///< how many grasps the robot's gripper has for its shape
  PlacementVerdict start, goal;
  /// Sizes or a mass that look like millimetres or grams ("size 50 m: millimetres?"): not a
  /// reason to be unsolvable, a hint.
  std::vector<std::string> warnings;

  /// Inside the workspace at start and goal and, when it moves, graspable at both.
  bool valid() const {
    return start.inside_workspace && goal.inside_workspace &&
           (!moves || (start.graspable && goal.graspable));
  }
  /// "ok: grasped from above at start and goal", or "invalid: " and every reason.
  std::string message() const;
};

/// The verdicts on a problem's start and goal arrangements and on each of its objects.
struct ProblemVerdict {
  ArrangementVerdict start;
  ArrangementVerdict goal;
  std::vector<ObjectVerdict> objects;  ///< one per object, in the problem's order

  bool valid() const {
    for (const ObjectVerdict& o : objects)
      if (!o.valid()) return false;
    return start.valid() && goal.valid();
  }
};

/// Judges `a` (judgeArrangement(): the planner's verdict, and how far an unstable object goes
/// within the whole settle time).
ArrangementVerdict checkArrangement(const Problem& problem, const Arrangement& a);

/// The checks of one object (its grasps and IK by the motion planner, with its default
/// parameters and seed 1).
std::vector<ObjectVerdict> checkObjects(const Problem& problem);

/// checkArrangement() of the start and of the goal, each on a thread of its own (a stability
/// check of 1000 cubes is tens of seconds), and checkObjects() meanwhile.
ProblemVerdict checkProblem(const Problem& problem);

}  // namespace sast
