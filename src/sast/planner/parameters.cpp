// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/parameters.h"

#include <algorithm>
#include <string>

namespace sast {

RunParameters runParameters(const SastParams& search) { return recordParams(search); }

RunParameters runParameters(const SimplifyParams& simplify) {
  return recordParams(simplify, "simplify.");
}

RunParameters runParameters(const TimingParams& timing) { return recordParams(timing, "timing."); }

void recordParameters(Plan& plan, const RunParameters& values) {
  for (const auto& [key, value] : values) {
    const auto same = [&key = key](const auto& p) { return p.first == key; };
    const auto it = std::find_if(plan.parameters.begin(), plan.parameters.end(), same);
    if (it != plan.parameters.end())
      it->second = value;
    else
      plan.parameters.emplace_back(key, value);
  }
}

}  // namespace sast
