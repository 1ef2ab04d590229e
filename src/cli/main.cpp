// SPDX-License-Identifier: BSD-3-Clause
// `sast`: a thin command-line layer over the sast library.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <iostream>

#include "cli/commands.h"
#include "cli/terminal.h"
#include "sast/core/error.h"
#include "sast/core/log.h"

int main(int argc, char** argv) {
  using namespace sast::cli;
  CLI::App app{
      "sast: Stable Arrangement Search Trees, object rearrangement planning with an "
      "embedded physics simulator"};
  app.set_version_flag("--version", std::string("sast ") + SAST_VERSION);
  app.require_subcommand(1);
  // Messages on stderr (results go to stdout): the log of sast and of DART and OMPL under it,
  // the profile and progress lines; errors are printed below, whatever the level.
  sast::logToStderr();
  removeTemporariesOnSignals();
  spdlog::set_level(spdlog::level::info);
  app.fallthrough();  // the options below may also follow the subcommand
  auto* verbose = app.add_flag_function(
      "-v,--verbose",
      [](std::int64_t count) {
        spdlog::set_level(count >= 2 ? spdlog::level::trace : spdlog::level::debug);
      },
      "more messages on stderr: -v the details of sast, DART and OMPL (their warnings), -vv "
      "everything they say");
  app.add_flag_callback(
         "-q,--quiet", [] { spdlog::set_level(spdlog::level::warn); },
         "no messages on stderr but warnings and errors (no progress or profile lines)")
      ->excludes(verbose);
  app.add_option_function<double>(
         "--progress-interval", [](double s) { StatusLine::setLinePeriod(s); },
         "s between progress lines when stderr is not a terminal (default 10)")
      ->check(inRange(0.01, 3600, " s"));
  int status = kOk;
  addCheck(app, status);
  addGenerate(app, status);
  addView(app, status);
  addValidate(app, status);
  addPlan(app, status);
  addBench(app, status);
  addBenchMerge(app, status);
  addTrajectory(app, status);
  addParams(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kMalformed;
  } catch (const sast::InputError& e) {
    // One line of bounded length, whatever the message quotes from the input.
    std::cerr << "error: " << sast::printable(e.what(), 1000) << "\n";
    return kMalformed;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what()
              << " (a bug in sast, not in the input: please report it with the command line)\n";
    return kInternal;
  }
  // A full disk, /dev/full or a closed pipe: the results did not reach stdout.
  if (!std::cout.flush()) {
    std::cerr << "error: cannot write to stdout (a full disk or a closed pipe?)\n";
    return kMalformed;
  }
  return status;
}
