// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "sast/core/problem.h"

namespace sast {

/// Loads a problem file (YAML, see docs/formats.md). Throws InputError naming the file, the key
/// path and the problem for anything malformed, unknown or missing.
Problem loadProblem(const std::string& path);

/// Parses problem YAML text; `file` names the source in error messages and is the base for
/// relative paths (robot.urdf).
Problem parseProblem(const std::string& yaml, const std::string& file);

/// The problem as YAML text that parseProblem() reads back to an equal problem.
std::string problemToYaml(const Problem& problem);

/// Writes problemToYaml() to `path` (atomically: a temporary file renamed into place).
void saveProblem(const Problem& problem, const std::string& path);

}  // namespace sast
