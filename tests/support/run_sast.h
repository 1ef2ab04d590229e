// SPDX-License-Identifier: BSD-3-Clause
// Runs the built `sast` executable as a user does, for the command-line tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sast::test {

/// What one run of `sast` produced.
struct CliResult {
  int status = -1;  ///< exit status, -1 when killed by a signal
  std::string out, err;
};

/// The whole content of a text file ("" when it cannot be read).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A test with its own empty temporary directory `dir_` (removed afterwards) and `sast(args)`.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           (std::string("sast-") + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs `sast ARGS` (a shell-quoted string), capturing stdout, stderr and the exit status.
  CliResult sast(const std::string& args) const {
    const std::filesystem::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("'") + SAST_EXECUTABLE + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
  }

  std::filesystem::path dir_;
};

}  // namespace sast::test
