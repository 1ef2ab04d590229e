// SPDX-License-Identifier: BSD-3-Clause
// The benchmark log, parsed by OMPL's own ompl_benchmark_statistics into SQLite, and the
// summary's numbers on known inputs.
#include <gtest/gtest.h>
#include <ompl/util/Time.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sast/core/error.h"
#include "sast/experiments/bench_log.h"
#include "sast/io/file_io.h"
#include "support/bench_db.h"
#include "support/run_sast.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
using test::query;

BenchRun makeRun(const std::string& problem, std::uint64_t seed, bool solved, double time,
                 int raw_length, int length, int nodes) {
  BenchRun r;
  r.problem = problem;
  r.seed = seed;
  r.solved = solved;
  r.feasible = solved;
  r.status =
      solved ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::TIMEOUT;
  r.stats.solve_time = time;
  r.stats.simplify_time = solved ? time / 2 : 0;
  r.stats.raw_length = raw_length;
  r.stats.length = length;
  r.stats.nodes = nodes;
  r.stats.stability_checks = static_cast<std::size_t>(10 * nodes);
  r.stats.motion_plans = static_cast<std::size_t>(3 * nodes);
  r.profile = {{"stability", time * 0.5}, {"motion", time * 0.25}};
  return r;
}

/// Two families, the ablation on one of them; known numbers.
BenchExperiment sampleExperiment() {
  BenchExperiment e;
  e.name = "sample";
  e.version = "sast version 0.1.0";
  e.parameters = {{"threads INTEGER", "2"}, {"simplify BOOLEAN", "1"}};
  e.setup = "a synthetic experiment\nof two lines";
  e.machine = {"testhost", "Test CPU", 4, "Model name: Test CPU\n"};
  e.start = std::chrono::system_clock::from_time_t(1700000000);
  e.seed = 7;
  e.timeout = 300;
  e.trials = 4;
  e.threads = 2;
  e.total_time = 123.5;

  BenchPlanner reverse{"SAST reverse", "reverse", true, {{"time_limit", "300"}}, {}};
  reverse.runs = {makeRun("reverse-seed7", 7, true, 1.0, 20, 12, 40),
                  makeRun("reverse-seed8", 8, true, 2.0, 30, 12, 50),
                  makeRun("reverse-seed9", 9, true, 3.0, 24, 12, 60),
                  makeRun("reverse-seed10", 10, false, 300.0, 0, 0, 70)};
  BenchPlanner ablation{"SAST reverse w/o motion checks", "reverse", false, {}, {}};
  ablation.runs = {makeRun("reverse-seed7", 7, true, 0.5, 20, 12, 10),
                   makeRun("reverse-seed8", 8, true, 0.7, 22, 22, 12)};
  ablation.runs[1].feasible = false;
  BenchPlanner custom{"SAST my-problem", "my-problem", true, {}, {}};
  custom.runs = {makeRun("my-problem", 7, true, 4.0, 2, 2, 3)};
  e.planners = {reverse, ablation, custom};
  return e;
}

class BenchLog : public test::CliTest {
 protected:
  /// Writes the log, parses it with ompl_benchmark_statistics into a database; its path.
  fs::path parse(const BenchExperiment& e) const {
    const fs::path log = dir_ / "bench.log", db = dir_ / "bench.db";
    writeFileAtomically(log.string(), benchLogText(e));
    test::parseBenchLog(log, db);
    return db;
  }
};

TEST_F(BenchLog, OmplBenchmarkStatisticsParsesEveryRun) {
  const fs::path db = parse(sampleExperiment());
  EXPECT_EQ(query(db,
                  "SELECT name, version, hostname, seed, timelimit, runcount, totaltime, date, "
                  "threads, simplify FROM experiments"),
            "sample|sast 0.1.0|testhost|7|300.0|4|123.5|" +
                ompl::time::as_string(std::chrono::system_clock::from_time_t(1700000000)) +
                "|2|1\n");
  EXPECT_EQ(query(db, "SELECT setup, cpuinfo FROM experiments"),
            "a synthetic experiment\nof two lines\n|Model name: Test CPU\n\n");
  EXPECT_EQ(query(db, "SELECT id, name, settings FROM plannerConfigs ORDER BY id"),
            "1|SAST reverse|time_limit = 300\n;\n2|SAST reverse w/o motion checks|\n"
            "3|SAST my-problem|\n");
  EXPECT_EQ(query(db,
                  "SELECT plannerid, problem, seed, status, solved, feasible, time, "
                  "simplify_time, raw_length, length, nodes, stability_checks, motion_plans, "
                  "stability_time, motion_time FROM runs ORDER BY id"),
            "1|reverse-seed7|7|6|1|1|1.0|0.5|20|12|40|400|120|0.5|0.25\n"
            "1|reverse-seed8|8|6|1|1|2.0|1.0|30|12|50|500|150|1.0|0.5\n"
            "1|reverse-seed9|9|6|1|1|3.0|1.5|24|12|60|600|180|1.5|0.75\n"
            "1|reverse-seed10|10|4|0||300.0||||70|700|210|150.0|75.0\n"
            "2|reverse-seed7|7|6|1|1|0.5|0.25|20|12|10|100|30|0.25|0.125\n"
            "2|reverse-seed8|8|6|1|0|0.7|0.35|22|22|12|120|36|0.35|0.175\n"
            "3|my-problem|7|6|1|1|4.0|2.0|2|2|3|30|9|2.0|1.0\n");
  EXPECT_EQ(query(db,
                  "SELECT value, description FROM enums WHERE name = 'status' AND value IN "
                  "(4, 6) ORDER BY value"),
            "4|Timeout\n6|Exact solution\n");
}

