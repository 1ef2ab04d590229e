// SPDX-License-Identifier: BSD-3-Clause
// The validator's collision scene: which robot pairs it exempts, and that it exempts no more.
#include <gtest/gtest.h>

#include <dart/collision/CollisionDetector.hpp>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionResult.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/SimpleFrame.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "sast/io/problem_io.h"
#include "sast/sim/simulator.h"
#include "sast/validate/scene.h"

namespace sast {
namespace {

const Problem& problem() {
  static const Problem p = loadProblem(std::string(SAST_TEST_DATA) + "/validate_cubes.yaml");
  return p;
}

JointVector config(double q2, double q4) {
  JointVector q(7);
  q << 0, q2, 0, q4, 0, 1.571, 0.785;
  return q;
}

/// Whether the shapes of `bodies` of an FCL copy of the robot at q collide with each other, or
/// with `frame` when given: the raw geometry, without the scene's rules.
bool rawCollision(const Robot& robot, const JointVector& q, std::vector<std::string> bodies,
                  dart::dynamics::SimpleFrame* frame = nullptr) {
  auto detector = makeCollisionDetector(CollisionBackend::Fcl);
  auto skel = fclRobotCopy(robot);
  std::vector<std::size_t> dofs;
  for (const std::string& name : robot.jointNames())
    dofs.push_back(skel->getJoint(name)->getDof(0)->getIndexInSkeleton());
  skel->setPositions(dofs, q);
  auto a = detector->createCollisionGroup(skel->getBodyNode(bodies[0]));
  auto b = frame ? detector->createCollisionGroup(frame)
                 : detector->createCollisionGroup(skel->getBodyNode(bodies[1]));
  dart::collision::CollisionResult result;
  return a->collide(b.get(), dart::collision::CollisionOption(true, 1), &result);
}

TEST(ValidationScene, SkipsTheModelsNeverCollidingPairs) {
  const Robot robot(problem().robot());
  ValidationScene scene(problem(), robot, 1e-3, 2e-3);
  scene.setMotion(problem().start(), -1, Pose::Identity());
  // Leaning forward (q2 = 1.4 > 1.29), the Panda's conservative link1 and link3 capsules overlap.
  const JointVector q = config(1.4, -0.3);
  ASSERT_TRUE(rawCollision(robot, q, {"panda_link1", "panda_link3"}));
  EXPECT_EQ(scene.motionCollision(q), std::nullopt);
}

TEST(ValidationScene, SkipsTheMountButNotTheHandOnTheTable) {
  const Robot robot(problem().robot());
  ValidationScene scene(problem(), robot, 1e-3, 2e-3);
  scene.setMotion(problem().start(), -1, Pose::Identity());
  const Obstacle& table = problem().obstacles()[0];
  dart::dynamics::SimpleFrame frame(dart::dynamics::Frame::World(), "table", table.pose);
  frame.setShape(dartShape(table.shape));
  // link1's capsule reaches below the base into the table top, at every configuration.
  const JointVector start = Eigen::Map<const Eigen::VectorXd>(problem().robot().start.data(), 7);
  ASSERT_TRUE(rawCollision(robot, start, {"panda_link1"}, &frame));
  EXPECT_EQ(scene.motionCollision(start), std::nullopt);
  // Reaching down into the table is a collision all the same.
  const auto pair = scene.motionCollision(config(1.4, -0.8));
  ASSERT_TRUE(pair.has_value());
  EXPECT_NE(pair->find(" vs table"), std::string::npos) << *pair;
}

}  // namespace
}  // namespace sast
