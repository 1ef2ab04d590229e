// SPDX-License-Identifier: BSD-3-Clause
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "sast/io/file_io.h"
#include "sast/io/problem_io.h"
#include "sast/problems/generators.h"

namespace sast::cli {

namespace {
struct GenerateOptions {
  std::string family;
  std::uint64_t seed = 1;
  int objects = 0;     ///< 0: the family's own number
  std::string output;  ///< empty: stdout
};

}  // namespace

std::string seedError(const std::string& text) {
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) {
    errno = 0;
    std::strtoull(text.c_str(), nullptr, 10);
    if (errno == 0) return "";
  }
  return "'" + text + "' is not an integer in [0, 2^64 - 1]";
}

void addGenerate(CLI::App& app, int& status) {
  auto opts = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Write a randomised problem of a family (the paper's Fig. 4, or ordinary objects) as YAML");
  cmd->add_option("family", opts->family, "one of " + problemFamilyList())->required();
  cmd->add_option("--seed", opts->seed, "random seed; the same seed gives the same file")
      ->capture_default_str()
      ->check(CLI::Validator(seedError, "UINT"));
  cmd->add_option("--objects", opts->objects,
                  "number of cubes of 'stacks' (default 6); the other families have a fixed number")
      ->check(inRange(kMinStackObjects, kMaxStackObjects));
  cmd->add_option("-o,--output", opts->output, "output file (default: stdout)");
  cmd->callback([opts, &status] {
    if (!opts->output.empty()) checkOutputPath(opts->output, "--output");
    const Problem problem = generate(opts->family, opts->seed, opts->objects);
    if (opts->output.empty()) {
      std::cout << problemToYaml(problem);
    } else {
      saveProblem(problem, opts->output);
    }
    status = kOk;
  });
}

}  // namespace sast::cli
