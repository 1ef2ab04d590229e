// SPDX-License-Identifier: BSD-3-Clause
// TRANSIT, TRANSFER and SampleGraspConfs on the real Panda, DART and OMPL.
#include <gtest/gtest.h>

#include <cmath>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionOption.hpp>
#include <dart/collision/CollisionResult.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/SimpleFrame.hpp>
#include <thread>

#include "sast/core/error.h"
#include "scenes.h"

namespace sast {
namespace {

using test::cubeAt;
using test::cubeProblem;
using test::topDown;

// Every state along the path, at most `step` apart in any joint, in the scene as last set.
bool freeAlong(MotionPlanner& planner, const JointPath& path, double step, std::string* why) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const JointVector d = path[k] - path[k - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int i = 0; i <= n; ++i)
      if (!planner.scene().valid(path[k - 1] + d * i / n, why)) return false;
  }
  return true;
}

// The contract of a returned path: it joins `from` to `to` in waypoints at most waypoint_step
// apart, and it is collision-free at a tenth of the planning resolution.
void expectGoodPath(MotionPlanner& planner, const JointPath& path, const JointVector& from,
                    const JointVector& to) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_TRUE(path.front().isApprox(from));
  EXPECT_TRUE(path.back().isApprox(to));
  for (std::size_t k = 1; k < path.size(); ++k)
    EXPECT_LE((path[k] - path[k - 1]).cwiseAbs().maxCoeff(),
              planner.params().waypoint_step + 1e-12);
  std::string why;
  EXPECT_TRUE(freeAlong(planner, path, planner.params().resolution / 10, &why)) << why;
}

// A wall of cubes along x, 3 high, between two top-down hand poses on either side of it.
std::vector<Pose> wall() {
  std::vector<Pose> cubes;
  for (double x : {0.38, 0.44, 0.50, 0.56, 0.62})
    for (int level = 0; level < 3; ++level) cubes.push_back(cubeAt(x, 0.0, level));
  return cubes;
}

TEST(MotionPlanner, TransitGoesAroundAWallOfCubes) {
  const Problem p = cubeProblem(wall());
  MotionPlanner planner(p, test::generous());
  std::mt19937_64 rng(11);
  planner.scene().setArrangement(p.start());
  planner.scene().setHeld(-1);
  const auto from = test::validIk(planner, topDown(0.5, -0.15, 0.06), rng);
  const auto to = test::validIk(planner, topDown(0.5, 0.15, 0.06), rng);
  ASSERT_TRUE(from && to);
  EXPECT_FALSE(freeAlong(planner, {*from, *to}, 0.01, nullptr)) << "the wall must be in the way";

  MotionFailure why;
  const auto path = planner.transit(p.start(), *from, *to, &why);
  ASSERT_TRUE(path) << why.reason;
  expectGoodPath(planner, *path, *from, *to);
  EXPECT_EQ(planner.motionPlans(), 1u);
}

TEST(MotionPlanner, OnePlannerPerThreadPlansConcurrently) {
  const Problem p = cubeProblem(wall());
  std::vector<int> solved(2, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&p, &solved, t] {
      MotionPlanner planner(p, test::generous());
      std::mt19937_64 rng(30 + t);
      planner.scene().setArrangement(p.start());
      planner.scene().setHeld(-1);
      const auto from = test::validIk(planner, topDown(0.5, -0.15, 0.06), rng);
      const auto to = test::validIk(planner, topDown(0.5, 0.15, 0.06), rng);
      for (int k = 0; k < 3 && from && to; ++k)
        solved[t] += planner.transit(p.start(), *from, *to) ? 1 : 0;
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(solved, std::vector<int>({3, 3}));
}

TEST(MotionPlanner, TransitTakesTheStraightSegmentWhenItIsFree) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.3)});
  MotionPlanner planner(p, test::generous());
  const JointVector from = test::startOf(p);
  JointVector to = from;
  to[0] += 0.3;
  const auto path = planner.transit(p.start(), from, to);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 4u);  // 0.3 rad in steps of at most 0.1
  for (std::size_t k = 0; k < path->size(); ++k)
    EXPECT_TRUE((*path)[k].isApprox(from + (to - from) * k / 3.0));
}

