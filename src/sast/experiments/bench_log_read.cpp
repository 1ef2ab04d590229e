// SPDX-License-Identifier: BSD-3-Clause
// Reading OMPL's benchmark log back, and merging the logs of a benchmark's shards (bench_log.h).
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "sast/core/error.h"
#include "sast/experiments/bench_log.h"
#include "sast/experiments/bench_log_keys.h"
#include "sast/planner/sast.h"

namespace sast {

using bench_detail::kShardKey;
using bench_detail::kShardsKey;

namespace {

/// Reads a benchLogText() log line by line; every error names the source and the line.
class LogReader {
 public:
  LogReader(const std::string& text, const std::string& source) : in_(text), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}: line {}: {}", source_, line_, what));
  }

  std::string line() {
    std::string l;
    ++line_;
    if (!std::getline(in_, l)) fail("the log ends early");
    return l;
  }

  /// Fails unless only blank lines remain: text after the last planner's end marker is not a
  /// log's.
  void requireEnd() {
    for (std::string l; std::getline(in_, l);) {
      ++line_;
      if (l.find_first_not_of(" \t\r") != std::string::npos)
        fail("text after the end of the log: '" + printable(l, 60) + "'");
    }
  }

  /// A line "N TEXT" (e.g. "3 planners"): N.
  long long count(const std::string& text) {
    const std::string l = line();
    const std::string suffix = " " + text;
    if (l.size() <= suffix.size() || l.compare(l.size() - suffix.size(), suffix.size(), suffix))
      fail("expected '<number> " + text + "', found '" + l + "'");
    return integer(l.substr(0, l.size() - suffix.size()));
  }

  double real(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) fail("'" + text + "' is not a number");
    return v;
  }

  long long integer(const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0) fail("'" + text + "' is not an integer");
    return v;
  }

  /// A line starting with `prefix`: the rest.
  std::string after(const std::string& prefix) {
    const std::string l = line();
    if (l.rfind(prefix, 0) != 0) fail("expected '" + prefix + "...', found '" + l + "'");
    return l.substr(prefix.size());
  }

  /// A "<<<|" ... "|>>>" block: its text.
  std::string block() {
    if (line() != "<<<|") fail("expected '<<<|'");
    std::string text;
    for (std::string l = line(); l != "|>>>"; l = line()) text += l + "\n";
    return text;
  }

  /// "key = value" lines.
  std::map<std::string, std::string> properties(long long n) {
    std::map<std::string, std::string> p;
    for (long long i = 0; i < n; ++i) {
      const std::string l = line();
      const std::size_t eq = l.find(" = ");
      if (eq == std::string::npos) fail("expected 'name = value', found '" + l + "'");
      p[l.substr(0, eq)] = l.substr(eq + 3);
    }
    return p;
  }

 private:
  std::istringstream in_;
  std::string source_;
  int line_ = 0;
};

/// The value after "KEY:" in lscpu's report, or "".
std::string lscpuField(const std::string& report, const std::string& key) {
  std::istringstream in(report);
  for (std::string l; std::getline(in, l);) {
    if (l.rfind(key + ":", 0) != 0) continue;
    const std::size_t at = l.find_first_not_of(" \t", key.size() + 1);
    return at == std::string::npos ? "" : l.substr(at);
  }
  return "";
}

/// The largest time (s) or memory (MB) a run records, and its largest count (the plan file's).
constexpr double kMaxRunValue = 1e9;
constexpr long long kMaxRunCount = 2147483647;

