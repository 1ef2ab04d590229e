// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/html_view.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/io/file_io.h"
#include "sast/robot/robot.h"

namespace sast {
namespace detail {
#ifdef SAST_WITHOUT_VIEWER
const char kViewerScript[] = "";
#else
/// The bundled viewer (web/src + three.js), generated at build time by web/build.mjs.
extern const char kViewerScript[];
#endif
}  // namespace detail

bool htmlViewAvailable() { return detail::kViewerScript[0] != '\0'; }

namespace {

using nlohmann::json;

/// Rounded to 10 µm (or 1e-5 of a quaternion component): far below what a screen shows, and it
/// keeps the page small.
double rounded(double v) { return std::round(v * 1e5) / 1e5; }

/// [x, y, z, qx, qy, qz, qw]
json poseJson(const Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  return {rounded(t.x()), rounded(t.y()), rounded(t.z()), rounded(q.x()),
          rounded(q.y()), rounded(q.z()), rounded(q.w())};
}

json shapeJson(const Shape& shape) {
  json j = {{"type", shapeTypeName(shape.type)}};
  switch (shape.type) {
    case Shape::Type::Box:
      j["size"] = {shape.size.x(), shape.size.y(), shape.size.z()};
      break;
    case Shape::Type::Sphere:
      j["radius"] = shape.radius;
      break;
    case Shape::Type::Cylinder:
      j["radius"] = shape.radius;
      j["length"] = shape.length;
      break;
  }
  return j;
}

json arrangementJson(const Arrangement& a) {
  json j = json::array();
  for (const Pose& p : a) j.push_back(poseJson(p));
  return j;
}

json linkShapeJson(const LinkShape& s) {
  switch (s.kind) {
    case LinkShape::Box:
      return {{"type", "box"}, {"size", {s.size.x(), s.size.y(), s.size.z()}}};
    case LinkShape::Sphere:
      return {{"type", "sphere"}, {"radius", s.radius}};
    case LinkShape::Cylinder:
      return {{"type", "cylinder"}, {"radius", s.radius}, {"length", s.length}};
    case LinkShape::Capsule:
      return {{"type", "capsule"}, {"radius", s.radius}, {"length", s.length}};
  }
  return nullptr;
}

json statsJson(const PlanStats& s) {
  return {{"solve_time", s.solve_time},
          {"simplify_time", s.simplify_time},
          {"raw_length", s.raw_length},
          {"length", s.length},
          {"nodes", s.nodes},
          {"stability_checks", s.stability_checks},
          {"motion_plans", s.motion_plans}};
}

/// The robot's collision primitives (their order is that of every frame's link poses).
json robotJson(Robot& robot, const JointVector& q) {
  json links = json::array();
  for (const LinkShape& s : robot.linkShapes(q)) {
    links.push_back({{"link", s.link}, {"shape", linkShapeJson(s)}});
  }
  return {{"links", links}};
}

/// Builds the frames: the robot's link poses per configuration, the held object's pose.
class FrameWriter {
 public:
  FrameWriter(Robot& robot, json& frames) : robot_(robot), frames_(frames) {}

  /// Appends one frame at configuration q; `held` is the grasp of the held object, if any.
  void add(int arrangement, int step, const char* phase, const JointVector& q,
           const Pose* grasp = nullptr) {
    json flat = json::array();
    for (const LinkShape& s : robot_.linkShapes(q)) {
      for (const auto& v : poseJson(s.pose)) flat.push_back(v);
    }
    json frame = {{"arrangement", arrangement}, {"step", step}, {"phase", phase}, {"links", flat}};
    if (grasp) frame["held"] = poseJson(robot_.tcpPose(q) * grasp->inverse());
    frames_.push_back(std::move(frame));
    last_ = q;
  }

  /// Appends the frames of a motion from the last frame's configuration along `path`, split so
  /// that no joint moves more than max_step between frames (a waypoint equal to the previous
  /// configuration adds no frame).
  void addPath(int arrangement, int step, const char* phase, const JointPath& path, double max_step,
               const Pose* grasp = nullptr) {
    for (const JointVector& q : path) {
      const JointVector from = last_;
      const double ratio = (q - from).cwiseAbs().maxCoeff() / max_step;
      reserve(ratio, max_step);  // before the count could overflow
      const long pieces = ratio > 0 ? stepsUp(ratio) : 0;
      for (long i = 1; i <= pieces; ++i) {
        add(arrangement, step, phase, from + (q - from) * (double(i) / pieces), grasp);
      }
    }
  }

