// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/robot_urdf.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/MeshShape.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <fstream>
#include <locale>
#include <map>
#include <sstream>

#include "sast/core/error.h"
#include "sast/core/limits.h"

namespace sast {

namespace fs = std::filesystem;

namespace {

std::string listNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Whether `dir` is the directory of ROS package `name`: named so, or holding a package.xml
// whose <name> is `name`.
bool isPackage(const fs::path& dir, const std::string& name) {
  if (dir.filename() == name) return true;
  std::error_code ec;
  if (!fs::is_regular_file(dir / "package.xml", ec)) return false;  // a FIFO would block
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile((dir / "package.xml").c_str()) != tinyxml2::XML_SUCCESS) return false;
  const auto* root = doc.FirstChildElement("package");
  const auto* element = root ? root->FirstChildElement("name") : nullptr;
  return element && element->GetText() && name == element->GetText();
}

// The directory of package `name`, as ROS users expect it: robot.packages; else, walking up
// from the URDF's folder, a folder that is the package (named so, or its package.xml names it)
// or that has the package as a subfolder; else the problem file's folder, likewise. Empty when
// none is found.
fs::path findPackage(const std::string& name, const RobotSpec& spec) {
  if (auto it = spec.packages.find(name); it != spec.packages.end()) return it->second;
  std::error_code ec;
  const auto in = [&](const fs::path& dir) -> fs::path {
    if (isPackage(dir, name)) return dir;
    if (fs::is_directory(dir / name, ec)) return dir / name;
    return {};
  };
  for (fs::path dir = fs::absolute(spec.urdf).parent_path();; dir = dir.parent_path()) {
    if (fs::path found = in(dir); !found.empty()) return found;
    if (dir == dir.parent_path()) break;
  }
  if (!spec.problem_dir.empty()) return in(spec.problem_dir);
  return {};
}

// The valid ranges of a URDF's numbers (docs/robot.md, "Valid ranges"): what DART, the planners
// and the plan file honour. DART asserts on empty shapes and on joint limits near 1e300.
constexpr double kMaxUrdfCoordinate = limits::kMaxCoordinate;  // m, origins
constexpr double kMaxUrdfAngle = limits::kMaxAngle;            // rad, origins' rpy
constexpr double kMinUrdfSize = 1e-4;                          // m, boxes, radii, lengths
constexpr double kMaxUrdfSize = limits::kMaxSize;              // m
constexpr double kMinMeshScale = 1e-4, kMaxMeshScale = 1e4;
constexpr double kMaxJointLimit = limits::kMaxJointValue;   // rad or m, as a plan's joint values
constexpr double kMinVelocity = 1e-3, kMaxVelocity = 1000;  // rad/s or m/s; 0: none given
constexpr double kMaxEffort = 1e9;
constexpr double kMaxInertial = 1e6;  // kg, kg m^2
constexpr std::size_t kMaxUriLength = 4096;

// Throws the InputError of an element of the URDF `path`: "PATH: line N: <NAME ATTR>: WHAT".
[[noreturn]] void badElement(const std::string& path, const tinyxml2::XMLElement& e,
                             const std::string& attribute, const std::string& what) {
  throw InputError(path + ": line " + std::to_string(e.GetLineNum()) + ": <" + e.Name() +
                   (attribute.empty() ? "" : " " + attribute) + ">: " + what);
}

// The numbers of `attribute` of `e` (none when it is absent), `count` of them unless 0, each
// finite with |v| in [lo, hi] (lo > 0: none zero or negative when `positive`).
std::vector<double> numbers(const std::string& path, const tinyxml2::XMLElement& e,
                            const char* attribute, std::size_t count, double lo, double hi,
                            bool positive) {
  const char* text = e.Attribute(attribute);
  if (!text) return {};
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::vector<double> out;
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size())
      badElement(path, e, attribute, "'" + printable(word, 40) + "' is not a number");
    const double a = positive ? v : std::abs(v);
    if (!(a >= lo && a <= hi))
      badElement(path, e, attribute,
                 formatNumber(v) + " is outside " +
                     (positive ? "[" + formatNumber(lo) + ", " : "+-[" + formatNumber(lo) + ", ") +
                     formatNumber(hi) + "]");
    out.push_back(v);
  }
  if (count != 0 && out.size() != count)
    badElement(path, e, attribute, "expected " + std::to_string(count) + " numbers");
  return out;
}

