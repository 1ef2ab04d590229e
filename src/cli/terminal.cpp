// SPDX-License-Identifier: BSD-3-Clause
#include "cli/terminal.h"

#include <unistd.h>

#include <csignal>
#include <iostream>

namespace sast::cli {

namespace {

std::atomic<bool> interrupted{false};

extern "C" void onInterrupt(int) { interrupted = true; }

}  // namespace

StatusLine::StatusLine() : enabled_(isatty(STDERR_FILENO) == 1) {}

StatusLine::~StatusLine() {
  if (drawn_) std::cerr << "\r\033[K" << std::flush;
}

void StatusLine::draw(const std::string& text, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && !force && now < next_) return;
  next_ = now + std::chrono::milliseconds(100);
  drawn_ = true;
  std::cerr << "\r\033[K" << text << std::flush;
}

InterruptFlag::InterruptFlag() {
  interrupted = false;
  previous_ = std::signal(SIGINT, onInterrupt);
}

InterruptFlag::~InterruptFlag() { std::signal(SIGINT, previous_); }

const std::atomic<bool>* InterruptFlag::flag() const { return &interrupted; }

}  // namespace sast::cli
