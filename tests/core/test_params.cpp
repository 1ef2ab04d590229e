// SPDX-License-Identifier: BSD-3-Clause
// Described<S> (core/params.h): every field of every parameter struct is described, every
// default is valid, every range end is accepted and a value just past it refused (by the
// library's checkParams() and by `--set`'s setParam()), and the text forms parse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <type_traits>

#include "sast/core/params.h"
#include "sast/experiments/benchmark.h"
#include "sast/io/html_view.h"
#include "sast/io/trajectory_io.h"
#include "sast/motion/trajectory.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/validate/validator.h"

namespace sast {
namespace {

template <class S>
void expectDescribed() {
  SCOPED_TRACE(Described<S>::name);
  EXPECT_EQ(describedFieldCount<S>(), fieldCount<S>())
      << Described<S>::name << " has a field that Described<" << Described<S>::name
      << "> does not list (or lists one twice)";
  EXPECT_NO_THROW(checkParams(S{}, "defaults"));
  std::set<std::string> keys;
  for (const ParamHelp& h : paramHelp<S>()) {
    EXPECT_TRUE(keys.insert(h.key).second) << h.key << " twice";
    EXPECT_STRNE(h.info.doc, "") << h.key << " has no doc";
  }
}

TEST(Described, EveryFieldOfEveryParameterStruct) {
  expectDescribed<RobotParams>();
  expectDescribed<MotionParams>();
  expectDescribed<SamplerParams>();
  expectDescribed<SastParams>();
  expectDescribed<SimplifyParams>();
  expectDescribed<TimingParams>();
  expectDescribed<ValidateParams>();
  expectDescribed<TrajectoryExportParams>();
  expectDescribed<BenchParams>();
  expectDescribed<HtmlViewParams>();
}

/// Every number of S at both ends of its range is valid, and just past either end (and NaN for
/// reals) refused, both when set directly (checkParams) and through setParam.
template <class S>
void expectRangeEnds() {
  for (const ParamHelp& h : paramHelp<S>()) {
    if (h.kind != "integer" && h.kind != "real") continue;
    SCOPED_TRACE(h.key);
    const ValueRange r = h.info.range;
    const bool integer = h.kind == "integer";
    for (const double end : {r.lo, r.hi}) {
      S s;
      char text[64];
      std::snprintf(text, sizeof text, integer ? "%.0f" : "%.17g", end);
      const std::string exact = integer && end > 9e18 ? "18446744073709551615" : text;  // 2^64-1
      EXPECT_NO_THROW(setParam(s, h.key, exact, "test")) << exact;
      EXPECT_NO_THROW(checkParams(s, "test")) << exact;
    }
    const double step = integer ? 1 : std::max(std::abs(r.lo), std::abs(r.hi)) * 1e-6 + 1e-12;
    for (const double past : {r.lo - step, r.hi + step}) {
      if (h.info.zero_allowed && past == 0) continue;
      if (integer && (past < 0 && h.key.find("seed") != std::string::npos)) continue;
      if (integer && past > 9e18) continue;  // past a uint64 seed: not representable
      S s;
      char text[64];
      std::snprintf(text, sizeof text, integer ? "%.0f" : "%.17g", past);
      EXPECT_THROW(setParam(s, h.key, text, "test"), InputError) << text;
    }
    if (!integer) {
      S s;
      EXPECT_THROW(setParam(s, h.key, "nan", "test"), InputError);
    }
  }
}

TEST(Described, RangeEndsAcceptedAndJustPastRefused) {
  expectRangeEnds<SastParams>();
  expectRangeEnds<SimplifyParams>();
  expectRangeEnds<TimingParams>();
  expectRangeEnds<ValidateParams>();
  expectRangeEnds<TrajectoryExportParams>();
  expectRangeEnds<BenchParams>();
  expectRangeEnds<HtmlViewParams>();
}

TEST(Described, CheckParamsNamesTheKeyTheValueAndTheRange) {
  SastParams p;
  p.motion.robot.ik_restarts = 0;
  try {
    checkParams(p, "search parameters");
    FAIL() << "ik_restarts = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "search parameters: motion.robot.ik_restarts: 0 is outside the valid range "
                 "[1, 10000]");
  }
  p = {};
  p.sampler.settle_time = std::nan("");
  EXPECT_THROW(checkParams(p, "x"), InputError);
  p = {};
  p.motion.transfer_clearance = 0;  // 0 switches it off
  EXPECT_NO_THROW(checkParams(p, "x"));
  p.motion.transfer_clearance = 1e-5;
  EXPECT_THROW(checkParams(p, "x"), InputError);
}

TEST(Described, SetParamParsesEachKind) {
  SastParams p;
  setParam(p, "motion.shortcut", "false", "--set");
  setParam(p, "motion.collision_model", "exact", "--set");
  setParam(p, "sampler.orientation", "uniform", "--set");
  setParam(p, "sampler.queue_size", "9", "--set");
  setParam(p, "time_limit", "2.5", "--set");
  setParam(p, "seed", "18446744073709551615", "--set");
  EXPECT_FALSE(p.motion.shortcut);
  EXPECT_EQ(p.motion.collision_model, CollisionModel::Exact);
  EXPECT_EQ(p.sampler.orientation, SampleOrientation::Uniform);
  EXPECT_EQ(p.sampler.queue_size, 9u);
  EXPECT_EQ(p.time_limit, 2.5);
  EXPECT_EQ(p.seed, ~std::uint64_t{0});
  EXPECT_THROW(setParam(p, "motion.nothing", "1", "--set"), InputError);
  EXPECT_THROW(setParam(p, "motion", "1", "--set"), InputError);  // a struct, not a value
  EXPECT_THROW(setParam(p, "motion.shortcut", "maybe", "--set"), InputError);
  EXPECT_THROW(setParam(p, "motion.collision_model", "Exact", "--set"), InputError);
  EXPECT_THROW(setParam(p, "sampler.threads", "2.5", "--set"), InputError);
  EXPECT_THROW(setParam(p, "sampler.threads", "99999999999999999999", "--set"), InputError);
  EXPECT_THROW(setParam(p, "seed", "-1", "--set"), InputError);
  EXPECT_THROW(setParam(p, "time_limit", "1s", "--set"), InputError);
  BenchParams b;
  setParam(b, "objects", "6,9,12", "--set");
  EXPECT_EQ(b.objects, (std::vector<int>{6, 9, 12}));
  EXPECT_THROW(setParam(b, "objects", "6,,9", "--set"), InputError);
  EXPECT_THROW(setParam(b, "objects", "6,1", "--set"), InputError);  // 1 is below 2
}

TEST(Described, RecordedKeysAreTheDottedFieldNames) {
  const RunParameters r = recordParams(SimplifyParams{}, "simplify.");
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front().first, "simplify.attempts");
  EXPECT_EQ(r.back().first, "simplify.motion.collision_model");
  EXPECT_EQ(r.back().second, ParameterValue(std::string("capsules")));
  for (const auto& [key, value] : recordParams(SastParams{})) EXPECT_NE(key, "seed");
}

}  // namespace
}  // namespace sast
