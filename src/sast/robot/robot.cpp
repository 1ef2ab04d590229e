// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/robot.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "sast/core/error.h"
#include "sast/robot/chain.h"
#include "sast/robot/panda.h"

namespace sast {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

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

// Loads spec.urdf through DART's URDF loader with a fixed root, placed at spec.base.
dart::dynamics::SkeletonPtr loadUrdf(const RobotSpec& spec) {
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

// Computes every shape's lazily cached values now, so that skeleton copies sharing the
// (immutable) shapes only ever read them from their threads.
void warmShapes(const dart::dynamics::SkeletonPtr& skel) {
  for (std::size_t b = 0; b < skel->getNumBodyNodes(); ++b)
    for (auto* node : skel->getBodyNode(b)->getShapeNodes()) {
      node->getShape()->getBoundingBox();
      node->getShape()->getVolume();
    }
}

}  // namespace

Robot::Robot(const RobotSpec& spec, RobotParams params) : spec_(spec), params_(params) {
  if (spec.model == "panda") {
    panda_ = true;
    gripper_ = panda::gripper();
    skel_ = panda::makeSkeleton(spec.base);
    tcp_link_ = panda::kTcpLink;
    tcp_offset_ = panda::tcpInHand();
    for (int i = 0; i < panda::kDof; ++i)
      spec_.arm_joints.push_back("panda_joint" + std::to_string(i + 1));
    never_colliding_ = {{"panda_link1", "panda_link3"}};
    panda_chain_ = true;
    panda_base_ = spec.base;
    panda_flange_in_tcp_ = panda::flangeInTcp();
  } else if (!spec.model.empty()) {
    throw InputError("robot.model: unknown built-in model '" + spec.model + "' (known: panda)");
  } else {
    if (spec.urdf.empty()) throw InputError("robot: give a built-in model or a urdf file");
    skel_ = loadUrdf(spec);
    gripper_ = spec.gripper.value_or(GripperSpec{0.0, GripperSpec{}.finger_depth});
    tcp_link_ = spec.tcp_link;
    tcp_offset_ = spec.tcp_offset;
    if (!skel_->getBodyNode(tcp_link_)) {
      std::vector<std::string> links;
      for (std::size_t b = 0; b < skel_->getNumBodyNodes(); ++b)
        links.push_back(skel_->getBodyNode(b)->getName());
      throw InputError(spec.urdf + ": robot.tcp_link: no link '" + tcp_link_ +
                       "' (links: " + listNames(links) + ")");
    }
    if (spec.arm_joints.empty())
      throw InputError(spec.urdf + ": robot.arm_joints: must not be empty");
    for (std::size_t i = 0; i < spec.arm_joints.size(); ++i) {
      const std::string& name = spec.arm_joints[i];
      const std::string key = spec.urdf + ": robot.arm_joints[" + std::to_string(i) + "]: ";
      const dart::dynamics::Joint* joint = skel_->getJoint(name);
      if (!joint) {
        std::vector<std::string> joints;
        for (std::size_t j = 0; j < skel_->getNumJoints(); ++j)
          if (skel_->getJoint(j)->getNumDofs() == 1)
            joints.push_back(skel_->getJoint(j)->getName());
        throw InputError(key + "no joint '" + name + "' (movable joints: " + listNames(joints) +
                         ")");
      }
      if (joint->getNumDofs() != 1)
        throw InputError(key + "joint '" + name + "' is not a revolute or prismatic joint");
      if (std::count(spec.arm_joints.begin(), spec.arm_joints.end(), name) > 1)
        throw InputError(key + "joint '" + name + "' is listed twice");
    }
    // Joints that are not planned rest at 0, or their limit nearest to 0 (fingers: open, below).
    for (std::size_t i = 0; i < skel_->getNumDofs(); ++i) {
      auto* dof = skel_->getDof(i);
      dof->setPosition(std::clamp(0.0, dof->getPositionLowerLimit(), dof->getPositionUpperLimit()));
    }
  }
  warmShapes(skel_);
  bindSkeleton();
  // DART's BodyNodeCollisionFilter skips a skeleton's own pairs unless this is on.
  skel_->enableSelfCollisionCheck();
  joint_names_ = spec_.arm_joints;
  lower_.resize(dof());
  upper_.resize(dof());
  max_velocity_.resize(dof());
  max_acceleration_.resize(dof());
  for (std::size_t i = 0; i < dof(); ++i) {
    const auto* d = skel_->getDof(dof_indices_[i]);
    // DART reads <limit velocity> as the DOF's velocity limits; a missing one is 0 or infinite.
    const double v = d->getVelocityUpperLimit();
    max_velocity_[i] = panda_                      ? panda::kMaxVelocity[i]
                       : std::isfinite(v) && v > 0 ? v
                                                   : kDefaultVelocityLimit;
    max_acceleration_[i] = panda_ ? panda::kMaxAcceleration[i] : kDefaultAccelerationLimit;
    const bool revolute = d->getJoint()->getType() == "RevoluteJoint";
    const double bound = revolute ? kPi : 1.0;
    lower_[i] = std::isfinite(d->getPositionLowerLimit()) ? d->getPositionLowerLimit() : -bound;
    upper_[i] = std::isfinite(d->getPositionUpperLimit()) ? d->getPositionUpperLimit() : bound;
    if (!(lower_[i] <= upper_[i]))
      throw InputError(spec.urdf + ": joint '" + joint_names_[i] + "': lower limit above upper");
  }
  if (!spec.start.empty() && spec.start.size() != dof())
    throw InputError("robot.start: expected " + std::to_string(dof()) + " joint values, got " +
                     std::to_string(spec.start.size()));
  if (!panda_) {
    findFingers();
    readSrdf();
    findChain();
    if (!panda_chain_)
      seeds_ = std::make_shared<chain::SeedTable>(*chain_, lower_, upper_, params_.ik_seed_table);
  }
  findHand();
  measureHand();
  setFingerOpening(gripper_.max_opening);
}

Robot::Robot(const Robot& other)
    : spec_(other.spec_),
      params_(other.params_),
      gripper_(other.gripper_),
      panda_(other.panda_),
      skel_(other.skel_->cloneSkeleton()),
      joint_names_(other.joint_names_),
      lower_(other.lower_),
      upper_(other.upper_),
      max_velocity_(other.max_velocity_),
      max_acceleration_(other.max_acceleration_),
      tcp_link_(other.tcp_link_),
      tcp_offset_(other.tcp_offset_),
      fingers_(other.fingers_),
      finger_span_(other.finger_span_),
      finger_names_(other.finger_names_),
      hand_bodies_(other.hand_bodies_),
      never_colliding_(other.never_colliding_),
      chain_(other.chain_),
      panda_chain_(other.panda_chain_),
      panda_base_(other.panda_base_),
      panda_flange_in_tcp_(other.panda_flange_in_tcp_),
      seeds_(other.seeds_),
      hand_corners_(other.hand_corners_),
      tip_reach_(other.tip_reach_),
      finger_half_width_(other.finger_half_width_) {
  bindSkeleton();
}

Robot& Robot::operator=(const Robot& other) {
  if (this != &other) *this = Robot(other);
  return *this;
}

Robot::Robot(Robot&&) noexcept = default;
Robot& Robot::operator=(Robot&&) noexcept = default;
Robot::~Robot() = default;

void Robot::bindSkeleton() {
  tcp_body_ = skel_->getBodyNode(tcp_link_);
  dof_indices_.clear();
  for (const auto& name : spec_.arm_joints)
    dof_indices_.push_back(skel_->getJoint(name)->getDof(0)->getIndexInSkeleton());
}

void Robot::measureHand() {
  // The hand as findHand() found it, its fingers where they are (open: see the constructor).
  std::vector<const dart::dynamics::BodyNode*> hand;
  for (const std::string& name : hand_bodies_) hand.push_back(skel_->getBodyNode(name));
  const Pose tcp_inverse = (tcp_body_->getWorldTransform() * tcp_offset_).inverse();
  hand_corners_.clear();
  tip_reach_ = finger_half_width_ = 0.0;
  std::vector<std::vector<Eigen::Vector3d>> boxes;
  for (const auto* body : hand)
    for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
      const auto& bb = node->getShape()->getBoundingBox();
      const Pose in_tcp = tcp_inverse * node->getWorldTransform();
      std::vector<Eigen::Vector3d> corners;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1 ? bb.getMax() : bb.getMin()).x(),
                                (i & 2 ? bb.getMax() : bb.getMin()).y(),
                                (i & 4 ? bb.getMax() : bb.getMin()).z());
        corners.push_back(in_tcp * c);
      }
      boxes.push_back(corners);
      hand_corners_.insert(hand_corners_.end(), corners.begin(), corners.end());
    }
  for (const Eigen::Vector3d& c : hand_corners_) tip_reach_ = std::max(tip_reach_, c.z());
  // The fingers: what reaches below the palm (beyond finger_depth from the TCP towards it).
  for (const auto& corners : boxes) {
    double deepest = -1e9, widest = 0.0;
    for (const Eigen::Vector3d& c : corners) {
      deepest = std::max(deepest, c.z());
      widest = std::max(widest, std::abs(c.x()));
    }
    if (deepest > -gripper_.finger_depth + 1e-6)
      finger_half_width_ = std::max(finger_half_width_, widest);
  }
}

