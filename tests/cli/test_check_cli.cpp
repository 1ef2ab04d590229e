// SPDX-License-Identifier: BSD-3-Clause
// `sast check` run as a user runs it: the built executable, its output and exit statuses.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "support/run_sast.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::readText;

const fs::path kStack = fs::path(SAST_TEST_DATA) / "cube_stack.yaml";
const fs::path kTwoCubes = fs::path(SAST_TEST_DATA) / "two_cubes.yaml";

class CheckCli : public test::CliTest {
 protected:
  CliResult check(const fs::path& file) const { return sast("check '" + file.string() + "'"); }

  /// Writes `source` with the first occurrence of `from` replaced by `to` as bad.yaml.
  fs::path edited(const fs::path& source, const std::string& from, const std::string& to) const {
    std::string text = readText(source);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path file = dir_ / "bad.yaml";
    std::ofstream(file) << text;
    return file;
  }

  /// Runs check on `file` and expects status 2 and one line on stderr naming the file, `key`
  /// and `what`, nothing on stdout.
  void expectMalformed(const fs::path& file, const std::string& key, const std::string& what) {
    const CliResult r = check(file);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(file.string() + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  }
};

TEST_F(CheckCli, ValidProblem) {
  const CliResult r = check(kStack);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "start: valid\ngoal: valid\nc0: ok: grasped from above at start and goal\n"
            "c1: ok: stays where it is\nc2: ok: grasped from above at start and goal\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(CheckCli, ProblemWithCylinders) {
  const CliResult r = check(kTwoCubes);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("start: valid\ngoal: valid\n", 0), 0u) << r.out;
  EXPECT_EQ(r.err, "");
}