// Checks every number of the URDF `doc` (of file `path`) against the ranges above and returns
// the filename of every <mesh>; throws InputError naming the file, the line and the element.
std::vector<std::string> checkUrdfElements(const std::string& path,
                                           const tinyxml2::XMLDocument& doc) {
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(path + ": no <robot> element (not a URDF file)");
  std::vector<std::string> meshes;
  std::vector<const tinyxml2::XMLElement*> todo{robot};
  while (!todo.empty()) {
    const tinyxml2::XMLElement& e = *todo.back();
    todo.pop_back();
    // In document order: the first bad element is the one reported.
    const std::size_t at = todo.size();
    for (const auto* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
    std::reverse(todo.begin() + static_cast<std::ptrdiff_t>(at), todo.end());
    for (const auto* a = e.FirstAttribute(); a; a = a->Next())
      if (std::strlen(a->Value()) > kMaxUriLength)
        badElement(path, e, a->Name(),
                   "longer than " + std::to_string(kMaxUriLength) + " characters");
    const std::string name = e.Name();
    if (name == "origin") {
      numbers(path, e, "xyz", 3, 0, kMaxUrdfCoordinate, false);
      numbers(path, e, "rpy", 3, 0, kMaxUrdfAngle, false);
    } else if (name == "box") {
      if (numbers(path, e, "size", 3, kMinUrdfSize, kMaxUrdfSize, true).empty())
        badElement(path, e, "size", "missing");
    } else if (name == "sphere" || name == "cylinder") {
      for (const char* key : {"radius", "length"}) {
        if (name == "sphere" && key[0] == 'l') continue;
        if (numbers(path, e, key, 1, kMinUrdfSize, kMaxUrdfSize, true).empty())
          badElement(path, e, key, "missing");
      }
    } else if (name == "mesh") {
      numbers(path, e, "scale", 3, kMinMeshScale, kMaxMeshScale, true);
      const char* file = e.Attribute("filename");
      if (!file || !*file) badElement(path, e, "filename", "missing");
      meshes.push_back(file);
    } else if (name == "limit") {
      numbers(path, e, "lower", 1, 0, kMaxJointLimit, false);
      numbers(path, e, "upper", 1, 0, kMaxJointLimit, false);
      numbers(path, e, "effort", 1, 0, kMaxEffort, false);
      for (double v : numbers(path, e, "velocity", 1, 0, kMaxVelocity, true))
        if (v != 0 && v < kMinVelocity)
          badElement(path, e, "velocity",
                     formatNumber(v) + " is outside [" + formatNumber(kMinVelocity) + ", " +
                         formatNumber(kMaxVelocity) + "] (or 0: none)");
    } else if (name == "axis") {
      const std::vector<double> xyz = numbers(path, e, "xyz", 3, 0, kMaxUrdfCoordinate, false);
      if (!xyz.empty() && std::abs(xyz[0]) + std::abs(xyz[1]) + std::abs(xyz[2]) < 1e-6)
        badElement(path, e, "xyz", "a zero axis");
    } else if (name == "mass") {
      numbers(path, e, "value", 1, 0, kMaxInertial, true);
    } else if (name == "inertia") {
      for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        numbers(path, e, key, 1, 0, kMaxInertial, false);
    }
  }
  return meshes;
}

// The file a URDF mesh filename names, for `dirs` (package directories by name, found with
// findPackage) and the URDF `path`; throws InputError naming the URI when it leads to no
// regular file (a FIFO or device would make the loader block or read forever).
fs::path meshFile(const RobotSpec& spec, const std::string& uri,
                  std::map<std::string, fs::path>& dirs) {
  const std::string where = spec.urdf + ": cannot resolve '" + printable(uri, 200) + "': ";
  fs::path file;
  if (uri.rfind("package://", 0) == 0) {
    const std::size_t slash = uri.find('/', 10);
    const std::string name = uri.substr(10, slash == std::string::npos ? slash : slash - 10);
    if (name.empty() || slash == std::string::npos)
      throw InputError(where + "not package://NAME/PATH");
    auto [entry, fresh] = dirs.emplace(name, fs::path());
    if (fresh) entry->second = findPackage(name, spec);
    if (entry->second.empty())
      throw InputError(where + "no package '" + printable(name, 200) +
                       "' above the URDF or in the problem file's folder (give robot.packages)");
    file = entry->second / uri.substr(slash + 1);
  } else if (uri.rfind("file://", 0) == 0) {
    file = uri.substr(7);
  } else if (uri.find("://") != std::string::npos) {
    throw InputError(where + "only package://, file:// and paths are read");
  } else {
    file = fs::absolute(spec.urdf).parent_path() / uri;
  }
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(where + "no file " + printable(file.string(), 300) +
                     (fs::exists(file, ec) ? " (not a regular file)" : ""));
  return file;
}

// Checks the URDF text of spec.urdf before DART parses it (DART crashes or asserts on deep
// nesting, empty shapes, huge limits), resolves its mesh files and registers the package
// directories with `loader`; throws InputError naming the file and the element.
void checkUrdf(const RobotSpec& spec, const std::string& text, dart::utils::DartLoader& loader) {
  tinyxml2::XMLDocument doc;
  // tinyxml2 refuses more than TINYXML2_MAX_ELEMENT_DEPTH nested elements.
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(spec.urdf + ": cannot read it as XML (" +
                     std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error") + ")");
  std::map<std::string, fs::path> dirs;
  for (const std::string& uri : checkUrdfElements(spec.urdf, doc)) meshFile(spec, uri, dirs);
  for (const auto& [name, dir] : dirs) loader.addPackageDirectory(name, dir.string());
}

// Throws InputError naming the URDF, the link and the mesh file when a mesh DART loaded has a
// vertex that is not finite or lies farther than kMaxUrdfCoordinate from its origin once scaled
// (the collision detectors abort on such geometry).
void checkMeshes(const std::string& path, const dart::dynamics::Skeleton& skel) {
  for (std::size_t b = 0; b < skel.getNumBodyNodes(); ++b) {
    const dart::dynamics::BodyNode* body = skel.getBodyNode(b);
    for (const auto* node : body->getShapeNodes()) {
      const auto* mesh = dynamic_cast<const dart::dynamics::MeshShape*>(node->getShape().get());
      const aiScene* scene = mesh ? mesh->getMesh() : nullptr;
      if (!scene) continue;
      const Eigen::Vector3d scale = mesh->getScale();
      for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
          const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
          const Eigen::Vector3d x = scale.cwiseProduct(Eigen::Vector3d(p.x, p.y, p.z));
          if (!(x.cwiseAbs().maxCoeff() <= kMaxUrdfCoordinate))
            throw InputError(path + ": link '" + body->getName() + "': mesh " +
                             printable(mesh->getMeshUri(), 300) + ": vertex " + std::to_string(v) +
                             " is not finite or farther than " + formatNumber(kMaxUrdfCoordinate) +
                             " m");
        }
    }
  }
}

}  // namespace