double Robot::handLowestZ(const Pose& tcp_world) const {
  double lowest = tcp_world.translation().z();
  for (const Eigen::Vector3d& c : hand_corners_) lowest = std::min(lowest, (tcp_world * c).z());
  return lowest;
}

bool Robot::withinLimits(const JointVector& q, double tol) const {
  if (static_cast<std::size_t>(q.size()) != dof()) return false;
  for (std::size_t i = 0; i < dof(); ++i)
    if (!std::isfinite(q[i]) || q[i] < lower_[i] - tol || q[i] > upper_[i] + tol) return false;
  return true;
}

void Robot::setPositions(const JointVector& q) {
  if (static_cast<std::size_t>(q.size()) != dof())
    throw InputError("joint vector has " + std::to_string(q.size()) + " values, the robot has " +
                     std::to_string(dof()) + " arm joints");
  for (std::size_t i = 0; i < dof(); ++i) skel_->setPosition(dof_indices_[i], q[i]);
}

Pose Robot::tcpPose(const JointVector& q) {
  setPositions(q);
  return tcp_body_->getWorldTransform() * tcp_offset_;
}

std::shared_ptr<dart::collision::BodyNodeCollisionFilter> Robot::selfCollisionFilter() const {
  auto filter = std::make_shared<dart::collision::BodyNodeCollisionFilter>();
  for (std::size_t b = 1; b < skel_->getNumBodyNodes(); ++b) {
    const auto* body = skel_->getBodyNode(b);
    if (body->getParentBodyNode())
      filter->addBodyNodePairToBlackList(body, body->getParentBodyNode());
  }
  for (const auto& [a, b] : neverCollidingPairs()) filter->addBodyNodePairToBlackList(a, b);
  return filter;
}

