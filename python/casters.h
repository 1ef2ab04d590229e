// SPDX-License-Identifier: BSD-3-Clause
// Conversions between the library's Eigen values and NumPy arrays (float64, always copies):
//  - a JointVector (Eigen::VectorXd) is a 1-D array, one value per joint; any 1-D sequence of
//    numbers is accepted;
//  - a JointPath (waypoints) is a 2-D array, one row per waypoint (shape (0, 0) when empty);
//    any 2-D array-like, or a list of joint vectors, is accepted;
//  - a Pose is {"xyz": array(3), "quat": array(4) [qx, qy, qz, qw]}, as in the plan file
//    (docs/formats.md); "rpy": [roll, pitch, yaw], no rotation at all, or a 4x4 homogeneous
//    matrix are accepted too.
// The names given to const_name() are what the type stubs (python/stubgen.py) say.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "sast/core/joints.h"
#include "sast/core/pose.h"

namespace pybind11::detail {

/// `src` as a C-contiguous float64 array of `dims` dimensions (converting lists and other
/// dtypes when `convert`), or an empty handle.
inline array_t<double, array::c_style | array::forcecast> float64Array(handle src, bool convert,
                                                                       ssize_t dims) {
  using Array = array_t<double, array::c_style | array::forcecast>;
  if (!convert && !Array::check_(src)) return {};
  // A list of lists etc.; strings and dicts are not numbers.
  if (isinstance<str>(src) || isinstance<dict>(src) || src.is_none()) return {};
  Array a = Array::ensure(src);  // null (the error cleared) when numpy cannot convert it
  if (!a || a.ndim() != dims) return {};
  return a;
}

template <>
struct type_caster<Eigen::VectorXd> {
  PYBIND11_TYPE_CASTER(Eigen::VectorXd, const_name("numpy.typing.NDArray[numpy.float64]"));

  bool load(handle src, bool convert) {
    const auto a = float64Array(src, convert, 1);
    if (!a) return false;
    value = Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.shape(0)));
    return true;
  }

  static handle cast(const Eigen::VectorXd& v, return_value_policy, handle) {
    return array_t<double>(static_cast<ssize_t>(v.size()), v.data()).release();
  }
};

template <>
struct type_caster<sast::JointPath> {
  PYBIND11_TYPE_CASTER(sast::JointPath, const_name("numpy.typing.NDArray[numpy.float64]"));

  bool load(handle src, bool convert) {
    // An empty list is an empty path, whatever numpy makes of it.
    if (isinstance<sequence>(src) && !isinstance<str>(src) && len(src) == 0) {
      value.clear();
      return true;
    }
    const auto a = float64Array(src, convert, 2);
    if (!a) return false;
    value.clear();
    for (ssize_t i = 0; i < a.shape(0); ++i)
      value.emplace_back(Eigen::Map<const Eigen::VectorXd>(a.data(i, 0), a.shape(1)));
    return true;
  }

  static handle cast(const sast::JointPath& path, return_value_policy, handle) {
    const ssize_t n = static_cast<ssize_t>(path.size());
    const ssize_t dof = path.empty() ? 0 : static_cast<ssize_t>(path.front().size());
    array_t<double> out({n, dof});
    auto rows = out.mutable_unchecked<2>();
    for (ssize_t i = 0; i < n; ++i) {
      if (path[static_cast<size_t>(i)].size() != dof)
        throw value_error("a joint path whose waypoints have different lengths");
      for (ssize_t j = 0; j < dof; ++j) rows(i, j) = path[static_cast<size_t>(i)][j];
    }
    return out.release();
  }
};

template <>
struct type_caster<sast::Pose> {
  PYBIND11_TYPE_CASTER(sast::Pose, const_name("dict[str, numpy.typing.NDArray[numpy.float64]]"));

  bool load(handle src, bool convert) {
    if (!isinstance<dict>(src)) return matrix(src, convert);
    const auto d = reinterpret_borrow<dict>(src);
    for (const auto& item : d) {
      const std::string key = str(item.first);
      if (key != "xyz" && key != "quat" && key != "rpy") return false;
    }
    if (!d.contains("xyz") || (d.contains("quat") && d.contains("rpy"))) return false;
    Eigen::VectorXd xyz, rotation;
    if (!values(d["xyz"], convert, 3, xyz)) return false;
    if (d.contains("quat")) {
      if (!values(d["quat"], convert, 4, rotation)) return false;
      const Eigen::Quaterniond q(rotation[3], rotation[0], rotation[1], rotation[2]);
      value = sast::poseFromXyzQuat(xyz, q.normalized());
    } else if (d.contains("rpy")) {
      if (!values(d["rpy"], convert, 3, rotation)) return false;
      value = sast::poseFromXyzRpy(xyz, rotation);
    } else {
      value = sast::poseFromXyzRpy(xyz, Eigen::Vector3d::Zero());
    }
    return true;
  }

  static handle cast(const sast::Pose& p, return_value_policy, handle) {
    const Eigen::Vector3d t = p.translation();
    const Eigen::Quaterniond q(p.linear());
    const double quat[4] = {q.x(), q.y(), q.z(), q.w()};
    dict out;
    out["xyz"] = array_t<double>(3, t.data());
    out["quat"] = array_t<double>(4, quat);
    return out.release();
  }

 private:
  static bool values(handle src, bool convert, Eigen::Index n, Eigen::VectorXd& out) {
    make_caster<Eigen::VectorXd> c;
    if (!c.load(src, convert)) return false;
    out = cast_op<Eigen::VectorXd&&>(std::move(c));
    return out.size() == n;
  }
  /// A 4x4 homogeneous transform (its rotation orthonormalised through a quaternion).
  bool matrix(handle src, bool convert) {
    const auto a = float64Array(src, convert, 2);
    if (!a || a.shape(0) != 4 || a.shape(1) != 4) return false;
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = *a.data(i, j);
    const Eigen::Vector3d t(*a.data(0, 3), *a.data(1, 3), *a.data(2, 3));
    value = sast::poseFromXyzQuat(t, Eigen::Quaterniond(r).normalized());
    return true;
  }
};

}  // namespace pybind11::detail
