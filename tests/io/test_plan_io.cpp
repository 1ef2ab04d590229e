// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sast/core/error.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"

namespace sast {
namespace {

using Json = nlohmann::ordered_json;

const Problem& problem() {
  static const Problem p = loadProblem(std::string(SAST_TEST_DATA) + "/two_cubes.yaml");
  return p;
}

JointVector q(double offset) {
  JointVector v(7);
  v << 0.1 + offset, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return v;
}

/// A three-step plan with distinct values everywhere (its motions need not be feasible).
Plan samplePlan() {
  Plan plan;
  plan.problem = problem().name();
  plan.solved = true;
  plan.seed = 18446744073709551615ull;  // the largest seed must survive the round trip
  plan.joint_names = {"j1", "j2", "j3", "j4", "j5", "j6", "j7"};
  plan.stats = {3.25, 0.5, 4, 3, 17, 512, 190};
  Arrangement a1 = problem().start();
  a1[0] = poseFromXyzRpy({0.6, -0.1, 0.025}, {0, 0, 0.4});
  Arrangement a2 = a1;
  a2[1] = problem().goal()[1];
  plan.arrangements = {problem().start(), a1, a2, problem().goal()};
  const Pose top_down = poseFromXyzRpy({0, 0, 0}, {M_PI, 0, 1e-3});
  plan.steps.push_back({0, top_down, {q(0), q(0.1)}, {q(0.1), q(0.2), q(0.3)}});
  plan.steps.push_back({1, top_down, {q(0.3)}, {q(0.3), q(0.4)}});
  plan.steps.push_back({0, top_down, {q(0.4), q(0.5)}, {q(0.5), q(0.6)}});
  plan.sast_version = "9.8.7";
  plan.parameters = {
      {"time_limit", 60.0}, {"motion_checks", true}, {"sampler.orientation", "resting"}};
  // Timing with distinct values (not a feasible one: the validator's tests judge those).
  double t = 0;
  const auto timed = [&](const JointPath& path) {
    TimedPath points;
    for (const JointVector& w : path) points.push_back({t += 0.25, w, w * 0.5, w * -0.25});
    return points;
  };
  for (const PlanStep& s : plan.steps) {
    StepTiming st;
    st.transit = timed(s.transit);
    st.close = {t, t + 0.5, 0.05};
    t += 0.5;
    st.transfer = timed(s.transfer);
    st.open = {t, t + 0.5, 0.08};
    t += 0.5;
    plan.timing.push_back(st);
  }
  return plan;
}

void expectSamePlan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.problem, b.problem);
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.joint_names, b.joint_names);
  EXPECT_EQ(a.stats.solve_time, b.stats.solve_time);
  EXPECT_EQ(a.stats.simplify_time, b.stats.simplify_time);
  EXPECT_EQ(a.stats.raw_length, b.stats.raw_length);
  EXPECT_EQ(a.stats.length, b.stats.length);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.stability_checks, b.stats.stability_checks);
  EXPECT_EQ(a.stats.motion_plans, b.stats.motion_plans);
  ASSERT_EQ(a.arrangements.size(), b.arrangements.size());
  for (std::size_t k = 0; k < a.arrangements.size(); ++k)
    EXPECT_TRUE(approxEqual(a.arrangements[k], b.arrangements[k], 1e-12)) << k;
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(a.steps[k].object, b.steps[k].object);
    EXPECT_TRUE(approxEqual(a.steps[k].grasp, b.steps[k].grasp, 1e-12));
    EXPECT_EQ(a.steps[k].transit, b.steps[k].transit);
    EXPECT_EQ(a.steps[k].transfer, b.steps[k].transfer);
  }
  EXPECT_EQ(a.sast_version, b.sast_version);
  EXPECT_EQ(a.parameters, b.parameters);
  ASSERT_EQ(a.timing.size(), b.timing.size());
  for (std::size_t k = 0; k < a.timing.size(); ++k) {
    const StepTiming &x = a.timing[k], &y = b.timing[k];
    for (const auto& [p, r] : {std::pair(&x.transit, &y.transit), {&x.transfer, &y.transfer}}) {
      ASSERT_EQ(p->size(), r->size());
      for (std::size_t i = 0; i < p->size(); ++i) {
        EXPECT_EQ((*p)[i].time, (*r)[i].time);
        EXPECT_EQ((*p)[i].position, (*r)[i].position);
        EXPECT_EQ((*p)[i].velocity, (*r)[i].velocity);
        EXPECT_EQ((*p)[i].acceleration, (*r)[i].acceleration);
      }
    }
    for (const auto& [e, f] : {std::pair(x.close, y.close), {x.open, y.open}}) {
      EXPECT_EQ(e.start, f.start);
      EXPECT_EQ(e.end, f.end);
      EXPECT_EQ(e.width, f.width);
    }
  }
}