std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>>
Robot::neverCollidingPairs() const {
  std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>> out;
  for (const auto& [a, b] : never_colliding_)
    out.emplace_back(skel_->getBodyNode(a), skel_->getBodyNode(b));
  return out;
}

void Robot::findHand() {
  // The hand: the nearest body at or rigidly above the TCP link that carries a finger joint
  // (the TCP body itself without fingers), and everything below it.
  const dart::dynamics::BodyNode* hand = tcp_body_;
  for (const auto* b = tcp_body_; b; b = b->getParentBodyNode()) {
    bool carries = false;
    for (std::size_t j = 0; j < b->getNumChildJoints(); ++j)
      carries = carries || std::count(finger_names_.begin(), finger_names_.end(),
                                      b->getChildJoint(j)->getName()) > 0;
    if (carries) {
      hand = b;
      break;
    }
    if (b->getParentJoint()->getNumDofs() > 0) break;
  }
  std::vector<const dart::dynamics::BodyNode*> open{hand};
  hand_bodies_.clear();
  while (!open.empty()) {
    const auto* b = open.back();
    open.pop_back();
    hand_bodies_.push_back(b->getName());
    for (std::size_t c = 0; c < b->getNumChildBodyNodes(); ++c)
      open.push_back(b->getChildBodyNode(c));
  }
}

