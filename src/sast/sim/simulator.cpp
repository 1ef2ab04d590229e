// SPDX-License-Identifier: BSD-3-Clause
#include "sast/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/bullet/BulletCollisionDetector.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/collision/ode/OdeCollisionDetector.hpp>
#include <dart/collision/ode/OdeCollisionObject.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/DantzigBoxedLcpSolver.hpp>
#include <dart/constraint/PgsBoxedLcpSolver.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>
#include <functional>
#include <iostream>
#include <mutex>
#include <unordered_map>
#include <utility>

#include "sast/core/contacts.h"
#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/core/log.h"
#include "sast/core/stopwatch.h"
#include "sast/sim/dart_shape.h"

namespace sast {

namespace dd = dart::dynamics;
namespace dc = dart::collision;

namespace {

bool hasCylinder(const Problem& p) {
  for (const Obstacle& o : p.obstacles())
    if (o.shape.type == Shape::Type::Cylinder) return true;
  for (const Object& o : p.objects())
    if (o.shape.type == Shape::Type::Cylinder) return true;
  return false;
}

/// Holds a process-wide mutex from its construction to its destruction, and lets it go in
/// between (unlock(), relock()).
class OdeGuard {
 protected:
  OdeGuard() { mutex().lock(); }
  ~OdeGuard() { mutex().unlock(); }
  static void unlock() { mutex().unlock(); }
  static void relock() { mutex().lock(); }
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
};

/// Keeps at most `keep` of the contacts in `contacts` (all of one pair of shapes), spread over
/// the contact patch: the deepest first, then each time the one farthest from those kept.
void spreadContacts(std::vector<dc::Contact>& contacts, std::size_t keep) {
  if (contacts.size() <= keep) return;
  std::vector<dc::Contact> kept;
  std::vector<double> nearest(contacts.size(), INFINITY);  // distance to the nearest kept
  std::size_t next = 0;
  for (std::size_t i = 1; i < contacts.size(); ++i)
    if (contacts[i].penetrationDepth > contacts[next].penetrationDepth) next = i;
  while (kept.size() < keep) {
    kept.push_back(contacts[next]);
    nearest[next] = -1;
    for (std::size_t i = 0; i < contacts.size(); ++i)
      if (nearest[i] >= 0)
        nearest[i] = std::min(nearest[i], (contacts[i].point - contacts[next].point).norm());
    next = static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) -
                                    nearest.begin());
  }
  contacts = std::move(kept);
}

/// An ODE collision object (an ODE geom and body), created and destroyed under OdeGuard's lock.
/// ODE as Debian builds it (without ODE_EXT_mt_collisions) keeps a one-entry cache of geom
/// poses in a plain global: every geom takes a pose from it when it is created, gives it back
/// when it is attached to a body (DART attaches every object's geom), and when it is destroyed.
/// Two threads creating or destroying geoms at once can take the same pose, and the geom whose
/// pose was freed under it later has a garbage box: ODE's hash space then aborts the process
/// ("aabbBound >= dMinIntExact" in collide()). `sast check` judging start and goal on two
/// threads hit it about once in 20 runs; every thread of the planner has its own simulator.
class LockedOdeObject : private OdeGuard, public dc::OdeCollisionObject {
 public:
  LockedOdeObject(dc::OdeCollisionDetector* detector, const dd::ShapeFrame* frame)
      : OdeCollisionObject(detector, frame) {
    unlock();
  }
  ~LockedOdeObject() override { relock(); }
};

