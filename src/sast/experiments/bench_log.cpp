// SPDX-License-Identifier: BSD-3-Clause
// Writing OMPL's benchmark log (bench_log.h).
#include "sast/experiments/bench_log.h"

#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "sast/experiments/bench_log_keys.h"

namespace sast {

using bench_detail::kShardKey;
using bench_detail::kShardsKey;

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

}  // namespace sast