namespace {

// A point that moves with `body`: the mean of its collision shapes' bounding-box centres (its
// origin without shapes), in the world.
Eigen::Vector3d bodyPoint(const dart::dynamics::BodyNode* body) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
    sum += node->getWorldTransform() * node->getShape()->getBoundingBox().computeCenter();
    ++n;
  }
  return n ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(body->getWorldTransform().translation());
}

}  // namespace

void Robot::findFingers() {
  const auto isArm = [&](const dart::dynamics::Joint* j) {
    return std::count(spec_.arm_joints.begin(), spec_.arm_joints.end(), j->getName()) > 0;
  };
  std::vector<const dart::dynamics::Joint*> driven;
  for (std::size_t i = 0; i < spec_.fingers.size(); ++i) {
    const std::string key = spec_.urdf + ": robot.fingers[" + std::to_string(i) + "]: ";
    const auto* j = skel_->getJoint(spec_.fingers[i]);
    if (!j) throw InputError(key + "no joint '" + spec_.fingers[i] + "'");
    if (j->getNumDofs() != 1 || isArm(j))
      throw InputError(key + "joint '" + j->getName() +
                       "' is not a revolute or prismatic joint outside arm_joints");
    driven.push_back(j);
  }
  if (spec_.fingers.empty()) {
    // Found automatically: the movable joints that are not arm joints, below the nearest body
    // at or rigidly above the TCP link that has any (Panda: the hand, whose child the TCP link
    // panda_grasptarget is, beside the fingers).
    for (const auto* b = tcp_body_; b && driven.empty(); b = b->getParentBodyNode()) {
      for (std::size_t c = 0; c < b->getNumChildJoints(); ++c) {
        const auto* j = b->getChildJoint(c);
        if (j->getNumDofs() == 1 && !isArm(j)) driven.push_back(j);
      }
      if (b->getParentJoint()->getNumDofs() > 0) break;
    }
  }
  // A mimic joint follows its driver: drop mimics from the driven set, add every mimic joint of
  // a driven one.
  const auto mimics = [](const dart::dynamics::Joint* j) {
    return j->getActuatorType() == dart::dynamics::Joint::MIMIC && j->getMimicJoint();
  };
  std::vector<const dart::dynamics::Joint*> all;
  for (const auto* j : driven)
    if (!mimics(j)) all.push_back(j);
  const std::size_t n_driven = all.size();
  for (std::size_t i = 0; i < skel_->getNumJoints(); ++i) {
    const auto* j = skel_->getJoint(i);
    if (j->getNumDofs() == 1 && mimics(j) &&
        std::count(all.begin(), all.begin() + n_driven, j->getMimicJoint()))
      all.push_back(j);
  }
  // Closed: the limit of each driven joint at which its finger is nearer the TCP's closing (y)
  // axis... measured as the finger's offset along y; the opening is the sum of the fingers'
  // travel along y from closed to open.
  const auto limits = [&](const dart::dynamics::Joint* j) {
    const auto* d = j->getDof(0);
    if (!std::isfinite(d->getPositionLowerLimit()) || !std::isfinite(d->getPositionUpperLimit()))
      throw InputError(spec_.urdf + ": finger joint '" + j->getName() + "' needs finite limits");
    return std::make_pair(d->getPositionLowerLimit(), d->getPositionUpperLimit());
  };
  const auto offsetAlongY = [&](const dart::dynamics::Joint* j) {
    const Pose tcp = tcp_body_->getWorldTransform() * tcp_offset_;
    return (tcp.inverse() * bodyPoint(j->getChildBodyNode())).y();
  };
  fingers_.clear();
  finger_names_.clear();
  for (std::size_t i = 0; i < n_driven; ++i) {
    auto* d = skel_->getDof(all[i]->getDof(0)->getIndexInSkeleton());
    const auto [lo, hi] = limits(all[i]);
    d->setPosition(lo);
    const double y_lo = offsetAlongY(all[i]);
    d->setPosition(hi);
    const double y_hi = offsetAlongY(all[i]);
    const bool lo_closed = std::abs(y_lo) <= std::abs(y_hi);
    fingers_.push_back({d->getIndexInSkeleton(), lo_closed ? lo : hi, lo_closed ? hi : lo});
    finger_names_.push_back(all[i]->getName());
  }
  for (std::size_t i = n_driven; i < all.size(); ++i) {
    const auto* j = all[i];
    std::size_t k = 0;
    while (all[k] != j->getMimicJoint()) ++k;
    const double m = j->getMimicMultiplier(), o = j->getMimicOffset();
    limits(j);
    fingers_.push_back(
        {j->getDof(0)->getIndexInSkeleton(), m * fingers_[k].closed + o, m * fingers_[k].open + o});
    finger_names_.push_back(j->getName());
  }
  // The opening the limits give: the fingers' travel along y from closed to open.
  const auto place = [&](double s) {
    for (const Finger& f : fingers_) skel_->setPosition(f.dof, f.closed + s * (f.open - f.closed));
  };
  double span = 0;
  std::vector<double> closed_y;
  place(0);
  for (const auto* j : all) closed_y.push_back(offsetAlongY(j));
  place(1);
  for (std::size_t i = 0; i < all.size(); ++i) span += std::abs(offsetAlongY(all[i]) - closed_y[i]);
  finger_span_ = span;
  if (!(gripper_.max_opening > 0))
    gripper_.max_opening = span > 0 ? span : GripperSpec{}.max_opening;
}

