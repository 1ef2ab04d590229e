// SPDX-License-Identifier: BSD-3-Clause
// The library's parameter structs as Python classes whose keywords are the struct's fields:
// SastParams(time_limit=30, seed=2, sampler=SamplerParams(threads=2)) or, for a nested struct,
// a dict of its fields (sampler={"threads": 2}).
#pragma once

#include <pybind11/pybind11.h>

#include <algorithm>
#include <deque>
#include <exception>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "fields.h"
#include "sast/core/params.h"

namespace sast::python {

namespace py = pybind11;

/// Binds `T` with one read-write attribute per field, a constructor taking the fields as
/// keywords (an unknown one raises TypeError), one taking a dict of them (so that a dict converts
/// to T where a T is expected), repr() and to_dict(). A described struct (Described<T>,
/// core/params.h) gets its fields, with their docs, units and ranges, from its description; any
/// other one from a chain of field() calls. Then requireAllBound().
template <class T>
class Params {
 public:
  Params(py::module_& m, const char* name, const char* doc) : cls_(m, name, doc) {
    cls_.def(py::init([](const py::kwargs& kwargs) { return with(T{}, kwargs); }),
             "The defaults, changed by the keywords given (the fields' names).");
    cls_.def(py::init([](const py::dict& values) { return with(T{}, values); }), py::arg("values"),
             "The defaults, changed by a dict of fields.");
    py::implicitly_convertible<py::dict, T>();
    cls_.def("__repr__", [](const py::object& self) {
      std::string out = name_() + "(";
      for (const std::string& f : fields()) {
        if (&f != &fields().front()) out += ", ";
        out += f + "=" + py::repr(self.attr(f.c_str())).template cast<std::string>();
      }
      return out + ")";
    });
    cls_.def(
        "to_dict",
        [](const py::object& self) {
          py::dict out;
          for (const std::string& f : fields()) {
            py::object v = self.attr(f.c_str());
            out[f.c_str()] = py::hasattr(v, "to_dict") ? v.attr("to_dict")() : v;
          }
          return out;
        },
        "The fields as a dict (nested parameter structs as dicts too).");
    name_() = name;
    if constexpr (detail::IsDescribed<T>::value) {
      auto bind = [this](auto member, const ParamInfo& info) {
        std::string doc = info.doc;
        if (info.range.lo != info.range.hi || info.range.lo != 0) {
          doc += "; valid: [" + formatNumber(info.range.lo) + ", " + formatNumber(info.range.hi) +
                 "]" + (info.unit[0] ? std::string(" ") + info.unit : "") +
                 (info.zero_allowed ? ", or 0" : "");
        }
        const char* d = docs().emplace_back(std::move(doc)).c_str();
        using M = std::remove_reference_t<decltype(std::declval<T&>().*member)>;
        if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool>)
          integer(info, member, d);
        else
          field(info.name, member, d);
      };
      Described<T>::fields(bind);
    }
  }
  ~Params() noexcept(false) {
    if (std::uncaught_exceptions() == 0) requireAllBound<T>(fields().size(), name_().c_str());
  }
  Params(const Params&) = delete;
  Params& operator=(const Params&) = delete;

  /// A read-write attribute `name` for the field `member`, documented by `doc`.
  template <class M>
  Params& field(const char* name, M T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    fields().push_back(name);
    return *this;
  }

  /// A read-write integer attribute whose setter raises ValueError, in the words of the
  /// library's range check (paramError()), for an int outside M's range or the field's, where
  /// pybind11 would raise a TypeError for a negative value of an unsigned field.
  template <class M>
  void integer(const ParamInfo& info, M T::*member, const char* doc) {
    const std::string name = info.name;
    cls_.def_property(
        info.name, [member](const T& self) { return self.*member; },
        [member, info, name](T& self, const py::object& value) {
          if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) {
            const py::int_ big(value);
            const bool fits = big >= py::int_(std::numeric_limits<M>::min()) &&
                              big <= py::int_(std::numeric_limits<M>::max());
            std::string why = paramError(big.template cast<double>(), info);
            if (why.empty() && !fits)
              why = py::repr(value).template cast<std::string>() + " does not fit its type";
            if (!why.empty()) throw py::value_error(name_() + "." + name + ": " + why);
          }
          try {
            self.*member = value.template cast<M>();
          } catch (const py::cast_error&) {
            throw py::type_error(name_() + "." + name + ": expected an int, got " +
                                 py::repr(py::type::handle_of(value)).template cast<std::string>());
          }
        },
        doc);
    fields().push_back(info.name);
  }

  /// `params` changed by `values` (keys named after fields; TypeError for any other).
  /// A copy is changed: py::cast of `params` itself would give back the Python object that
  /// holds it (a default argument's, say) and change that one for every later call.
  static T with(const T& params, const py::dict& values) {
    py::object self = py::cast(T(params));
    for (const auto& item : values) {
      const std::string key = py::str(item.first);
      if (std::find(fields().begin(), fields().end(), key) == fields().end())
        throw py::type_error(name_() + "() got an unexpected keyword argument '" + key + "'");
      py::setattr(self, key.c_str(), item.second);
    }
    return self.cast<T>();
  }

 private:
  // One binding per T, so per-T statics.
  static std::vector<std::string>& fields() {
    static std::vector<std::string> f;
    return f;
  }
  /// The docstrings made from descriptions, kept for the module's lifetime.
  static std::deque<std::string>& docs() {
    static std::deque<std::string> d;
    return d;
  }
  static std::string& name_() {
    static std::string n;
    return n;
  }

  py::class_<T> cls_;
};

}  // namespace sast::python
