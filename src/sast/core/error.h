// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sast {

/// Malformed user input (a problem or plan file, a command-line value). The message names the
/// file, the key path (for example `objects[2].size`) and what is wrong, on one line.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `v` as printf's "%g" writes it: numbers in messages.
std::string formatNumber(double v);

/// Empty when lo <= v <= hi, else "<v> is outside the valid range [lo, hi]<unit>" (NaN is
/// outside every range).
std::string rangeError(double v, double lo, double hi, const std::string& unit = "");

/// Throws InputError("<key>: " + rangeError(...)) unless lo <= v <= hi.
void requireInRange(double v, double lo, double hi, const std::string& key,
                    const std::string& unit = "");

/// `text` (a file name, key or value taken from the input) fit for a one-line message: control
/// characters escaped as `\n`, `\t` or `\xNN`, and, when that is longer than `max` characters, its
/// middle replaced by "..." so that both ends stay readable.
std::string printable(const std::string& text, std::size_t max = 80);

}  // namespace sast