/// ODE's detector, created and destroyed under a lock: each one initialises ODE (dInitODE2) and
/// closes it (dCloseODE) through a process-wide counter that ODE does not guard, and every thread
/// of the planner has its own simulator. OdeGuard is the first base: it locks before
/// OdeCollisionDetector is built and unlocks after it is destroyed. Its collision objects are
/// LockedOdeObjects, and refreshing one (a shape that changed) rebuilds its geom under the lock.
///
/// ODE reports up to 8 contacts where a cylinder's end rests on a face (a box face, 4 points)
/// and 9 between two cylinders' ends; the contact LCP grows with their number, so each pair of
/// shapes keeps at most `per_pair` of them, spread over the patch (spreadContacts()).
class LockedOdeDetector : private OdeGuard, public dc::OdeCollisionDetector {
 public:
  static std::shared_ptr<LockedOdeDetector> create(std::size_t per_pair) {
    return std::shared_ptr<LockedOdeDetector>(new LockedOdeDetector(per_pair));
  }
  ~LockedOdeDetector() override { relock(); }

  bool collide(dc::CollisionGroup* group, const dc::CollisionOption& option,
               dc::CollisionResult* result) override {
    const bool hit = OdeCollisionDetector::collide(group, option, result);
    if (result) thin(*result);
    return hit;
  }
  bool collide(dc::CollisionGroup* group1, dc::CollisionGroup* group2,
               const dc::CollisionOption& option, dc::CollisionResult* result) override {
    const bool hit = OdeCollisionDetector::collide(group1, group2, option, result);
    if (result) thin(*result);
    return hit;
  }

 private:
  explicit LockedOdeDetector(std::size_t per_pair) : per_pair_(per_pair) { unlock(); }

  std::unique_ptr<dc::CollisionObject> createCollisionObject(const dd::ShapeFrame* frame) override {
    return std::make_unique<LockedOdeObject>(this, frame);
  }
  void refreshCollisionObject(dc::CollisionObject* object) override {
    const std::lock_guard<std::mutex> lock(mutex());
    OdeCollisionDetector::refreshCollisionObject(object);
  }

  /// At most per_pair_ contacts for each pair of shapes in `result`, in their order. Linear in
  /// the number of contacts (a hash of the unordered pair): a table carrying hundreds of
  /// objects reports thousands of contacts at every step.
  void thin(dc::CollisionResult& result) const {
    if (per_pair_ == 0) return;
    using Key = std::pair<const dc::CollisionObject*, const dc::CollisionObject*>;
    struct KeyHash {
      std::size_t operator()(const Key& k) const {
        const std::hash<const void*> h;
        return h(k.first) ^ (h(k.second) * 0x9e3779b97f4a7c15ULL);
      }
    };
    std::unordered_map<Key, std::size_t, KeyHash> index;  // pair -> position in `pairs`
    std::vector<std::vector<dc::Contact>> pairs;
    bool over = false;
    for (const dc::Contact& c : result.getContacts()) {
      const Key key = std::minmax<const dc::CollisionObject*>(
          c.collisionObject1, c.collisionObject2, std::less<const dc::CollisionObject*>());
      const auto [it, added] = index.try_emplace(key, pairs.size());
      if (added) pairs.emplace_back();
      std::vector<dc::Contact>& p = pairs[it->second];
      p.push_back(c);
      over = over || p.size() > per_pair_;
    }
    if (!over) return;
    result.clear();
    for (std::vector<dc::Contact>& p : pairs) {
      spreadContacts(p, per_pair_);
      for (const dc::Contact& c : p) result.addContact(c);
    }
  }

  std::size_t per_pair_;
};

}  // namespace

dc::CollisionDetectorPtr makeCollisionDetector(CollisionBackend backend,
                                               std::size_t contacts_per_pair) {
  switch (backend) {
    case CollisionBackend::Dart:
      return dc::DARTCollisionDetector::create();
    case CollisionBackend::Bullet:
      return dc::BulletCollisionDetector::create();
    case CollisionBackend::Auto:
    case CollisionBackend::Ode:
      return LockedOdeDetector::create(contacts_per_pair);
    case CollisionBackend::Fcl: {
      auto fcl = dc::FCLCollisionDetector::create();
      // FCL's primitives, chosen knowingly (docs/simulator.md): DART's warning goes to the log.
      withCerrLogged([&] { fcl->setPrimitiveShapeType(dc::FCLCollisionDetector::PRIMITIVE); });
      fcl->setContactPointComputationMethod(dc::FCLCollisionDetector::DART);
      return fcl;
    }
  }
  return nullptr;
}

