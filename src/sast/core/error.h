// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <stdexcept>
#include <string>

namespace sast {

/// Malformed user input (a problem or plan file, a command-line value). The message names the
/// file, the key path (for example `objects[2].size`) and what is wrong, on one line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sast