// What `plan` could only show as "without grasp" in its profile: a box wider than the
// gripper opens, a goal beyond the arm's reach and outside the workspace.
TEST_F(CheckCli, UngraspableAndUnreachableObjectsAreNamedWithTheirReasons) {
  const fs::path wide = edited(kStack, "size: [0.05, 0.05, 0.05]", "size: [0.1, 0.1, 0.05]");
  CliResult r = check(wide);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  // Lying flat, the 10 cm square is grasped across its 5 cm height alone, which the table is
  // in the way of.
  EXPECT_NE(r.out.find("\nc0: invalid: no grasp at start: every IK solution grasping c0 "
                       "collides"),
            std::string::npos)
      << r.out;
  const fs::path far =
      edited(kStack, "c0: {xyz: [0.5, 0.0, 0.125]}", "c0: {xyz: [1.5, 0.0, 0.125]}");
  r = sast("check --json '" + far.string() + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& c0 = j.at("objects").at(0);
  EXPECT_EQ(c0.at("name"), "c0");
  EXPECT_EQ(c0.at("valid"), false);
  EXPECT_EQ(c0.at("start").at("graspable"), true);
  EXPECT_EQ(c0.at("start").at("approach"), "from above");
  EXPECT_EQ(c0.at("goal").at("graspable"), false);
  EXPECT_EQ(c0.at("goal").at("inside_workspace"), false);
  EXPECT_NE(c0.at("goal").at("outside").get<std::string>().find("x 1.5 m beyond"),
            std::string::npos)
      << c0;
  EXPECT_FALSE(c0.at("goal").at("why").get<std::string>().empty());
}

// Sizes and masses that look like millimetres or grams are warned about on stderr (and in
// the JSON), without changing the verdict.
TEST_F(CheckCli, ImplausibleUnitsAreWarnedAbout) {
  const CliResult r = check(edited(kStack, "mass: 0.1", "mass: 100"));
  EXPECT_NE(r.err.find("warning: c0: mass 100 kg: grams? (0.1 kg)\n"), std::string::npos) << r.err;
}

// `plan` and `check` measure an unstable goal with one function (judgeArrangement()): the
// same displacement.
TEST_F(CheckCli, CheckAndPlanReportTheSameDisplacement) {
  const fs::path file =
      edited(kStack, "c0: {xyz: [0.5, 0.0, 0.125]}", "c0: {xyz: [0.54, 0.0, 0.125]}");
  const CliResult c = sast("check --json '" + file.string() + "'");
  const double moved = nlohmann::json::parse(c.out).at("goal").at("moved").at("displacement");
  const CliResult p = sast("plan --json '" + file.string() + "'");
  EXPECT_EQ(p.status, 1) << p.out << p.err;
  char mm[32];
  std::snprintf(mm, sizeof mm, "c0 moves %.1f mm", moved * 1e3);
  EXPECT_NE(nlohmann::json::parse(p.out).at("reason").get<std::string>().find(mm),
            std::string::npos)
      << p.out << " vs " << mm;
}

TEST_F(CheckCli, TopplingGoalNamesTheObjectThatMoved) {
  // c0 on top, 4 cm off the stack's axis: it falls.
  const CliResult r =
      check(edited(kStack, "c0: {xyz: [0.5, 0.0, 0.125]}", "c0: {xyz: [0.54, 0.0, 0.125]}"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("start: valid\ngoal: invalid: c0 moved ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("(tolerance 0.005 m)"), std::string::npos) << r.out;
}

TEST_F(CheckCli, JsonGivesTheVerdictsAndTheObjectThatMoved) {
  const fs::path file =
      edited(kStack, "c0: {xyz: [0.5, 0.0, 0.125]}", "c0: {xyz: [0.54, 0.0, 0.125]}");
  const CliResult r = sast("check --json '" + file.string() + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("problem"), "cube-stack");
  EXPECT_EQ(j.at("format"), "sast-check/1.0");
  EXPECT_EQ(j.at("sast_version"), SAST_VERSION);
  EXPECT_EQ(j.at("valid"), false);
  EXPECT_EQ(j.at("start").at("valid"), true);
  EXPECT_EQ(j.at("start").at("message"), "valid");
  const nlohmann::json& goal = j.at("goal");
  EXPECT_EQ(goal.at("valid"), false);
  EXPECT_EQ(goal.at("moved").at("object"), "c0");
  EXPECT_GT(goal.at("moved").at("displacement").get<double>(), 0.005);
  EXPECT_DOUBLE_EQ(goal.at("moved").at("tolerance").get<double>(), 0.005);
  EXPECT_EQ(goal.at("message").get<std::string>().rfind("invalid: c0 moved ", 0), 0u);
  EXPECT_FALSE(goal.contains("collision"));
}

TEST_F(CheckCli, CollidingStartNamesThePair) {
  // c1 sunk 1 cm into c0.
  const CliResult r =
      check(edited(kStack, "c1: {xyz: [0.5, 0.0, 0.075]}", "c1: {xyz: [0.5, 0.0, 0.065]}"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("start: invalid: c0 collides with c1 (depth 0.01", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\ngoal: valid\n"), std::string::npos) << r.out;
}

TEST_F(CheckCli, ObjectInTheTable) {
  const CliResult r =
      check(edited(kStack, "c2: {xyz: [0.5, 0.0, 0.025]", "c2: {xyz: [0.5, 0.0, 0.02]"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("goal: invalid: c2 collides with table (depth 0.005"), std::string::npos)
      << r.out;
}

TEST_F(CheckCli, MalformedYaml) {
  expectMalformed(edited(kStack, "objects:", "objects: [\n"), "line", "YAML syntax error");
}

TEST_F(CheckCli, TruncatedFile) {
  const std::string text = readText(kStack);
  const fs::path file = dir_ / "bad.yaml";
  std::ofstream(file) << text.substr(0, text.find("goal:"));
  expectMalformed(file, "goal", "missing required key");
}

TEST_F(CheckCli, UnknownKey) {
  expectMalformed(edited(kStack, "mass: 0.1}", "mass: 0.1, colour: red}"), "objects[0].colour",
                  "unknown key");
}

TEST_F(CheckCli, DuplicateKey) {
  expectMalformed(edited(kStack, "mass: 0.1}", "mass: 0.1, mass: 1}"), "objects[0].mass",
                  "duplicate key");
}

TEST_F(CheckCli, MissingKey) {
  expectMalformed(edited(kStack, "name: cube-stack\n", ""), "name", "missing required key");
}

TEST_F(CheckCli, WrongType) {
  expectMalformed(edited(kStack, "mass: 0.1}", "mass: heavy}"), "objects[0].mass",
                  "expected a number");
}

TEST_F(CheckCli, NegativeSize) {
  expectMalformed(edited(kStack, "size: [0.05, 0.05, 0.05]", "size: [0.05, -0.05, 0.05]"),
                  "objects[0].size", "outside the valid range");
}

TEST_F(CheckCli, NotANumber) {
  expectMalformed(edited(kStack, "xyz: [0.5, 0.0, 0.075]", "xyz: [0.5, .nan, 0.075]"),
                  "start.c1.xyz[1]", "finite");
}

TEST_F(CheckCli, DuplicateNames) {
  expectMalformed(edited(kStack, "{name: c1,", "{name: c0,"), "objects[1].name",
                  "duplicate name 'c0'");
}

TEST_F(CheckCli, MissingStartPose) {
  expectMalformed(edited(kStack, "  c1: {xyz: [0.5, 0.0, 0.075]}\n", ""), "start.c1",
                  "object has no pose");
}

TEST_F(CheckCli, MissingFile) {
  expectMalformed(dir_ / "none.yaml", "none.yaml", "cannot open file");
}

// Issue 15: values DART aborted on, or that hung or overflowed the step count, are refused.
TEST_F(CheckCli, ValuesThePhysicsCannotHonour) {
  expectMalformed(edited(kStack, "mass: 0.1}", "mass: 1e-12}"), "objects[0].mass",
                  "outside the valid range [0.001, 1000] kg");
  expectMalformed(edited(kStack, "size: [0.05, 0.05, 0.05]", "size: [0.05, 1e20, 0.05]"),
                  "objects[0].size", "outside the valid range");
  expectMalformed(
      edited(kStack, "name: cube-stack\n", "name: cube-stack\nphysics: {settle_time: 1e16}\n"),
      "physics.settle_time", "outside the valid range");
}

// Inside the ranges: an answer, never an abort (docs/formats.md). The smallest and largest
// masses, sizes, time steps, settle times and quaternion norms in one problem each.
TEST_F(CheckCli, TheExtremesOfTheRangesGetAnAnswer) {
  // A 1000 kg cube resting on a 1 g cube, 1 mm objects, time step 1e-4 s: all at rest.
  CliResult r = check(fs::path(SAST_TEST_DATA) / "range_extremes_small.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("start: valid\ngoal: valid\n", 0), 0u) << r.out;
  // 100 m objects of 1000 kg and 1 g, 10 s settled at 0.01 s steps, friction 10: a verdict.
  r = check(fs::path(SAST_TEST_DATA) / "range_extremes_large.yaml");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("start: invalid: pillar collides with ball", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\ngoal: invalid: "), std::string::npos) << r.out;
  // Valid, but 100 m looks like 100 mm: a warning, not an error.
  EXPECT_NE(r.err.find("warning: slab: size 100 m: millimetres? (0.1 m)\n"), std::string::npos)
      << r.err;
}

TEST_F(CheckCli, OnlyRegularFilesAreRead) {
  expectMalformed(dir_, dir_.string(), "is a directory");
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectMalformed(fifo, "fifo.yaml", "is not a regular file");  // and does not block
  const CliResult r = check("/dev/zero");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: /dev/zero: is not a regular file (a FIFO, socket or device)\n");
}

TEST_F(CheckCli, LongFileNamesAreShortened) {
  const std::string name(200, 'x');
  fs::create_directories(dir_ / name / name);
  const CliResult r = check(dir_ / name / name / "p.yaml");
  EXPECT_EQ(r.status, 2);
  // The path (over 400 characters) is shortened to 80 around "...", whatever the temporary
  // directory's name.
  const std::string rest = ": cannot open file: No such file or directory\n";
  EXPECT_LE(r.err.size(), std::string("error: ").size() + 80 + rest.size()) << r.err;
  EXPECT_NE(r.err.find("...xxx"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("p.yaml: cannot open file"), std::string::npos) << r.err;
}

// Out of memory while loading names the file (it was "error: std::bad_alloc"). The address space
// limit does not combine with AddressSanitizer's shadow memory: skipped in the sanitizer build.
TEST_F(CheckCli, OutOfMemoryNamesTheFile) {
#ifdef __SANITIZE_ADDRESS__  // this test's build, so also the `sast` it runs (the same tree's)
  GTEST_SKIP() << "ulimit -v and ASan";
#endif
  const fs::path big = dir_ / "big.yaml";
  {
    std::ofstream out(big);
    out << "name: big\nobjects:\n";
    for (int i = 0; i < 2000000; ++i) out << "  - [1, 2, 3, 4, 5, 6, 7, 8]\n";
  }
  const std::string cmd = "ulimit -v 600000; '" + std::string(SAST_EXECUTABLE) + "' check '" +
                          big.string() + "' 2>'" + (dir_ / "err").string() + "'";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  EXPECT_EQ(readText(dir_ / "err").rfind("error: " + big.string() + ": out of memory", 0), 0u)
      << readText(dir_ / "err");
}

TEST_F(CheckCli, MissingArgument) {
  const CliResult r = sast("check");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace sast