// Penetration depth of `box` (a 5 cm cube at `pose`) into the given cubes and the table,
// computed independently of the planner with DART's own detector.
class Penetration {
 public:
  explicit Penetration(const std::vector<Pose>& others) {
    const auto cube =
        std::make_shared<dart::dynamics::BoxShape>(Eigen::Vector3d::Constant(test::kCube));
    for (const Pose& pose : others) addBox(cube, pose);
    addBox(std::make_shared<dart::dynamics::BoxShape>(Eigen::Vector3d(1.0, 1.2, 0.1)),
           test::at(0.5, 0, -0.05));
    moving_->setShape(cube);
    mine_->addShapeFrame(moving_.get());
  }
  double depth(const Pose& pose) {
    moving_->setTransform(pose);
    dart::collision::CollisionResult result;
    world_->collide(mine_.get(), dart::collision::CollisionOption(true, 16), &result);
    double d = 0;
    for (const auto& c : result.getContacts()) d = std::max(d, c.penetrationDepth);
    return d;
  }

 private:
  void addBox(const dart::dynamics::ShapePtr& shape, const Pose& pose) {
    frames_.push_back(
        std::make_shared<dart::dynamics::SimpleFrame>(dart::dynamics::Frame::World(), "f", pose));
    frames_.back()->setShape(shape);
    world_->addShapeFrame(frames_.back().get());
  }
  dart::collision::CollisionDetectorPtr detector_ =
      dart::collision::DARTCollisionDetector::create();
  std::unique_ptr<dart::collision::CollisionGroup> world_ = detector_->createCollisionGroup();
  std::unique_ptr<dart::collision::CollisionGroup> mine_ = detector_->createCollisionGroup();
  std::vector<std::shared_ptr<dart::dynamics::SimpleFrame>> frames_;
  std::shared_ptr<dart::dynamics::SimpleFrame> moving_ =
      std::make_shared<dart::dynamics::SimpleFrame>(dart::dynamics::Frame::World(), "moving");
};

TEST(MotionPlanner, TransferCarriesACubeOntoAStackPastATower) {
  // c0 on the table, a 2-stack (c1, c2) to put it on, a 3-tower (c3..c5) in between.
  const std::vector<Pose> cur{cubeAt(0.45, -0.2), cubeAt(0.45, 0.2),    cubeAt(0.45, 0.2, 1),
                              cubeAt(0.45, 0.0),  cubeAt(0.45, 0.0, 1), cubeAt(0.45, 0.0, 2)};
  const Pose target = cubeAt(0.45, 0.2, 2);
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p, test::generous());
  std::mt19937_64 rng(12);
  MotionFailure why;
  const auto confs = planner.sampleGraspConfs(cur, 0, target, rng, &why);
  ASSERT_TRUE(confs) << why.reason;
  EXPECT_TRUE(
      approxEqual(planner.robot().tcpPose(confs->pick) * confs->grasp.inverse(), cur[0], 1e-6));
  EXPECT_TRUE(
      approxEqual(planner.robot().tcpPose(confs->place) * confs->grasp.inverse(), target, 1e-6));

  const JointVector start = test::startOf(p);
  const auto transit = planner.transit(cur, start, confs->pick, &why);
  ASSERT_TRUE(transit) << why.reason;
  expectGoodPath(planner, *transit, start, confs->pick);

  const auto transfer = planner.transfer(cur, 0, confs->grasp, confs->pick, confs->place, &why);
  ASSERT_TRUE(transfer) << why.reason;
  expectGoodPath(planner, *transfer, confs->pick, confs->place);
  EXPECT_EQ(planner.motionPlans(), 2u);

  // Independently: the carried cube never sinks into another cube or the table by more than
  // the resting-contact tolerance (plus the corner geometry of the shrunk check).
  Penetration others({cur.begin() + 1, cur.end()});
  double deepest = 0;
  for (std::size_t k = 1; k < transfer->size(); ++k)
    for (int i = 0; i <= 10; ++i) {
      const JointVector q = (*transfer)[k - 1] + ((*transfer)[k] - (*transfer)[k - 1]) * i / 10.0;
      const Pose carried = planner.robot().tcpPose(q) * confs->grasp.inverse();
      deepest = std::max(deepest, others.depth(carried));
    }
  EXPECT_LT(deepest, 2 * planner.params().held_tolerance);
}

// A wall of three 3-cube stacks along y; index of the cube at (y index, level).
std::vector<Pose> stackWall() {
  std::vector<Pose> cubes;
  for (double y : {-0.06, 0.0, 0.06})
    for (int level = 0; level < 3; ++level) cubes.push_back(cubeAt(0.5, y, level));
  return cubes;
}

TEST(MotionPlanner, BuriedCubeHasNoCollisionFreeGrasp) {
  const std::vector<Pose> cur = stackWall();
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p);
  std::mt19937_64 rng(13);
  MotionFailure why;
  const int middle = 4, top = 5;
  EXPECT_FALSE(planner.sampleGraspConfs(cur, middle, cubeAt(0.5, -0.25), rng, &why));
  EXPECT_EQ(why.status, MotionStatus::GraspInCollision) << why.reason;
  // The cube on top of the same stack can be taken.
  EXPECT_TRUE(planner.sampleGraspConfs(cur, top, cubeAt(0.5, -0.25), rng, &why)) << why.reason;
}

