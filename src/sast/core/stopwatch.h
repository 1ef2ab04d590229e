// SPDX-License-Identifier: BSD-3-Clause
// Wall-clock timing of the library's activities, for their profiles.
#pragma once

#include <chrono>

namespace sast {

/// s on the steady clock, from an arbitrary fixed point.
inline double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Adds the wall time of its scope (s) to `total`.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), begin_(monotonicSeconds()) {}
  ~Stopwatch() { total_ += monotonicSeconds() - begin_; }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  double begin_;
};

}  // namespace sast
