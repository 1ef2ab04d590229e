// SPDX-License-Identifier: BSD-3-Clause
// Process-wide output of third-party libraries.
#pragma once

#include <iostream>
#include <mutex>
#include <utility>

namespace sast {

/// Runs `f` with std::cerr muted, for a library call known to print a warning that does not
/// apply (DART's "FCL primitives are incomplete" when a detector is set to FCL's primitive
/// shapes, of which sast uses only the complete ones). std::cerr is one per process: every
/// caller goes through this one lock, so that two threads never swap its buffer at once, and
/// the buffer is restored even when `f` throws.
template <typename F>
decltype(auto) withCerrMuted(F&& f) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  struct Restore {
    std::streambuf* buffer;
    ~Restore() { std::cerr.rdbuf(buffer); }
  } restore{std::cerr.rdbuf(nullptr)};
  return std::forward<F>(f)();
}

}  // namespace sast
