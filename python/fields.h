// SPDX-License-Identifier: BSD-3-Clause
// That the module binds every field of a library struct (fieldCount(), core/params.h): a field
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

#include "sast/core/params.h"

namespace sast::python {

using sast::fieldCount;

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
