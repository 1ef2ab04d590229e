// SPDX-License-Identifier: BSD-3-Clause
// The parameters of a planner run as the plan file records them (docs/formats.md, plan file:
// `parameters`). Sast::solve() records the search's, PlanSimplifier::simplify() adds its own,
// and whoever times a plan adds the timing's (`sast plan` does).
#pragma once

#include "sast/core/plan.h"
#include "sast/motion/trajectory.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"

namespace sast {

/// Every field of `search` by dotted key as the structs nest (recordParams(), Described<S>), the
/// keys being the fields' (and Python keywords') names: "time_limit", "motion.resolution",
/// "sampler.threads", ...; not the seed, which is the plan's own `seed`. Flags as true/false,
/// integers as integers, real numbers as real numbers, enumerations by name ("resting",
/// "capsules").
RunParameters runParameters(const SastParams& search);

/// Every field of `simplify` under "simplify." ("simplify.attempts", "simplify.motion.resolution").
RunParameters runParameters(const SimplifyParams& simplify);

/// Every field of `timing` under "timing." ("timing.velocity_scale").
RunParameters runParameters(const TimingParams& timing);

/// Sets `values` in `plan.parameters`: a key already there gets the new value in place, the
/// others are appended in order.
void recordParameters(Plan& plan, const RunParameters& values);

}  // namespace sast