TEST(MotionPlanner, MiddleOfALoneStackCollidesForTopAndVerticalGrasps) {
  const std::vector<Pose> cur{cubeAt(0.5, 0.0), cubeAt(0.5, 0.0, 1), cubeAt(0.5, 0.0, 2)};
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p);
  std::mt19937_64 rng(14);
  CollisionScene& scene = planner.scene();
  scene.setArrangement(cur);
  int checked = 0;
  for (const Pose& grasp : planner.robot().grasps(p.objects()[1].shape)) {
    const bool vertical =
        std::abs(grasp.linear()(2, 2)) > 0.99 || std::abs(grasp.linear()(2, 1)) > 0.99;
    if (!vertical) continue;  // horizontal side grasps pinch it between the open fingers
    scene.setHeld(1, grasp);
    for (const JointVector& q : planner.robot().inverseKinematics(cur[1] * grasp, rng, 8)) {
      ++checked;
      EXPECT_FALSE(scene.valid(q));
    }
  }
  EXPECT_GT(checked, 8);
}

TEST(MotionPlanner, BadQueriesGiveStatusesNotExceptions) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.0)});
  MotionPlanner planner(p);
  const JointVector start = test::startOf(p);
  MotionFailure why;

  JointVector out = start;
  out[3] = 0.5;  // joint 4 must stay below -0.07
  EXPECT_FALSE(planner.transit(p.start(), out, start, &why));
  EXPECT_EQ(why.status, MotionStatus::OutOfLimits);
  EXPECT_FALSE(planner.transit(p.start(), start, out, &why));
  EXPECT_EQ(why.status, MotionStatus::OutOfLimits);
  out = start;
  out[0] = std::nan("");
  EXPECT_FALSE(planner.transfer(p.start(), 0, Pose::Identity(), out, start, &why));
  EXPECT_EQ(why.status, MotionStatus::OutOfLimits);

  // The fingers 2 cm into the table.
  std::mt19937_64 rng(15);
  const auto sunk = planner.robot().inverseKinematics(topDown(0.4, 0.3, -0.02), rng, 1);
  ASSERT_EQ(sunk.size(), 1u);
  EXPECT_FALSE(planner.transit(p.start(), sunk[0], start, &why));
  EXPECT_EQ(why.status, MotionStatus::StartInCollision);
  EXPECT_NE(why.reason.find("table"), std::string::npos) << why.reason;
  EXPECT_FALSE(planner.transit(p.start(), start, sunk[0], &why));
  EXPECT_EQ(why.status, MotionStatus::GoalInCollision);

  EXPECT_FALSE(planner.sampleGraspConfs(p.start(), 0, cubeAt(2.0, 0.0), rng, &why));
  EXPECT_EQ(why.status, MotionStatus::Unreachable) << why.reason;

  EXPECT_THROW(planner.transit(p.start(), JointVector::Zero(3), start), InputError);
  EXPECT_THROW(planner.transit({}, start, start), InputError);
  EXPECT_THROW(planner.transfer(p.start(), 1, Pose::Identity(), start, start), InputError);
}

TEST(MotionPlanner, TooWideObjectHasNoGrasp) {
  Problem::Data d = cubeProblem({cubeAt(0.5, 0.0)}).data();
  d.objects[0].shape = Shape::box(Eigen::Vector3d::Constant(0.2));
  d.start[0] = d.goal[0] = test::at(0.5, 0.0, 0.1);
  const Problem p(d);
  MotionPlanner planner(p);
  std::mt19937_64 rng(16);
  MotionFailure why;
  EXPECT_FALSE(planner.sampleGraspConfs(p.start(), 0, p.start()[0], rng, &why));
  EXPECT_EQ(why.status, MotionStatus::NoGrasp);
}

TEST(MotionPlanner, ExpiredTimeLimitIsATimeout) {
  const Problem p = cubeProblem(wall());
  MotionParams params;
  params.transit_timeout = 0;
  MotionPlanner planner(p, params);
  std::mt19937_64 rng(17);
  planner.scene().setArrangement(p.start());
  planner.scene().setHeld(-1);
  const auto from = test::validIk(planner, topDown(0.5, -0.15, 0.06), rng);
  const auto to = test::validIk(planner, topDown(0.5, 0.15, 0.06), rng);
  ASSERT_TRUE(from && to);
  MotionFailure why;
  EXPECT_FALSE(planner.transit(p.start(), *from, *to, &why));
  EXPECT_EQ(why.status, MotionStatus::Timeout) << why.reason;
}

}  // namespace
}  // namespace sast
