// SPDX-License-Identifier: BSD-3-Clause
// The execution check of validatePlan(): the plan replayed in physics. Internal to the validate
// module.
#pragma once

#include <atomic>

#include "sast/core/plan.h"
#include "sast/core/problem.h"
#include "sast/robot/robot.h"
#include "sast/validate/validator.h"

namespace sast {

/// Replays `plan` in a DART world of its own (the simulator's collision detector,
/// makeCollisionDetector(), and the problem's physics): the arm,
/// driven kinematically by velocity-actuated joints, follows every TRANSIT and TRANSFER at
/// params.execution_speed; during TRANSFER the held object is driven kinematically along with
/// the TCP; after the last step the world settles for physics().settle_time. The first moment an
/// object that is not held is displaced more than params.execution_tolerance from its pose in
/// the plan fails the check. `plan` must have passed the static checks. `*interrupt` becoming
/// true stops the replay at the next waypoint with interruptedResult().
ValidationResult replayPlan(const Problem& problem, const Robot& robot, const Plan& plan,
                            const ValidateParams& params, const std::atomic<bool>* interrupt);

/// The result of checks stopped by the caller's interrupt flag (Check::Interrupted).
ValidationResult interruptedResult();

}  // namespace sast