namespace {

/// m, |x|, |y|, |z| of a simulated object's centre beyond which it has escaped (World::escaped):
/// 10^4 times the largest position a file may give (limits::kMaxCoordinate; parked objects
/// are at -1000 m), and far inside the integer range ODE's hash space bins coordinates into.
constexpr double kEscapeDistance = 1e6;

/// m/s, the fastest DART pushes penetrating bodies apart (see the constructor).
constexpr double kMaxErrorReductionVelocity = 0.01;

/// Where removed object i is parked: far below everything, immobile, apart from the others.
Pose parkedPose(std::size_t i) {
  return poseFromXyzRpy({10.0 * static_cast<double>(i), 0, -1000}, Eigen::Vector3d::Zero());
}

/// Half extents of the world-axis-aligned box around `shape` at `pose`.
Eigen::Vector3d aabbHalfExtents(const Shape& shape, const Pose& pose) {
  return pose.linear().cwiseAbs() * shape.halfExtents();
}

}  // namespace

double objectDisplacement(const Shape& shape, const Pose& from, const Pose& to) {
  const Eigen::Vector3d h = shape.halfExtents();
  double d = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(),
                            (k & 4) ? h.z() : -h.z());
    d = std::max(d, (to * c - from * c).norm());
  }
  return d;
}

/// The DART world and the bookkeeping around it.
struct Simulator::World {
  dart::simulation::WorldPtr world;
  CollisionBackend backend = CollisionBackend::Dart;
  std::size_t contacts_per_pair = 0;
  std::vector<dd::SkeletonPtr> objects;
  dd::SkeletonPtr obstacles;
  std::vector<Shape> shapes;  ///< per object
  std::unordered_map<const dd::ShapeFrame*, std::string> names;
  std::unordered_map<const dd::ShapeFrame*, int> object_of;  ///< object index of a shape
  dc::CollisionDetectorPtr detector;
  std::shared_ptr<dc::CollisionGroup> object_group, obstacle_group;

  /// Installs a fresh detector in the world's constraint solver and the query groups.
  void installDetector() {
    detector = makeCollisionDetector(backend, contacts_per_pair);
    world->getConstraintSolver()->setCollisionDetector(detector);
    object_group = detector->createCollisionGroup();
    for (const auto& s : objects) object_group->addShapeFramesOf(s.get());
    obstacle_group = detector->createCollisionGroup();
    obstacle_group->addShapeFramesOf(obstacles.get());
  }

  /// Puts the objects at `a`, at rest, those without present[i] parked out of the world
  /// (all present when `present` is empty), and clears all state a previous simulation left
  /// behind.
  void place(const Arrangement& a, const std::vector<bool>& present = {}) {
    if (backend == CollisionBackend::Bullet) installDetector();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      dd::Skeleton& s = *objects[i];
      const bool parked = !present.empty() && !present[i];
      s.setMobile(!parked);
      s.setPositions(dd::FreeJoint::convertToPositions(parked ? parkedPose(i) : a[i]));
      s.resetVelocities();
      s.resetAccelerations();
      s.clearExternalForces();
      s.clearInternalForces();
      s.clearConstraintImpulses();
    }
    world->reset();
  }

  Pose pose(std::size_t i) const { return objects[i]->getBodyNode(0)->getWorldTransform(); }

  double displacement(std::size_t i, const Pose& from) const {
    return objectDisplacement(shapes[i], from, pose(i));
  }

  /// Whether object i has left what the simulation can go on with: a pose that is not finite,
  /// or a centre farther than kEscapeDistance from the origin along an axis. A diverging
  /// contact can launch an object so, and the next step's collision detection would then abort
  /// inside ODE, which hashes every geometry's bounding box to integers (its assertion
  /// "aabbBound >= dMinIntExact"). Checked between steps: DART detects collisions at the start
  /// of a step and moves the bodies at its end.
  bool escaped(std::size_t i) const {
    const Pose p = pose(i);
    return !p.matrix().allFinite() || p.translation().cwiseAbs().maxCoeff() > kEscapeDistance;
  }

  /// An upper bound of the speed of any point of object i (m/s): |v| + |ω| r, r the distance
  /// from the centre to a bounding-box corner.
  double cornerSpeed(std::size_t i) const {
    const dd::BodyNode* b = objects[i]->getBodyNode(0);
    return b->getLinearVelocity().norm() +
           b->getAngularVelocity().norm() * shapes[i].halfExtents().norm();
  }
};

