// SPDX-License-Identifier: BSD-3-Clause
// `sast plan` as a user runs it: exit statuses, plan file written only when complete, --seed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sast/core/trajectory.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/planner/parameters.h"
#include "sast/validate/validator.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(SAST_TEST_DATA) + "/planner/";

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sast_plan_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `sast plan ARGS`; the exit status, stdout in `out`.
  int plan(const std::string& args) {
    const std::string out_file = (dir_ / "stdout.txt").string();
    const std::string cmd = std::string(SAST_EXECUTABLE) + " plan " + args + " >" + out_file +
                            " 2>" + (dir_ / "stderr.txt").string();
    const int raw = std::system(cmd.c_str());
    std::ifstream in(out_file);
    std::stringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// What the last plan() printed on stderr.
  std::string stderrText() const {
    std::stringstream ss;
    ss << std::ifstream(dir_ / "stderr.txt").rdbuf();
    return ss.str();
  }

  fs::path dir_;
  std::string out;
};

TEST_F(PlanCli, SolvesAndWritesAPlanThatLoads) {
  const std::string plan_file = path("plan.json");
  const std::string html_file = path("plan.html");
  ASSERT_EQ(
      plan(kData + "swap2.yaml --seed 1 --timeout 120 -o " + plan_file + " --html " + html_file), 0)
      << out;
  EXPECT_EQ(out.rfind("solved swap2", 0), 0u) << out;
  EXPECT_NE(stderrText().find("wrote " + plan_file + "\n"), std::string::npos) << stderrText();
  EXPECT_NE(stderrText().find("wrote " + html_file + "\n"), std::string::npos) << stderrText();
  ASSERT_TRUE(fs::exists(html_file));
  EXPECT_GT(fs::file_size(html_file), 1000u);
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const Plan p = loadPlan(plan_file, problem);
  EXPECT_TRUE(p.solved);
  EXPECT_EQ(p.seed, 1u);
  EXPECT_GE(p.steps.size(), 3u);
  EXPECT_EQ(p.stats.length, static_cast<int>(p.steps.size()));
}

TEST_F(PlanCli, TheSameSeedGivesTheSamePlan) {
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 5 --threads 1 -o " + path("a.json")), 0) << out;
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 5 --threads 1 -o " + path("b.json")), 0) << out;
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const Plan a = loadPlan(path("a.json"), problem), b = loadPlan(path("b.json"), problem);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.stability_checks, b.stats.stability_checks);
  for (std::size_t k = 0; k < a.arrangements.size(); ++k) {
    EXPECT_TRUE(approxEqual(a.arrangements[k], b.arrangements[k], 1e-12)) << k;
  }
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(a.steps[k].object, b.steps[k].object);
    EXPECT_EQ(a.steps[k].transfer.size(), b.steps[k].transfer.size());
  }
}

