// SPDX-License-Identifier: BSD-3-Clause
// The subcommands of the `sast` executable. Each add* function registers one subcommand on
// `app`; its callback stores the command's exit status in `status`.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sast/core/params.h"
#include "sast/motion/trajectory.h"

namespace sast::cli {

/// Exit statuses shared by all subcommands (docs/formats.md).
enum Status : int {
  kOk = 0,
  kInvalid = 1,        ///< a valid file that describes an invalid problem or plan
  kMalformed = 2,      ///< unreadable or malformed input, bad arguments
  kNoPlan = 3,         ///< no plan within the time limit
  kInternal = 4,       ///< an internal error (a bug): not the user's input
  kRejected = 5,       ///< `plan`: the plan found fails validation (a bug), not written
  kFailed = 6,         ///< `plan`: a plan of arrangements whose motions are infeasible
  kInterrupted = 130,  ///< stopped by Ctrl-C (SIGINT): `plan`, or `bench` after writing its runs
                       ///< (SIGTERM: 143, SIGHUP: 129, likewise)
};

/// `j`, a --json object, with the keys that say what it is (docs/formats.md): "format"
/// (`format`, "sast-NAME/MAJOR.MINOR") and "sast_version" (the sast that wrote it).
inline nlohmann::json versioned(nlohmann::json j, const char* format) {
  j["format"] = format;
  j["sast_version"] = SAST_VERSION;
  return j;
}

/// `sast check PROBLEM`: are start and goal collision-free and stable?
void addCheck(CLI::App& app, int& status);
/// Empty when `text` is a valid seed, else why not: a CLI11 validator for --seed options. CLI11
/// alone would wrap "-1" around to 2^64 - 1 and saturate overflowing values, so seeds are
/// checked as plain digits.
std::string seedError(const std::string& text);

/// A CLI11 check that a number lies in [lo, hi] (docs/formats.md lists each option's range);
/// its message is rangeError()'s.
CLI::Validator inRange(double lo, double hi, const std::string& unit = "");

/// A CLI11 check that a number is valid for the parameter `info` describes (its range, or 0 where
/// that is valid too); its message is paramError()'s.
CLI::Validator paramCheck(const ParamInfo& info);

/// "--" and `key` with '-' for '.' and '_' ("motion.transit_timeout": "--motion-transit-timeout").
std::string flagName(const std::string& key);

/// The option `flag` (empty: flagName(key)) of `cmd` that sets the number at dotted `key` of
/// `params`, with the description's doc and unit as its help and its range as its check: every
/// numeric option of a parameter comes from Described<S>.
template <class S>
CLI::Option* addParamOption(CLI::App* cmd, S& params, const std::string& key,
                            const std::string& flag = "") {
  CLI::Option* added = nullptr;
  forEachParam(params, "", [&](const std::string& k, auto& v, const ParamInfo& info) {
    using T = std::decay_t<decltype(v)>;
    if (k != key) return;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const std::string unit = info.unit[0] ? std::string(" (") + info.unit + ")" : "";
      added = cmd->add_option(flag.empty() ? flagName(key) : flag, v, info.doc + unit)
                  ->check(paramCheck(info))
                  ->capture_default_str();
    }
  });
  if (added == nullptr) throw std::logic_error("addParamOption: no number at " + key);
  return added;
}

/// Every `--set KEY=VALUE` of `sets` applied, in order, to the parameter at KEY of `params`
/// (setParam()); `context` names the option in errors.
template <class S>
void applySets(S& params, const std::vector<std::string>& sets, const std::string& context) {
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos)
      throw InputError(context + ": '" + printable(set) + "' is not KEY=VALUE");
    setParam(params, set.substr(0, eq), set.substr(eq + 1), context);
  }
}

/// Help of --set (plan and bench).
inline constexpr const char* kSetHelp =
    "KEY=VALUE: set any planner parameter by its plan-file key (motion.transit_timeout=2, "
    "sampler.settle_time=0.5; `sast params` lists them); repeatable, applied after the other "
    "options";

/// Valid ranges of the options of `sast plan` and `sast bench` that are not parameters.
inline constexpr int kMaxShards = 100000;  ///< --shard I/N: N at most this

/// Help of --uniform-orientations, a flag of `sast plan` and `sast bench`.
inline constexpr const char* kUniformOrientationsHelp =
    "SampleArrangement as in the paper: object orientations uniform over SO(3) (default: each "
    "object in a resting pose, its start or goal one preferred, turned about the vertical; "
    "docs/planner.md)";

/// Help of --json (check, validate, plan).
inline constexpr const char* kJsonHelp =
    "print the result as one JSON object on stdout instead of text (docs/formats.md)";

/// Help of --exact-checks (plan and bench).
inline constexpr const char* kExactChecksHelp =
    "check the arm's states with its exact collision shapes through FCL (default: the "
    "conservative capsule model, ~20x faster; docs/motion.md)";

/// Help of --generic-ik (plan and bench).
inline constexpr const char* kGenericIkHelp =
    "solve a URDF arm's IK with the generic solver even where its chain is the Panda's and the "
    "closed form applies (docs/robot.md; the built-in Panda keeps its closed form)";

/// `sast generate FAMILY [--seed N] [-o FILE]`: writes a problem of the paper's Fig. 4.
void addGenerate(CLI::App& app, int& status);
/// `sast view PROBLEM [PLAN] -o FILE.html`: the HTML replay.
void addView(CLI::App& app, int& status);
/// `sast validate PROBLEM PLAN`: checks a plan independently of the planner.
void addValidate(CLI::App& app, int& status);
/// `sast bench FAMILY|PROBLEM... [--trials N] [--timeout S] [--seed N] [--log FILE]
/// [--summary FILE]`: the paper's experiments.
void addBench(CLI::App& app, int& status);
/// `sast bench-merge LOG...`: the shards of one `sast bench --shard` run as one log and summary.
void addBenchMerge(CLI::App& app, int& status);
/// The flags of TimingParams' fields on `cmd` (plan, trajectory).
void addTimingOptions(CLI::App* cmd, TimingParams& params);
/// `sast trajectory PROBLEM PLAN [-o FILE] [--format F] [--period S]`: exports the timed motion.
void addTrajectory(CLI::App& app, int& status);
/// `sast params`: the planner's parameters, their defaults, ranges and meanings.
void addParams(CLI::App& app, int& status);
/// `sast plan PROBLEM [-o PLAN] [--seed N] [--timeout S] [--threads T] [--no-simplify]
/// [--no-motion-checks] [--html FILE]`: solves a problem with SAST.
void addPlan(CLI::App& app, int& status);

}  // namespace sast::cli
