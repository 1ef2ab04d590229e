// SPDX-License-Identifier: BSD-3-Clause
// `sast generate` run as a user runs it: the built executable, its output and exit statuses.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sast
