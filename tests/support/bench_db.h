// SPDX-License-Identifier: BSD-3-Clause
// Benchmark logs parsed by OMPL's own ompl_benchmark_statistics into SQLite, for the tests of
// the log writer and of `sast bench` (needs OMPL_BENCHMARK_STATISTICS and SQLITE3 defined).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace sast::test {

/// Runs a shell command; its stdout (a test failure when it exits with non-zero status).
inline std::string runCommand(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << out;
  return out;
}

/// Parses `log` with ompl_benchmark_statistics into the database `db`.
inline void parseBenchLog(const std::filesystem::path& log, const std::filesystem::path& db) {
  runCommand("'" OMPL_BENCHMARK_STATISTICS "' '" + log.string() + "' -d '" + db.string() +
             "' 2>&1");
}

/// The rows of an SQL query on `db`, one line each, columns separated by '|'.
inline std::string query(const std::filesystem::path& db, const std::string& sql) {
  return runCommand("'" SQLITE3 "' -separator '|' '" + db.string() + "' \"" + sql + "\"");
}

}  // namespace sast::test