TEST(PlanIo, RoundTripKeepsEverything) {
  const Plan plan = samplePlan();
  const std::string text = planToJson(plan, problem());
  expectSamePlan(plan, parsePlan(text, "p.json", problem()));
}

TEST(PlanIo, WritesTheDocumentedFormat) {
  const Json doc = Json::parse(planToJson(samplePlan(), problem()));
  EXPECT_EQ(doc["format"], "sast-plan/1.1");
  EXPECT_EQ(doc["sast_version"], "9.8.7");
  EXPECT_EQ(doc["parameters"]["sampler.orientation"], "resting");
  EXPECT_EQ(doc["parameters"]["motion_checks"], true);
  EXPECT_EQ(doc["timing"].size(), 3u);
  EXPECT_EQ(doc["timing"][0]["transit"][1]["t"], 0.5);
  EXPECT_EQ(doc["timing"][0]["close"]["width"], 0.05);
  EXPECT_EQ(doc["timing"][0]["transfer"][0]["q"].size(), 7u);
  EXPECT_EQ(doc["problem"], "two-cubes");
  EXPECT_EQ(doc["steps"][1]["object"], "can");
  EXPECT_EQ(doc["steps"][0]["transfer"].size(), 3u);
  EXPECT_EQ(doc["stats"]["stability_checks"], 512);
  // Arrangements are keyed by object name, poses as xyz + quat in (x, y, z, w) order.
  const Json& can = doc["arrangements"][0]["can"];
  EXPECT_DOUBLE_EQ(can["xyz"][1].get<double>(), 0.2);
  EXPECT_NEAR(can["quat"][2].get<double>(), 0.3826834, 1e-6);
  EXPECT_NEAR(can["quat"][3].get<double>(), 0.9238795, 1e-6);
}

TEST(PlanIo, SavesAtomicallyAndLoads) {
  const auto dir = std::filesystem::temp_directory_path() / "sast_test_plan_io";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plan.json").string();
  savePlan(samplePlan(), problem(), path);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1)
      << "no temporary file left beside it";
  expectSamePlan(samplePlan(), loadPlan(path, problem()));
  std::filesystem::remove_all(dir);
}

TEST(PlanIo, MissingFileNamesIt) {
  try {
    loadPlan("/nonexistent/plan.json", problem());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/plan.json: cannot open"), std::string::npos);
  }
}

