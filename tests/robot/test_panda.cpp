// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/CollisionOption.hpp>
#include <dart/collision/bullet/BulletCollisionDetector.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "ik_round_trip.h"
#include "sast/robot/robot.h"

namespace sast {
namespace {

constexpr double kPi = 3.14159265358979323846;

RobotSpec pandaSpec() {
  RobotSpec spec;
  spec.model = "panda";
  return spec;
}

JointVector joints(std::initializer_list<double> values) {
  JointVector q(values.size());
  int i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

TEST(Panda, ZeroConfigurationMatchesPublishedFlangeAndTcp) {
  Robot robot(pandaSpec());
  ASSERT_EQ(robot.dof(), 7u);
  const Pose tcp = robot.tcpPose(JointVector::Zero(7));
  // Flange: x = a4 - a5 + a7 = 0.088, z = d1 + d3 + d5 - d_flange = 0.926; TCP 0.1034 below.
  const Pose flange = robot.skeleton()->getBodyNode("panda_hand")->getWorldTransform();
  EXPECT_LT((flange.translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  EXPECT_LT((tcp.translation() - Eigen::Vector3d(0.088, 0, 0.8226)).norm(), 1e-12);
  EXPECT_LT((tcp.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);  // pointing down
  // The hand is turned -pi/4 about the flange's z axis.
  EXPECT_LT((tcp.linear().col(0) - Eigen::Vector3d(std::sqrt(0.5), std::sqrt(0.5), 0)).norm(),
            1e-12);
}

TEST(Panda, ReadyPoseMatchesHandDerivation) {
  Robot robot(pandaSpec());
  // In the x-z plane: the upper arm tilts back by pi/4, the forearm is horizontal (pi/2 in
  // total), the wrist turns it back down. x = d5 + a7 - (d3 - a4) / sqrt(2),
  // z = d1 + a4 + (d3 + a4) / sqrt(2) - d_flange - 0.1034.
  const Pose tcp = robot.tcpPose(joints({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4}));
  const double x = 0.384 + 0.088 - (0.316 - 0.0825) / std::sqrt(2.0);
  const double z = 0.333 + 0.0825 + (0.316 + 0.0825) / std::sqrt(2.0) - 0.107 - 0.1034;
  EXPECT_NEAR(x, 0.306891, 1e-6);
  EXPECT_NEAR(z, 0.486882, 1e-6);
  EXPECT_LT((tcp.translation() - Eigen::Vector3d(x, 0, z)).norm(), 1e-12);
  EXPECT_TRUE(
      tcp.linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12));
}

TEST(Panda, BasePoseIsIncluded) {
  RobotSpec spec = pandaSpec();
  spec.base = poseFromXyzRpy({1, 2, 0.5}, {0, 0, kPi / 2});
  Robot moved(spec);
  Robot origin(pandaSpec());
  const JointVector q = joints({0.3, -0.2, 0.1, -2.0, 0.4, 1.8, -0.5});
  EXPECT_TRUE(approxEqual(moved.tcpPose(q), spec.base * origin.tcpPose(q), 1e-12));
}

TEST(Panda, JointLimitsAreTheDatasheetValues) {
  Robot robot(pandaSpec());
  EXPECT_EQ(robot.jointNames().front(), "panda_joint1");
  EXPECT_EQ(robot.jointNames().back(), "panda_joint7");
  EXPECT_DOUBLE_EQ(robot.lowerLimits()[3], -3.0718);
  EXPECT_DOUBLE_EQ(robot.upperLimits()[3], -0.0698);
  EXPECT_DOUBLE_EQ(robot.lowerLimits()[5], -0.0175);
  EXPECT_DOUBLE_EQ(robot.upperLimits()[5], 3.7525);
  EXPECT_DOUBLE_EQ(robot.upperLimits()[1], 1.7628);
  const JointVector ready = joints({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4});
  EXPECT_TRUE(robot.withinLimits(ready));
  EXPECT_FALSE(robot.withinLimits(JointVector::Zero(7)));  // q4 = 0 is outside [-3.07, -0.07]
  EXPECT_FALSE(robot.withinLimits(JointVector::Zero(6)));
  JointVector nan = ready;
  nan[2] = std::nan("");
  EXPECT_FALSE(robot.withinLimits(nan));
}

TEST(Panda, IkRoundTripOnRandomReachablePoses) {
  Robot robot(pandaSpec());
  std::mt19937_64 rng(42);
  const int trials = 300;
  const int solved = ikRoundTrip(robot, rng, trials, 8);
  EXPECT_GE(solved, trials * 95 / 100) << solved << " of " << trials;
}

TEST(Panda, UnreachablePoseHasNoSolution) {
  Robot robot(pandaSpec());
  std::mt19937_64 rng(1);
  EXPECT_TRUE(robot.inverseKinematics(poseFromXyzRpy({1.5, 0, 0.5}, {kPi, 0, 0}), rng).empty());
  EXPECT_TRUE(robot.inverseKinematics(poseFromXyzRpy({0, 0, 0.1}, {kPi, 0, 0}), rng).empty());
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_TRUE(robot.inverseKinematics(nan, rng).empty());
}

TEST(Panda, CopiesOwnIndependentSkeletons) {
  Robot a(pandaSpec());
  const JointVector ready = joints({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4});
  const Pose at_ready = a.tcpPose(ready);
  Robot b(a);
  EXPECT_NE(a.skeleton(), b.skeleton());
  EXPECT_EQ(b.tcpBody()->getSkeleton(), b.skeleton());
  b.setPositions(JointVector::Zero(7));
  EXPECT_TRUE(approxEqual(a.tcpBody()->getWorldTransform() * a.tcpOffset(), at_ready, 1e-12));
  Robot c(pandaSpec());
  c = b;
  EXPECT_TRUE(approxEqual(c.tcpPose(ready), at_ready, 1e-12));
  EXPECT_EQ(c.tcpBody()->getSkeleton(), c.skeleton());
}

TEST(Panda, LinkShapesCoverArmAndOpenFingers) {
  Robot robot(pandaSpec());
  const JointVector ready = joints({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4});
  const auto shapes = robot.linkShapes(ready);
  int capsules = 0;
  std::vector<Eigen::Vector3d> pads;
  for (const auto& s : shapes) {
    if (s.kind == LinkShape::Capsule) ++capsules;
    if (s.kind == LinkShape::Box && s.size.isApprox(Eigen::Vector3d(0.0175, 0.0152, 0.0185)))
      pads.push_back(s.pose.translation());
  }
  EXPECT_EQ(capsules, 11);  // link0-7 (10) and the palm
  ASSERT_EQ(pads.size(), 2u);
  // The pads' inner faces are 8 cm apart, centred on the TCP.
  const Pose tcp = robot.tcpPose(ready);
  EXPECT_NEAR((pads[0] - pads[1]).norm(), 0.08 + 0.0152, 1e-4);
  EXPECT_LT(((pads[0] + pads[1]) / 2 - tcp.translation()).norm(), 1e-3);
  EXPECT_NEAR(std::abs((pads[0] - pads[1]).normalized().dot(tcp.linear().col(1))), 1.0, 1e-9);
}

TEST(Panda, SelfCollisionFilterSkipsAdjacentAndNeverCollidingLinks) {
  Robot robot(pandaSpec());
  auto detector = dart::collision::BulletCollisionDetector::create();
  auto group = detector->createCollisionGroup(robot.skeleton().get());
  dart::collision::CollisionOption option;
  option.collisionFilter = robot.selfCollisionFilter();
  // Ready pose: only parent/child capsules overlap.
  robot.setPositions(joints({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4}));
  EXPECT_FALSE(group->collide(option));
  // Upper arm tilted to the joint-2 limit: link 3's capsule overlaps link 1's, a pair the
  // filter skips (the real links never touch).
  robot.setPositions(joints({0, 1.7, 0, -1.0, 0, 1.5, 0}));
  EXPECT_FALSE(group->collide(option));
  EXPECT_TRUE(group->collide(dart::collision::CollisionOption(
      false, 1, std::make_shared<dart::collision::BodyNodeCollisionFilter>())));
  // Wrist folded back: the hand hits link 5.
  robot.setPositions(joints({0, 0, 0, -1.5, 0, -0.0175, 0}));
  EXPECT_TRUE(group->collide(option));
  // A copy's filter refers to the copy's bodies.
  Robot copy(robot);
  auto copy_group = detector->createCollisionGroup(copy.skeleton().get());
  option.collisionFilter = copy.selfCollisionFilter();
  copy.setPositions(joints({0, 1.7, 0, -1.0, 0, 1.5, 0}));
  EXPECT_FALSE(copy_group->collide(option));
}

}  // namespace
}  // namespace sast
