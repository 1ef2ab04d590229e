// SPDX-License-Identifier: BSD-3-Clause
#include "sast/motion/collision_scene.h"

#include <algorithm>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/CollisionOption.hpp>
#include <dart/collision/CollisionResult.hpp>
#include <dart/collision/DistanceOption.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/SimpleFrame.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <iostream>
#include <mutex>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include "sast/core/error.h"
#include "sast/core/log.h"
#include "sast/motion/capsule_scene.h"
#include "sast/robot/capsules.h"
#include "sast/sim/dart_shape.h"

namespace sast {
namespace {

using dart::dynamics::Frame;
using dart::dynamics::SimpleFrame;

// FCL's primitive mode (exact boxes, spheres, cylinders instead of their meshes) logs a warning
// on std::cerr when chosen; it is the mode we want, so the warning goes to the log (debug).
dart::collision::CollisionDetectorPtr makeDetector() {
  auto detector = dart::collision::FCLCollisionDetector::create();
  withCerrLogged(
      [&] { detector->setPrimitiveShapeType(dart::collision::FCLCollisionDetector::PRIMITIVE); });
  return detector;
}

/// Puts a skeleton's joint positions back as they were found when it goes out of scope: the
/// calibrations move the arm, and the skeleton's users may read its poses.
class PositionsKept {
 public:
  explicit PositionsKept(dart::dynamics::Skeleton& skeleton)
      : skeleton_(skeleton), found_(skeleton.getPositions()) {}
  ~PositionsKept() { skeleton_.setPositions(found_); }
  PositionsKept(const PositionsKept&) = delete;
  PositionsKept& operator=(const PositionsKept&) = delete;

 private:
  dart::dynamics::Skeleton& skeleton_;
  const Eigen::VectorXd found_;
};

}  // namespace

struct CollisionScene::Impl {
  // What a collision object of the group stands for.
  struct Entry {
    enum Part { Link, Obstacle, Object, Held } part;
    int index;  ///< Link: rigid part of the robot; Obstacle, Object, Held: problem index
    std::string name;
    bool clears = false;  ///< Link: of a body of Robot::handBodies(), keeps the clearance
  };

  // Decides which pairs of the single group are checked (see the class comment).
  struct Filter : dart::collision::CollisionFilter {
    const Impl* scene = nullptr;
    bool ignoresCollision(const dart::collision::CollisionObject* a,
                          const dart::collision::CollisionObject* b) const override {
      const Entry* x = &scene->entry(a);
      const Entry* y = &scene->entry(b);
      if (x->part > y->part) std::swap(x, y);
      if (scene->calibrating) return scene->calibrationIgnores(*x, *y);
      const int held = scene->held;
      switch (x->part) {
        case Entry::Link:
          switch (y->part) {
            case Entry::Link:
              return !scene->self_checked[x->index][y->index];
            case Entry::Obstacle:
              return scene->mount[x->index][y->index];
            case Entry::Object:
              return y->index == held;
            case Entry::Held:
              return y->index != held || x->index == scene->hand_part;
          }
          return true;
        case Entry::Obstacle:
          return y->part != Entry::Held || y->index != held;
        case Entry::Object:
          return y->part != Entry::Held || y->index != held || x->index == held;
        case Entry::Held:
          return true;
      }
      return true;
    }
  };

  // A shape frame that keeps the clearance (setClearance), alone in a collision group: DART
  // 6.12's group distance reports the last pair FCL measured, not the nearest, so the pairs are
  // measured one by one.
  struct Single {
    const dart::dynamics::ShapeFrame* frame = nullptr;
    std::unique_ptr<dart::collision::CollisionGroup> group;
    double radius = 0;  // m: bounding sphere about the frame's origin
  };

  Single single(const dart::dynamics::ShapeFrame* frame) {
    const auto& box = frame->getShape()->getBoundingBox();
    return {frame, detector->createCollisionGroup(frame),
            std::max(box.getMin().norm(), box.getMax().norm())};
  }

