// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/log.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <mutex>
#include <sstream>
#include <string>

namespace sast {

void withCerrLogged(const std::function<void()>& f) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::ostringstream captured;
  struct Restore {
    std::streambuf* buffer;
    const std::ostringstream& captured;
    ~Restore() {
      std::cerr.rdbuf(buffer);
      std::istringstream lines(captured.str());
      for (std::string line; std::getline(lines, line);)
        if (!line.empty()) spdlog::debug("dart: {}", line);
    }
  } restore{std::cerr.rdbuf(captured.rdbuf()), captured};
  f();
}

void logToStderr() {
  if (!spdlog::default_logger()->name().empty()) return;
  auto log = spdlog::stderr_logger_mt("sast");
  log->set_pattern("%v");
  spdlog::set_default_logger(log);
}

}  // namespace sast
