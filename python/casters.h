// SPDX-License-Identifier: BSD-3-Clause
// Conversions between the library's Eigen values and plain Python values (no NumPy needed):
//  - a Pose is {"xyz": [x, y, z], "quat": [qx, qy, qz, qw]}, as in the plan file
//    (docs/formats.md); "rpy": [roll, pitch, yaw] or no rotation at all are accepted too;
//  - a JointVector (Eigen::VectorXd) is a list of floats.
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "sast/core/joints.h"
#include "sast/core/pose.h"

namespace pybind11::detail {

template <>
struct type_caster<Eigen::VectorXd> {
  PYBIND11_TYPE_CASTER(Eigen::VectorXd, const_name("list[float]"));

  bool load(handle src, bool convert) {
    make_caster<std::vector<double>> values;
    if (!values.load(src, convert)) return false;
    const auto& v = cast_op<const std::vector<double>&>(values);
    value = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    return true;
  }

  static handle cast(const Eigen::VectorXd& v, return_value_policy, handle) {
    list out(static_cast<size_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) out[static_cast<size_t>(i)] = float_(v[i]);
    return out.release();
  }
};

template <>
struct type_caster<sast::Pose> {
  PYBIND11_TYPE_CASTER(sast::Pose, const_name("dict[str, list[float]]"));

  bool load(handle src, bool convert) {
    if (!isinstance<dict>(src)) return false;
    const auto d = reinterpret_borrow<dict>(src);
    for (const auto& item : d) {
      const std::string key = str(item.first);
      if (key != "xyz" && key != "quat" && key != "rpy") return false;
    }
    if (!d.contains("xyz") || (d.contains("quat") && d.contains("rpy"))) return false;
    std::vector<double> xyz, rotation;
    if (!values(d["xyz"], convert, 3, xyz)) return false;
    if (d.contains("quat")) {
      if (!values(d["quat"], convert, 4, rotation)) return false;
      const Eigen::Quaterniond q(rotation[3], rotation[0], rotation[1], rotation[2]);
      value = sast::poseFromXyzQuat(vector3(xyz), q.normalized());
    } else if (d.contains("rpy")) {
      if (!values(d["rpy"], convert, 3, rotation)) return false;
      value = sast::poseFromXyzRpy(vector3(xyz), vector3(rotation));
    } else {
      value = sast::poseFromXyzRpy(vector3(xyz), Eigen::Vector3d::Zero());
    }
    return true;
  }

  static handle cast(const sast::Pose& p, return_value_policy, handle) {
    const Eigen::Vector3d t = p.translation();
    const Eigen::Quaterniond q(p.linear());
    // Lists, as json.loads() of a plan file gives them.
    list xyz, quat;
    for (const double v : {t.x(), t.y(), t.z()}) xyz.append(v);
    for (const double v : {q.x(), q.y(), q.z(), q.w()}) quat.append(v);
    dict out;
    out["xyz"] = xyz;
    out["quat"] = quat;
    return out.release();
  }

 private:
  static bool values(handle src, bool convert, size_t n, std::vector<double>& out) {
    make_caster<std::vector<double>> c;
    if (!c.load(src, convert)) return false;
    out = cast_op<std::vector<double>&&>(std::move(c));
    return out.size() == n;
  }
  static Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
};

}  // namespace pybind11::detail