std::vector<std::pair<std::size_t, double>> Robot::fingerPositions(double width) const {
  std::vector<std::pair<std::size_t, double>> out;
  const double s = finger_span_ > 0 ? std::clamp(width / finger_span_, 0.0, 1.0) : 1.0;
  for (const Finger& f : fingers_) out.emplace_back(f.dof, f.closed + s * (f.open - f.closed));
  return out;
}

void Robot::setFingerOpening(double width) {
  for (const auto& [dof, value] : fingerPositions(width)) skel_->setPosition(dof, value);
}

double Robot::graspWidth(const Shape& shape, const Pose& grasp) const {
  const Eigen::Vector3d y = grasp.linear().col(1);
  double w = 0;
  switch (shape.type) {
    case Shape::Type::Box:
      w = y.cwiseAbs().dot(shape.size);
      break;
    case Shape::Type::Sphere:
      w = 2 * shape.radius;
      break;
    case Shape::Type::Cylinder:
      w = std::abs(y.z()) * shape.length +
          2 * shape.radius * std::sqrt(std::max(0.0, 1 - y.z() * y.z()));
      break;
  }
  return std::min(w, gripper_.max_opening);
}

void Robot::readSrdf() {
  if (spec_.srdf.empty()) return;
  const std::string where = "robot.srdf: " + spec_.srdf + ": ";
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(spec_.srdf.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(where + "cannot read it as XML (" +
                     std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error") + ")");
  const auto* root = doc.FirstChildElement("robot");
  if (!root) throw InputError(where + "no <robot> element");
  for (const auto* e = root->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b)
      throw InputError(where + "line " + std::to_string(e->GetLineNum()) +
                       ": disable_collisions needs link1 and link2");
    for (const char* link : {a, b})
      if (!skel_->getBodyNode(link))
        throw InputError(where + "line " + std::to_string(e->GetLineNum()) + ": no link '" + link +
                         "' in " + spec_.urdf);
    never_colliding_.emplace_back(a, b);
  }
}

