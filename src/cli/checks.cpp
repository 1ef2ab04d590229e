// SPDX-License-Identifier: BSD-3-Clause
// Checks of option values shared by the subcommands.
#include <string>

#include "cli/commands.h"
#include "sast/core/error.h"

namespace sast::cli {

CLI::Validator inRange(double lo, double hi, const std::string& unit) {
  return CLI::Validator(
      [=](const std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return "'" + printable(text) + "' is not a number";
        return rangeError(v, lo, hi, unit);
      },
      "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
}

}  // namespace sast::cli
