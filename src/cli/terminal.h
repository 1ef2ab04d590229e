// SPDX-License-Identifier: BSD-3-Clause
// What long-running subcommands share: progress on stderr and a clean Ctrl-C.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

namespace sast::cli {

/// Progress of a long command on stderr. On a terminal: one status line, redrawn in place at
/// most every 0.1 s, cleared when it goes out of scope. Elsewhere (a log file, CI, nohup): a
/// "progress: " line through the log (info level) at most every linePeriod() seconds.
class StatusLine {
 public:
  StatusLine();
  ~StatusLine();
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  /// Shows `text`, unless the last one was shown less than the period ago and not `force`.
  void draw(const std::string& text, bool force = false);

  /// s between progress lines when stderr is not a terminal (`--progress-interval`).
  static double linePeriod();
  static void setLinePeriod(double seconds);

 private:
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point next_;
};

/// From now on SIGINT, SIGTERM and SIGHUP (unless ignored, as under nohup) end the process as
/// before, but first remove the temporary file of an output being written (AtomicFileWriter).
void removeTemporariesOnSignals();

/// While it lives, Ctrl-C (SIGINT), SIGTERM and SIGHUP set flag() instead of ending the process,
/// so that a long command stops cleanly and reports; the previous handlers are restored
/// afterwards. One at a time.
class InterruptFlag {
 public:
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  /// The flag, for the library's interrupt parameters.
  const std::atomic<bool>* flag() const;
  /// Whether Ctrl-C was pressed (or SIGTERM or SIGHUP received).
  bool raised() const { return flag()->load(); }
  /// The signal that raised the flag (SIGINT, SIGTERM, SIGHUP), 0 when none did.
  int signal() const;

 private:
  void (*previous_[3])(int);
};

}  // namespace sast::cli