BenchRun runFromProperties(LogReader& reader, const std::map<std::string, std::string>& p) {
  std::set<std::string> known;  // every property the run is read from
  const auto get = [&](const char* key) -> const std::string* {
    known.insert(key);
    const auto it = p.find(key);
    return it == p.end() || it->second.empty() ? nullptr : &it->second;
  };
  const auto flag = [&](const char* key) {
    const std::string* v = get(key);
    const long long b = v ? reader.integer(*v) : 0;
    if (b != 0 && b != 1) reader.fail(fmt::format("{}: {} is not 0 or 1", key, b));
    return b == 1;
  };
  const auto integer = [&](const char* key) {
    const std::string* v = get(key);
    const long long n = v ? reader.integer(*v) : 0;
    if (std::string(key) != "seed INTEGER" && (n < 0 || n > kMaxRunCount))
      reader.fail(fmt::format("{}: {} is outside [0, {}]", key, n, kMaxRunCount));
    return n;
  };
  const auto real = [&](const char* key) {
    const std::string* v = get(key);
    const double x = v ? reader.real(*v) : 0.0;
    if (!(x >= 0 && x <= kMaxRunValue))
      reader.fail(fmt::format("{}: {} is outside [0, {}]", key, *v, kMaxRunValue));
    return x;
  };
  BenchRun r;
  if (const std::string* v = get("problem STRING")) r.problem = *v;
  r.seed = static_cast<std::uint64_t>(integer("seed INTEGER"));
  const long long status = integer("status ENUM");
  if (status < 0 || status >= ompl::base::PlannerStatus::TYPE_COUNT)
    reader.fail(fmt::format("status {} is not one of OMPL's", status));
  r.status = static_cast<ompl::base::PlannerStatus::StatusType>(status);
  r.stats.solve_time = real("time REAL");
  r.solved = flag("solved BOOLEAN");
  r.feasible = flag("feasible BOOLEAN");
  r.stats.nodes = static_cast<int>(integer("nodes INTEGER"));
  r.stats.stability_checks = static_cast<std::size_t>(integer("stability checks INTEGER"));
  r.stats.motion_plans = static_cast<std::size_t>(integer("motion plans INTEGER"));
  r.stats.raw_length = static_cast<int>(integer("raw length INTEGER"));
  r.stats.length = static_cast<int>(integer("length INTEGER"));
  r.stats.simplify_time = real("simplify time REAL");
  if (const std::string* v = get("first failure STRING")) r.first_failure = *v;
  r.raw_valid = flag("raw valid BOOLEAN");
  r.valid = flag("valid BOOLEAN");
  r.simplify_tried = static_cast<int>(integer("simplify tried INTEGER"));
  r.simplify_stability_checks =
      static_cast<std::size_t>(integer("simplify stability checks INTEGER"));
  r.simplify_motion_plans = static_cast<std::size_t>(integer("simplify motion plans INTEGER"));
  r.memory = real("memory REAL");
  // The search's activities, in the order the planner reports them (profileTimes).
  for (const auto& [activity, seconds] : profileTimes(SastProfile{})) {
    (void)seconds;
    const std::string key = activity + " time REAL";
    if (get(key.c_str())) r.profile.emplace_back(activity, real(key.c_str()));
  }
  for (const auto& [name, value] : p)
    if (!known.count(name)) reader.fail("unknown run property '" + printable(name, 60) + "'");
  return r;
}

}  // namespace

BenchExperiment benchLogFromText(const std::string& text, const std::string& source) {
  LogReader in(text, source);
  BenchExperiment e;
  e.version = in.line();
  e.name = in.after("Experiment ");
  e.parameters = in.properties(in.count("experiment properties"));
  for (const auto& [key, field] :
       {std::pair{kShardKey, &e.shard_index}, {kShardsKey, &e.shard_count}}) {
    const auto it = e.parameters.find(key);
    if (it == e.parameters.end()) continue;  // a log of a sast before shards: the whole benchmark
    *field = static_cast<int>(in.integer(it->second));
    e.parameters.erase(it);
  }
  if (const auto threads = e.parameters.find("threads INTEGER"); threads != e.parameters.end())
    e.threads = static_cast<int>(in.integer(threads->second));
  if (e.shard_count < 1 || e.shard_index < 1 || e.shard_index > e.shard_count)
    in.fail(fmt::format("shard {} of {} is not a slice", e.shard_index, e.shard_count));
  e.machine.host = in.after("Running on ");
  const std::string start = in.after("Starting at ");
  std::tm tm{};
  std::istringstream when(start);
  when >> std::get_time(&tm, "%Y-%m-%d %H:%M:%S");
  if (when.fail()) in.fail("'" + start + "' is not a time");
  tm.tm_isdst = -1;
  e.start = std::chrono::system_clock::from_time_t(std::mktime(&tm));
  e.setup = in.block();
  e.machine.cpu_info = in.block();
  e.machine.cpu_model = lscpuField(e.machine.cpu_info, "Model name");
  if (e.machine.cpu_model.empty()) e.machine.cpu_model = "unknown CPU";
  const std::string cores = lscpuField(e.machine.cpu_info, "CPU(s)");
  e.machine.cores = cores.empty() ? 0u : static_cast<unsigned>(in.integer(cores));
  e.seed = static_cast<std::uint64_t>(in.count("is the random seed"));
  {
    const std::string l = in.after("");
    const std::string suffix = " seconds per run";
    if (l.size() <= suffix.size() || l.substr(l.size() - suffix.size()) != suffix)
      in.fail("expected '<seconds> seconds per run'");
    e.timeout = in.real(l.substr(0, l.size() - suffix.size()));
  }
  in.count("MB per run");
  e.trials = static_cast<int>(in.count("runs per planner"));
  {
    const std::string l = in.after("");
    const std::size_t space = l.find(' ');
    if (space == std::string::npos || l.substr(space) != " seconds spent to collect the data")
      in.fail("expected '<seconds> seconds spent to collect the data'");
    e.total_time = in.real(l.substr(0, space));
  }
  const long long enums = in.count("enum type");
  for (long long i = 0; i < enums; ++i) in.line();
  const long long planners = in.count("planners");
  for (long long i = 0; i < planners; ++i) {
    BenchPlanner planner;
    planner.name = in.line();
    planner.settings = in.properties(in.count("common properties"));
    const auto checks = planner.settings.find("motion_checks");
    planner.motion_checks = checks == planner.settings.end() || checks->second != "0";
    // "SAST COLUMN" or "SAST COLUMN w/o motion checks" (Benchmark::run)
    std::string column =
        planner.name.rfind("SAST ", 0) == 0 ? planner.name.substr(5) : planner.name;
    const std::string without = " w/o motion checks";
    if (!planner.motion_checks && column.size() > without.size() &&
        column.substr(column.size() - without.size()) == without)
      column.resize(column.size() - without.size());
    planner.column = column;
    const long long n = in.count("properties for each run");
    std::vector<std::string> names;
    for (long long k = 0; k < n; ++k) names.push_back(in.line());
    const long long runs = in.count("runs");
    for (long long k = 0; k < runs; ++k) {
      const std::string l = in.line();
      std::map<std::string, std::string> values;
      std::size_t at = 0;
      for (const std::string& name : names) {
        const std::size_t end = l.find("; ", at);
        if (end == std::string::npos) in.fail(fmt::format("a run with fewer than {} values", n));
        values[name] = l.substr(at, end - at);
        at = end + 2;
      }
      planner.runs.push_back(runFromProperties(in, values));
    }
    if (in.line() != ".") in.fail("expected '.' after the runs of " + planner.name);
    e.planners.push_back(std::move(planner));
  }
  in.requireEnd();
  return e;
}

