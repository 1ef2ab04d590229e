// SPDX-License-Identifier: BSD-3-Clause
// The Markdown summary of a benchmark: the paper's Tables I-III and where the time went
// (bench_log.h).
#include <fmt/format.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "sast/experiments/bench_log.h"

namespace sast {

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
