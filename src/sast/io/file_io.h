// SPDX-License-Identifier: BSD-3-Clause
// Writing the files sast produces (problem, plan, HTML replay, benchmark log and summary).
#pragma once

#include <string>

namespace sast {

/// Writes `text` to `path` through a temporary file renamed into place, so that a reader never
/// sees a partial file. Throws InputError when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace sast
