// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/html_view.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sast/core/problem_io.h"

namespace sast {
namespace detail {
/// The bundled viewer (web/src + three.js), generated at build time by web/build.mjs.
extern const char kViewerScript[];
}  // namespace detail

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

json frameJson(int arrangement, int step, const char* phase) {
  return {{"arrangement", arrangement}, {"step", step}, {"phase", phase}};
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

std::string sceneJson(const Problem& problem) {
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
  scene["robot"] = nullptr;
  scene["plan"] = nullptr;
  scene["arrangements"] = {scene["start"], scene["goal"]};
  scene["frames"] = {frameJson(0, -1, "start"), frameJson(1, -1, "goal")};
  return scene.dump();
}

std::string htmlView(const Problem& problem) {
  // '<' only occurs inside JSON strings, where \u003c is the same character: the data can then
  // never close its <script> element.
  std::string data;
  for (char c : sceneJson(problem)) {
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

void saveHtmlView(const Problem& problem, const std::string& path) {
  writeFileAtomically(path, htmlView(problem));
}

}  // namespace sast
