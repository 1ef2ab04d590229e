// SPDX-License-Identifier: BSD-3-Clause
// `sast view PROBLEM [PLAN] -o FILE.html`: writes the self-contained HTML replay.
#include <spdlog/spdlog.h>

#include <optional>

#include "cli/commands.h"
#include "sast/io/file_io.h"
#include "sast/io/html_view.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"

namespace sast::cli {

void addView(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "view",
      "Write a self-contained 3D replay (HTML) of a plan, or of a problem's start and goal");
  auto problem_path = std::make_shared<std::string>();
  auto plan_path = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto params = std::make_shared<HtmlViewParams>();
  cmd->add_option("PROBLEM", *problem_path, "problem file (YAML)")->required();
  cmd->add_option("PLAN", *plan_path, "plan file (JSON); without it: start and goal only");
  cmd->add_option("-o,--output", *output, "HTML file to write")->required();
  addParamOption(cmd, *params, "max_joint_step");
  cmd->callback([=, &status] {
    checkOutputPath(*output, "--output");
    const Problem problem = loadProblem(*problem_path);
    std::optional<Plan> plan;
    if (!plan_path->empty()) plan = loadPlan(*plan_path, problem);
    saveHtmlView(problem, plan ? &*plan : nullptr, *output, *params);
    spdlog::info("wrote {}", *output);
    status = kOk;
  });
}

}  // namespace sast::cli
