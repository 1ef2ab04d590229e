// SPDX-License-Identifier: BSD-3-Clause
// What long-running subcommands share: a status line on the terminal and a clean Ctrl-C.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

namespace sast::cli {

/// One status line on stderr, redrawn in place, only when stderr is a terminal; cleared when
/// it goes out of scope.
class StatusLine {
 public:
  StatusLine();
  ~StatusLine();
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  /// Redraws the line with `text`, unless it was drawn less than 0.1 s ago and not `force`.
  void draw(const std::string& text, bool force = false);

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point next_;
};

/// While it lives, Ctrl-C (SIGINT) sets flag() instead of ending the process, so that a long
/// command stops cleanly and reports; the previous handler is restored afterwards. One at a time.
class InterruptFlag {
 public:
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  /// The flag, for the library's interrupt parameters.
  const std::atomic<bool>* flag() const;
  /// Whether Ctrl-C was pressed.
  bool raised() const { return flag()->load(); }

 private:
  void (*previous_)(int);
};

}  // namespace sast::cli