// Loads spec.urdf through DART's URDF loader with a fixed root, placed at spec.base.
dart::dynamics::SkeletonPtr robot_detail::loadUrdf(const RobotSpec& spec) {
  const std::string& path = spec.urdf;
  std::error_code ec;
  // Checked before opening: opening a FIFO blocks.
  if (!fs::is_regular_file(path, ec))
    throw InputError("robot.urdf: cannot read URDF file '" + path + "'" +
                     (fs::exists(path, ec) ? " (not a regular file)" : ""));
  std::ifstream file(path);
  if (!file.good()) throw InputError("robot.urdf: cannot read URDF file '" + path + "'");
  std::stringstream text;
  text << file.rdbuf();
  dart::utils::DartLoader::Options options;
  options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
  dart::utils::DartLoader loader(options);
  checkUrdf(spec, text.str(), loader);
  const std::string abs = fs::absolute(path).lexically_normal().string();
  dart::dynamics::SkeletonPtr skel = loader.parseSkeleton(dart::common::Uri::createFromPath(abs));
  if (!skel) throw InputError(path + ": not a URDF robot DART can load (see the messages above)");
  checkMeshes(path, *skel);
  dart::dynamics::Joint* root = skel->getRootJoint();
  root->setTransformFromParentBodyNode(spec.base * root->getTransformFromParentBodyNode());
  return skel;
}

void robot_detail::checkUrdfArm(const dart::dynamics::Skeleton& skel, const RobotSpec& spec) {
  if (!skel.getBodyNode(spec.tcp_link)) {
    std::vector<std::string> links;
    for (std::size_t b = 0; b < skel.getNumBodyNodes(); ++b)
      links.push_back(skel.getBodyNode(b)->getName());
    throw InputError(spec.urdf + ": robot.tcp_link: no link '" + spec.tcp_link +
                     "' (links: " + listNames(links) + ")");
  }
  if (spec.arm_joints.empty())
    throw InputError(spec.urdf + ": robot.arm_joints: must not be empty");
  for (std::size_t i = 0; i < spec.arm_joints.size(); ++i) {
    const std::string& name = spec.arm_joints[i];
    const std::string key = spec.urdf + ": robot.arm_joints[" + std::to_string(i) + "]: ";
    const dart::dynamics::Joint* joint = skel.getJoint(name);
    if (!joint) {
      std::vector<std::string> joints;
      for (std::size_t j = 0; j < skel.getNumJoints(); ++j)
        if (skel.getJoint(j)->getNumDofs() == 1) joints.push_back(skel.getJoint(j)->getName());
      throw InputError(key + "no joint '" + name + "' (movable joints: " + listNames(joints) + ")");
    }
    if (joint->getNumDofs() != 1)
      throw InputError(key + "joint '" + name + "' is not a revolute or prismatic joint");
    if (std::count(spec.arm_joints.begin(), spec.arm_joints.end(), name) > 1)
      throw InputError(key + "joint '" + name + "' is listed twice");
  }
}

}  // namespace sast
