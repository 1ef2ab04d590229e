// SPDX-License-Identifier: BSD-3-Clause
// `sast bench` run as a user runs it: a tiny benchmark whose log OMPL's own
// ompl_benchmark_statistics parses, and bad input refused before anything runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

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

// A bench trial is the run `sast plan --seed` of its seed: the planner seeds every generator
// (OMPL's included) from its seed, so nothing of the trials before it carries over.
TEST_F(BenchCli, ATrialReplaysWithPlanSeed) {
  const fs::path log = dir_ / "bench.log", db = dir_ / "bench.db";
  const CliResult bench = sast("bench '" + kSwap + "' --trials 2 --timeout 120 --seed 3 " +
                               "--no-simplify --log '" + log.string() + "'");
  ASSERT_EQ(bench.status, 0) << bench.err;
  test::parseBenchLog(log, db);
  const std::string trial =
      query(db, "SELECT solved, nodes, raw_length, motion_plans FROM runs WHERE seed = 4");
  ASSERT_EQ(trial.substr(0, 2), "1|") << trial;

  const CliResult plan =
      sast("plan '" + kSwap + "' --seed 4 --timeout 120 --threads 1 --no-simplify");
  ASSERT_EQ(plan.status, 0) << plan.err;
  // "solved swap2 in T s: L steps (L before simplification, 0.0 s, E s to execute), N nodes,
  // C stability checks, M motion plans, seed 4"
  int steps = 0, raw = 0, nodes = 0, checks = 0, motions = 0;
  const std::size_t colon = plan.out.find(": ");
  ASSERT_NE(colon, std::string::npos) << plan.out;
  ASSERT_EQ(
      std::sscanf(
          plan.out.c_str() + colon,
          ": %d steps (%d before simplification, %*f s, %*f s to execute), %d nodes, %d stability "
          "checks, %d motion plans",
          &steps, &raw, &nodes, &checks, &motions),
      5)
      << plan.out;
  EXPECT_EQ(trial, "1|" + std::to_string(nodes) + "|" + std::to_string(raw) + "|" +
                       std::to_string(motions) + "\n")
      << plan.out;
}

// Three shards at once with GNU parallel (docs/bench.md), merged: the trials of the unsharded
// run, each once, with the same outcome.
TEST_F(BenchCli, ThreeShardsMergeIntoTheUnshardedRun) {
  const std::string common = "bench '" + kSwap + "' --trials 4 --timeout 60 --seed 3 " +
                             "--no-simplify --no-motion-checks";
  const std::string dir = dir_.string();
  const CliResult whole =
      sast(common + " --log '" + dir + "/whole.log' --summary '" + dir + "/whole.md'");
  ASSERT_EQ(whole.status, 0) << whole.err;
  const std::string parallel = "parallel -j3 --halt now,fail=1 '" + std::string(SAST_EXECUTABLE) +
                               "' " + common + " --shard {}/3 --log '" + dir +
                               "/shard{}.log' --summary '" + dir + "/shard{}.md' ::: 1 2 3 " +
                               ">'" + dir + "/parallel.out' 2>&1";
  ASSERT_EQ(std::system(parallel.c_str()), 0) << readText(dir_ / "parallel.out");
  // Trials 0 and 3 in shard 1, trial 1 in shard 2, trial 2 in shard 3.
  EXPECT_NE(readText(dir_ / "shard2.md").find("- Shard 2 of 3"), std::string::npos);
  const CliResult merged =
      sast("bench-merge '" + dir + "/shard3.log' '" + dir + "/shard1.log' '" + dir +
           "/shard2.log' --log '" + dir + "/merged.log' --summary '" + dir + "/merged.md'");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.err.find("4 runs from 3 shard(s)"), std::string::npos) << merged.err;

  const std::string trials =
      "SELECT p.name, r.problem, r.seed, r.solved FROM runs r JOIN plannerConfigs p ON p.id = "
      "r.plannerid ORDER BY p.name, r.seed";
  test::parseBenchLog(dir_ / "whole.log", dir_ / "whole.db");
  test::parseBenchLog(dir_ / "merged.log", dir_ / "merged.db");
  const std::string expected = query(dir_ / "whole.db", trials);
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 4) << expected;
  EXPECT_EQ(query(dir_ / "merged.db", trials), expected);
  EXPECT_EQ(query(dir_ / "merged.db", "SELECT runcount, seed FROM experiments"), "4|3\n");

  // A shard missing, or given twice: refused, nothing written.
  const CliResult missing = sast("bench-merge '" + dir + "/shard1.log' '" + dir +
                                 "/shard2.log' --summary '" + dir + "/partial.md'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("shard 3 of 3 is missing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "partial.md"));
  const CliResult twice = sast("bench-merge '" + dir + "/shard1.log' '" + dir + "/shard1.log' '" +
                               dir + "/shard2.log'");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("shard 1 of 3 is given twice"), std::string::npos) << twice.err;
  for (const char* bad : {"0/3", "4/3", "1/0", "x/2", "2"}) {
    const CliResult r = sast(common + " --shard " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
}

// A scaling column per number of cubes of the stacks family.
TEST_F(BenchCli, ObjectsGiveOneStacksColumnEach) {
  const CliResult r = sast("bench stacks --objects 2,4 --trials 1 --timeout 60 --no-simplify");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| | stacks-2 | stacks-4 |"), std::string::npos) << r.out;
  const CliResult reverse = sast("bench reverse --objects 9 --trials 1");
  EXPECT_EQ(reverse.status, 2);
  EXPECT_NE(reverse.err.find("only the 'stacks' family"), std::string::npos) << reverse.err;
  const CliResult range = sast("bench stacks --objects 1 --trials 1");
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.err.find("--objects"), std::string::npos) << range.err;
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
        Case{"bench" + out, "inputs"}, Case{"bench reverse --threads 1000" + out, "threads"},
        Case{"bench reverse --summary '" + dir_.string() + "'", "is a directory"},
        Case{"bench reverse --trials 1e9" + out, "trials"}}) {
    const CliResult r = sast(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("runs in"), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(log)) << c.args;
  }
}

// Ctrl-C (or SIGTERM, SIGHUP) during a benchmark: the runs done are written, and the exit
// status, 128 + the signal, says it was interrupted (it was 0; SIGTERM and SIGHUP lost them).
TEST_F(BenchCli, InterruptedBenchWritesTheRunsDoneAndExitsNonZero) {
  for (const auto& [signal, status] : {std::pair{"INT", 130}, {"TERM", 143}, {"HUP", 129}}) {
    const fs::path summary = dir_ / "bench.md", log = dir_ / "bench.log";
    fs::remove(summary);
    fs::remove(log);
    const std::string cmd = "'" + std::string(SAST_EXECUTABLE) + "' bench '" + kSwap +
                            "' --trials 1000 --timeout 3 --no-motion-checks --summary '" +
                            summary.string() + "' --log '" + log.string() + "' 2>'" +
                            (dir_ / "err").string() + "' & pid=$!; sleep 10; kill -" + signal +
                            " $pid; wait $pid";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw)) << signal;
    EXPECT_EQ(WEXITSTATUS(raw), status) << signal << ": " << readText(dir_ / "err");
    EXPECT_NE(readText(dir_ / "err").find("interrupted: "), std::string::npos) << signal;
    EXPECT_NE(readText(summary).find("## Table I"), std::string::npos) << signal;
    EXPECT_TRUE(fs::exists(log)) << signal;
  }
}

}  // namespace
}  // namespace sast
