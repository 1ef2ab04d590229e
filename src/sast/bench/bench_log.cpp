// SPDX-License-Identifier: BSD-3-Clause
#include "sast/bench/bench_log.h"

#include <fmt/format.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <set>
#include <sstream>
#include <thread>

#include "sast/core/error.h"
#include "sast/planner/sast.h"

namespace sast {

namespace {

/// Text between "<<<|" and "|>>>": the closing marker must start a line of its own.
std::string multiline(const std::string& text) {
  if (text.empty() || text.back() == '\n') return text;
  return text + "\n";
}

std::string boolean(bool value) { return value ? "1" : "0"; }

/// The properties of one run, keyed "name TYPE" as in ompl::tools::Benchmark::RunProperties.
std::map<std::string, std::string> runProperties(const BenchRun& run) {
  std::map<std::string, std::string> p;
  p["problem STRING"] = run.problem;
  p["seed INTEGER"] = std::to_string(run.seed);
  p["status ENUM"] = std::to_string(static_cast<int>(run.status));
  p["time REAL"] = ompl::toString(run.stats.solve_time);
  p["solved BOOLEAN"] = boolean(run.solved);
  p["nodes INTEGER"] = std::to_string(run.stats.nodes);
  p["stability checks INTEGER"] = std::to_string(run.stats.stability_checks);
  p["motion plans INTEGER"] = std::to_string(run.stats.motion_plans);
  if (run.solved) {
    p["feasible BOOLEAN"] = boolean(run.feasible);
    p["raw length INTEGER"] = std::to_string(run.stats.raw_length);
    p["length INTEGER"] = std::to_string(run.stats.length);
    p["simplify time REAL"] = ompl::toString(run.stats.simplify_time);
    if (!run.feasible) p["first failure STRING"] = run.first_failure;
  }
  if (run.solved && run.feasible) {
    p["raw valid BOOLEAN"] = boolean(run.raw_valid);
    p["valid BOOLEAN"] = boolean(run.valid);
    p["simplify tried INTEGER"] = std::to_string(run.simplify_tried);
    p["simplify stability checks INTEGER"] = std::to_string(run.simplify_stability_checks);
    p["simplify motion plans INTEGER"] = std::to_string(run.simplify_motion_plans);
  }
  for (const auto& [activity, seconds] : run.profile) {
    p[activity + " time REAL"] = ompl::toString(seconds);
  }
  p["memory REAL"] = ompl::toString(run.memory);
  return p;
}

/// The experiment properties the log records besides `parameters`.
constexpr const char* kShardKey = "shard INTEGER";
constexpr const char* kShardsKey = "shards INTEGER";

/// The experiment's properties as written: its parameters and its shard.
std::map<std::string, std::string> experimentProperties(const BenchExperiment& e) {
  std::map<std::string, std::string> p = e.parameters;
  p[kShardKey] = std::to_string(e.shard_index);
  p[kShardsKey] = std::to_string(e.shard_count);
  return p;
}

}  // namespace

MachineInfo thisMachine() {
  MachineInfo m;
  m.host = ompl::machine::getHostname();
  m.cpu_info = ompl::machine::getCPUInfo();
  m.cores = std::thread::hardware_concurrency();
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    m.cpu_model = line.substr(line.find_first_not_of(" \t", colon + 1));
    break;
  }
  if (m.cpu_model.empty()) m.cpu_model = "unknown CPU";
  return m;
}