BenchExperiment mergeBenchShards(const std::vector<BenchExperiment>& shards,
                                 const std::vector<std::string>& sources) {
  if (shards.empty()) throw InputError("no benchmark log to merge");
  const BenchExperiment& first = shards.front();
  BenchExperiment merged = first;
  merged.shard_index = merged.shard_count = 1;
  merged.total_time = 0;
  for (BenchPlanner& p : merged.planners) p.runs.clear();
  std::vector<int> seen(static_cast<std::size_t>(first.shard_count), 0);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const BenchExperiment& s = shards[i];
    const std::string& source = sources.at(i);
    const auto differs = [&](const std::string& what) {
      throw InputError(fmt::format("{}: not a shard of the benchmark of {}: its {} differs", source,
                                   sources.front(), what));
    };
    if (s.name != first.name) differs("experiment name");
    if (s.setup != first.setup) differs("setup");
    if (s.parameters != first.parameters) differs("experiment properties");
    if (s.seed != first.seed) differs("seed");
    if (s.timeout != first.timeout) differs("timeout");
    if (s.trials != first.trials) differs("number of trials");
    if (s.shard_count != first.shard_count) differs("number of shards");
    if (s.planners.size() != first.planners.size()) differs("planners");
    if (seen[static_cast<std::size_t>(s.shard_index - 1)]++)
      throw InputError(
          fmt::format("{}: shard {} of {} is given twice", source, s.shard_index, s.shard_count));
    merged.start = std::min(merged.start, s.start);
    merged.total_time += s.total_time;
    for (std::size_t k = 0; k < s.planners.size(); ++k) {
      const BenchPlanner& p = s.planners[k];
      BenchPlanner& into = merged.planners[k];
      if (p.name != into.name || p.settings != into.settings) differs("planners");
      for (const BenchRun& r : p.runs) {
        for (const BenchRun& other : into.runs)
          if (other.seed == r.seed && other.problem == r.problem)
            throw InputError(fmt::format("{}: the run of {} with seed {} is in another log too",
                                         source, p.name, r.seed));
        into.runs.push_back(r);
      }
    }
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k])
      throw InputError(fmt::format("shard {} of {} is missing", k + 1, first.shard_count));
  for (BenchPlanner& p : merged.planners)
    std::stable_sort(p.runs.begin(), p.runs.end(),
                     [](const BenchRun& a, const BenchRun& b) { return a.seed < b.seed; });
  return merged;
}

}  // namespace sast
