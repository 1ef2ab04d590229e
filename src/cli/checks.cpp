// SPDX-License-Identifier: BSD-3-Clause
// Checks of option values shared by the subcommands.
#include <string>

#include "cli/commands.h"
#include "sast/core/error.h"

namespace sast::cli {

namespace {

/// A CLI11 check: empty when `text` is a number for which `why` says nothing.
template <class Why>
CLI::Validator numberCheck(Why why, const std::string& description) {
  return CLI::Validator(
      [why](const std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return "'" + printable(text) + "' is not a number";
        return why(v);
      },
      description);
}

}  // namespace

CLI::Validator inRange(double lo, double hi, const std::string& unit) {
  return numberCheck([=](double v) { return rangeError(v, lo, hi, unit); },
                     "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
}

CLI::Validator paramCheck(const ParamInfo& info) {
  return numberCheck([info](double v) { return paramError(v, info); },
                     "[" + formatNumber(info.range.lo) + ", " + formatNumber(info.range.hi) + "]" +
                         (info.zero_allowed ? " or 0" : ""));
}

std::string flagName(const std::string& key) {
  std::string flag = "--" + key;
  for (char& c : flag)
    if (c == '.' || c == '_') c = '-';
  return flag;
}

}  // namespace sast::cli
