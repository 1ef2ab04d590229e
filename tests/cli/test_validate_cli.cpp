// SPDX-License-Identifier: BSD-3-Clause
// `sast validate` as a user runs it: exit 0 valid, 1 invalid with the first failure, 2 malformed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "support/hand_plan.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

const std::string kProblem = std::string(SAST_TEST_DATA) + "/validate_cubes.yaml";

class ValidateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sast-validate-cli-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  const Problem& problem() const {
    static const Problem p = loadProblem(kProblem);
    return p;
  }
  Plan plan() const {
    Arrangement middle = problem().start();
    middle[1] = problem().goal()[1];
    return test::handPlan(problem(), {problem().start(), middle, problem().goal()});
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Runs `sast validate ARGS`; sets out_ and err_, returns the exit status.
  int validate(const std::string& args) {
    const std::string out = (dir_ / "out").string(), err = (dir_ / "err").string();
    const int raw = std::system(
        (std::string(SAST_EXECUTABLE) + " validate " + args + " >" + out + " 2>" + err).c_str());
    const auto slurp = [](const std::string& path) {
      std::stringstream ss;
      ss << std::ifstream(path).rdbuf();
      return ss.str();
    };
    out_ = slurp(out);
    err_ = slurp(err);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(ValidateCli, AcceptsAValidPlan) {
  const std::string path = (dir_ / "plan.json").string();
  savePlan(plan(), problem(), path);
  EXPECT_EQ(validate(kProblem + " " + path), 0) << out_ << err_;
  EXPECT_EQ(out_, "valid: 2 steps\n");
  EXPECT_EQ(err_, "") << "a valid plan passes quietly";
  EXPECT_EQ(validate(kProblem + " " + path + " --no-execute"), 0) << out_ << err_;
  EXPECT_EQ(out_, "valid: 2 steps (not executed)\n");
}

TEST_F(ValidateCli, PrintsTheFirstFailureOfAnInvalidPlan) {
  Plan p = plan();
  p.steps[1].transit[0][1] += 0.05;
  p.steps[1].transfer[3][0] += 0.05;  // a later failure, not reported
  const std::string path = (dir_ / "plan.json").string();
  savePlan(p, problem(), path);
  EXPECT_EQ(validate(kProblem + " " + path), 1) << out_ << err_;
  EXPECT_EQ(out_.rfind("invalid: continuity: step 1 transit waypoint 0: ", 0), 0u) << out_;
  EXPECT_EQ(out_.find('\n'), out_.size() - 1) << "one line: " << out_;
}

TEST_F(ValidateCli, JsonSaysWhereTheFirstFailureIs) {
  const std::string valid = (dir_ / "valid.json").string();
  savePlan(plan(), problem(), valid);
  EXPECT_EQ(validate("--json " + kProblem + " " + valid), 0) << out_ << err_;
  const nlohmann::json ok = nlohmann::json::parse(out_);
  EXPECT_EQ(ok, (nlohmann::json{{"valid", true},
                                {"steps", 2},
                                {"executed", true},
                                {"format", "sast-validate/1.0"},
                                {"sast_version", SAST_VERSION}}));
  Plan p = plan();
  p.steps[1].transit[0][1] += 0.05;
  const std::string path = (dir_ / "plan.json").string();
  savePlan(p, problem(), path);
  EXPECT_EQ(validate(kProblem + " " + path + " --json"), 1) << out_ << err_;
  const nlohmann::json bad = nlohmann::json::parse(out_);
  EXPECT_EQ(bad.at("valid"), false);
  EXPECT_EQ(bad.at("check"), "continuity");
  EXPECT_EQ(bad.at("step"), 1);
  EXPECT_EQ(bad.at("phase"), "transit");
  EXPECT_EQ(bad.at("waypoint"), 0);
  EXPECT_EQ(bad.at("message").get<std::string>().rfind("continuity: step 1 transit waypoint 0", 0),
            0u)
      << bad.dump();
}

TEST_F(ValidateCli, MalformedInputIsStatus2WithTheFileAndKey) {
  std::string text = planToJson(plan(), problem());
  text.replace(text.find("\"object\": \"c1\""), 14, "\"object\": \"c7\"");
  const std::string bad = write("bad.json", text);
  EXPECT_EQ(validate(kProblem + " " + bad), 2);
  EXPECT_NE(err_.find(bad + ": steps[0].object: no object named 'c7'"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty()) << out_;

  EXPECT_EQ(validate(kProblem + " " + (dir_ / "missing.json").string()), 2);
  EXPECT_NE(err_.find("missing.json: cannot open file"), std::string::npos) << err_;
  // A directory read as "malformed JSON ... unexpected end of input" (issue 15).
  EXPECT_EQ(validate(kProblem + " " + dir_.string()), 2);
  EXPECT_EQ(err_, "error: " + dir_.string() + ": is a directory, not a file\n");
  EXPECT_EQ(validate(kProblem + " /dev/zero"), 2);  // never ends: not read
  EXPECT_EQ(err_, "error: /dev/zero: is not a regular file (a FIFO, socket or device)\n");

  const std::string good = write("plan.json", planToJson(plan(), problem()));
  EXPECT_EQ(validate(kProblem + " " + good + " --resolution -1"), 2);
  // 1e-12 overflowed the interpolation count (only segment ends were checked); 1e-10 never ended.
  EXPECT_EQ(validate(kProblem + " " + good + " --resolution 1e-12"), 2);
  EXPECT_NE(err_.find("--resolution: 1e-12 is outside the valid range [0.0001, 10] rad"),
            std::string::npos)
      << err_;
  EXPECT_EQ(validate(kProblem + " " + good + " --execution-speed 1e-300"), 2);
  EXPECT_EQ(validate(kProblem + " " + good + " --pose-tolerance inf"), 2);
  EXPECT_EQ(validate(kProblem + " " + good + " --max-joint-step nan"), 2);
  EXPECT_EQ(validate(kProblem), 2);
}

// A plan nested 10^6 deep under a key crashed `sast validate` (stack overflow in the parser).
TEST_F(ValidateCli, DeeplyNestedPlanIsStatus2) {
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  std::string text = planToJson(plan(), problem());
  text.insert(text.find('{') + 1, "\"x\": " + deep + ", ");
  const std::string path = write("deep.json", text);
  EXPECT_EQ(validate(kProblem + " " + path), 2) << err_;
  const std::string what = ": (top level): malformed JSON: nested deeper than 32 levels\n";
  EXPECT_EQ(err_.rfind("error: ", 0), 0u) << err_;
  ASSERT_GE(err_.size(), what.size());
  EXPECT_EQ(err_.substr(err_.size() - what.size()), what) << err_;
  EXPECT_EQ(err_.find('\n'), err_.size() - 1) << "one line";
  EXPECT_EQ(out_, "");
}

}  // namespace
}  // namespace sast
