// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/error.h"

#include <cstdio>

namespace sast {

namespace {

/// c as it appears in a one-line message.
std::string escaped(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (c == '\n') return "\\n";
  if (c == '\t') return "\\t";
  if (u < 0x20 || u == 0x7f) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    return buf;
  }
  return std::string(1, c);
}

}  // namespace

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string rangeError(double v, double lo, double hi, const std::string& unit) {
  if (v >= lo && v <= hi) return "";
  return formatNumber(v) + " is outside the valid range [" + formatNumber(lo) + ", " +
         formatNumber(hi) + "]" + unit;
}

void requireInRange(double v, double lo, double hi, const std::string& key,
                    const std::string& unit) {
  const std::string e = rangeError(v, lo, hi, unit);
  if (!e.empty()) throw InputError(key + ": " + e);
}

std::string printable(const std::string& text, std::size_t max) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() <= max; ++i) out += escaped(text[i]);
  if (i == text.size() && out.size() <= max) return out;
  // Too long: the first and last characters, about half of `max` each, around "...".
  const std::size_t keep = max > 3 ? max - 3 : 0, head = (keep + 1) / 2, tail = keep - head;
  std::string end;
  for (std::size_t j = text.size(); j > 0 && end.size() < tail; --j)
    end = escaped(text[j - 1]) + end;
  return out.substr(0, head) + "..." + end.substr(end.size() > tail ? end.size() - tail : 0);
}

}  // namespace sast