Simulator::Simulator(const Problem& problem, SimulatorOptions options)
    : problem_(problem), options_(options), world_(std::make_unique<World>()) {
  World& w = *world_;
  w.backend = options_.collision;
  w.contacts_per_pair = options_.contacts_per_pair;
  if (w.backend == CollisionBackend::Auto) w.backend = CollisionBackend::Ode;
  if (w.backend == CollisionBackend::Dart && hasCylinder(problem_))
    throw InputError("simulator: DART's collision detector does not support cylinders");

  // DART corrects penetration at most at 1 mm/s by default, so an object that landed 1 mm deep
  // (a drop in settle()) stays that deep for a second. 1 cm/s keeps stacks as still (measured in
  // docs/simulator.md). A process-wide setting of DART: the same value for every simulator.
  // Set once (thread-safe static initialisation): simulators of other threads may be stepping.
  static const bool erv_set = [] {
    dart::constraint::ContactConstraint::setMaxErrorReductionVelocity(kMaxErrorReductionVelocity);
    return true;
  }();
  (void)erv_set;
  const PhysicsParams& ph = problem_.physics();
  w.world = dart::simulation::World::create("sast");
  w.world->setGravity({0, 0, -9.81});
  w.world->setTimeStep(ph.time_step);
  std::unique_ptr<dart::constraint::BoxedLcpConstraintSolver> solver;
  if (options_.lcp == LcpSolver::Pgs)
    solver = std::make_unique<dart::constraint::BoxedLcpConstraintSolver>(
        std::make_shared<dart::constraint::PgsBoxedLcpSolver>());
  else
    solver = std::make_unique<dart::constraint::BoxedLcpConstraintSolver>(
        std::make_shared<dart::constraint::DantzigBoxedLcpSolver>(),
        std::make_shared<dart::constraint::PgsBoxedLcpSolver>());
  w.world->setConstraintSolver(std::move(solver));
  w.world->getConstraintSolver()->getCollisionOption().maxNumContacts =
      contactBound(problem_.objects().size());

  // All obstacles are shapes of one fixed body: they never collide among themselves.
  w.obstacles = dd::Skeleton::create("obstacles");
  dd::BodyNode* ground = w.obstacles->createJointAndBodyNodePair<dd::WeldJoint>(nullptr).second;
  for (const Obstacle& o : problem_.obstacles()) {
    dd::ShapeNode* sn = ground->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
        dartShape(o.shape), o.name);
    sn->setRelativeTransform(o.pose);
    sn->getDynamicsAspect()->setFrictionCoeff(ph.friction);
    sn->getDynamicsAspect()->setRestitutionCoeff(0.0);
    w.names[sn] = o.name;
  }
  w.obstacles->setMobile(false);
  w.world->addSkeleton(w.obstacles);

  for (std::size_t i = 0; i < problem_.objects().size(); ++i) {
    const Object& o = problem_.objects()[i];
    dd::SkeletonPtr s = dd::Skeleton::create("object:" + o.name);
    dd::BodyNode::Properties body;
    body.mName = o.name;
    dd::BodyNode* bn =
        s->createJointAndBodyNodePair<dd::FreeJoint>(nullptr, dd::FreeJoint::Properties(), body)
            .second;
    const auto shape = dartShape(o.shape);
    dd::ShapeNode* sn =
        bn->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(shape, o.name);
    sn->getDynamicsAspect()->setFrictionCoeff(ph.friction);
    sn->getDynamicsAspect()->setRestitutionCoeff(0.0);
    bn->setInertia(dd::Inertia(o.mass, Eigen::Vector3d::Zero(), shape->computeInertia(o.mass)));
    w.names[sn] = o.name;
    w.object_of[sn] = static_cast<int>(i);
    w.shapes.push_back(o.shape);
    w.objects.push_back(s);
    w.world->addSkeleton(s);
  }
  w.installDetector();
}

