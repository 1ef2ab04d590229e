// SPDX-License-Identifier: BSD-3-Clause
#include "cli/terminal.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <iostream>

namespace sast::cli {

namespace {

std::atomic<bool> interrupted{false};

double line_period = 10.0;  // s, StatusLine::linePeriod()

std::chrono::steady_clock::duration period() {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(line_period));
}

extern "C" void onInterrupt(int) { interrupted = true; }

}  // namespace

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
  previous_ = std::signal(SIGINT, onInterrupt);
}

InterruptFlag::~InterruptFlag() { std::signal(SIGINT, previous_); }

const std::atomic<bool>* InterruptFlag::flag() const { return &interrupted; }

}  // namespace sast::cli