TEST_F(BenchLog, APlannerWithoutRunsStillParses) {
  BenchExperiment e = sampleExperiment();
  e.planners[1].runs.clear();
  const fs::path db = parse(e);
  EXPECT_EQ(query(db, "SELECT plannerid, count(*) FROM runs GROUP BY plannerid"), "1|4\n3|1\n");
}

/// sampleExperiment() as `sast bench` writes it: every planner says whether it checks motions,
/// and the lscpu report has the core count.
BenchExperiment benchLikeExperiment() {
  BenchExperiment e = sampleExperiment();
  e.machine.cpu_info = "Model name: Test CPU\nCPU(s): 4\n";
  for (BenchPlanner& p : e.planners) p.settings["motion_checks"] = p.motion_checks ? "1" : "0";
  e.planners[0].runs[1].memory = 12.5;
  return e;
}

TEST(BenchLogReader, ReadsBackWhatItWrote) {
  const BenchExperiment e = benchLikeExperiment();
  const std::string text = benchLogText(e);
  const BenchExperiment back = benchLogFromText(text, "bench.log");
  EXPECT_EQ(benchLogText(back), text);
  EXPECT_EQ(benchSummaryMarkdown(back), benchSummaryMarkdown(e));
  EXPECT_EQ(back.machine.cores, 4u);
  EXPECT_EQ(back.machine.cpu_model, "Test CPU");
  ASSERT_EQ(back.planners.size(), 3u);
  EXPECT_EQ(back.planners[1].column, "reverse");
  EXPECT_FALSE(back.planners[1].motion_checks);
  EXPECT_DOUBLE_EQ(back.planners[0].runs[1].memory, 12.5);
}

