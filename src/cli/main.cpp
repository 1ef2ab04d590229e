// SPDX-License-Identifier: BSD-3-Clause
// `sast`: a thin command-line layer over the sast library.
#include <iostream>

#include "cli/commands.h"
#include "sast/core/error.h"

int main(int argc, char** argv) {
  using namespace sast::cli;
  CLI::App app{
      "sast: Stable Arrangement Search Trees, object rearrangement planning with an "
      "embedded physics simulator"};
  app.set_version_flag("--version", std::string("sast ") + SAST_VERSION);
  app.require_subcommand(1);
  int status = kOk;
  addCheck(app, status);
  addGenerate(app, status);
  addView(app, status);
  addValidate(app, status);
  addPlan(app, status);
  addBench(app, status);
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
  return status;
}
