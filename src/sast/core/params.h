// SPDX-License-Identifier: BSD-3-Clause
// Parameters described once. Each parameter struct S (SastParams, MotionParams, ...) stays a
// plain struct of values with their defaults; next to it, a specialisation of Described<S> lists
// its fields in declaration order, each with its name, unit, valid range and one line of
// documentation (OMPL's declareParam idea, as data). Everything that names a parameter comes from
// there: the plan file's `parameters` (recordParams), the range checks of the library's entry
// points (checkParams), the CLI's `--set KEY=VALUE` and its help (setParam, paramHelp, and
// describeParam for flags of their own), the Python keywords (python/params.h) and the bench's
// settings. tests/core/test_params.cpp fails when a field of a struct is not described.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/core/plan.h"

namespace sast {

/// What one parameter is, besides its value.
struct ParamInfo {
  const char* name = "";   ///< the field's name: the plan file's key (dotted), the Python keyword
  const char* unit = "";   ///< "s", "m", "rad", "m and rad", ...; "" for counts, flags, choices
  ValueRange range{0, 0};  ///< numbers (and each number of a list): the valid values, inclusive
  const char* doc = "";    ///< one line
  /// 0 is valid too, besides `range` (it switches the feature off, as the doc says).
  bool zero_allowed = false;
  /// false: not among the plan file's `parameters` (the plan has a key of its own for it).
  bool recorded = true;

  ParamInfo() = default;
  /// A flag, a choice or a nested parameter struct.
  ParamInfo(const char* name_, const char* doc_) : name(name_), doc(doc_) {}
  /// A number, or a list of numbers, valid in [lo, hi].
  ParamInfo(const char* name_, const char* unit_, double lo, double hi, const char* doc_)
      : name(name_), unit(unit_), range{lo, hi}, doc(doc_) {}

