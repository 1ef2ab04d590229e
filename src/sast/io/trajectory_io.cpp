// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/trajectory_io.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sast/core/error.h"
#include "sast/core/limits.h"

namespace sast {
namespace {

using Json = nlohmann::ordered_json;

std::vector<double> values(const JointVector& q) { return {q.data(), q.data() + q.size()}; }

/// {sec, nanosec} of a time, as builtin_interfaces/Duration.
Json duration(double t) {
  double sec = std::floor(t);
  long nanosec = std::lround((t - sec) * 1e9);
  if (nanosec >= 1000000000L) {
    sec += 1;
    nanosec -= 1000000000L;
  }
  return Json{{"sec", static_cast<long>(sec)}, {"nanosec", nanosec}};
}

Json messageJson(const Plan& plan, const TimedPath& points) {
  Json list = Json::array();
  for (const TrajectoryPoint& p : points)
    list.push_back(Json{{"positions", values(p.position)},
                        {"velocities", values(p.velocity)},
                        {"accelerations", values(p.acceleration)},
                        {"effort", Json::array()},
                        {"time_from_start", duration(p.time)}});
  return Json{{"header", {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", ""}}},
              {"joint_names", plan.joint_names},
              {"points", std::move(list)}};
}

/// `message` as block YAML with flow sequences and maps one level down (JSON's numbers and
/// strings are YAML's).
std::string messageYaml(const Json& message) {
  std::string out = "header:\n";
  out += "  stamp: {sec: 0, nanosec: 0}\n  frame_id: \"\"\n";
  out += "joint_names: " + message["joint_names"].dump() + "\n";
  out += "points:\n";
  for (const Json& p : message["points"]) {
    const char* lead = "  - ";
    for (auto it = p.begin(); it != p.end(); ++it) {
      out += lead + it.key() + ": ";
      if (it.key() == "time_from_start")
        out += "{sec: " + it.value()["sec"].dump() + ", nanosec: " + it.value()["nanosec"].dump() +
               "}";
      else
        out += it.value().dump();
      out += "\n";
      lead = "    ";
    }
  }
  return out;
}

}  // namespace

TimedPath planTrajectory(const Plan& plan, const TrajectoryExportParams& params) {
  if (plan.timing.empty())
    throw InputError("plan '" + printable(plan.problem) + "': has no timing to export");
  checkParams(params, "trajectory export");
  TimedPath all;
  for (const StepTiming& s : plan.timing)
    for (const TimedPath* path : {&s.transit, &s.transfer})
      for (const TrajectoryPoint& p : *path)
        if (all.empty() || p.time > all.back().time) all.push_back(p);
  if (duration(plan.timing) > all.back().time) {  // the arm at rest while the gripper opens
    all.push_back(all.back());
    all.back().time = duration(plan.timing);
  }
  if (params.period == 0) return all;
  const double end = all.back().time;
  if (end / params.period > static_cast<double>(TrajectoryExportParams::kMaxPoints))
    throw InputError("period: " + formatNumber(params.period) + " s gives more than " +
                     std::to_string(TrajectoryExportParams::kMaxPoints) + " points over " +
                     formatNumber(end) + " s");
  TimedPath sampled;
  const long n = stepsUp(end / params.period);
  for (long i = 0; i <= n; ++i) {
    const double t = std::min(end, static_cast<double>(i) * params.period);
    if (!sampled.empty() && t <= sampled.back().time) break;
    sampled.push_back(stateAt(all, t));
  }
  return sampled;
}

double gripperWidthAt(const Plan& plan, double time) {
  if (plan.timing.empty()) return 0;
  double width = plan.timing.front().open.width;
  for (const StepTiming& s : plan.timing)
    for (const GripperEvent* e : {&s.close, &s.open}) {
      if (time >= e->end) {
        width = e->width;
      } else {
        if (time > e->start) width += (e->width - width) * (time - e->start) / (e->end - e->start);
        return width;
      }
    }
  return width;
}

std::string trajectoryToRos(const Plan& plan, bool json, const TrajectoryExportParams& params) {
  const Json message = messageJson(plan, planTrajectory(plan, params));
  return json ? message.dump(2) + "\n" : messageYaml(message);
}

std::string trajectoryToCsv(const Plan& plan, const TrajectoryExportParams& params) {
  const TimedPath points = planTrajectory(plan, params);
  std::string out = "time";
  for (const char* suffix : {"", "_velocity", "_acceleration"})
    for (const std::string& name : plan.joint_names) out += "," + name + suffix;
  out += ",gripper\n";
  const auto number = [](double v) { return Json(v).dump(); };
  for (const TrajectoryPoint& p : points) {
    out += number(p.time);
    for (const JointVector* v : {&p.position, &p.velocity, &p.acceleration})
      for (Eigen::Index j = 0; j < v->size(); ++j) out += "," + number((*v)[j]);
    out += "," + number(gripperWidthAt(plan, p.time)) + "\n";
  }
  return out;
}

}  // namespace sast