  // The distance between two singles, or more when it is at least `bound` (0 when they touch).
  double distance(const Single& a, const Single& b, double bound) const {
    const double centres =
        (a.frame->getWorldTransform().translation() - b.frame->getWorldTransform().translation())
            .norm();
    if (centres - a.radius - b.radius >= bound) return bound;
    return a.group->distance(b.group.get(), dart::collision::DistanceOption(false, 0.0, nullptr));
  }

  Impl(const Problem& problem, Robot& r, double tolerance) : robot(r), raise(tolerance) {
    detector = makeDetector();
    group = detector->createCollisionGroup();
    filter = std::make_shared<Filter>();
    filter->scene = this;
    // Contacts on, one at most: FCL 0.7's contact-free primitive tests miss overlaps of spheres
    // and cylinders (measured: a sphere 1 cm from another of radius 4 cm "does not collide").
    option = dart::collision::CollisionOption(true, 1, filter);
    pair_option = dart::collision::CollisionOption(true, 1, nullptr);
    addRobot();
    for (std::size_t i = 0; i < problem.obstacles().size(); ++i) {
      const Obstacle& ob = problem.obstacles()[i];
      auto f = std::make_shared<SimpleFrame>(Frame::World(), ob.name, ob.pose);
      f->setShape(dartShape(ob.shape));
      add(f.get(), {Entry::Obstacle, static_cast<int>(i), ob.name});
      frames.push_back(f);
    }
    obstacles = problem.obstacles().size();
    for (std::size_t i = 0; i < problem.objects().size(); ++i) {
      const Object& obj = problem.objects()[i];
      auto f = std::make_shared<SimpleFrame>(Frame::World(), obj.name);
      f->setShape(dartShape(obj.shape));
      add(f.get(), {Entry::Object, static_cast<int>(i), obj.name});
      objects.push_back(f);
      shapes.push_back(obj.shape);
      auto h = std::make_shared<SimpleFrame>(robot.tcpBody(), "held " + obj.name);
      h->setShape(dartShape(obj.shape));
      add(h.get(), {Entry::Held, static_cast<int>(i), "held " + obj.name});
      held_frames.push_back(h);
      object_singles.push_back(single(f.get()));
      held_singles.push_back(single(h.get()));
    }
    std::vector<std::pair<std::size_t, const dart::dynamics::ShapeFrame*>> hand;  // in order
    for (const auto& [frame, k] : index)
      if (entries[k].clears) hand.emplace_back(k, frame);
    std::sort(hand.begin(), hand.end());
    for (const auto& [k, frame] : hand) hand_singles.push_back(single(frame));
    calibrate();
  }

  // Pairs that are part of the robot's build, not of its motion, found over kCalibrationSamples
  // random configurations and never checked afterwards:
  //  - two links that collide in every sample (MoveIt's "always in collision" pairs);
  //  - an obstacle that the base, or the link turned only by the first arm joint, touches in any
  //    sample: the robot is mounted on it (the table under the Panda's base, which its first
  //    link's capsule reaches into).
  // Each sample lists its colliding candidate pairs one binary check at a time.
  void calibrate() {
    constexpr int kCalibrationSamples = 100;
    const int parts = static_cast<int>(self_checked.size());
    stride = parts + static_cast<int>(obstacles);
    std::vector<bool> near_base(parts);
    for (int a = 0; a < parts; ++a)
      near_base[a] = parent_part[a] < 0 || parent_part[parent_part[a]] < 0;
    candidate.assign(parts * stride, false);
    std::vector<bool> mounted(parts * stride, false);
    for (int a = 0; a < parts; ++a)
      for (int b = 0; b < stride; ++b)
        candidate[a * stride + b] = b < parts ? a < b && self_checked[a][b] : near_base[a];
    calibrating = true;
    {
      const PositionsKept kept(*robot.skeleton());  // the samples move the arm
      std::mt19937_64 rng(1);
      for (int k = 0; k < kCalibrationSamples; ++k) {
        const JointVector q = randomConfiguration(robot, rng);
        robot.setPositions(q);
        seen.assign(candidate.size(), false);
        dart::collision::CollisionResult result;
        while (group->collide(option, &result)) {
          const auto& c = result.getContact(0);
          seen[pairKey(entry(c.collisionObject1), entry(c.collisionObject2))] = true;
          result.clear();
        }
        for (int i = 0; i < parts * stride; ++i) {
          if (i % stride < parts) {
            candidate[i] = candidate[i] && seen[i];
          } else if (seen[i]) {
            mounted[i] = true;
            candidate[i] = false;
          }
        }
      }
    }
    calibrating = false;
    mount.assign(parts, std::vector<bool>(obstacles, false));
    for (int a = 0; a < parts; ++a)
      for (int b = 0; b < stride; ++b) {
        if (b < parts && candidate[a * stride + b]) self_checked[a][b] = self_checked[b][a] = false;
        if (b >= parts) mount[a][b - parts] = mounted[a * stride + b];
      }
  }