  /// This description with 0 valid besides the range.
  ParamInfo orZero() const {
    ParamInfo p = *this;
    p.zero_allowed = true;
    return p;
  }
  /// This description, not recorded in the plan file.
  ParamInfo unrecorded() const {
    ParamInfo p = *this;
    p.recorded = false;
    return p;
  }
};

/// The names of an enumeration's values, specialised for each enumeration that is a parameter:
///   template <> struct ParamChoices<E> {
///     static constexpr std::pair<E, const char*> values[] = {{E::A, "a"}, {E::B, "b"}};
///   };
template <class E>
struct ParamChoices;

/// The description of parameter struct S, specialised next to S:
///   template <> struct Described<S> {
///     static constexpr const char* name = "S";
///     template <class V> static void fields(V& visit) {
///       visit(&S::first, ParamInfo("first", "s", 0, 10, "..."));
///       ...
///     }
///   };
/// `visit` is called once per field, in the order of declaration, with the field's member
/// pointer and its description. A field whose type is itself described is a nested struct (its
/// fields under "name."), a bool a flag, an enumeration a choice (ParamChoices), a
/// std::vector of numbers a list, any other arithmetic type a number.
template <class S>
struct Described;

/// Empty when the number `v` is valid for `info`, else why not: "<v> is outside the valid range
/// [lo, hi] <unit>" (rangeError's words; "(or 0)" added where 0 is valid too).
inline std::string paramError(double v, const ParamInfo& info) {
  if (info.zero_allowed && v == 0) return "";
  const std::string unit = info.unit[0] != '\0' ? std::string(" ") + info.unit : "";
  std::string why = rangeError(v, info.range.lo, info.range.hi, unit);
  if (!why.empty() && info.zero_allowed) why += " (or 0)";
  return why;
}

namespace detail {

template <class T, class = void>
struct IsDescribed : std::false_type {};
template <class T>
struct IsDescribed<T, std::void_t<decltype(Described<T>::name)>> : std::true_type {};

template <class T>
struct IsList : std::false_type {};
template <class T>
struct IsList<std::vector<T>> : std::is_arithmetic<T> {};

/// `v` as the plan file and the messages write it: an integer as digits, a real as %g.
template <class T>
std::string numberText(T v) {
  if constexpr (std::is_integral_v<T>)
    return std::to_string(v);
  else
    return formatNumber(static_cast<double>(v));
}

/// The name of `value` (ParamChoices), "?" for a value without one.
template <class E>
const char* choiceName(E value) {
  for (const auto& [e, name] : ParamChoices<E>::values)
    if (e == value) return name;
  return "?";
}

/// The number in `text`, exactly as written (the whole text, in T's range), or nullopt.
template <class T>
std::optional<T> parseNumber(const std::string& text) {
  if (text.empty() || text.size() > 64) return std::nullopt;
  try {
    std::size_t used = 0;
    if constexpr (std::is_integral_v<T>) {
      if (text[0] == '-' && std::is_unsigned_v<T>) return std::nullopt;
      const long long ll = std::is_unsigned_v<T> ? 0 : std::stoll(text, &used);
      const unsigned long long ull = std::is_unsigned_v<T> ? std::stoull(text, &used) : 0;
      if (used != text.size()) return std::nullopt;
      if constexpr (std::is_unsigned_v<T>) {
        if (ull > std::numeric_limits<T>::max()) return std::nullopt;
        return static_cast<T>(ull);
      } else {
        if (ll < std::numeric_limits<T>::min() || ll > std::numeric_limits<T>::max())
          return std::nullopt;
        return static_cast<T>(ll);
      }
    } else {
      const double d = std::stod(text, &used);
      if (used != text.size()) return std::nullopt;
      return static_cast<T>(d);
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace detail

/// Calls `leaf(key, value, info)` for every parameter of `s` (a reference to its field, const
/// when `s` is) that is not a nested struct, and so for the nested ones' fields, `key` being the
/// dotted key under `prefix` ("motion.robot.ik_restarts").
template <class S, class Leaf>
void forEachParam(S& s, const std::string& prefix, Leaf&& leaf) {
  auto visit = [&](auto member, const ParamInfo& info) {
    auto& value = s.*member;
    using M = std::remove_const_t<std::remove_reference_t<decltype(value)>>;
    const std::string key = prefix + info.name;
    if constexpr (detail::IsDescribed<M>::value)
      forEachParam(value, key + ".", leaf);
    else
      leaf(key, value, info);
  };
  Described<std::remove_const_t<S>>::fields(visit);
}

namespace detail {
/// Converts to any field's type, to probe aggregate initialisation.
struct AnyField {
  template <class U>
  operator U() const;  // NOLINT: implicit on purpose; declared only, used unevaluated
};

template <class T, class... A>
auto bracesTest(int) -> decltype(void(T{std::declval<A>()...}), std::true_type{});
template <class T, class... A>
std::false_type bracesTest(...);

template <class T, std::size_t... I>
constexpr bool initializableFrom(std::index_sequence<I...>) {
  return decltype(bracesTest<T, decltype((void)I, AnyField{})...>(0))::value;
}
}  // namespace detail

/// The number of fields of the aggregate T (a plain struct without base classes): the most
/// initialisers T{...} accepts. tests/core/test_params.cpp compares it with
/// describedFieldCount<T>() for every described struct.
template <class T, std::size_t N = 0>
constexpr std::size_t fieldCount() {
  static_assert(std::is_aggregate_v<T>, "fieldCount needs a plain struct");
  if constexpr (detail::initializableFrom<T>(std::make_index_sequence<N + 1>{}))
    return fieldCount<T, N + 1>();
  else
    return N;
}

/// The number of fields Described<S> lists (a nested struct counts once).
template <class S>
std::size_t describedFieldCount() {
  std::size_t n = 0;
  auto count = [&n](auto, const ParamInfo&) { ++n; };
  Described<S>::fields(count);
  return n;
}

/// Every recorded parameter of `s` by dotted key under `prefix` ("motion.resolution"), in order
/// of declaration: flags as flags, integers as integers, reals as reals, choices by name, lists as
/// their numbers joined by commas.
template <class S>
RunParameters recordParams(const S& s, const std::string& prefix = "") {
  RunParameters out;
  forEachParam(s, prefix, [&out](const std::string& key, const auto& v, const ParamInfo& p) {
    using T = std::decay_t<decltype(v)>;
    if (!p.recorded) return;
    if constexpr (std::is_same_v<T, bool>) {
      out.emplace_back(key, v);
    } else if constexpr (std::is_enum_v<T>) {
      out.emplace_back(key, std::string(detail::choiceName(v)));
    } else if constexpr (detail::IsList<T>::value) {
      std::string joined;
      for (const auto& x : v) joined += (joined.empty() ? "" : ",") + detail::numberText(x);
      out.emplace_back(key, joined);
    } else if constexpr (std::is_integral_v<T>) {
      out.emplace_back(key, static_cast<std::int64_t>(v));
    } else {
      out.emplace_back(key, static_cast<double>(v));
    }
  });
  return out;
}

/// Throws InputError("<context>: <key>: <value> is outside the valid range [lo, hi] <unit>") for
/// the first field of `s` (nested ones included) outside its range; NaN is outside every range.
template <class S>
void checkParams(const S& s, const std::string& context) {
  forEachParam(s, "", [&context](const std::string& key, const auto& v, const ParamInfo& p) {
    using T = std::decay_t<decltype(v)>;
    std::string why;
    if constexpr (detail::IsList<T>::value) {
      for (const auto& x : v)
        if (why.empty()) why = paramError(static_cast<double>(x), p);
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      why = paramError(static_cast<double>(v), p);
    }
    if (!why.empty()) throw InputError(context + ": " + key + ": " + why);
  });
}

/// A parameter's description and its default, for help texts.
struct ParamHelp {
  std::string key;    ///< dotted key
  std::string kind;   ///< "flag", "integer", "real", "choice", "list"
  std::string value;  ///< the default as `--set` takes it
  std::string range;  ///< "[lo, hi] unit" (", or 0" where 0 is valid too), "a|b", "true|false"
  ParamInfo info;     ///< the description
};

/// Every parameter of S (nested ones by dotted key under `prefix`), with the defaults of
/// `defaults`, in order of declaration.
template <class S>
std::vector<ParamHelp> paramHelp(const S& defaults = S{}, const std::string& prefix = "") {
  std::vector<ParamHelp> out;
  forEachParam(defaults, prefix, [&out](const std::string& key, const auto& v, const ParamInfo& p) {
    using T = std::decay_t<decltype(v)>;
    ParamHelp h;
    h.key = key;
    h.info = p;
    const std::string unit = p.unit[0] ? std::string(" ") + p.unit : "";
    const std::string range = "[" + formatNumber(p.range.lo) + ", " + formatNumber(p.range.hi) +
                              "]" + unit + (p.zero_allowed ? ", or 0" : "");
    if constexpr (std::is_same_v<T, bool>) {
      h.kind = "flag";
      h.value = v ? "true" : "false";
      h.range = "true|false";
    } else if constexpr (std::is_enum_v<T>) {
      h.kind = "choice";
      h.value = detail::choiceName(v);
      for (const auto& c : ParamChoices<T>::values)
        h.range += (h.range.empty() ? "" : "|") + std::string(c.second);
    } else if constexpr (detail::IsList<T>::value) {
      h.kind = "list";
      for (const auto& x : v) h.value += (h.value.empty() ? "" : ",") + detail::numberText(x);
      h.range = "each in " + range;
    } else {
      h.kind = std::is_integral_v<T> ? "integer" : "real";
      h.value = detail::numberText(v);
      h.range = range;
    }
    out.push_back(std::move(h));
  });
  return out;
}

/// The help of the parameter at dotted `key` of S, or nullopt when S has none.
template <class S>
std::optional<ParamHelp> describeParam(const std::string& key, const S& defaults = S{}) {
  for (ParamHelp& h : paramHelp(defaults))
    if (h.key == key) return std::move(h);
  return std::nullopt;
}

/// Sets the parameter at dotted `key` of `s` from `text` as `--set KEY=VALUE` gives it (a flag:
/// true/false/1/0; a choice: its name; a list: numbers joined by commas). Throws InputError
/// (naming `context` and the key) for an unknown key, a value that does not parse or one
/// outside the parameter's range.
template <class S>
void setParam(S& s, const std::string& key, const std::string& text, const std::string& context) {
  bool found = false;
  forEachParam(s, "", [&](const std::string& k, auto& v, const ParamInfo& p) {
    using T = std::decay_t<decltype(v)>;
    if (k != key) return;
    found = true;
    const std::string where = context + ": " + key;
    const auto bad = [&](const std::string& expected) {
      return InputError(where + ": '" + printable(text) + "' is not " + expected);
    };
    if constexpr (std::is_same_v<T, bool>) {
      if (text == "true" || text == "1")
        v = true;
      else if (text == "false" || text == "0")
        v = false;
      else
        throw bad("true, false, 1 or 0");
    } else if constexpr (std::is_enum_v<T>) {
      std::string names;
      for (const auto& [e, name] : ParamChoices<T>::values) {
        if (text == name) {
          v = e;
          return;
        }
        names += (names.empty() ? "" : ", ") + std::string(name);
      }
      throw bad("one of " + names);
    } else if constexpr (detail::IsList<T>::value) {
      T list;
      std::size_t at = 0;
      while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const auto x = detail::parseNumber<typename T::value_type>(text.substr(at, comma - at));
        if (!x) throw bad("a list of numbers joined by commas");
        list.push_back(*x);
        at = comma + 1;
      }
      for (const auto& x : list)
        if (const std::string why = paramError(static_cast<double>(x), p); !why.empty())
          throw InputError(where + ": " + why);
      v = std::move(list);
    } else {
      const auto x = detail::parseNumber<T>(text);
      if (!x) throw bad(std::is_integral_v<T> ? "an integer" : "a number");
      if (const std::string why = paramError(static_cast<double>(*x), p); !why.empty())
        throw InputError(where + ": " + why);
      v = *x;
    }
  });
  if (!found) throw InputError(context + ": " + printable(key) + ": no such parameter");
}

}  // namespace sast