// The layout of ompl::tools::Benchmark::saveResultsToStream (OMPL 1.5), which
// ompl_benchmark_statistics parses line by line.
std::string benchLogText(const BenchExperiment& e) {
  std::ostringstream out;
  out << e.version << "\n";
  out << "Experiment " << (e.name.empty() ? "NO_NAME" : e.name) << "\n";
  const std::map<std::string, std::string> properties = experimentProperties(e);
  out << properties.size() << " experiment properties\n";
  for (const auto& [key, value] : properties) out << key << " = " << value << "\n";
  out << "Running on " << (e.machine.host.empty() ? "UNKNOWN" : e.machine.host) << "\n";
  out << "Starting at " << ompl::time::as_string(e.start) << "\n";
  out << "<<<|\n" << multiline(e.setup) << "|>>>\n";
  out << "<<<|\n" << multiline(e.machine.cpu_info) << "|>>>\n";
  out << e.seed << " is the random seed\n";
  out << ompl::toString(e.timeout) << " seconds per run\n";
  out << "0 MB per run\n";  // no memory limit
  out << e.trials << " runs per planner\n";
  out << ompl::toString(e.total_time) << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i) {
    out << '|'
        << ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
               .asString();
  }
  out << "\n";
  out << e.planners.size() << " planners\n";
  for (const BenchPlanner& planner : e.planners) {
    out << planner.name << "\n";
    out << planner.settings.size() << " common properties\n";
    for (const auto& [key, value] : planner.settings) out << key << " = " << value << "\n";

    std::vector<std::map<std::string, std::string>> runs;
    std::set<std::string> names;  // sorted, as OMPL sorts them
    for (const BenchRun& run : planner.runs) {
      runs.push_back(runProperties(run));
      for (const auto& property : runs.back()) names.insert(property.first);
    }
    out << names.size() << " properties for each run\n";
    for (const std::string& name : names) out << name << "\n";
    out << runs.size() << " runs\n";
    for (const auto& run : runs) {
      for (const std::string& name : names) {
        const auto it = run.find(name);
        if (it != run.end()) out << it->second;
        out << "; ";
      }
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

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

BenchRun runFromProperties(LogReader& reader, const std::map<std::string, std::string>& p) {
  const auto get = [&](const char* key) -> const std::string* {
    const auto it = p.find(key);
    return it == p.end() || it->second.empty() ? nullptr : &it->second;
  };
  const auto flag = [&](const char* key) {
    const std::string* v = get(key);
    return v != nullptr && reader.integer(*v) != 0;
  };
  const auto integer = [&](const char* key) {
    const std::string* v = get(key);
    return v ? reader.integer(*v) : 0;
  };
  const auto real = [&](const char* key) {
    const std::string* v = get(key);
    return v ? reader.real(*v) : 0.0;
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

MeanSe meanAndStandardError(const std::vector<double>& values) {
  MeanSe r;
  r.n = values.size();
  if (r.n == 0) return r;
  double sum = 0;
  for (const double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n < 2) return r;
  double squares = 0;
  for (const double v : values) squares += (v - r.mean) * (v - r.mean);
  r.se = std::sqrt(squares / static_cast<double>(r.n - 1)) / std::sqrt(static_cast<double>(r.n));
  return r;
}

namespace {

/// "mean (se)" with `decimals` places; the paper prints a standard error of 0 as "(0)".
std::string cell(const MeanSe& m, int decimals) {
  if (m.n == 0) return "–";
  const std::string mean = fmt::format("{:.{}f}", m.mean, decimals);
  if (m.n < 2) return mean + " (–)";
  if (m.se == 0) return mean + " (0)";
  return fmt::format("{} ({:.{}f})", mean, m.se, decimals);
}

/// The paper's results (Tables I-III) for one family, as printed there.
struct PaperColumn {
  const char* family;
  const char *success, *time, *length, *nodes;
  const char *simplify_time, *simplified_length, *improvement;
  const char *feasible_checked, *feasible_unchecked;
  const char* none = "";  ///< rows the paper does not have
};

constexpr PaperColumn kPaper[] = {
    {"reverse", "0.96 (0.03)", "16.5 (0.9)", "25.6 (0.7)", "44.1 (2.4)", "26.5 (1.4)", "12.1 (0.1)",
     "51.5 (1.2)", "1.00 (0)", "0.60 (0.07)"},
    {"transform", "0.96 (0.03)", "55.0 (5.6)", "23.7 (0.8)", "86.2 (9.6)", "41.8 (2.7)",
     "12.0 (0.1)", "46.8 (1.7)", "1.00 (0)", "0.42 (0.07)"},
    {"rotate", "1.00 (0)", "61.5 (6.6)", "15.2 (0.5)", "57.4 (6.0)", "28.0 (2.0)", "8.0 (0.1)",
     "44.9 (1.7)", "1.00 (0)", "0.56 (0.07)"},
};

const PaperColumn* paperColumn(const std::string& column) {
  for (const PaperColumn& p : kPaper) {
    if (column == p.family) return &p;
  }
  return nullptr;
}

/// A Markdown table: one column per summary column (each of the paper's families followed by
/// the paper's value), one row per metric.
class Table {
 public:
  explicit Table(const std::vector<std::string>& columns) : columns_(columns) {
    header_ = "| |";
    rule_ = "|---|";
    for (const std::string& c : columns_) {
      header_ += " " + c + " |";
      rule_ += "---|";
      if (paperColumn(c)) {
        header_ += " " + c + " (paper) |";
        rule_ += "---|";
      }
    }
  }
  /// A row: `ours(column)` for each column, `paper(p)` next to the paper's families.
  void row(const std::string& label, const std::function<std::string(const std::string&)>& ours,
           const std::function<std::string(const PaperColumn&)>& paper = {}) {
    std::string line = "| " + label + " |";
    for (const std::string& c : columns_) {
      line += " " + ours(c) + " |";
      if (const PaperColumn* p = paperColumn(c)) line += " " + (paper ? paper(*p) : "") + " |";
    }
    rows_.push_back(line);
  }
  std::string text() const {
    std::string t = header_ + "\n" + rule_ + "\n";
    for (const std::string& r : rows_) t += r + "\n";
    return t;
  }

 private:
  std::vector<std::string> columns_;
  std::string header_, rule_;
  std::vector<std::string> rows_;
};

/// The runs of the variant with (or without) motion checks in `column`.
std::vector<const BenchRun*> runsOf(const BenchExperiment& e, const std::string& column,
                                    bool motion_checks) {
  std::vector<const BenchRun*> runs;
  for (const BenchPlanner& p : e.planners) {
    if (p.column != column || p.motion_checks != motion_checks) continue;
    for (const BenchRun& r : p.runs) runs.push_back(&r);
  }
  return runs;
}

/// Mean and standard error of `value` over the runs that pass `filter`.
MeanSe over(const std::vector<const BenchRun*>& runs,
            const std::function<bool(const BenchRun&)>& filter,
            const std::function<double(const BenchRun&)>& value) {
  std::vector<double> values;
  for (const BenchRun* r : runs) {
    if (filter(*r)) values.push_back(value(*r));
  }
  return meanAndStandardError(values);
}

bool any(const BenchRun&) { return true; }
bool solved(const BenchRun& r) { return r.solved; }
bool feasible(const BenchRun& r) { return r.solved && r.feasible; }
bool simplified(const BenchRun& r) { return feasible(r) && r.stats.raw_length > 0; }

/// A row of Tables I-III: mean (se) of `value` over the runs that pass `filter`.
struct Metric {
  const char* label;
  bool (*filter)(const BenchRun&);
  double (*value)(const BenchRun&);
  int decimals;
  const char* PaperColumn::*paper;  ///< the paper's value, for the variant it ran
};

const Metric kPlanning[] = {
    {"Success Rate", any, [](const BenchRun& r) { return r.solved ? 1.0 : 0.0; }, 2,
     &PaperColumn::success},
    {"Solve Time (s)", solved, [](const BenchRun& r) { return r.stats.solve_time; }, 1,
     &PaperColumn::time},
    {"Solution Length", solved, [](const BenchRun& r) { return double(r.stats.raw_length); }, 1,
     &PaperColumn::length},
    {"Num. Nodes", solved, [](const BenchRun& r) { return double(r.stats.nodes); }, 1,
     &PaperColumn::nodes},
    {"Valid (sast validate, replay)", feasible,
     [](const BenchRun& r) { return r.raw_valid ? 1.0 : 0.0; }, 2, &PaperColumn::none},
};

const Metric kSimplification[] = {
    {"Simplify Time (s)", feasible, [](const BenchRun& r) { return r.stats.simplify_time; }, 1,
     &PaperColumn::simplify_time},
    {"Simplified Solution Length", feasible,
     [](const BenchRun& r) { return double(r.stats.length); }, 1, &PaperColumn::simplified_length},
    {"Improvement (%)", simplified,
     [](const BenchRun& r) {
       return 100.0 * (r.stats.raw_length - r.stats.length) / r.stats.raw_length;
     },
     1, &PaperColumn::improvement},
    {"Valid (sast validate, replay)", feasible,
     [](const BenchRun& r) { return r.valid ? 1.0 : 0.0; }, 2, &PaperColumn::none},
    {"Changes Tried", feasible, [](const BenchRun& r) { return double(r.simplify_tried); }, 1,
     &PaperColumn::none},
    {"Stable() Calls", feasible,
     [](const BenchRun& r) { return double(r.simplify_stability_checks); }, 1, &PaperColumn::none},
    {"Motion Plans", feasible, [](const BenchRun& r) { return double(r.simplify_motion_plans); }, 1,
     &PaperColumn::none},
};

/// The row of `metric` over the runs of one variant; the paper's value only beside the
/// variant the paper ran (with motion checks) unless `paper_always`.
void addRow(Table& table, const BenchExperiment& e, bool checks, const Metric& m,
            bool paper_always = false) {
  table.row(
      m.label,
      [&](const std::string& c) {
        return cell(over(runsOf(e, c, checks), m.filter, m.value), m.decimals);
      },
      [&](const PaperColumn& p) { return checks || paper_always ? p.*m.paper : ""; });
}

std::string variantName(bool checks) {
  return checks ? "with motion checks" : "without motion checks";
}

}  // namespace

std::string benchSummaryMarkdown(const BenchExperiment& e) {
  std::vector<std::string> columns;
  bool variants[2] = {false, false};  // [motion_checks]
  std::vector<std::string> activities;
  for (const BenchPlanner& p : e.planners) {
    if (std::find(columns.begin(), columns.end(), p.column) == columns.end()) {
      columns.push_back(p.column);
    }
    variants[p.motion_checks ? 1 : 0] = true;
    for (const BenchRun& r : p.runs) {
      for (const auto& a : r.profile) {
        if (std::find(activities.begin(), activities.end(), a.first) == activities.end()) {
          activities.push_back(a.first);
        }
      }
    }
  }
  std::vector<bool> ran;  // the variants run, with motion checks first
  for (const bool checks : {true, false}) {
    if (variants[checks ? 1 : 0]) ran.push_back(checks);
  }

  // A log of a run with --no-simplify has no simplification to tabulate (its simplified
  // columns repeat the raw plans); logs without the property are of runs that simplified.
  const auto simplify = e.parameters.find("simplify BOOLEAN");
  const bool simplified = simplify == e.parameters.end() || simplify->second != "0";

  std::string md = "# sast bench: summary\n\n";
  md += fmt::format("- Machine: {}, {} logical cores (host {})\n", e.machine.cpu_model,
                    e.machine.cores, e.machine.host);
  md += fmt::format("- Runs: {} trials per column, timeout {} s, {} sampler thread{}, seed {}\n",
                    e.trials, ompl::toString(e.timeout), e.threads, e.threads == 1 ? "" : "s",
                    e.seed);
  if (e.shard_count > 1)
    md += fmt::format("- Shard {} of {}: the trials t (from 0) with t mod {} = {}\n", e.shard_index,
                      e.shard_count, e.shard_count, e.shard_index - 1);
  md += fmt::format("- Started {}, {:.0f} s in all; {}\n\n", ompl::time::as_string(e.start),
                    e.total_time, e.version);
  md +=
      "Each cell: mean (standard error = sample standard deviation / sqrt(n)), as in the "
      "paper; \"–\" where there is no run to average. The paper's numbers (50 trials, 300 s, "
      "AMD 5900x, 6 threads) stand next to its families.\n";

  for (const bool checks : ran) {
    Table planning(columns);
    for (const Metric& m : kPlanning) addRow(planning, e, checks, m);
    planning.row(
        "Runs", [&](const std::string& c) { return std::to_string(runsOf(e, c, checks).size()); },
        [checks](const PaperColumn&) { return checks ? "50" : ""; });
    md += "\n## Table I: planning, " + variantName(checks) + "\n\n";
    md +=
        "Solve time, solution length (moves, before simplification) and nodes: solved runs. "
        "Valid: share of the solved runs with motions whose plan, as the search found it, "
        "passes `sast validate` (physics replay included).\n\n";
    md += planning.text();

    md += "\n## Table II: simplification, " + variantName(checks) + "\n\n";
    if (!simplified) {
      md += "Not run: the plans were not simplified (`--no-simplify`).\n";
      continue;
    }
    Table simplification(columns);
    for (const Metric& m : kSimplification) addRow(simplification, e, checks, m);
    md +=
        "Over solved runs whose motions are feasible; improvement = share of the moves "
        "removed; valid: share of simplified plans passing `sast validate` (physics replay "
        "included); changes tried, Stable() calls and motion plans: the simplification's "
        "counts per run.\n\n";
    md += simplification.text();
  }

  if (variants[0]) {
    Table feasibility(columns);
    for (const bool checks : ran) {
      const Metric m{checks ? "w/ Motion Checks" : "w/o Motion Checks", solved,
                     [](const BenchRun& r) { return r.feasible ? 1.0 : 0.0; }, 2,
                     checks ? &PaperColumn::feasible_checked : &PaperColumn::feasible_unchecked};
      addRow(feasibility, e, checks, m, true);
    }
    md += "\n## Table III: feasibility of solutions\n\n";
    md += "Share of solved runs whose TRANSIT and TRANSFER motions could all be planned.\n\n";
    md += feasibility.text();
  }

  std::vector<std::string> failures;  // the first-failure categories, sorted
  for (const BenchPlanner& p : e.planners)
    for (const BenchRun& r : p.runs)
      if (r.solved && !r.feasible) failures.push_back(r.first_failure);
  std::sort(failures.begin(), failures.end());
  failures.erase(std::unique(failures.begin(), failures.end()), failures.end());
  for (const bool checks : ran) {
    if (failures.empty()) break;
    Table first(columns);
    bool any_run = false;
    for (const std::string& f : failures) {
      std::size_t total = 0;
      first.row(f.empty() ? "(not recorded)" : f, [&](const std::string& c) {
        std::size_t n = 0;
        for (const BenchRun* r : runsOf(e, c, checks))
          n += r->solved && !r->feasible && r->first_failure == f;
        total += n;
        return std::to_string(n);
      });
      any_run = any_run || total > 0;
    }
    if (!any_run) continue;
    md += "\n## First failures of infeasible plans, " + variantName(checks) + "\n\n";
    md +=
        "Solved runs whose motions could not all be planned, by the first TRANSIT or TRANSFER "
        "that failed (query, motion status, straight segment and cause).\n\n";
    md += first.text();
  }

  for (const bool checks : ran) {
    if (activities.empty()) break;
    Table profile(columns);
    auto seconds = [&](const std::string& c, const std::function<double(const BenchRun&)>& f) {
      return cell(over(runsOf(e, c, checks), any, f), 2);
    };
    for (const std::string& a : activities) {
      profile.row(a, [&](const std::string& c) {
        return seconds(c, [&a](const BenchRun& r) {
          for (const auto& p : r.profile) {
            if (p.first == a) return p.second;
          }
          return 0.0;
        });
      });
    }
    profile.row("solve time", [&](const std::string& c) {
      return seconds(c, [](const BenchRun& r) { return r.stats.solve_time; });
    });
    md += "\n## Where the time goes, " + variantName(checks) + "\n\n";
    md += "Mean seconds per run (all runs) in each activity of the search.\n\n";
    md += profile.text();
  }
  return md;
}

}  // namespace sast