  // Calibration index of a robot-robot or robot-obstacle pair.
  int pairKey(const Entry& x, const Entry& y) const {
    const int parts = static_cast<int>(self_checked.size());
    if (x.part == Entry::Obstacle) return y.index * stride + parts + x.index;
    if (y.part == Entry::Obstacle) return x.index * stride + parts + y.index;
    return std::min(x.index, y.index) * stride + std::max(x.index, y.index);
  }

  // During calibration: whether the pair is checked (candidates not yet seen in this sample).
  bool calibrationIgnores(const Entry& x, const Entry& y) const {
    if (x.part != Entry::Link || (y.part != Entry::Link && y.part != Entry::Obstacle)) return true;
    const int key = pairKey(x, y);
    return !candidate[key] || seen[key];
  }

  const Entry& entry(const dart::collision::CollisionObject* o) const {
    return entries[index.at(o->getShapeFrame())];
  }

  void add(const dart::dynamics::ShapeFrame* frame, Entry e) {
    index[frame] = entries.size();
    if (e.part == Entry::Link) {
      const auto* body = robot.skeleton()->getBodyNode(e.name);
      auto& own = body_groups[body->getIndexInSkeleton()];
      if (!own) own = detector->createCollisionGroup();
      own->addShapeFrame(frame);
    }
    entries.push_back(std::move(e));
    group->addShapeFrame(frame);
  }

  // Whether skeleton bodies a and b collide at q, their shapes alone (the capsule model's
  // confirmation of a self collision with a mesh body).
  bool bodiesCollide(const JointVector& q, int a, int b) {
    const auto& ga = body_groups[a];
    const auto& gb = body_groups[b];
    if (!ga || !gb) return false;
    robot.setPositions(q);
    dart::collision::CollisionResult result;
    return ga->collide(gb.get(), pair_option, &result);
  }

  // Splits the skeleton into rigid parts (bodies joined by joints that are not planned move
  // together), decides which part pairs are checked, and adds every collision shape; capsules,
  // which DART's FCL binding does not support, become a cylinder and two spheres.
  void addRobot() {
    auto skel = robot.skeleton();
    std::unordered_set<const dart::dynamics::Joint*> arm;
    for (const auto& name : robot.jointNames()) arm.insert(skel->getJoint(name));
    const std::size_t n = skel->getNumBodyNodes();
    std::vector<int> part(n, -1);
    int parts = 0;
    for (std::size_t i = 0; i < n; ++i) {  // DART orders body nodes parents first
      const auto* body = skel->getBodyNode(i);
      const auto* parent = body->getParentBodyNode();
      if (parent && !arm.count(body->getParentJoint())) {
        part[i] = part[parent->getIndexInSkeleton()];
      } else {
        part[i] = parts++;
        parent_part.push_back(parent ? part[parent->getIndexInSkeleton()] : -1);
      }
    }
    hand_part = part[robot.tcpBody()->getIndexInSkeleton()];
    self_checked.assign(parts, std::vector<bool>(parts, false));
    for (int a = 0; a < parts; ++a)
      for (int b = 0; b < parts; ++b)
        self_checked[a][b] = a != b && parent_part[a] != b && parent_part[b] != a;
    for (const auto& [a, b] : robot.neverCollidingPairs()) {
      const int pa = part[a->getIndexInSkeleton()], pb = part[b->getIndexInSkeleton()];
      self_checked[pa][pb] = self_checked[pb][pa] = false;
    }

    body_groups.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto* body = skel->getBodyNode(i);
      const std::vector<std::string>& hand = robot.handBodies();
      const Entry e{Entry::Link, part[i], body->getName(),
                    std::find(hand.begin(), hand.end(), body->getName()) != hand.end()};
      for (auto* node : body->getShapeNodesWith<dart::dynamics::CollisionAspect>()) {
        const auto* capsule =
            dynamic_cast<const dart::dynamics::CapsuleShape*>(node->getShape().get());
        if (!capsule) {
          add(node, e);
          continue;
        }
        const double r = capsule->getRadius(), h = capsule->getHeight();
        auto cyl = std::make_shared<SimpleFrame>(node, node->getName() + " cylinder");
        cyl->setShape(std::make_shared<dart::dynamics::CylinderShape>(r, h));
        add(cyl.get(), e);
        frames.push_back(cyl);
        for (double end : {-0.5 * h, 0.5 * h}) {
          Pose at = Pose::Identity();
          at.translation().z() = end;
          auto cap = std::make_shared<SimpleFrame>(node, node->getName() + " cap", at);
          cap->setShape(std::make_shared<dart::dynamics::SphereShape>(r));
          add(cap.get(), e);
          frames.push_back(cap);
        }
      }
    }
  }

