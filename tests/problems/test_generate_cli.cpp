// SPDX-License-Identifier: BSD-3-Clause
// `sast generate` run as a user runs it: the built executable, its output and exit statuses.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sast/core/problem_io.h"
#include "sast/problems/generators.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out, err;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class GenerateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sast-generate-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `sast ARGS` (a shell-quoted string), capturing stdout, stderr and the exit status.
  CliResult sast(const std::string& args) const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = std::string("'") + SAST_EXECUTABLE + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readText(out);
    r.err = readText(err);
    return r;
  }

  fs::path dir_;
};

TEST_F(GenerateCli, WritesTheLibrarysYamlToStdout) {
  const CliResult r = sast("generate transform --seed 7");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, problemToYaml(generateTransform(7)));
  EXPECT_EQ(r.err, "");
}

TEST_F(GenerateCli, DefaultSeedIsOne) {
  const CliResult r = sast("generate rotate");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, problemToYaml(generateRotate(1)));
}

TEST_F(GenerateCli, WritesALoadableFileWithDashO) {
  const fs::path file = dir_ / "reverse.yaml";
  const CliResult r = sast("generate reverse --seed 3 -o '" + file.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const Problem p = loadProblem(file.string());
  EXPECT_EQ(p.name(), "reverse-seed3");
  EXPECT_EQ(readText(file), problemToYaml(generateReverse(3)));
}

TEST_F(GenerateCli, BadArgumentsExitWithStatusTwoAndWriteNothing) {
  const fs::path file = dir_ / "p.yaml";
  const std::string o = " -o '" + file.string() + "'";
  struct Case {
    std::string args, mention;
  };
  for (const Case& c :
       {Case{"generate shuffle" + o, "shuffle"}, Case{"generate reverse --seed abc" + o, "abc"},
        Case{"generate reverse --seed -1" + o, "-1"},
        Case{"generate reverse --seed 1.5" + o, "1.5"},
        Case{"generate reverse --seed 18446744073709551616" + o, "18446744073709551616"},
        Case{"generate" + o, "family"}, Case{"generate reverse --bogus" + o, "bogus"}}) {
    const CliResult r = sast(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(file)) << c.args;
  }
}

TEST_F(GenerateCli, UnwritableOutputIsAnError) {
  const fs::path file = dir_ / "no-such-dir" / "p.yaml";
  const CliResult r = sast("generate reverse -o '" + file.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

}  // namespace
}  // namespace sast