Simulator::~Simulator() = default;

CollisionBackend Simulator::collisionBackend() const { return world_->backend; }

namespace {

void checkSize(const Arrangement& a, const Problem& p) {
  if (a.size() != p.objects().size())
    throw InputError("arrangement: expected " + std::to_string(p.objects().size()) +
                     " poses, got " + std::to_string(a.size()));
}

void checkIndex(int o, const Problem& p, const char* check) {
  if (o < 0 || o >= static_cast<int>(p.objects().size()))
    throw InputError(std::string(check) + ": no object with index " + std::to_string(o));
}

}  // namespace

bool Simulator::collisionFree(const Arrangement& a, CollisionReport* report) {
  const Stopwatch watch(collision_time_);
  checkSize(a, problem_);
  World& w = *world_;
  w.place(a);
  const dc::CollisionOption option(true, contactBound(problem_.objects().size()));
  // Each collide() call starts its result afresh.
  dc::CollisionResult among, with_obstacles;
  w.object_group->collide(option, &among);
  w.object_group->collide(w.obstacle_group.get(), option, &with_obstacles);
  // The deepest contact decides; resting contact (shallow) is no collision.
  const dc::Contact* deepest = nullptr;
  for (const dc::CollisionResult* result : {&among, &with_obstacles})
    for (const dc::Contact& c : result->getContacts())
      if (c.penetrationDepth > options_.contact_tolerance &&
          (!deepest || c.penetrationDepth > deepest->penetrationDepth))
        deepest = &c;
  if (!deepest) return true;
  if (report) {
    const dd::ShapeFrame* f1 = deepest->collisionObject1->getShapeFrame();
    const dd::ShapeFrame* f2 = deepest->collisionObject2->getShapeFrame();
    // Name an object first, and the lower-indexed one of two objects.
    const auto index = [&](const dd::ShapeFrame* f) {
      const auto it = w.object_of.find(f);
      return it == w.object_of.end() ? static_cast<int>(a.size()) : it->second;
    };
    if (index(f2) < index(f1)) std::swap(f1, f2);
    report->a = w.names.at(f1);
    report->b = w.names.at(f2);
    report->depth = deepest->penetrationDepth;
  }
  return false;
}

bool Simulator::stable(const Arrangement& a, StabilityReport* report) {
  checkSize(a, problem_);
  return runStability(a, std::vector<bool>(a.size(), true), false, report);
}

bool Simulator::stableUntilRest(const Arrangement& a, StabilityReport* report) {
  checkSize(a, problem_);
  return runMemoised(a, std::vector<bool>(a.size(), true), report);
}

bool Simulator::stableWithout(const Arrangement& a, int removed, StabilityReport* report) {
  checkSize(a, problem_);
  checkIndex(removed, problem_, "stableWithout");
  std::vector<bool> simulated(a.size(), true);
  simulated[static_cast<std::size_t>(removed)] = false;
  return runStability(a, simulated, false, report);
}

bool Simulator::stableGivenStableWithout(const Arrangement& a, int o, StabilityReport* report) {
  checkSize(a, problem_);
  checkIndex(o, problem_, "stableGivenStableWithout");
  return runMemoised(a, island(a, o), report);
}

