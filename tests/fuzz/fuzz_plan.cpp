// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the plan loader on arbitrary text, against tests/data/two_cubes.yaml
// (scripts/fuzz runs it with the seed corpus in tests/fuzz/corpus/plan). Any input either loads
// or throws InputError; a plan that loads writes out and reads back to the same shape.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sast/core/error.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sast::Problem problem =
      sast::loadProblem(std::string(SAST_TEST_DATA) + "/two_cubes.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sast::Plan plan = sast::parsePlan(text, "fuzz.json", problem);
    const sast::Plan again = sast::parsePlan(sast::planToJson(plan, problem), "fuzz.json", problem);
    if (again.steps.size() != plan.steps.size() ||
        again.arrangements.size() != plan.arrangements.size())
      std::abort();
  } catch (const sast::InputError&) {
    // bad input, reported as such: fine
  }
  return 0;
}
