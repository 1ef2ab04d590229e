// SPDX-License-Identifier: BSD-3-Clause
// `sast view PROBLEM -o FILE.html`: writes the self-contained HTML replay.
#include <iostream>

#include "cli/commands.h"
#include "sast/core/problem_io.h"
#include "sast/io/html_view.h"

namespace sast::cli {

void addView(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("view", "Write a self-contained 3D replay (HTML) of a problem");
  auto problem = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("PROBLEM", *problem, "problem file (YAML)")->required();
  cmd->add_option("-o,--output", *output, "HTML file to write")->required();
  cmd->callback([problem, output, &status] {
    saveHtmlView(loadProblem(*problem), *output);
    std::cerr << "wrote " << *output << "\n";
    status = kOk;
  });
}

}  // namespace sast::cli
