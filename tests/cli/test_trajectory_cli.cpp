// SPDX-License-Identifier: BSD-3-Clause
// `sast plan` writes timed plans, `sast validate` judges their timing, `sast trajectory` exports
// them (and times untimed ones), as a user runs them: exit statuses, one-line errors, no output
// file on error.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_sast.h"

namespace sast {
namespace {

using test::readText;
const std::string kData = std::string(SAST_TEST_DATA) + "/";

class TrajectoryCli : public test::CliTest {
 protected:
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  /// swap2 planned with seed 1 into plan.json (timed by `sast plan`).
  std::string planned() {
    const std::string plan = file("plan.json");
    const test::CliResult r =
        sast("plan " + kData + "planner/swap2.yaml --seed 1 --threads 1 -o " + plan);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(" s to execute"), std::string::npos) << r.out;
    return plan;
  }
};

TEST_F(TrajectoryCli, PlanIsTimedValidAndExported) {
  const std::string plan = planned();
  const nlohmann::json doc = nlohmann::json::parse(readText(plan));
  EXPECT_EQ(doc["format"], "sast-plan/1.1");
  EXPECT_EQ(doc["timing"].size(), doc["steps"].size());
  test::CliResult r = sast("validate " + kData + "planner/swap2.yaml " + plan);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "valid: " + std::to_string(doc["steps"].size()) + " steps, timed\n");

  r = sast("trajectory " + kData + "planner/swap2.yaml " + plan + " --format ros-json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json message = nlohmann::json::parse(r.out);
  EXPECT_EQ(message["joint_names"], doc["joint_names"]);
  EXPECT_EQ(message["header"]["frame_id"], "");
  double last = -1;
  for (const auto& p : message["points"]) {
    const double t = p["time_from_start"]["sec"].get<double>() +
                     1e-9 * p["time_from_start"]["nanosec"].get<double>();
    EXPECT_GT(t, last);  // strictly increasing, as a controller requires
    last = t;
    EXPECT_EQ(p["positions"].size(), 7u);
    EXPECT_EQ(p["effort"].size(), 0u);
  }
  EXPECT_NEAR(last, doc["timing"].back()["open"]["end"].get<double>(), 1e-9);

  const std::string csv = file("t.csv");
  r = sast("trajectory " + kData + "planner/swap2.yaml " + plan +
           " --format csv --period 0.01 -o " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = readText(csv);
  EXPECT_EQ(text.rfind("time,panda_joint1,", 0), 0u);
  EXPECT_NE(text.find(",panda_joint7_acceleration,gripper\n"), std::string::npos);
  const long rows = std::count(text.begin(), text.end(), '\n') - 1;
  EXPECT_NEAR(static_cast<double>(rows), last / 0.01 + 1, 1.0);

  r = sast("trajectory " + kData + "planner/swap2.yaml " + plan);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("header:\n  stamp: {sec: 0, nanosec: 0}\n", 0), 0u) << r.out.substr(0, 80);
}

TEST_F(TrajectoryCli, CorruptedTimingIsInvalid) {
  const std::string plan = planned();
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(readText(plan));
  doc["timing"][1]["transit"][1]["v"][0] = 50.0;
  std::ofstream(file("bad.json")) << doc.dump();
  const test::CliResult r = sast("validate " + kData + "planner/swap2.yaml " + file("bad.json"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("invalid: timing: step 1 transit point 1: panda_joint1 moves at 50", 0), 0u)
      << r.out;
}

// A "sast-plan/1" file has no timing: `sast trajectory` times it with the timing options.
TEST_F(TrajectoryCli, TimesAnUntimedPlan) {
  const std::string plan = kData + "two_cubes_plan.json";
  const test::CliResult fast =
      sast("trajectory " + kData + "two_cubes.yaml " + plan + " --format ros-json");
  ASSERT_EQ(fast.status, 0) << fast.err;
  const test::CliResult slow = sast("trajectory " + kData + "two_cubes.yaml " + plan +
                                    " --format ros-json --velocity-scale 0.5 --gripper-time 2");
  ASSERT_EQ(slow.status, 0) << slow.err;
  const auto end = [](const std::string& out) {
    const nlohmann::json message = nlohmann::json::parse(out);
    const nlohmann::json& t = message["points"].back()["time_from_start"];
    return t["sec"].get<double>() + 1e-9 * t["nanosec"].get<double>();
  };
  EXPECT_GT(end(slow.out), end(fast.out) + 2);
}

TEST_F(TrajectoryCli, BadArgumentsAreOneLineErrors) {
  const std::string args =
      "trajectory " + kData + "two_cubes.yaml " + kData + "two_cubes_plan.json";
  const std::string out = " -o " + file("out.yaml");
  for (const auto& [flags, what] : std::vector<std::pair<std::string, std::string>>{
           {"--format xml", "xml"},
           {"--period -1", "--period"},
           {"--period 0.00001", "period"},
           {"--velocity-scale 0", "--velocity-scale"},
           {"--acceleration-scale 2", "--acceleration-scale"},
           {"--gripper-time -1", "--gripper-time"},
           {"--gripper-time x", "--gripper-time"}}) {
    const test::CliResult r = sast(args + " " + flags + out);
    EXPECT_EQ(r.status, 2) << flags;
    EXPECT_NE(r.err.find(what), std::string::npos) << flags << ": " << r.err;
    EXPECT_EQ(
        r.err.rfind("error: ", 0) == 0 || r.err.find("\nRun with --help") != std::string::npos,
        true)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(file("out.yaml"))) << flags;
  }
  const test::CliResult r = sast("plan " + kData + "planner/swap2.yaml --velocity-scale 1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--velocity-scale"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sast