TEST(BenchLogReader, ATruncatedOrAlteredLogNamesTheFileAndLine) {
  const std::string text = benchLogText(benchLikeExperiment());
  const auto error = [](const std::string& log) {
    try {
      benchLogFromText(log, "shard.log");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(text.substr(0, text.size() / 2)).find("shard.log: line "), std::string::npos);
  std::string altered = text;
  altered.replace(altered.find("is the random seed") - 2, 1, "x");
  EXPECT_NE(error(altered).find("is not an integer"), std::string::npos) << error(altered);
  EXPECT_NE(error("").find("shard.log: line 1: the log ends early"), std::string::npos)
      << error("");
}

/// `log` with the value of run property `name` in the first planner's first run set to `value`.
std::string withRunValue(const std::string& log, const std::string& name,
                         const std::string& value) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::size_t header = 0;
  while (lines[header].find(" properties for each run") == std::string::npos) ++header;
  const std::size_t n = std::stoul(lines[header]);
  std::size_t k = 0;
  while (lines[header + 1 + k] != name) ++k;
  std::string& run = lines[header + n + 2];
  std::size_t at = 0;
  for (std::size_t i = 0; i < k; ++i) at = run.find("; ", at) + 2;
  run.replace(at, run.find("; ", at) - at, value);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Issue 33: values no run can have, a property the reader does not know and text after the end
// were merged as if they were runs.
TEST(BenchLogReader, ImpossibleValuesUnknownPropertiesAndTrailingTextAreErrors) {
  const std::string text = benchLogText(benchLikeExperiment());
  const auto error = [](const std::string& log) {
    try {
      benchLogFromText(log, "shard.log");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ASSERT_EQ(error(withRunValue(text, "time REAL", "1")), "no error");
  for (const char* value : {"-1", "1e308"})
    EXPECT_NE(error(withRunValue(text, "time REAL", value)).find("time REAL: "), std::string::npos)
        << value << ": " << error(withRunValue(text, "time REAL", value));
  EXPECT_NE(error(withRunValue(text, "solved BOOLEAN", "7")).find("not 0 or 1"), std::string::npos)
      << error(withRunValue(text, "solved BOOLEAN", "7"));
  EXPECT_NE(error(withRunValue(text, "nodes INTEGER", "-3")).find("nodes INTEGER"),
            std::string::npos);
  std::string renamed = text;
  renamed.replace(renamed.find("\ntime REAL\n"), 11, "\ntiem REAL\n");
  EXPECT_NE(error(renamed).find("unknown run property 'tiem REAL'"), std::string::npos)
      << error(renamed);
  EXPECT_NE(error(text + "garbage\n").find("text after the end of the log"), std::string::npos)
      << error(text + "garbage\n");
  EXPECT_EQ(error(text + "\n\n"), "no error");
}

/// The trials t of `e` with t % n == i - 1 (seed = e.seed + t), as `sast bench --shard i/n`.
BenchExperiment shardOf(const BenchExperiment& e, int i, int n) {
  BenchExperiment s = e;
  s.shard_index = i;
  s.shard_count = n;
  s.total_time = i;  // 1 + 2 + ... : the merged time is their sum
  for (BenchPlanner& p : s.planners) {
    p.runs.clear();
    for (const BenchRun& r : e.planners[&p - s.planners.data()].runs)
      if (static_cast<int>((r.seed - e.seed) % static_cast<std::uint64_t>(n)) == i - 1)
        p.runs.push_back(r);
  }
  return s;
}

TEST(BenchShards, MergeIntoTheWholeBenchmark) {
  BenchExperiment whole = benchLikeExperiment();
  const BenchExperiment a = shardOf(whole, 1, 3), b = shardOf(whole, 2, 3),
                        c = shardOf(whole, 3, 3);
  EXPECT_EQ(a.planners[0].runs.size() + b.planners[0].runs.size() + c.planners[0].runs.size(), 4u);
  // Through their log files and in any order.
  std::vector<BenchExperiment> shards;
  for (const BenchExperiment* s : {&c, &a, &b})
    shards.push_back(benchLogFromText(benchLogText(*s), "x.log"));
  const BenchExperiment merged = mergeBenchShards(shards, {"c.log", "a.log", "b.log"});
  whole.total_time = 6;
  EXPECT_EQ(benchLogText(merged), benchLogText(whole));
  EXPECT_EQ(benchSummaryMarkdown(merged), benchSummaryMarkdown(whole));
  EXPECT_NE(benchSummaryMarkdown(a).find("- Shard 1 of 3: the trials t (from 0) with t mod 3 = 0"),
            std::string::npos);
}

TEST(BenchShards, OnlySlicesOfOneBenchmarkMerge) {
  const BenchExperiment whole = benchLikeExperiment();
  const BenchExperiment a = shardOf(whole, 1, 2), b = shardOf(whole, 2, 2);
  const auto error = [](const std::vector<BenchExperiment>& shards) {
    try {
      mergeBenchShards(shards, {"a.log", "b.log"});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({a, a}), "b.log: shard 1 of 2 is given twice");
  EXPECT_EQ(error({a}), "shard 2 of 2 is missing");
  BenchExperiment other = b;
  other.seed = 8;
  EXPECT_EQ(error({a, other}), "b.log: not a shard of the benchmark of a.log: its seed differs");
  other = b;
  other.shard_index = 2;
  other.planners[0].runs.push_back(a.planners[0].runs[0]);
  EXPECT_EQ(error({a, other}), "b.log: the run of SAST reverse with seed 7 is in another log too");
}

TEST(MeanAndStandardError, SampleStandardDeviationOverRootN) {
  const MeanSe m = meanAndStandardError({1, 2, 3, 4});
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.se, std::sqrt(5.0 / 3.0) / 2.0);  // s^2 = 5/3, n = 4
  const MeanSe rate = meanAndStandardError({1, 1, 1, 0});
  EXPECT_DOUBLE_EQ(rate.mean, 0.75);
  EXPECT_DOUBLE_EQ(rate.se, 0.25);  // s^2 = 0.75 / 3
  EXPECT_EQ(meanAndStandardError({}).n, 0u);
  EXPECT_DOUBLE_EQ(meanAndStandardError({5}).se, 0.0);
}

/// The line of `md` that starts with `prefix`, after the line `after`.
std::string line(const std::string& md, const std::string& after, const std::string& prefix) {
  std::size_t at = md.find(after);
  if (at == std::string::npos) return "no '" + after + "'";
  at = md.find("\n" + prefix, at);
  if (at == std::string::npos) return "no '" + prefix + "' after '" + after + "'";
  return md.substr(at + 1, md.find('\n', at + 1) - at - 1);
}

TEST(BenchSummary, PaperTablesWithMeanAndStandardError) {
  const std::string md = benchSummaryMarkdown(sampleExperiment());
  const std::string t1 = "## Table I: planning, with motion checks";
  EXPECT_EQ(line(md, t1, "| |"), "| | reverse | reverse (paper) | my-problem |");
  // Solved: 3 of 4; times 1, 2, 3 (s = 1); raw lengths 20, 30, 24; nodes 40, 50, 60.
  EXPECT_EQ(line(md, t1, "| Success Rate"),
            "| Success Rate | 0.75 (0.25) | 0.96 (0.03) | 1.00 (–) |");
  EXPECT_EQ(line(md, t1, "| Solve Time (s)"),
            "| Solve Time (s) | 2.0 (0.6) | 16.5 (0.9) | 4.0 (–) |");
  EXPECT_EQ(line(md, t1, "| Solution Length"),
            "| Solution Length | 24.7 (2.9) | 25.6 (0.7) | 2.0 (–) |");
  EXPECT_EQ(line(md, t1, "| Num. Nodes"), "| Num. Nodes | 50.0 (5.8) | 44.1 (2.4) | 3.0 (–) |");
  EXPECT_EQ(line(md, t1, "| Runs"), "| Runs | 4 | 50 | 1 |");

  const std::string t2 = "## Table II: simplification, with motion checks";
  EXPECT_EQ(line(md, t2, "| Simplify Time (s)"),
            "| Simplify Time (s) | 1.0 (0.3) | 26.5 (1.4) | 2.0 (–) |");
  EXPECT_EQ(line(md, t2, "| Simplified Solution Length"),
            "| Simplified Solution Length | 12.0 (0) | 12.1 (0.1) | 2.0 (–) |");
  // 100 * (8/20, 18/30, 12/24) = 40, 60, 50.
  EXPECT_EQ(line(md, t2, "| Improvement (%)"),
            "| Improvement (%) | 50.0 (5.8) | 51.5 (1.2) | 0.0 (–) |");

  // Without motion checks: 2 of 2 solved, one feasible; only the feasible one simplified.
  const std::string t1b = "## Table I: planning, without motion checks";
  EXPECT_EQ(line(md, t1b, "| Success Rate"), "| Success Rate | 1.00 (0) |  | – |");
  const std::string t2b = "## Table II: simplification, without motion checks";
  EXPECT_EQ(line(md, t2b, "| Simplified Solution Length"),
            "| Simplified Solution Length | 12.0 (–) |  | – |");

  const std::string t3 = "## Table III: feasibility of solutions";
  EXPECT_EQ(line(md, t3, "| w/ Motion Checks"),
            "| w/ Motion Checks | 1.00 (0) | 1.00 (0) | 1.00 (–) |");
  EXPECT_EQ(line(md, t3, "| w/o Motion Checks"),
            "| w/o Motion Checks | 0.50 (0.50) | 0.60 (0.07) | – |");

  // Profile over all runs: stability = time / 2 = 0.5, 1, 1.5, 150.
  const std::string profile = "## Where the time goes, with motion checks";
  EXPECT_EQ(line(md, profile, "| stability"), "| stability | 38.25 (37.25) |  | 2.00 (–) |");

  EXPECT_NE(md.find("Test CPU, 4 logical cores (host testhost)"), std::string::npos) << md;
  EXPECT_NE(md.find("4 trials per column, timeout 300 s, 2 sampler threads, seed 7"),
            std::string::npos)
      << md;
}

TEST(BenchSummary, NoSimplificationTableForUnsimplifiedRuns) {
  BenchExperiment e = sampleExperiment();
  e.parameters["simplify BOOLEAN"] = "0";  // `sast bench --no-simplify`
  const std::string md = benchSummaryMarkdown(e);
  EXPECT_EQ(md.find("| Simplify Time (s)"), std::string::npos) << md;
  EXPECT_EQ(line(md, "## Table II: simplification, with motion checks", "Not run"),
            "Not run: the plans were not simplified (`--no-simplify`).");
  EXPECT_NE(md.find("| Success Rate"), std::string::npos) << md;  // Table I stays
}

}  // namespace
}  // namespace sast
