// SPDX-License-Identifier: BSD-3-Clause
// `sast params`: every parameter of `sast plan` by the key that `--set` and the plan file's
// `parameters` use, with its default, valid values, unit and meaning (Described<S>).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"

namespace sast::cli {

namespace {

void print(const std::vector<ParamHelp>& params) {
  for (const ParamHelp& h : params)
    std::cout << fmt::format("{}\n    {} ({}), default {}, valid: {}\n", h.key, h.info.doc, h.kind,
                             h.value, h.range);
}

}  // namespace

void addParams(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand(
      "params",
      "List the planner's parameters (`sast plan --set KEY=VALUE`, the plan file's "
      "`parameters`) with their defaults, valid values, units and meanings");
  cmd->callback([&status] {
    print(paramHelp(SastParams{}));
    print(paramHelp(SimplifyParams{}, "simplify."));
    print(paramHelp(TimingParams{}, "timing."));
    status = kOk;
  });
}

}  // namespace sast::cli
