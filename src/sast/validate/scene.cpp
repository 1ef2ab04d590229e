// SPDX-License-Identifier: BSD-3-Clause
#include "sast/validate/scene.h"

#include <dart/collision/CollisionDetector.hpp>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/CollisionResult.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/SimpleFrame.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <iostream>
#include <set>
#include <unordered_map>

#include "sast/sim/simulator.h"

namespace sast {

namespace dc = dart::collision;
namespace dd = dart::dynamics;

dd::SkeletonPtr fclRobotCopy(const Robot& robot) {
  dd::SkeletonPtr copy = robot.skeleton()->cloneSkeleton();
  for (std::size_t b = 0; b < copy->getNumBodyNodes(); ++b) {
    dd::BodyNode* body = copy->getBodyNode(b);
    for (dd::ShapeNode* node : body->getShapeNodesWith<dd::CollisionAspect>()) {
      if (!node->getDynamicsAspect()) node->createDynamicsAspect();
      const auto* capsule = dynamic_cast<const dd::CapsuleShape*>(node->getShape().get());
      if (!capsule) continue;
      const double r = capsule->getRadius(), h = capsule->getHeight();
      const Pose at = node->getRelativeTransform();
      const auto add = [&](const dd::ShapePtr& shape, double z, const char* part) {
        body->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(shape,
                                                                           node->getName() + part)
            ->setRelativeTransform(at * Eigen::Translation3d(0, 0, z));
      };
      add(std::make_shared<dd::CylinderShape>(r, h), 0, " cylinder");
      add(std::make_shared<dd::SphereShape>(r), h / 2, " top");
      add(std::make_shared<dd::SphereShape>(r), -h / 2, " bottom");
      node->remove();
    }
  }
  return copy;
}

struct ValidationScene::Impl {
  /// Lets FCL check only the pairs checked() accepts.
  struct Filter : dc::CollisionFilter {
    explicit Filter(const Impl& i) : impl(i) {}
    bool ignoresCollision(const dc::CollisionObject* a,
                          const dc::CollisionObject* b) const override {
      const int ia = impl.entity_of.at(a->getShapeFrame());
      const int ib = impl.entity_of.at(b->getShapeFrame());
      return ia == ib || !impl.checked(ia, ib);
    }
    const Impl& impl;
  };

  /// A thing that collides: a robot link (all its shapes), an obstacle, an object at rest, or an
  /// object's copy that moves with the TCP while it is held.
  struct Entity {
    enum Kind { Link, Obstacle, Object, Held } kind;
    int index;  ///< obstacle or object index; body node index for links
    std::string name;
    const dd::BodyNode* body = nullptr;  ///< links only
    bool in_hand = false;                ///< links only
  };
  enum class Mode { Arrangement, Motion, MountedContacts };

  const Robot* robot;  ///< for the finger positions
  dd::SkeletonPtr skel;
  std::vector<std::size_t> dofs;  ///< skeleton index of each arm joint
  std::vector<Shape> shapes;      ///< of the objects
  dd::BodyNode* tcp_body = nullptr;
  Pose tcp_offset = Pose::Identity();
  // FCL with primitive shapes and DART's contact points, as the simulator's Fcl backend.
  dc::CollisionDetectorPtr detector = makeCollisionDetector(CollisionBackend::Fcl);
  std::unique_ptr<dc::CollisionGroup> group;
  std::vector<std::shared_ptr<dd::SimpleFrame>> frames;  // keeps obstacle and object frames alive
  std::vector<dd::SimpleFrame*> object_frames, held_frames;
  std::vector<Entity> entities;
  std::unordered_map<const dd::ShapeFrame*, int> entity_of;
  /// Robot pairs never checked: in contact at q_start, or declared never-colliding by the model.
  std::set<std::pair<int, int>> exempt;
  std::shared_ptr<Filter> filter = std::make_shared<Filter>(*this);
  Mode mode = Mode::Arrangement;
  int held = -1;
  Pose grasp_inverse = Pose::Identity();

