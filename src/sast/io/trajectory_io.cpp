// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/trajectory_io.h"

#include <cmath>
#include <exception>
#include <functional>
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

Json pointJson(const TrajectoryPoint& p) {
  return Json{{"positions", values(p.position)},
              {"velocities", values(p.velocity)},
              {"accelerations", values(p.acceleration)},
              {"effort", Json::array()},
              {"time_from_start", duration(p.time)}};
}

/// A point as an item of the YAML list `points`: block YAML with flow sequences and maps one
/// level down (JSON's numbers and strings are YAML's).
std::string pointYaml(const Json& p) {
  std::string out;
  const char* lead = "  - ";
  for (auto it = p.begin(); it != p.end(); ++it) {
    out += lead + it.key() + ": ";
    if (it.key() == "time_from_start")
      out +=
          "{sec: " + it.value()["sec"].dump() + ", nanosec: " + it.value()["nanosec"].dump() + "}";
    else
      out += it.value().dump();
    out += "\n";
    lead = "    ";
  }
  return out;
}

/// Collects text and hands it to `out` in pieces of about kPiece bytes: the export streams.
class Chunks {
 public:
  explicit Chunks(const TextSink& out) : out_(out) {}
  ~Chunks() noexcept(false) {
    if (!text_.empty() && std::uncaught_exceptions() == 0) out_(text_);
  }
  void operator+=(const std::string& text) {
    text_ += text;
    if (text_.size() >= kPiece) {
      out_(text_);
      text_.clear();
    }
  }

 private:
  static constexpr std::size_t kPiece = std::size_t(1) << 20;
  const TextSink& out_;
  std::string text_;
};

/// Calls `visit` on every point of planTrajectory(), in order, without holding them all.
void forEachPoint(const Plan& plan, const TrajectoryExportParams& params,
                  const std::function<void(const TrajectoryPoint&)>& visit) {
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
  if (params.period == 0) {
    for (const TrajectoryPoint& p : all) visit(p);
    return;
  }
  const double end = all.back().time;
  if (end / params.period > static_cast<double>(TrajectoryExportParams::kMaxPoints))
    throw InputError("period: " + formatNumber(params.period) + " s gives more than " +
                     std::to_string(TrajectoryExportParams::kMaxPoints) + " points over " +
                     formatNumber(end) + " s");
  const long n = stepsUp(end / params.period);
  double last = -1;
  for (long i = 0; i <= n; ++i) {
    const double t = std::min(end, static_cast<double>(i) * params.period);
    if (i > 0 && t <= last) break;
    last = t;
    visit(stateAt(all, t));
  }
}

}  // namespace

TimedPath planTrajectory(const Plan& plan, const TrajectoryExportParams& params) {
  TimedPath points;
  forEachPoint(plan, params, [&](const TrajectoryPoint& p) { points.push_back(p); });
  return points;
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

void writeTrajectoryRos(const Plan& plan, bool json, const TrajectoryExportParams& params,
                        const TextSink& out) {
  Chunks text(out);
  if (json) {
    // The message's dump(2) with its points written one by one: the head up to "points": [].
    std::string head = Json{
        {"header", {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", ""}}},
        {"joint_names", plan.joint_names},
        {"points",
         Json::array()}}.dump(2);
    head.resize(head.rfind("[]"));
    text += head + "[\n";
    bool first = true;
    forEachPoint(plan, params, [&](const TrajectoryPoint& p) {
      std::string item = pointJson(p).dump(2);
      for (std::size_t at = item.find('\n'); at != std::string::npos; at = item.find('\n', at + 1))
        item.insert(at + 1, "    ");
      text += (first ? "    " : ",\n    ") + item;
      first = false;
    });
    text += "\n  ]\n}\n";
    return;
  }
  text += "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: \"\"\n";
  text += "joint_names: " + Json(plan.joint_names).dump() + "\npoints:\n";
  forEachPoint(plan, params, [&](const TrajectoryPoint& p) { text += pointYaml(pointJson(p)); });
}

void writeTrajectoryCsv(const Plan& plan, const TrajectoryExportParams& params,
                        const TextSink& out) {
  Chunks text(out);
  std::string header = "time";
  for (const char* suffix : {"", "_velocity", "_acceleration"})
    for (const std::string& name : plan.joint_names) header += "," + name + suffix;
  text += header + ",gripper\n";
  const auto number = [](double v) { return Json(v).dump(); };
  forEachPoint(plan, params, [&](const TrajectoryPoint& p) {
    std::string row = number(p.time);
    for (const JointVector* v : {&p.position, &p.velocity, &p.acceleration})
      for (Eigen::Index j = 0; j < v->size(); ++j) row += "," + number((*v)[j]);
    text += row + "," + number(gripperWidthAt(plan, p.time)) + "\n";
  });
}

std::string trajectoryToRos(const Plan& plan, bool json, const TrajectoryExportParams& params) {
  std::string text;
  writeTrajectoryRos(plan, json, params, [&](const std::string& piece) { text += piece; });
  return text;
}

std::string trajectoryToCsv(const Plan& plan, const TrajectoryExportParams& params) {
  std::string text;
  writeTrajectoryCsv(plan, params, [&](const std::string& piece) { text += piece; });
  return text;
}

}  // namespace sast
