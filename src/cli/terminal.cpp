// SPDX-License-Identifier: BSD-3-Clause
#include "cli/terminal.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <iterator>

#include "sast/io/file_io.h"

namespace sast::cli {

namespace {

std::atomic<bool> interrupted{false};
std::atomic<int> interrupt_signal{0};

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

double line_period = 10.0;  // s, StatusLine::linePeriod()

std::chrono::steady_clock::duration period() {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(line_period));
}

extern "C" void onInterrupt(int signal) {
  interrupt_signal = signal;
  interrupted = true;
}

// Ends the process as `signal` would, without the temporary file being written.
extern "C" void onFatalSignal(int signal) {
  removePendingTemporaryFile();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void removeTemporariesOnSignals() {
  for (int signal : kSignals)
    if (std::signal(signal, onFatalSignal) == SIG_IGN) std::signal(signal, SIG_IGN);
}

StatusLine::StatusLine()
    : terminal_(isatty(STDERR_FILENO) == 1),
      next_(std::chrono::steady_clock::now() +
            (terminal_ ? std::chrono::steady_clock::duration::zero() : period())) {}

StatusLine::~StatusLine() {
  if (drawn_) std::cerr << "\r\033[K" << std::flush;
}

void StatusLine::draw(const std::string& text, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now < next_) return;
  if (!terminal_) {
    next_ = now + period();
    spdlog::info("progress: {}", text);
    return;
  }
  next_ = now + std::chrono::milliseconds(100);
  drawn_ = true;
  std::cerr << "\r\033[K" << text << std::flush;
}

double StatusLine::linePeriod() { return line_period; }

void StatusLine::setLinePeriod(double seconds) { line_period = seconds; }

InterruptFlag::InterruptFlag() {
  interrupted = false;
  interrupt_signal = 0;
  for (std::size_t i = 0; i < std::size(kSignals); ++i) {
    previous_[i] = std::signal(kSignals[i], onInterrupt);
    // Under nohup SIGHUP stays ignored: closing the terminal must not stop a benchmark.
    if (kSignals[i] == SIGHUP && previous_[i] == SIG_IGN) std::signal(SIGHUP, SIG_IGN);
  }
}

InterruptFlag::~InterruptFlag() {
  for (std::size_t i = 0; i < std::size(kSignals); ++i) std::signal(kSignals[i], previous_[i]);
}

int InterruptFlag::signal() const { return interrupt_signal.load(); }

const std::atomic<bool>* InterruptFlag::flag() const { return &interrupted; }

}  // namespace sast::cli