  Impl(const Problem& problem, const Robot& robot, double contact_tolerance, double held_tolerance)
      : robot(&robot), skel(fclRobotCopy(robot)), tcp_offset(robot.tcpOffset()) {
    for (const Object& o : problem.objects()) shapes.push_back(o.shape);
    group = detector->createCollisionGroup();
    for (const std::string& name : robot.jointNames())
      dofs.push_back(skel->getJoint(name)->getDof(0)->getIndexInSkeleton());
    tcp_body = skel->getBodyNode(robot.tcpBody()->getName());
    std::set<const dd::BodyNode*> hand;
    for (const std::string& name : robot.handBodies()) hand.insert(skel->getBodyNode(name));
    std::unordered_map<std::string, int> link_entity;
    for (std::size_t b = 0; b < skel->getNumBodyNodes(); ++b) {
      const dd::BodyNode* body = skel->getBodyNode(b);
      const int id = static_cast<int>(entities.size());
      link_entity[body->getName()] = id;
      entities.push_back(
          {Entity::Link, static_cast<int>(b), body->getName(), body, hand.count(body) > 0});
      for (const dd::ShapeNode* node : body->getShapeNodesWith<dd::CollisionAspect>())
        entity_of[node] = id;
      group->addShapeFramesOf(body);
    }
    for (const auto& [a, b] : robot.neverCollidingPairs())
      exempt.insert(ordered(link_entity.at(a->getName()), link_entity.at(b->getName())));
    const auto addFrame = [&](Entity::Kind kind, int index, const std::string& name,
                              const dd::ShapePtr& shape, const Pose& pose) {
      auto frame = std::make_shared<dd::SimpleFrame>(dd::Frame::World(), name, pose);
      frame->setShape(shape);
      entity_of[frame.get()] = static_cast<int>(entities.size());
      entities.push_back({kind, index, name});
      group->addShapeFrame(frame.get());
      frames.push_back(frame);
      return frame.get();
    };
    for (std::size_t i = 0; i < problem.obstacles().size(); ++i) {
      const Obstacle& o = problem.obstacles()[i];
      addFrame(Entity::Obstacle, static_cast<int>(i), o.name, dartShape(o.shape, 0), o.pose);
    }
    for (std::size_t i = 0; i < problem.objects().size(); ++i) {
      const Object& o = problem.objects()[i];
      const int index = static_cast<int>(i);
      object_frames.push_back(addFrame(Entity::Object, index, o.name,
                                       dartShape(o.shape, contact_tolerance), problem.start()[i]));
      held_frames.push_back(addFrame(Entity::Held, index, o.name,
                                     dartShape(o.shape, held_tolerance), problem.start()[i]));
    }
    // Record the robot pairs in contact at q_start: those are how the robot is built or mounted.
    mode = Mode::MountedContacts;
    skel->setPositions(dofs, Eigen::Map<const Eigen::VectorXd>(problem.robot().start.data(),
                                                               problem.robot().start.size()));
    dc::CollisionResult result;
    group->collide(dc::CollisionOption(true, 100000, filter), &result);
    for (const dc::Contact& c : result.getContacts()) exempt.insert(pairOf(c));
    mode = Mode::Arrangement;
  }

  static std::pair<int, int> ordered(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

  std::pair<int, int> pairOf(const dc::Contact& c) const {
    return ordered(entity_of.at(c.collisionObject1->getShapeFrame()),
                   entity_of.at(c.collisionObject2->getShapeFrame()));
  }

  /// Whether the pair of entities `ia`, `ib` is checked in the current mode.
  bool checked(int ia, int ib) const {
    const Entity* a = &entities[ia];
    const Entity* b = &entities[ib];
    if (a->kind > b->kind) std::swap(a, b);  // Link < Obstacle < Object < Held
    switch (mode) {
      case Mode::Arrangement:
        return a->kind != Entity::Link && b->kind == Entity::Object;
      case Mode::MountedContacts:
        return a->kind == Entity::Link && b->kind <= Entity::Obstacle;
      case Mode::Motion:
        break;
    }
    if (a->kind == Entity::Link && b->kind == Entity::Link) {
      if (a->body->getParentBodyNode() == b->body || b->body->getParentBodyNode() == a->body)
        return false;
      if (a->in_hand && b->in_hand) return false;
    }
    switch (b->kind) {
      case Entity::Link:
      case Entity::Obstacle:  // links with each other and with obstacles
        return a->kind == Entity::Link && !exempt.count(ordered(ia, ib));
      case Entity::Object:  // at rest: checked against the robot, the held object's rest copy not
        return a->kind == Entity::Link && b->index != held;
      case Entity::Held:  // vs everything but the hand, its own rest copy and the other copies
        return b->index == held && !(a->kind == Entity::Link && a->in_hand) &&
               !(a->kind == Entity::Object && a->index == held) && a->kind != Entity::Held;
    }
    return false;
  }

  std::optional<std::string> collide() {
    dc::CollisionResult result;
    if (!group->collide(dc::CollisionOption(true, 1, filter), &result)) return std::nullopt;
    const auto [a, b] = pairOf(result.getContact(0));
    return entities[a].name + " vs " + entities[b].name;
  }
};

ValidationScene::ValidationScene(const Problem& problem, const Robot& robot,
                                 double contact_tolerance, double held_tolerance)
    : impl_(std::make_unique<Impl>(problem, robot, contact_tolerance, held_tolerance)) {}

ValidationScene::~ValidationScene() = default;

std::optional<std::string> ValidationScene::arrangementCollision(const Arrangement& a) {
  impl_->mode = Impl::Mode::Arrangement;
  impl_->held = -1;
  for (std::size_t i = 0; i < a.size(); ++i) impl_->object_frames[i]->setRelativeTransform(a[i]);
  return impl_->collide();
}

void ValidationScene::setMotion(const Arrangement& a, int held, const Pose& grasp) {
  impl_->mode = Impl::Mode::Motion;
  impl_->held = held;
  impl_->grasp_inverse = grasp.inverse();
  const Robot& robot = *impl_->robot;
  const double width =
      held >= 0 ? robot.graspWidth(impl_->shapes[held], grasp) : robot.gripper().max_opening;
  for (const auto& [dof, value] : robot.fingerPositions(width))
    impl_->skel->setPosition(dof, value);
  for (std::size_t i = 0; i < a.size(); ++i) impl_->object_frames[i]->setRelativeTransform(a[i]);
}

std::optional<std::string> ValidationScene::motionCollision(const JointVector& q) {
  impl_->skel->setPositions(impl_->dofs, q);
  if (impl_->held >= 0)
    impl_->held_frames[impl_->held]->setRelativeTransform(impl_->tcp_body->getWorldTransform() *
                                                          impl_->tcp_offset * impl_->grasp_inverse);
  return impl_->collide();
}

}  // namespace sast