bool Simulator::stableWithoutGivenStable(const Arrangement& a, int o, StabilityReport* report) {
  checkSize(a, problem_);
  checkIndex(o, problem_, "stableWithoutGivenStable");
  std::vector<bool> simulated = island(a, o);
  simulated[static_cast<std::size_t>(o)] = false;
  return runMemoised(a, simulated, report);
}

double Simulator::restSpeed() const {
  const PhysicsParams& ph = problem_.physics();
  const double t = ph.settle_time, w = options_.rest_window;
  return ph.displacement_tolerance * w / (2 * t * (t + w));
}

std::vector<bool> Simulator::island(const Arrangement& a, int o) const {
  const double margin = options_.island_margin >= 0 ? options_.island_margin
                                                    : 2 * problem_.physics().displacement_tolerance;
  const std::vector<Shape>& shapes = world_->shapes;
  std::vector<Eigen::Vector3d> half(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    half[i] = aabbHalfExtents(shapes[i], a[i]) + Eigen::Vector3d::Constant(margin / 2);
  std::vector<bool> in(a.size(), false);
  std::vector<std::size_t> todo{static_cast<std::size_t>(o)};
  in[static_cast<std::size_t>(o)] = true;
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (in[j]) continue;
      // Boxes grown by half the margin each overlap: the shapes may be within the margin.
      const Eigen::Vector3d gap =
          (a[i].translation() - a[j].translation()).cwiseAbs() - half[i] - half[j];
      if (gap.maxCoeff() <= 0) {
        in[j] = true;
        todo.push_back(j);
      }
    }
  }
  return in;
}

namespace {

/// Verdicts kept at most; the memory starts afresh when it is full.
constexpr std::size_t kMaxVerdicts = 1 << 16;

/// The indices of the simulated objects and the bits of their poses in `a`.
std::string verdictKey(const Arrangement& a, const std::vector<bool>& simulated) {
  std::string key;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!simulated[i]) continue;
    const std::uint32_t index = static_cast<std::uint32_t>(i);
    key.append(reinterpret_cast<const char*>(&index), sizeof index);
    // The whole 4x4 matrix (column-major: rotation columns, then the translation).
    key.append(reinterpret_cast<const char*>(a[i].matrix().data()), 16 * sizeof(double));
  }
  return key;
}

}  // namespace

bool Simulator::runMemoised(const Arrangement& a, const std::vector<bool>& simulated,
                            StabilityReport* report) {
  if (!options_.reuse_verdicts) return runStability(a, simulated, options_.accept_at_rest, report);
  std::string key = verdictKey(a, simulated);
  if (const auto it = verdicts_.find(key); it != verdicts_.end()) {
    ++stability_checks_;
    ++stability_reused_;
    if (report) *report = it->second.report;
    return it->second.stable;
  }
  Verdict v;
  v.stable = runStability(a, simulated, options_.accept_at_rest, &v.report);
  if (verdicts_.size() >= kMaxVerdicts) verdicts_.clear();
  verdicts_.emplace(std::move(key), v);
  if (report) *report = v.report;
  return v.stable;
}

