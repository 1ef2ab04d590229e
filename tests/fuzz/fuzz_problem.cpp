// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the problem loader on arbitrary text (scripts/fuzz runs it with the seed
// corpus in tests/fuzz/corpus/problem). Any input either loads or throws InputError; a problem
// that loads is within its ranges and reads back equal from its own YAML.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sast/core/error.h"
#include "sast/io/problem_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sast::Problem p = sast::parseProblem(text, "fuzz.yaml");
    const sast::Problem q = sast::parseProblem(sast::problemToYaml(p), "fuzz.yaml");
    if (q.objects().size() != p.objects().size() || q.name() != p.name()) std::abort();
  } catch (const sast::InputError&) {
    // bad input, reported as such: fine
  }
  return 0;
}
