// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/log.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <mutex>
#include <sstream>
#include <string>

namespace sast {

// CSI sequences: ESC '[', parameters, one final character in '@'..'~'.
std::string withoutAnsi(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\033' && i + 1 < line.size() && line[i + 1] == '[') {
      i += 2;
      while (i < line.size() && !(line[i] >= '@' && line[i] <= '~')) ++i;
      continue;
    }
    out += line[i];
  }
  return out;
}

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
        if (const std::string text = withoutAnsi(line); !text.empty())
          spdlog::debug("dart: {}", text);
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