  /// Appends the frames of a timed motion, each with its time "t" (s): every point (but one
  /// that repeats the last frame) and between points, along their constant-acceleration motion,
  /// frames at most kFramePeriod apart in which no joint moves more than max_step.
  void addTimedPath(int arrangement, int step, const char* phase, const TimedPath& points,
                    double max_step, const Pose* grasp = nullptr) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const TrajectoryPoint& p = points[i];
      if (i > 0) {
        const TrajectoryPoint& b = points[i - 1];
        const double dt = p.time - b.time;
        const double move = (p.position - b.position).cwiseAbs().maxCoeff();
        const double ratio = std::max(move / max_step, dt / kFramePeriod);
        reserve(ratio, max_step);  // before the count could overflow (a point at 1e9 s)
        const long pieces = stepsUp(ratio);
        for (long k = 1; k < pieces; ++k) {
          const double tau = dt * static_cast<double>(k) / static_cast<double>(pieces);
          add(arrangement, step, phase,
              b.position + b.velocity * tau + 0.5 * tau * tau * b.acceleration, grasp);
          frames_.back()["t"] = b.time + tau;
        }
      }
      if (size() > 0 && p.time <= last_time_ && p.position == last_) continue;
      add(arrangement, step, phase, p.position, grasp);
      frames_.back()["t"] = last_time_ = p.time;
    }
  }

  /// Throws InputError when `pieces` more frames (rounded up) would exceed
  /// HtmlViewParams::kMaxFrames.
  void reserve(double pieces, double max_step) const {
    if (!(static_cast<double>(size()) + pieces <= static_cast<double>(HtmlViewParams::kMaxFrames)))
      throw InputError("plan: the replay would have more than " +
                       std::to_string(HtmlViewParams::kMaxFrames) + " frames at max_joint_step " +
                       formatNumber(max_step) + " rad (and one per " + formatNumber(kFramePeriod) +
                       " s of a timed plan)");
  }

  std::size_t size() const { return frames_.size(); }
  const JointVector& last() const { return last_; }
  /// s: at most this long between the frames of a timed motion (the viewer interpolates).
  static constexpr double kFramePeriod = 1.0 / 30;

 private:
  Robot& robot_;
  json& frames_;
  JointVector last_;
  double last_time_ = 0;  ///< s, of the last frame of a timed motion
};

JointVector toJointVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Throws InputError unless `plan` fits `problem` and `robot`.
void checkPlan(const Plan& plan, const Problem& problem, const Robot& robot) {
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw InputError("plan '" + plan.problem + "': " + key + ": " + what);
  };
  if (plan.arrangements.size() != plan.steps.size() + 1) {
    fail("arrangements", "expected one more arrangement than steps");
  }
  for (std::size_t k = 0; k < plan.arrangements.size(); ++k) {
    if (plan.arrangements[k].size() != problem.objects().size()) {
      fail("arrangements[" + std::to_string(k) + "]", "expected one pose per object");
    }
  }
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    const std::string key = "steps[" + std::to_string(k) + "]";
    if (step.object < 0 || step.object >= int(problem.objects().size())) {
      fail(key + ".object", "no such object");
    }
    for (const JointPath* path : {&step.transit, &step.transfer}) {
      for (const JointVector& q : *path) {
        if (q.size() != int(robot.dof()) || !q.allFinite()) {
          fail(key + (path == &step.transit ? ".transit" : ".transfer"),
               "expected " + std::to_string(robot.dof()) + " finite joint values");
        }
      }
    }
  }
  if (!plan.timing.empty() && plan.timing.size() != plan.steps.size())
    fail("timing", "expected one entry per step");
  for (std::size_t k = 0; k < plan.timing.size(); ++k)
    for (const TimedPath* path : {&plan.timing[k].transit, &plan.timing[k].transfer}) {
      if (path->empty()) fail("timing[" + std::to_string(k) + "]", "a motion without points");
      for (const TrajectoryPoint& p : *path)
        for (const JointVector* v : {&p.position, &p.velocity, &p.acceleration})
          if (v->size() != int(robot.dof()) || !v->allFinite())
            fail("timing[" + std::to_string(k) + "]",
                 "expected " + std::to_string(robot.dof()) + " finite values per point");
    }
}

/// World axis-aligned bounding box of a shape at a pose.
Eigen::AlignedBox3d worldBox(const Shape& shape, const Pose& pose) {
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * shape.halfExtents();
  return {pose.translation() - half, pose.translation() + half};
}

/// The name of what object o rests on in arrangement a: the obstacle or object whose top is
/// within 1 cm of o's bottom and which overlaps o seen from above; empty when there is none.
std::string supportName(const Problem& problem, const Arrangement& a, int o) {
  const Eigen::AlignedBox3d box = worldBox(problem.objects()[o].shape, a[o]);
  std::string best;
  double best_gap = 0.01;
  const auto consider = [&](const std::string& name, const Eigen::AlignedBox3d& other) {
    const double gap = std::abs(box.min().z() - other.max().z());
    const bool overlaps = box.min().x() < other.max().x() && other.min().x() < box.max().x() &&
                          box.min().y() < other.max().y() && other.min().y() < box.max().y();
    if (overlaps && gap < best_gap) {
      best = name;
      best_gap = gap;
    }
  };
  for (const Obstacle& obstacle : problem.obstacles()) {
    consider(obstacle.name, worldBox(obstacle.shape, obstacle.pose));
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (int(i) != o)
      consider(problem.objects()[i].name, worldBox(problem.objects()[i].shape, a[i]));
  }
  return best;
}