std::vector<LinkShape> Robot::linkShapes(const JointVector& q) {
  setPositions(q);
  std::vector<LinkShape> out;
  for (std::size_t b = 0; b < skel_->getNumBodyNodes(); ++b) {
    const auto* body = skel_->getBodyNode(b);
    for (const auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
      LinkShape s;
      s.link = body->getName();
      s.pose = node->getWorldTransform();
      const auto* shape = node->getShape().get();
      if (const auto* box = dynamic_cast<const dart::dynamics::BoxShape*>(shape)) {
        s.kind = LinkShape::Box;
        s.size = box->getSize();
      } else if (const auto* sphere = dynamic_cast<const dart::dynamics::SphereShape*>(shape)) {
        s.kind = LinkShape::Sphere;
        s.radius = sphere->getRadius();
      } else if (const auto* cyl = dynamic_cast<const dart::dynamics::CylinderShape*>(shape)) {
        s.kind = LinkShape::Cylinder;
        s.radius = cyl->getRadius();
        s.length = cyl->getHeight();
      } else if (const auto* cap = dynamic_cast<const dart::dynamics::CapsuleShape*>(shape)) {
        s.kind = LinkShape::Capsule;
        s.radius = cap->getRadius();
        s.length = cap->getHeight();
      } else {  // meshes and other shapes: their bounding box
        const auto& bb = shape->getBoundingBox();
        s.kind = LinkShape::Box;
        s.size = bb.computeFullExtents();
        s.pose = s.pose * Eigen::Translation3d(bb.computeCenter());
      }
      out.push_back(s);
    }
  }
  return out;
}

std::vector<JointVector> Robot::inverseKinematics(const Pose& tcp_world, std::mt19937_64& rng,
                                                  int max_solutions) {
  if (max_solutions <= 0 || !tcp_world.matrix().allFinite()) return {};
  return panda_chain_ ? pandaIk(tcp_world, rng, max_solutions)
                      : numericIk(tcp_world, rng, max_solutions);
}

namespace {

// Adds q to `solutions` when it is within limits, reaches `target` within the tolerance (checked
// by the robot's forward kinematics), and differs from every solution found so far.
bool acceptSolution(Robot& robot, const JointVector& q, const Pose& target,
                    std::vector<JointVector>& solutions) {
  const RobotParams& p = robot.params();
  if (!robot.withinLimits(q)) return false;
  const Pose t = robot.tcpPose(q);
  if ((t.translation() - target.translation()).norm() > p.ik_tolerance ||
      rotationAngle(t, target) > p.ik_tolerance)
    return false;
  for (const auto& s : solutions)
    if ((s - q).cwiseAbs().maxCoeff() < p.ik_distinct) return false;
  solutions.push_back(q);
  return true;
}

}  // namespace

