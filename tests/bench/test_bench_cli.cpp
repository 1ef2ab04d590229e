// SPDX-License-Identifier: BSD-3-Clause
// `sast bench` run as a user runs it: a tiny benchmark whose log OMPL's own
// ompl_benchmark_statistics parses, and bad input refused before anything runs.
#include <gtest/gtest.h>

#include "support/bench_db.h"
#include "support/run_sast.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::query;
using test::readText;

const std::string kSwap = std::string(SAST_TEST_DATA) + "/planner/swap2.yaml";

class BenchCli : public test::CliTest {};

TEST_F(BenchCli, TinyBenchWritesALogThatOmplParsesAndTheTables) {
  const fs::path log = dir_ / "bench.log", summary = dir_ / "bench.md", db = dir_ / "bench.db";
  // A problem file that solves in a second and a family that need not solve in 3 s; both
  // variants (--ablation).
  const CliResult r =
      sast("bench '" + kSwap + "' reverse --trials 1 --timeout 3 --seed 5 " + "--ablation --log '" +
           log.string() + "' --summary '" + summary.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the summary went to its file
  EXPECT_NE(r.err.find("4 runs in"), std::string::npos) << r.err;

  test::parseBenchLog(log, db);
  EXPECT_EQ(query(db, "SELECT name, timelimit, runcount, seed, threads FROM experiments"),
            "swap2+reverse|3.0|1|5|1\n");
  EXPECT_EQ(query(db,
                  "SELECT p.name, r.problem, r.seed, r.nodes > 0, r.time > 0, "
                  "r.stability_checks > 0, r.status IN (4, 5, 6) FROM runs r JOIN plannerConfigs "
                  "p ON p.id = r.plannerid ORDER BY r.id"),
            "SAST swap2|swap2|5|1|1|1|1\n"
            "SAST swap2 w/o motion checks|swap2|5|1|1|1|1\n"
            "SAST reverse|reverse-seed5|5|1|1|1|1\n"
            "SAST reverse w/o motion checks|reverse-seed5|5|1|1|1|1\n");
  // A solved run has its lengths; simplification never lengthens a plan.
  EXPECT_EQ(query(db,
                  "SELECT count(*) FROM runs WHERE solved = 1 AND (raw_length IS NULL OR "
                  "length IS NULL OR length > raw_length OR simplify_time IS NULL)"),
            "0\n");
  EXPECT_EQ(query(db, "SELECT count(*) FROM runs WHERE solved = 0 AND length IS NOT NULL"), "0\n");

  const std::string md = readText(summary);
  for (const char* heading :
       {"## Table I: planning, with motion checks",
        "## Table II: simplification, with motion checks",
        "## Table I: planning, without motion checks", "## Table III: feasibility of solutions",
        "| | swap2 | reverse | reverse (paper) |",
        "1 trials per column, timeout 3 s, 1 sampler thread, seed 5"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading << "\n" << md;
  }
}

TEST_F(BenchCli, WithoutSummaryFileTheSummaryGoesToStdout) {
  const CliResult r = sast("bench '" + kSwap + "' --trials 1 --timeout 3 --no-motion-checks");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("## Table I: planning, without motion checks"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("with motion checks"), std::string::npos) << r.out;  // only the ablation
}

TEST_F(BenchCli, BadInputExitsWithStatusTwoBeforeRunning) {
  const fs::path log = dir_ / "b.log";
  const std::string out = " --log '" + log.string() + "'";
  struct Case {
    std::string args, mention;
  };
  for (const Case& c :
       {Case{"bench shuffle" + out, "shuffle"}, Case{"bench reverse --trials 0" + out, "trials"},
        Case{"bench reverse --timeout -1" + out, "timeout"},
        Case{"bench reverse --seed -1" + out, "-1"}, Case{"bench reverse reverse" + out, "twice"},
        Case{"bench reverse --log '" + (dir_ / "no-such-dir" / "b.log").string() + "'",
             "no-such-dir"},
        Case{"bench" + out, "inputs"}}) {
    const CliResult r = sast(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("runs in"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(log)) << c.args;
  }
}

}  // namespace
}  // namespace sast