/// Parses `text`, expecting InputError "bad.json: KEY...: ...WHAT..." on one line.
void expectError(const std::string& text, const std::string& key, const std::string& what) {
  std::string msg;
  try {
    parsePlan(text, "bad.json", problem());
  } catch (const InputError& e) {
    msg = e.what();
  }
  ASSERT_FALSE(msg.empty()) << "expected an error about " << key;
  EXPECT_EQ(msg.rfind("bad.json: " + key + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

/// The sample plan's JSON with `edit` applied.
std::string edited(const std::function<void(Json&)>& edit) {
  Json doc = Json::parse(planToJson(samplePlan(), problem()));
  edit(doc);
  return doc.dump();
}

TEST(PlanIo, RejectsMalformedJson) {
  std::string text = planToJson(samplePlan(), problem());
  expectError(text.substr(0, text.size() / 2), "(top level)", "malformed JSON");
  expectError("", "(top level)", "malformed JSON");
  expectError("[1, 2]", "(top level)", "expected an object");
  // Neither NaN nor a number that overflows to infinity gets in.
  expectError(edited([](Json&) {}).replace(0, 1, "{\"x\": NaN, "), "(top level)", "malformed");
  std::string huge = edited([](Json& d) { d["stats"]["solve_time"] = 1.5; });
  huge.replace(huge.find("\"solve_time\":1.5"), 16, "\"solve_time\":1e999");
  expectError(huge, "(top level)", "number overflow");
  // A key given twice is an error, not the last one winning.
  std::string twice = planToJson(samplePlan(), problem());
  twice.replace(twice.find("\"solved\": true"), 14, "\"solved\": true, \"solved\": false");
  expectError(twice, "(top level)", "key 'solved' given twice");
}

TEST(PlanIo, RejectsUnknownAndMissingKeys) {
  expectError(edited([](Json& d) { d["extra"] = 1; }), "extra", "unknown key");
  expectError(edited([](Json& d) { d.erase("seed"); }), "seed", "missing required key");
  expectError(edited([](Json& d) { d["stats"].erase("nodes"); }), "stats.nodes", "missing");
  expectError(edited([](Json& d) { d["steps"][1]["speed"] = 2; }), "steps[1].speed", "unknown");
  expectError(edited([](Json& d) { d["steps"][2].erase("transfer"); }), "steps[2].transfer",
              "missing");
  expectError(edited([](Json& d) {
                d["steps"][0]["grasp"]["rpy"] = {0, 0, 0};
              }),
              "steps[0].grasp.rpy", "unknown key");
  expectError(edited([](Json& d) { d["arrangements"][1]["c0"].erase("quat"); }),
              "arrangements[1].c0.quat", "missing");
}

TEST(PlanIo, RejectsWrongTypes) {
  expectError(edited([](Json& d) { d["format"] = "sast-plan/2"; }), "format", "unsupported");
  expectError(edited([](Json& d) { d["solved"] = 1; }), "solved", "true or false");
  expectError(edited([](Json& d) { d["seed"] = -3; }), "seed", "non-negative integer");
  expectError(edited([](Json& d) { d["stats"]["nodes"] = 2.5; }), "stats.nodes", "integer");
  expectError(edited([](Json& d) { d["problem"] = nullptr; }), "problem", "expected a string");
  expectError(edited([](Json& d) { d["steps"][0]["transit"][1][3] = "x"; }),
              "steps[0].transit[1][3]", "expected a number");
  expectError(edited([](Json& d) { d["steps"][0]["transit"][1][3] = nullptr; }),
              "steps[0].transit[1][3]", "expected a number");
  expectError(edited([](Json& d) { d["steps"] = Json::object(); }), "steps", "expected an array");
  expectError(edited([](Json& d) {
                d["arrangements"][0]["can"]["xyz"] = {1, 2};
              }),
              "arrangements[0].can.xyz", "expected 3 numbers");
  expectError(edited([](Json& d) {
                d["steps"][1]["grasp"]["quat"] = {0, 0, 0, 0};
              }),
              "steps[1].grasp.quat", "norm");
}

TEST(PlanIo, RejectsUnknownObjects) {
  expectError(edited([](Json& d) { d["steps"][1]["object"] = "c9"; }), "steps[1].object",
              "no object named 'c9'");
  expectError(edited([](Json& d) { d["arrangements"][2]["c9"] = d["arrangements"][2]["c0"]; }),
              "arrangements[2].c9", "no object named 'c9'");
  expectError(edited([](Json& d) { d["arrangements"][2].erase("can"); }), "arrangements[2].can",
              "object has no pose");
}

TEST(PlanIo, RejectsWrongJointVectorSizes) {
  expectError(edited([](Json& d) { d["steps"][2]["transfer"][0].push_back(0.0); }),
              "steps[2].transfer[0]", "expected 7 numbers, got 8");
  expectError(edited([](Json& d) { d["steps"][0]["transit"][0].erase(0); }), "steps[0].transit[0]",
              "expected 7 numbers, got 6");
  expectError(edited([](Json& d) { d["joint_names"].erase(0); }), "joint_names",
              "expected 7 joint names, got 6");
}

TEST(PlanIo, RejectsArrangementCountMismatch) {
  expectError(edited([](Json& d) { d["arrangements"].erase(3); }), "arrangements",
              "one more arrangement than steps");
  expectError(edited([](Json& d) { d["steps"].erase(0); }), "arrangements",
              "one more arrangement than steps");
}

// Issue 15: values that the plan loader used to take, and what they did.
TEST(PlanIo, RejectsValuesOutsideTheirRanges) {
  // A quaternion whose norm overflows used to be read as the identity (a plan 120 degrees off
  // its start then validated).
  expectError(edited([](Json& d) {
                d["arrangements"][0]["c0"]["quat"] = {0, 1e200, 0, 1e200};
              }),
              "arrangements[0].c0.quat", "quaternion norm inf is outside the valid range");
  expectError(edited([](Json& d) {
                d["steps"][0]["grasp"]["quat"] = {0, 0, 0, 1e-9};
              }),
              "steps[0].grasp.quat", "cannot be normalised");
  expectError(edited([](Json& d) {
                d["arrangements"][1]["can"]["xyz"] = {0.5, 0, 1e300};
              }),
              "arrangements[1].can.xyz", "1e+300 is outside the valid range [-100, 100] m");
  expectError(edited([](Json& d) { d["steps"][1]["transfer"][0][3] = -1e9; }),
              "steps[1].transfer[0]", "outside the valid range [-100, 100]");
  expectError(edited([](Json& d) { d["stats"]["nodes"] = 4294967296ull; }), "stats.nodes",
              "must be at most 2147483647");
  expectError(edited([](Json& d) { d["stats"]["solve_time"] = -1; }), "stats.solve_time",
              "must not be negative");
}

// A plan nested 10^6 deep crashed `sast validate` (stack overflow): the depth is bounded.
TEST(PlanIo, RejectsDeepNesting) {
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  const std::string text = edited([](Json&) {}).replace(1, 0, "\"x\": " + deep + ", ");
  expectError(text, "(top level)", "malformed JSON: nested deeper than 32 levels");
  expectError(std::string(40, '[') + std::string(40, ']'), "(top level)", "nested deeper");
}

TEST(PlanIo, LongNamesAreShortenedInMessages) {
  const std::string name(100000, 'n');
  std::string msg;
  try {
    parsePlan(edited([&](Json& d) { d["steps"][0]["object"] = name; }), name + ".json", problem());
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_LT(msg.size(), 300u) << msg;
  EXPECT_NE(msg.find("nnn...nnn"), std::string::npos) << msg;
  EXPECT_NE(msg.find("steps[0].object: no object named"), std::string::npos) << msg;
}

// "sast-plan/1" files (before timing, version and parameters) load as they did, without them;
// the keys added in 1.1 are unknown in such a file.
TEST(PlanIo, ReadsFormatOneWithoutTheNewKeys) {
  const Plan old = loadPlan(std::string(SAST_TEST_DATA) + "/two_cubes_plan.json", problem());
  EXPECT_FALSE(old.steps.empty());
  EXPECT_TRUE(old.timing.empty());
  EXPECT_TRUE(old.parameters.empty());
  EXPECT_EQ(old.sast_version, "");
  const std::string one = edited([](Json& d) {
    d["format"] = "sast-plan/1";
    d.erase("timing");
    d.erase("parameters");
    d.erase("sast_version");
  });
  const Plan p = parsePlan(one, "one.json", problem());
  EXPECT_TRUE(p.timing.empty());
  EXPECT_EQ(p.sast_version, "");
  expectError(edited([](Json& d) { d["format"] = "sast-plan/1"; }), "sast_version", "unknown key");
  // An untimed 1.1 plan writes no timing key.
  Plan untimed = samplePlan();
  untimed.timing.clear();
  EXPECT_FALSE(Json::parse(planToJson(untimed, problem())).contains("timing"));
}

TEST(PlanIo, RejectsBadTiming) {
  expectError(edited([](Json& d) { d["timing"].erase(0); }), "timing", "one entry per step");
  expectError(edited([](Json& d) { d["timing"][0]["transit"] = Json::array(); }),
              "timing[0].transit", "at least one point");
  expectError(edited([](Json& d) { d["timing"][0]["transit"][0]["t"] = -1; }),
              "timing[0].transit[0].t", "negative");
  expectError(edited([](Json& d) { d["timing"][1]["transfer"][0]["v"].erase(0); }),
              "timing[1].transfer[0].v", "expected 7 numbers");
  expectError(edited([](Json& d) { d["timing"][0]["transfer"][1]["a"][2] = 1e7; }),
              "timing[0].transfer[1].a", "outside the valid range");
  expectError(edited([](Json& d) { d["timing"][0]["close"].erase("width"); }),
              "timing[0].close.width", "missing");
  expectError(edited([](Json& d) { d["timing"][2]["open"]["speed"] = 1; }), "timing[2].open.speed",
              "unknown key");
  expectError(edited([](Json& d) { d["parameters"]["seeds"] = Json::array(); }), "parameters.seeds",
              "expected a number, true, false or a string");
  expectError(edited([](Json& d) { d["sast_version"] = 1; }), "sast_version", "expected a string");
}

}  // namespace
}  // namespace sast