bool Simulator::runStability(const Arrangement& a, const std::vector<bool>& simulated,
                             bool accept_at_rest, StabilityReport* report) {
  const Stopwatch watch(stability_time_);
  ++stability_checks_;
  if (report) *report = StabilityReport{};
  if (std::none_of(simulated.begin(), simulated.end(), [](bool s) { return s; })) return true;
  World& w = *world_;
  w.place(a, simulated);
  const PhysicsParams& ph = problem_.physics();
  const double dt = ph.time_step;
  const long steps = stepsRounded(ph.settle_time / dt);
  const long window = std::max(1L, stepsRounded(options_.rest_window / dt));
  const double rest_speed = restSpeed();
  std::vector<double> moved(a.size(), 0.0);
  std::vector<long> resting(a.size(), 0);  // consecutive steps below rest_speed
  // moved[i] after each of the last window + 1 steps (a ring indexed by step % (window + 1)).
  const std::size_t ring = static_cast<std::size_t>(window) + 1;
  std::vector<std::vector<double>> reached(a.size(), std::vector<double>(ring, 0.0));
  const long half = std::max(1L, window / 2);
  const double half_growth = rest_speed * static_cast<double>(half) * dt;
  bool ok = true;
  bool escaped = false;  // then simulating on could abort inside ODE
  for (long k = 0; k < steps && !escaped && (ok || !options_.early_exit); ++k) {
    w.world->step();
    ++stability_steps_;
    bool at_rest = accept_at_rest;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!simulated[i]) continue;
      const double d = w.displacement(i, a[i]);
      // NaN (a diverged simulation) and an escape count as moved.
      const bool gone = w.escaped(i);
      escaped = escaped || gone;
      moved[i] = std::isnan(d) || gone ? INFINITY : std::max(moved[i], d);
      if (!(moved[i] < ph.displacement_tolerance)) ok = false;
      resting[i] = w.cornerSpeed(i) < rest_speed ? resting[i] + 1 : 0;
      std::vector<double>& r = reached[i];
      r[static_cast<std::size_t>(k) % ring] = moved[i];
      // At rest: slower than rest_speed all along the window, or the largest displacement so
      // far grew by at most rest_speed times each half of the window, in the later half no
      // more than in the earlier (contact jitter and rocking in place keep the speed up but
      // leave this envelope still; docs/simulator.md).
      bool still = resting[i] >= window;
      if (!still && k >= window) {
        const double mid = r[static_cast<std::size_t>(k - half) % ring];
        const double earlier = mid - r[static_cast<std::size_t>(k - window) % ring];
        still = earlier <= half_growth && moved[i] - mid <= earlier;
      }
      at_rest = at_rest && still && moved[i] <= ph.displacement_tolerance / 2;
    }
    if (ok && at_rest) break;
  }
  if (report)
    for (std::size_t i = 0; i < a.size(); ++i)
      if (simulated[i] && (report->object < 0 || moved[i] > report->displacement))
        *report = StabilityReport{static_cast<int>(i), moved[i]};
  return ok;
}

std::optional<Arrangement> Simulator::settle(const Arrangement& a, double max_time,
                                             const std::function<bool()>& stop) {
  checkSize(a, problem_);
  World& w = *world_;
  w.place(a);
  const double dt = problem_.physics().time_step;
  const long interval = std::max(1L, stepsRounded(options_.rest_interval / dt));
  const long steps = stepsRounded(max_time / dt);
  const Workspace& ws = problem_.workspace();
  Arrangement last = a;
  for (long k = 1; k <= steps; ++k) {
    if (stop && stop()) return std::nullopt;
    w.world->step();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Eigen::Vector3d c = w.pose(i).translation();
      if (w.escaped(i) || !(c.x() >= ws.min.x() && c.x() <= ws.max.x() && c.y() >= ws.min.y() &&
                            c.y() <= ws.max.y() && c.z() >= ws.min.z()))
        return std::nullopt;
    }
    if (k % interval != 0) continue;
    double motion = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      motion = std::max(motion, w.displacement(i, last[i]));
    for (std::size_t i = 0; i < a.size(); ++i) last[i] = w.pose(i);
    if (motion < options_.rest_epsilon) return last;
  }
  return std::nullopt;
}

ArrangementJudgement judgeArrangement(const Problem& problem, const Arrangement& a,
                                      SimulatorOptions options) {
  options.early_exit = false;
  Simulator sim(problem, options);
  ArrangementJudgement j;
  j.collision_free = sim.collisionFree(a, &j.collision);
  if (j.collision_free) j.stable = sim.stableUntilRest(a, &j.moved);
  return j;
}

}  // namespace sast