/// Escapes text for an HTML element's content.
std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string sceneJson(const Problem& problem, const Plan* plan, const HtmlViewParams& params) {
  checkParams(params, "view parameters");
  json scene = {{"format", "sast-view/1"}, {"problem", problem.name()}};
  json& obstacles = scene["obstacles"] = json::array();
  for (const Obstacle& o : problem.obstacles()) {
    obstacles.push_back(
        {{"name", o.name}, {"shape", shapeJson(o.shape)}, {"pose", poseJson(o.pose)}});
  }
  json& objects = scene["objects"] = json::array();
  for (const Object& o : problem.objects()) {
    objects.push_back({{"name", o.name}, {"shape", shapeJson(o.shape)}});
  }
  scene["start"] = arrangementJson(problem.start());
  scene["goal"] = arrangementJson(problem.goal());

  Robot robot(problem.robot());
  const JointVector q_start = toJointVector(problem.robot().start);
  if (q_start.size() != int(robot.dof())) {
    throw InputError("robot.start: expected " + std::to_string(robot.dof()) + " joint values");
  }
  scene["robot"] = robotJson(robot, q_start);
  scene["frames"] = json::array();
  FrameWriter frames(robot, scene["frames"]);
  frames.add(0, -1, "start", q_start);
  if (!plan) {
    scene["plan"] = nullptr;
    scene["arrangements"] = {scene["start"], scene["goal"]};
    frames.add(1, -1, "goal", q_start);
    return scene.dump();
  }

  checkPlan(*plan, problem, robot);
  const bool timed = !plan->timing.empty();
  if (timed) scene["frames"][0]["t"] = 0.0;
  json& arrangements = scene["arrangements"] = json::array();
  for (const Arrangement& a : plan->arrangements) arrangements.push_back(arrangementJson(a));
  json steps = json::array();
  for (std::size_t k = 0; k < plan->steps.size(); ++k) {
    const PlanStep& step = plan->steps[k];
    const int s = static_cast<int>(k);
    const std::size_t first = frames.size();
    if (timed)
      frames.addTimedPath(s, s, "transit", plan->timing[k].transit, params.max_joint_step);
    else
      frames.addPath(s, s, "transit", step.transit, params.max_joint_step);
    const std::size_t transfer = frames.size();
    if (timed)
      frames.addTimedPath(s, s, "transfer", plan->timing[k].transfer, params.max_joint_step,
                          &step.grasp);
    else
      frames.addPath(s, s, "transfer", step.transfer, params.max_joint_step, &step.grasp);
    steps.push_back({{"object", step.object},
                     {"from_on", supportName(problem, plan->arrangements[k], step.object)},
                     {"to_on", supportName(problem, plan->arrangements[k + 1], step.object)},
                     {"frame", std::min(first, frames.size() - 1)},
                     {"transfer_frame", std::min(transfer, frames.size() - 1)}});
  }
  frames.add(static_cast<int>(plan->steps.size()), -1, "goal", frames.last());
  if (timed) scene["frames"].back()["t"] = duration(plan->timing);
  scene["plan"] = {{"solved", plan->solved},
                   {"seed", plan->seed},
                   {"stats", statsJson(plan->stats)},
                   {"steps", steps}};
  return scene.dump();
}

std::string htmlView(const Problem& problem, const Plan* plan, const HtmlViewParams& params) {
  if (!htmlViewAvailable()) {
    throw InputError("this sast was built without the HTML viewer (-DSAST_WITH_VIEWER=OFF)");
  }
  // '<' only occurs inside JSON strings, where \u003c is the same character: the data can then
  // never close its <script> element.
  std::string data;
  for (char c : sceneJson(problem, plan, params)) {
    if (c == '<') {
      data += "\\u003c";
    } else {
      data += c;
    }
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>sast: " + htmlEscape(problem.name()) + "</title>\n";
  html += "<script id=\"sast-scene\" type=\"application/json\">" + data + "</script>\n";
  html += "</head>\n<body>\n<script>";
  html += detail::kViewerScript;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

void saveHtmlView(const Problem& problem, const Plan* plan, const std::string& path,
                  const HtmlViewParams& params) {
  writeFileAtomically(path, htmlView(problem, plan, params));
}

}  // namespace sast
