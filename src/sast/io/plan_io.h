// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "sast/core/plan.h"
#include "sast/core/problem.h"

namespace sast {

/// The plan as JSON text in the "sast-plan/1" format of docs/formats.md; object indices become
/// the names of `problem`'s objects.
std::string planToJson(const Plan& plan, const Problem& problem);

/// Writes planToJson() to `path` atomically (a reader never sees a partial file).
void savePlan(const Plan& plan, const Problem& problem, const std::string& path);

/// Parses plan JSON text against `problem`; `file` names the source in error messages. Strict:
/// malformed JSON, unknown or missing keys, wrong types, non-finite numbers, unknown object names,
/// joint vectors of the wrong size and arrangements.size() != steps.size() + 1 throw InputError
/// "file: key: what".
Plan parsePlan(const std::string& json, const std::string& file, const Problem& problem);

/// Reads and parses a plan file (see parsePlan()).
Plan loadPlan(const std::string& path, const Problem& problem);

}  // namespace sast