  Robot& robot;
  dart::collision::CollisionDetectorPtr detector;
  std::unique_ptr<dart::collision::CollisionGroup> group;
  std::shared_ptr<Filter> filter;
  dart::collision::CollisionOption option, pair_option;  // the scene's; two bodies'
  std::vector<std::unique_ptr<dart::collision::CollisionGroup>> body_groups;  // by skeleton index
  std::vector<Single> object_singles, held_singles, hand_singles;  // setClearance's shapes
  std::vector<Entry> entries;
  std::unordered_map<const dart::dynamics::ShapeFrame*, std::size_t> index;
  std::vector<std::shared_ptr<SimpleFrame>> frames;  // obstacles and capsule replacements
  std::vector<std::shared_ptr<SimpleFrame>> objects, held_frames;
  std::vector<Shape> shapes;                    // of the objects
  std::vector<std::vector<bool>> self_checked;  // by rigid part
  std::vector<std::vector<bool>> mount;         // by rigid part and obstacle: never checked
  std::size_t obstacles = 0;
  bool calibrating = false;     // the filter answers calibrationIgnores()
  int stride = 0;               // calibration pair index: part * stride + (part | obstacle)
  std::vector<bool> candidate;  // pairs colliding in every calibration sample so far
  std::vector<bool> seen;       // pairs found colliding in the current sample
  int hand_part = -1;
  std::vector<int> parent_part;  // part reached through the arm joint at a part's root, or -1
  int held = -1;
  bool allowance = true;  // the held object's copy is checked raised by `raise`, else in place
  double raise = 0;       // m, world +z: the held object's resting-contact allowance
  double clearance = 0;   // m: of the hand and the held object from the other objects
  Pose held_offset = Pose::Identity();  // the held copy in the TCP body's frame
};

CollisionScene::CollisionScene(const Problem& problem, Robot& robot, double held_tolerance,
                               CollisionModel model) {
  model_ = model;
  // The capsule model's collisions of the hand with an obstacle, and of two links one of which
  // has a mesh, are confirmed with the exact shapes, so the exact scene is built for it too.
  impl_ = std::make_unique<Impl>(problem, robot, held_tolerance);
  if (model == CollisionModel::Capsules) {
    const PositionsKept kept(*robot.skeleton());  // its calibration moves the arm
    Impl* exact = impl_.get();
    capsules_ = std::make_unique<CapsuleScene>(
        problem, robot, held_tolerance,
        [exact](const JointVector& q, int a, int b) { return exact->bodiesCollide(q, a, b); });
  }
  objects_ = problem.objects().size();
}

CollisionScene::~CollisionScene() = default;

