// SPDX-License-Identifier: BSD-3-Clause
// runParameters(): the keys of the plan file's `parameters` (the fields' names as the structs
// nest), their values and types; recordParameters() replaces and appends.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>

#include "sast/planner/parameters.h"

namespace sast {
namespace {

std::map<std::string, ParameterValue> byKey(const RunParameters& p) {
  std::map<std::string, ParameterValue> m(p.begin(), p.end());
  EXPECT_EQ(m.size(), p.size()) << "a key appears twice";
  return m;
}

TEST(RunParameters, EveryFieldByDottedKeyWithItsValueAndType) {
  SastParams search;
  search.time_limit = 42.5;
  search.motion.grasp_attempts = 7;
  search.motion.collision_model = CollisionModel::Exact;
  search.motion.shortcut = false;
  search.motion.robot.closed_form_ik = false;
  search.sampler.orientation = SampleOrientation::Uniform;
  search.sampler.queue_size = 9;
  search.sampler.search_samples = false;
  search.motion_checks = false;
  search.seed = 99;
  const RunParameters p = runParameters(search);
  const auto m = byKey(p);
  // time_limit, 14 motion fields and 14 of its robot's, 8 sampler fields, motion_checks,
  // move_attempts; not the seed.
  EXPECT_EQ(p.size(), 39u);
  EXPECT_EQ(p.front().first, "time_limit");
  EXPECT_EQ(m.at("time_limit"), ParameterValue(42.5));
  EXPECT_EQ(m.at("motion.resolution"), ParameterValue(MotionParams{}.resolution));
  EXPECT_EQ(m.at("motion.transfer_clearance"), ParameterValue(MotionParams{}.transfer_clearance));
  EXPECT_EQ(m.at("motion.grasp_attempts"), ParameterValue(std::int64_t{7}));
  EXPECT_EQ(m.at("motion.collision_model"), ParameterValue(std::string("exact")));
  EXPECT_EQ(m.at("motion.shortcut"), ParameterValue(false));
  EXPECT_EQ(m.at("motion.robot.closed_form_ik"), ParameterValue(false));
  EXPECT_EQ(m.at("motion.robot.ik_seed_table"), ParameterValue(std::int64_t{20000}));
  EXPECT_EQ(m.at("motion.robot.ik_self_motion_step"), ParameterValue(0.3));
  EXPECT_EQ(m.at("sampler.orientation"), ParameterValue(std::string("uniform")));
  EXPECT_EQ(m.at("sampler.queue_size"), ParameterValue(std::int64_t{9}));
  EXPECT_EQ(m.at("sampler.threads"), ParameterValue(std::int64_t{1}));
  EXPECT_EQ(m.at("sampler.search_samples"), ParameterValue(false));
  EXPECT_EQ(m.at("motion_checks"), ParameterValue(false));
  EXPECT_EQ(m.at("move_attempts"), ParameterValue(std::int64_t{1}));
  EXPECT_EQ(m.count("seed"), 0u);
  EXPECT_EQ(byKey(runParameters(SastParams{})).at("motion.collision_model"),
            ParameterValue(std::string("capsules")));

  SimplifyParams simplify;
  simplify.time_limit = 3;
  simplify.motion.resolution = 0.02;
  const auto s = byKey(runParameters(simplify));
  EXPECT_EQ(s.size(), 32u);
  EXPECT_EQ(s.at("simplify.attempts"), ParameterValue(std::int64_t{2}));
  EXPECT_EQ(s.at("simplify.time_limit"), ParameterValue(3.0));
  EXPECT_EQ(s.at("simplify.motion.resolution"), ParameterValue(0.02));

  TimingParams timing;
  timing.velocity_scale = 0.25;
  const RunParameters t = runParameters(timing);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], (std::pair<std::string, ParameterValue>("timing.velocity_scale", 0.25)));
  EXPECT_EQ(t[1].first, "timing.acceleration_scale");
  EXPECT_EQ(t[2].first, "timing.gripper_time");
}

TEST(RunParameters, RecordingReplacesKeysInPlaceAndAppendsNewOnes) {
  Plan plan;
  plan.parameters = {{"time_limit", 1.0}, {"timing.gripper_time", 0.5}, {"motion_checks", true}};
  recordParameters(plan, {{"timing.gripper_time", 0.25}, {"timing.velocity_scale", 0.5}});
  const RunParameters expected = {{"time_limit", 1.0},
                                  {"timing.gripper_time", 0.25},
                                  {"motion_checks", true},
                                  {"timing.velocity_scale", 0.5}};
  EXPECT_EQ(plan.parameters, expected);
}

}  // namespace
}  // namespace sast
