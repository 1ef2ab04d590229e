// SPDX-License-Identifier: BSD-3-Clause
// How many fields a library struct has, so that the module binds every one of them: a field
// added to a parameter struct or a report in the library and not to the module makes
// `import sast` fail, naming the struct (parameters map one to one to Python keywords).
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace sast::python {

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
/// initialisers T{...} accepts.
template <class T, std::size_t N = 0>
constexpr std::size_t fieldCount() {
  static_assert(std::is_aggregate_v<T>, "fieldCount needs a plain struct");
  if constexpr (detail::initializableFrom<T>(std::make_index_sequence<N + 1>{}))
    return fieldCount<T, N + 1>();
  else
    return N;
}

/// Throws std::logic_error (an ImportError of the module) unless `bound` is T's field count.
template <class T>
void requireAllBound(std::size_t bound, const char* name) {
  if (bound != fieldCount<T>())
    throw std::logic_error(std::string("sast: ") + name + " has " +
                           std::to_string(fieldCount<T>()) + " fields, the module binds " +
                           std::to_string(bound) + ": bind the new ones in python/module.cpp");
}

/// Binds T's fields one by one as attributes (read-only or read-write) of `cls`; when it goes
/// out of scope (at the end of the chain of calls), requireAllBound().
template <class T>
class Fields {
 public:
  Fields(pybind11::class_<T>& cls, const char* name) : cls_(cls), name_(name) {}
  ~Fields() noexcept(false) {
    if (std::uncaught_exceptions() == 0) requireAllBound<T>(bound_, name_);
  }
  Fields(const Fields&) = delete;
  Fields& operator=(const Fields&) = delete;

  template <class M>
  Fields& readonly(const char* name, const M T::*member, const char* doc = "") {
    cls_.def_readonly(name, member, doc);
    ++bound_;
    return *this;
  }
  template <class M>
  Fields& readwrite(const char* name, M T::*member, const char* doc = "") {
    cls_.def_readwrite(name, member, doc);
    ++bound_;
    return *this;
  }

 private:
  pybind11::class_<T>& cls_;
  const char* name_;
  std::size_t bound_ = 0;
};

}  // namespace sast::python