void CollisionScene::setArrangement(const Arrangement& a) {
  if (capsules_) capsules_->setArrangement(a);
  if (a.size() != objects_)
    throw InputError("arrangement: has " + std::to_string(a.size()) + " poses for " +
                     std::to_string(objects_) + " objects");
  for (std::size_t i = 0; i < a.size(); ++i) impl_->objects[i]->setRelativeTransform(a[i]);
}

void CollisionScene::setHeld(int o, const Pose& grasp) {
  if (o < -1 || o >= static_cast<int>(objects_))
    throw InputError("held object: index " + std::to_string(o) + " out of range");
  held_ = o;
  if (capsules_) capsules_->setHeld(o, grasp);
  impl_->held = o;
  // The fingers: open (at the maximum) with an empty hand, closed to the object's width while
  // holding it.
  impl_->robot.setFingerOpening(o >= 0 ? impl_->robot.graspWidth(impl_->shapes[o], grasp)
                                       : impl_->robot.gripper().max_opening);
  impl_->held_offset = impl_->robot.tcpOffset() * grasp.inverse();
}

void CollisionScene::setHeldAllowance(bool on) {
  if (capsules_) capsules_->setHeldAllowance(on);
  impl_->allowance = on;
}

void CollisionScene::setClearance(double clearance) {
  if (capsules_) capsules_->setClearance(clearance);
  impl_->clearance = clearance;
}

int CollisionScene::held() const { return held_; }

bool CollisionScene::valid(const JointVector& q, std::string* why) {
  ++checks_;
  // A collision of the hand's capsules with an obstacle may be one of their
  // millimetres beyond the hand's boxes (a finger pad's capsule reaches 12 mm past its tip end:
  // next to a tile, no top-down grasp of a cube was free; docs/motion.md): the exact shapes
  // decide those. Every other verdict of the capsules stands (they are conservative).
  if (capsules_) {
    if (capsules_->valid(q, why)) return true;
    if (!capsules_->handHit()) return false;
  }
  impl_->robot.setPositions(q);
  if (impl_->held >= 0) {
    // The allowance lifts the held copy along world +z: into the support below it may sink
    // `raise`, into a neighbour beside it not at all (a uniform shrink let a placed cube push
    // its neighbour: docs/motion.md).
    Pose offset = impl_->held_offset;
    if (impl_->allowance) {
      const Pose body = impl_->robot.tcpBody()->getWorldTransform();
      offset = body.inverse() * Eigen::Translation3d(0, 0, impl_->raise) * body * offset;
    }
    impl_->held_frames[static_cast<std::size_t>(impl_->held)]->setRelativeTransform(offset);
  }
  dart::collision::CollisionResult result;
  if (impl_->group->collide(impl_->option, &result)) {
    if (why && result.getNumContacts() > 0) {
      const auto& c = result.getContact(0);
      *why = impl_->entry(c.collisionObject1).name + " vs " + impl_->entry(c.collisionObject2).name;
    }
    return false;
  }
  const int held = impl_->held;
  if (impl_->clearance <= 0) return true;
  // Collision-free: the hand and the held object at least the clearance from the other objects.
  for (std::size_t o = 0; o < impl_->object_singles.size(); ++o) {
    if (static_cast<int>(o) == held) continue;
    const auto& object = impl_->object_singles[o];
    const auto near = [&](const Impl::Single& a) {
      return impl_->distance(a, object, impl_->clearance) < impl_->clearance;
    };
    const Impl::Single* culprit = nullptr;
    if (held >= 0 && near(impl_->held_singles[static_cast<std::size_t>(held)]))
      culprit = &impl_->held_singles[static_cast<std::size_t>(held)];
    for (std::size_t k = 0; !culprit && k < impl_->hand_singles.size(); ++k)
      if (near(impl_->hand_singles[k])) culprit = &impl_->hand_singles[k];
    if (!culprit) continue;
    if (why)
      *why = impl_->entries[impl_->index.at(culprit->frame)].name + " vs " +
             impl_->entries[impl_->index.at(object.frame)].name;
    return false;
  }
  return true;
}

std::size_t CollisionScene::checks() const { return checks_; }

CollisionModel CollisionScene::model() const { return model_; }

}  // namespace sast