std::vector<JointVector> Robot::pandaIk(const Pose& tcp_world, std::mt19937_64& rng,
                                        int max_solutions) {
  const Pose flange = panda_base_.inverse() * tcp_world * panda_flange_in_tcp_;
  const int n = std::max(1, params_.panda_q7_samples);
  std::vector<int> bins(n);
  for (int i = 0; i < n; ++i) bins[i] = i;
  std::shuffle(bins.begin(), bins.end(), rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double lo = lower_[6], span = upper_[6] - lower_[6];
  std::vector<JointVector> solutions;
  for (int bin : bins) {
    const double q7 = lo + span * (bin + unit(rng)) / n;
    for (const auto& q : panda::flangeIk(flange, q7)) {
      acceptSolution(*this, q, tcp_world, solutions);
      if (static_cast<int>(solutions.size()) >= max_solutions) return solutions;
    }
  }
  return solutions;
}

void Robot::findChain() {
  // The arm joints on the path from the TCP body up to the root, base to tip; the joints between
  // them are fixed or not planned (at rest where the constructor left them).
  std::vector<const dart::dynamics::Joint*> path;
  for (const auto* b = tcp_body_; b; b = b->getParentBodyNode())
    if (std::count(spec_.arm_joints.begin(), spec_.arm_joints.end(),
                   b->getParentJoint()->getName()))
      path.insert(path.begin(), b->getParentJoint());
  auto chain = std::make_shared<chain::Chain>();
  chain->dof = dof();
  // The fixed transforms between consecutive joints, from the skeleton at its current
  // configuration (the bodies between are moved by no arm joint).
  Pose previous = Pose::Identity();  // frame after the previous joint's motion, in the world
  for (const auto* j : path) {
    const auto* parent = j->getParentBodyNode();
    const Pose joint_world = (parent ? parent->getWorldTransform() : Pose::Identity()) *
                             j->getTransformFromParentBodyNode();
    const std::size_t index =
        std::find(spec_.arm_joints.begin(), spec_.arm_joints.end(), j->getName()) -
        spec_.arm_joints.begin();
    // URDF's movable 1-DOF joints are revolute (continuous too) or prismatic in DART.
    const auto* prismatic = dynamic_cast<const dart::dynamics::PrismaticJoint*>(j);
    const auto* revolute = dynamic_cast<const dart::dynamics::RevoluteJoint*>(j);
    if (!prismatic && !revolute)
      throw InputError(spec_.urdf + ": joint '" + j->getName() +
                       "' is neither revolute nor prismatic");
    chain->joints.emplace_back(Pose(previous.inverse() * joint_world),
                               prismatic ? prismatic->getAxis() : revolute->getAxis(),
                               prismatic != nullptr, index);
    previous = j->getChildBodyNode()->getWorldTransform() * j->getTransformFromChildBodyNode();
  }
  chain->tcp = previous.inverse() * tcp_body_->getWorldTransform() * tcp_offset_;
  chain_ = chain;
  // Closed form: 7 revolute joints in arm_joints order with the Panda's joint origins and axes.
  panda_chain_ = false;
  if (!params_.closed_form_ik || dof() != static_cast<std::size_t>(panda::kDof) ||
      chain->joints.size() != dof())
    return;
  for (std::size_t k = 0; k < dof(); ++k) {
    const chain::Joint& c = chain->joints[k];
    if (c.prismatic || c.index != k || !c.axis.isApprox(Eigen::Vector3d::UnitZ())) return;
    if (k > 0 && !approxEqual(c.before, panda::jointOrigin(static_cast<int>(k)), 1e-9)) return;
  }
  panda_chain_ = true;
  panda_base_ = chain->joints[0].before * panda::jointOrigin(0).inverse();
  panda_flange_in_tcp_ = chain->tcp.inverse() * panda::flangeInLink7();
}

std::vector<JointVector> Robot::numericIk(const Pose& tcp_world, std::mt19937_64& rng,
                                          int max_solutions) {
  chain::Settings settings;
  settings.restarts = params_.ik_restarts;
  settings.iterations = params_.ik_iterations;
  settings.stall_window = params_.ik_stall_window;
  settings.self_motion_steps = params_.ik_self_motion_steps;
  settings.self_motion_step = params_.ik_self_motion_step;
  settings.converged = params_.ik_tolerance * 0.1;  // a margin for DART's FK check
  std::vector<JointVector> solutions;
  chain::solve(
      *chain_, *seeds_, lower_, upper_, settings, tcp_world, rng, max_solutions,
      [&](const JointVector& q) { return acceptSolution(*this, q, tcp_world, solutions); });
  return solutions;
}

}  // namespace sast
