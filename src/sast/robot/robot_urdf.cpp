// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/robot_urdf.h"

#include <tinyxml2.h>

#include <algorithm>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "sast/core/error.h"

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

// Registers the directory of every package the URDF's package:// URIs name with `loader`;
// throws InputError naming the first URI that does not lead to a file.
void resolvePackages(const RobotSpec& spec, const std::string& text,
                     dart::utils::DartLoader& loader) {
  static const std::regex uri(R"(package://([^/\s"'<>]+)/([^\s"'<>]*))");
  std::map<std::string, fs::path> dirs;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), uri); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[1], rest = (*it)[2];
    auto [entry, fresh] = dirs.emplace(name, fs::path());
    if (fresh) entry->second = findPackage(name, spec);
    const std::string where = spec.urdf + ": cannot resolve '" + it->str() + "': ";
    if (entry->second.empty())
      throw InputError(where + "no package '" + name +
                       "' above the URDF or in the problem file's folder (give robot.packages)");
    std::error_code ec;
    if (!fs::is_regular_file(entry->second / rest, ec))
      throw InputError(where + "no file " + (entry->second / rest).string());
  }
  for (const auto& [name, dir] : dirs) loader.addPackageDirectory(name, dir.string());
}

}  // namespace

// Loads spec.urdf through DART's URDF loader with a fixed root, placed at spec.base.
dart::dynamics::SkeletonPtr robot_detail::loadUrdf(const RobotSpec& spec) {
  const std::string& path = spec.urdf;
  std::error_code ec;
  std::ifstream file(path);
  if (!fs::is_regular_file(path, ec) || !file.good())
    throw InputError("robot.urdf: cannot read URDF file '" + path + "'");
  std::stringstream text;
  text << file.rdbuf();
  dart::utils::DartLoader::Options options;
  options.mDefaultRootJointType = dart::utils::DartLoader::RootJointType::FIXED;
  dart::utils::DartLoader loader(options);
  resolvePackages(spec, text.str(), loader);
  const std::string abs = fs::absolute(path).lexically_normal().string();
  dart::dynamics::SkeletonPtr skel = loader.parseSkeleton(dart::common::Uri::createFromPath(abs));
  if (!skel) throw InputError(path + ": not a URDF robot DART can load (see the messages above)");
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
