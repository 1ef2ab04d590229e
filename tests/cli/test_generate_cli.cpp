// SPDX-License-Identifier: BSD-3-Clause
// `sast generate` run as a user runs it: the built executable, its output and exit statuses.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "sast/io/problem_io.h"
#include "sast/problems/generators.h"
#include "support/run_sast.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::readText;
using GenerateCli = test::CliTest;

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

// Issue 15: every writer used path + ".tmp", so two `generate -o same.yaml` at once made one of
// them fail (13 of 200 rounds). Now both succeed and the file is one writer's whole problem.
TEST_F(GenerateCli, ConcurrentWritersOfOneFileBothSucceed) {
  const fs::path file = dir_ / "same.yaml";
  const std::string exe = "'" + std::string(SAST_EXECUTABLE) + "'";
  const std::string one = exe + " generate reverse --seed 1 -o '" + file.string() + "'";
  const std::string two = exe + " generate transform --seed 2 -o '" + file.string() + "'";
  // Each round: both in the background, the round fails unless both exit 0.
  const std::string cmd = "for i in $(seq 50); do " + one + " & a=$!; " + two +
                          " & b=$!; wait $a || exit 1; wait $b || exit 2; done 2>'" +
                          (dir_ / "err").string() + "'";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 0) << readText(dir_ / "err");
  const std::string text = readText(file);
  EXPECT_TRUE(text == problemToYaml(generateReverse(1)) ||
              text == problemToYaml(generateTransform(2)));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 2) << "same.yaml, err: no leftovers";
}

// A symbolic link is followed (its target replaced, the link kept); a device is written, not
// replaced by a regular file (the rename went over it).
TEST_F(GenerateCli, WritesThroughLinksAndIntoDevices) {
  const fs::path target = dir_ / "target.yaml", link = dir_ / "link.yaml";
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  CliResult r = sast("generate reverse --seed 3 -o '" + link.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readText(target), problemToYaml(generateReverse(3)));

  r = sast("generate reverse --seed 3 -o /dev/null");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // /dev/stdout is the captured stdout here: written directly.
  r = sast("generate reverse --seed 3 -o /dev/stdout");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, problemToYaml(generateReverse(3)));
}

}  // namespace
}  // namespace sast