TEST_F(PlanCli, SimplifyTimeKeepsTheBestPlanSoFarAndProfilesTheSimplification) {
  ASSERT_EQ(
      plan(kData + "swap2.yaml --seed 1 --threads 1 --simplify-time 1e-9 -o " + path("plan.json")),
      0)
      << out;
  std::ifstream err(path("stderr.txt"));
  std::stringstream ss;
  ss << err.rdbuf();
  EXPECT_NE(ss.str().find("profile: simplify time (s): "), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("0 changes tried, 0 kept"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("stopped early"), std::string::npos) << ss.str();
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const Plan p = loadPlan(path("plan.json"), problem);
  EXPECT_EQ(p.stats.length, p.stats.raw_length);  // nothing was tried
  EXPECT_EQ(plan(kData + "swap2.yaml --simplify-time -1"), 2) << out;
}

// The plan file records the sast version and every parameter of the run, the flags' values
// (defaults or not) under the parameter structs' field names.
TEST_F(PlanCli, ThePlanFileRecordsTheVersionAndEveryParameterOfTheRun) {
  const std::string plan_file = path("plan.json");
  ASSERT_EQ(plan(kData +
                 "swap2.yaml --seed 3 --threads 1 --timeout 90 --simplify-time 45 "
                 "--velocity-scale 0.5 --gripper-time 0.25 -o " +
                 plan_file),
            0)
      << out;
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const Plan p = loadPlan(plan_file, problem);
  const ValidationResult verdict = validatePlan(problem, p);
  ASSERT_TRUE(verdict.valid) << verdict.message;
  EXPECT_EQ(p.sast_version, SAST_VERSION);
  EXPECT_EQ(p.seed, 3u);

  SastParams search;
  search.time_limit = 90;
  SimplifyParams simplify;
  simplify.motion = search.motion;
  simplify.time_limit = 45;
  TimingParams timing;
  timing.velocity_scale = 0.5;
  timing.gripper_time = 0.25;
  RunParameters expected = runParameters(search);
  for (const RunParameters& more : {runParameters(simplify), runParameters(timing)})
    expected.insert(expected.end(), more.begin(), more.end());
  EXPECT_EQ(p.parameters, expected);
  const std::map<std::string, ParameterValue> m(p.parameters.begin(), p.parameters.end());
  EXPECT_EQ(m.at("time_limit"), ParameterValue(90.0));
  EXPECT_EQ(m.at("sampler.threads"), ParameterValue(std::int64_t{1}));
  EXPECT_EQ(m.at("simplify.time_limit"), ParameterValue(45.0));
  EXPECT_EQ(m.at("timing.velocity_scale"), ParameterValue(0.5));
  EXPECT_EQ(m.at("timing.acceleration_scale"), ParameterValue(1.0));
  EXPECT_EQ(m.at("timing.gripper_time"), ParameterValue(0.25));
  EXPECT_EQ(m.at("motion_checks"), ParameterValue(true));

  // --no-simplify: no simplification parameters; the flags that set enumerations by name.
  ASSERT_EQ(
      plan(kData + "swap2.yaml --seed 3 --threads 1 --no-simplify --exact-checks --generic-ik -o " +
           plan_file),
      0)
      << out;
  const Plan raw = loadPlan(plan_file, problem);
  const ValidationResult raw_verdict = validatePlan(problem, raw);
  ASSERT_TRUE(raw_verdict.valid) << raw_verdict.message;
  const std::map<std::string, ParameterValue> r(raw.parameters.begin(), raw.parameters.end());
  EXPECT_EQ(r.at("motion.collision_model"), ParameterValue(std::string("exact")));
  EXPECT_EQ(r.at("motion.robot.closed_form_ik"), ParameterValue(false));
  EXPECT_EQ(r.at("timing.velocity_scale"), ParameterValue(1.0));
  EXPECT_EQ(r.count("simplify.time_limit"), 0u);
  EXPECT_EQ(r.size(), runParameters(SastParams{}).size() + runParameters(TimingParams{}).size());
}

TEST_F(PlanCli, SetChangesAnyParameterByItsPlanFileKey) {
  const std::string plan_file = path("plan.json");
  ASSERT_EQ(plan(kData +
                 "swap2.yaml --seed 3 --set motion.transit_timeout=2 --set "
                 "sampler.orientation=uniform --set simplify.attempts=3 --set "
                 "timing.gripper_time=0.3 --set simplify.motion.shortcut=false -o " +
                 plan_file),
            0)
      << out << stderrText();
  const Problem problem = loadProblem(kData + "swap2.yaml");
  const Plan p = loadPlan(plan_file, problem);
  const ValidationResult verdict = validatePlan(problem, p);
  ASSERT_TRUE(verdict.valid) << verdict.message;
  const std::map<std::string, ParameterValue> m(p.parameters.begin(), p.parameters.end());
  EXPECT_EQ(m.at("motion.transit_timeout"), ParameterValue(2.0));
  EXPECT_EQ(m.at("simplify.motion.transit_timeout"), ParameterValue(2.0));  // the search's
  EXPECT_EQ(m.at("sampler.orientation"), ParameterValue(std::string("uniform")));
  EXPECT_EQ(m.at("simplify.attempts"), ParameterValue(std::int64_t{3}));
  EXPECT_EQ(m.at("simplify.motion.shortcut"), ParameterValue(false));
  EXPECT_EQ(m.at("motion.shortcut"), ParameterValue(true));
  EXPECT_EQ(m.at("timing.gripper_time"), ParameterValue(0.3));

  // An unknown key, a value out of range or not of its kind: exit 2 naming the key, no plan.
  fs::remove(plan_file);
  for (const auto& [set, says] : std::vector<std::pair<std::string, std::string>>{
           {"motion.nothing=1", "motion.nothing: no such parameter"},
           {"sampler.threads=0", "sampler.threads: 0 is outside the valid range [1, 64]"},
           {"motion.shortcut=maybe", "motion.shortcut: 'maybe' is not true, false, 1 or 0"},
           {"time_limit", "'time_limit' is not KEY=VALUE"}}) {
    EXPECT_EQ(plan(kData + "swap2.yaml --set " + set + " -o " + plan_file), 2) << set;
    EXPECT_NE(stderrText().find(says), std::string::npos) << stderrText();
    EXPECT_FALSE(fs::exists(plan_file));
  }
}

TEST_F(PlanCli, ParamsListsEveryKeyWithItsDefaultAndRange) {
  const std::string out_file = path("params.txt");
  ASSERT_EQ(std::system((std::string(SAST_EXECUTABLE) + " params >" + out_file).c_str()), 0);
  std::stringstream ss;
  ss << std::ifstream(out_file).rdbuf();
  const std::string text = ss.str();
  for (const auto& [key, value] : runParameters(SastParams{}))
    EXPECT_NE(text.find(key + "\n"), std::string::npos) << key;
  EXPECT_NE(text.find("simplify.aside_draws\n"), std::string::npos);
  EXPECT_NE(text.find("timing.velocity_scale\n"), std::string::npos);
  EXPECT_NE(text.find("default 300, valid: [0.001, 1e+06] s"), std::string::npos) << text;
}

TEST_F(PlanCli, JsonSummarisesTheRunAndQuietKeepsStderrEmpty) {
  const std::string plan_file = path("plan.json");
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 1 --threads 1 --json -q -o " + plan_file), 0) << out;
  EXPECT_EQ(stderrText(), "") << "-q: no profile lines";
  const nlohmann::json j = nlohmann::json::parse(out);
  const Plan p = loadPlan(plan_file, loadProblem(kData + "swap2.yaml"));
  EXPECT_EQ(j.at("problem"), "swap2");
  EXPECT_EQ(j.at("format"), "sast-plan-summary/1.0");
  EXPECT_EQ(j.at("sast_version"), SAST_VERSION);
  EXPECT_EQ(j.at("status"), "solved");
  EXPECT_EQ(j.at("reason"), "");
  EXPECT_EQ(j.at("seed"), 1);
  EXPECT_EQ(j.at("length"), p.steps.size());
  EXPECT_EQ(j.at("raw_length"), p.stats.raw_length);
  // The time the timed plan takes to execute: when its last event (the last opening) ends.
  EXPECT_GT(j.at("duration").get<double>(), 0.0);
  EXPECT_EQ(j.at("duration").get<double>(), duration(p.timing));
  EXPECT_EQ(j.at("duration").get<double>(), p.timing.back().open.end);
  EXPECT_EQ(j.at("nodes"), p.stats.nodes);
  EXPECT_EQ(j.at("plan_file"), plan_file);
  EXPECT_TRUE(j.at("html_file").is_null());
  EXPECT_EQ(j.at("motion_checks"), true);
  EXPECT_GT(j.at("profile").at("count").at("edges").get<int>(), 0);
  EXPECT_GE(j.at("profile").at("time").at("motion").get<double>(), 0.0);
  for (const auto& [key, value] : j.at("profile").at("time").items())
    EXPECT_EQ(key.find(' '), std::string::npos) << key;
  EXPECT_GE(j.at("profile").at("time").at("sample_wait").get<double>(), 0.0);

  // Unsolved: the status and the reason, no plan file, exit 3.
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 1 --timeout 0.001 --json -o " + path("none.json")), 3)
      << out;
  const nlohmann::json none = nlohmann::json::parse(out);
  EXPECT_EQ(none.at("status"), "timeout");
  EXPECT_TRUE(none.at("length").is_null());
  EXPECT_TRUE(none.at("duration").is_null());
  EXPECT_TRUE(none.at("plan_file").is_null());
  EXPECT_FALSE(fs::exists(path("none.json")));
}

TEST_F(PlanCli, VerbosityAndProgressLinesOnStderr) {
  // Not a terminal: progress lines at the interval asked for; -vv: OMPL's messages too.
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 1 --threads 1 -vv --progress-interval 0.01"), 0) << out;
  const std::string err = stderrText();
  EXPECT_NE(err.find("progress: "), std::string::npos) << err;
  EXPECT_NE(err.find("ompl: "), std::string::npos) << err;
  EXPECT_NE(err.find("profile: "), std::string::npos) << err;
  EXPECT_EQ(out.rfind("solved swap2", 0), 0u) << out;
  // The default: the profile, no library detail, no progress line in a run this short.
  ASSERT_EQ(plan(kData + "swap2.yaml --seed 1 --threads 1"), 0) << out;
  EXPECT_EQ(stderrText().find("ompl: "), std::string::npos) << stderrText();
  EXPECT_NE(stderrText().find("profile: "), std::string::npos) << stderrText();
  EXPECT_EQ(plan(kData + "swap2.yaml -q -v"), 2) << "-q and -v exclude each other";
  EXPECT_EQ(plan(kData + "swap2.yaml --progress-interval 0"), 2);
}

// Ctrl-C once the search has ended (its profile line is printed then) stops the
// simplification: the shortest plan found so far is written, whole and valid (replay included).
// rotate seed 3: the search ends after seconds, the simplification takes seconds more (Stable()
// of pyramids), so that the interrupt arrives during it.
TEST_F(PlanCli, CtrlCDuringSimplificationWritesTheBestPlanSoFar) {
  const std::string exe = std::string("'") + SAST_EXECUTABLE + "'";
  const std::string problem_file = path("rotate.yaml"), plan_file = path("plan.json");
  const std::string err = path("stderr.txt");
  ASSERT_EQ(std::system((exe + " generate rotate --seed 3 -o '" + problem_file + "'").c_str()), 0);
  const std::string cmd = exe + " plan '" + problem_file + "' --seed 3 --threads 1 -o '" +
                          plan_file + "' >'" + path("stdout.txt") + "' 2>'" + err +
                          "' & pid=$!; while kill -0 $pid 2>/dev/null && ! grep -q "
                          "'^profile: time' '" +
                          err + "'; do sleep 0.02; done; kill -INT $pid; wait $pid";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  ASSERT_EQ(WEXITSTATUS(raw), 0) << ss.str();
  EXPECT_NE(ss.str().find("stopped early"), std::string::npos) << ss.str();
  const Problem problem = loadProblem(problem_file);
  const Plan p = loadPlan(plan_file, problem);
  EXPECT_TRUE(p.solved);
  EXPECT_EQ(p.stats.length, static_cast<int>(p.steps.size()));
  EXPECT_LE(p.stats.length, p.stats.raw_length);
  const ValidationResult v = validatePlan(problem, p);
  EXPECT_TRUE(v.valid) << v.message;
}

// Interrupted, timed out and failed runs exit with statuses of their own (docs/formats.md):
// Ctrl-C during the search of a goal beyond the arm's reach exits 130 (3 is the time limit's).
TEST_F(PlanCli, CtrlCDuringTheSearchExits130) {
  Problem::Data d = loadProblem(kData + "swap2.yaml").data();
  d.obstacles[0].shape.size = {1.6, 1.0, 0.1};
  d.obstacles[0].pose = poseFromXyzRpy({1.0, 0, -0.05}, {0, 0, 0});
  d.goal[1] = poseFromXyzRpy({1.3, 0, 0.025}, {0, 0, 0});
  saveProblem(Problem(d), path("unreachable.yaml"));
  const std::string cmd = std::string("'") + SAST_EXECUTABLE + "' plan '" +
                          path("unreachable.yaml") + "' --timeout 60 --json -o '" +
                          path("plan.json") + "' >'" + path("stdout.txt") +
                          "' 2>/dev/null & pid=$!; sleep 1; kill -INT $pid; wait $pid";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  std::stringstream ss;
  ss << std::ifstream(path("stdout.txt")).rdbuf();
  EXPECT_EQ(nlohmann::json::parse(ss.str()).at("status"), "interrupted") << ss.str();
  EXPECT_FALSE(fs::exists(path("plan.json")));
}

TEST_F(PlanCli, InvalidStartExitsOneWithoutAPlan) {
  Problem::Data d = loadProblem(kData + "swap2.yaml").data();
  d.start[1] = poseFromXyzRpy({0.52, -0.1, 0.025}, {0, 0, 0});
  saveProblem(Problem(d), path("bad_start.yaml"));
  EXPECT_EQ(
      plan(path("bad_start.yaml") + " -o " + path("plan.json") + " --html " + path("plan.html")), 1)
      << out;
  EXPECT_NE(out.find("invalid start"), std::string::npos) << out;
  EXPECT_NE(out.find("intersect"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("plan.json")));
  EXPECT_FALSE(fs::exists(path("plan.html")));
}

TEST_F(PlanCli, MalformedInputExitsTwo) {
  std::ofstream(path("broken.yaml")) << "name: [unclosed\n";
  EXPECT_EQ(plan(path("broken.yaml")), 2);
  EXPECT_EQ(plan(path("missing.yaml")), 2);
  EXPECT_EQ(plan(kData + "swap2.yaml --timeout -1"), 2);
  EXPECT_EQ(plan(kData + "swap2.yaml --threads 0"), 2);
  // Issue 15: every option is validated; outputs before the search starts.
  for (const std::string& bad :
       {std::string("--seed -1"), std::string("--seed 18446744073709551616"),
        std::string("--threads 100000"), std::string("--timeout inf"),
        std::string("--timeout 1e300"), "-o " + path("no-dir/plan.json"),
        "-o " + path("ok.json") + " --html " + path("no-dir/x.html"), "--html " + dir_.string()}) {
    EXPECT_EQ(plan(kData + "swap2.yaml " + bad), 2) << bad;
    EXPECT_EQ(out, "") << bad;  // nothing solved
    EXPECT_FALSE(fs::exists(path("ok.json"))) << bad;
  }
}

TEST_F(PlanCli, NoPlanWithinTheTimeLimitExitsThreeWithoutAPlan) {
  Problem::Data d = loadProblem(kData + "swap2.yaml").data();
  d.obstacles[0].shape.size = {1.6, 1.0, 0.1};  // x from 0.2 to 1.8
  d.obstacles[0].pose.translation().x() = 1.0;
  d.goal[1] = poseFromXyzRpy({1.3, 0.0, 0.025}, {0, 0, 0});  // beyond the Panda's reach
  saveProblem(Problem(d), path("unreachable.yaml"));
  EXPECT_EQ(plan(path("unreachable.yaml") + " --seed 1 --timeout 2 -o " + path("plan.json")), 3)
      << out;
  EXPECT_NE(out.find("no plan"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("plan.json")));
}

}  // namespace
}  // namespace sast
