// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <filesystem>
#include <fstream>

#include "arm6.h"
#include "ik_round_trip.h"
#include "sast/core/error.h"
#include "sast/robot/robot.h"
#include "support/test_arms.h"

namespace sast {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(UrdfRobot, LoadsJointsLimitsAndGeometry) {
  Robot robot(arm6());
  ASSERT_EQ(robot.dof(), 6u);
  EXPECT_EQ(robot.jointNames()[2], "elbow");
  EXPECT_DOUBLE_EQ(robot.lowerLimits()[0], -kPi);  // continuous joint
  EXPECT_DOUBLE_EQ(robot.upperLimits()[0], kPi);
  EXPECT_DOUBLE_EQ(robot.lowerLimits()[1], -2.0);
  EXPECT_DOUBLE_EQ(robot.upperLimits()[2], 2.6);
  EXPECT_DOUBLE_EQ(robot.gripper().max_opening, 0.06);
  EXPECT_EQ(robot.tcpBody()->getName(), "tool0");

  int kinds[4] = {0, 0, 0, 0};
  bool mesh_box = false, finger = false;
  for (const auto& s : robot.linkShapes(JointVector::Zero(6))) {
    ++kinds[s.kind];
    if (s.link == "tool0")  // the mesh (single-precision STL), as its bounding box
      mesh_box = s.kind == LinkShape::Box &&
                 (s.size - Eigen::Vector3d(0.04, 0.08, 0.02)).norm() < 1e-6 &&
                 (s.pose.translation() - Eigen::Vector3d(0, 0, 0.98)).norm() < 1e-6;
    if (s.link == "finger")  // the finger joint below the TCP link: open (its upper limit)
      finger = (s.pose.translation() - Eigen::Vector3d(0, 0.065, 1.01)).norm() < 1e-9;
  }
  EXPECT_EQ(kinds[LinkShape::Sphere], 1);
  EXPECT_EQ(kinds[LinkShape::Cylinder], 5);
  EXPECT_EQ(kinds[LinkShape::Box], 3);
  EXPECT_TRUE(mesh_box);
  EXPECT_TRUE(finger);
}

TEST(UrdfRobot, ForwardKinematicsMatchesHandComputation) {
  RobotSpec spec = arm6();
  Robot robot(spec);
  // Straight up: 0.1 + 0.1 + 0.3 + 0.25 + 0.08 + 0.08 + 0.06 + 0.05 (TCP offset).
  EXPECT_TRUE(approxEqual(robot.tcpPose(JointVector::Zero(6)),
                          poseFromXyzRpy({0, 0, 1.02}, {0, 0, 0}), 1e-12));
  // Shoulder lifted by pi/2 about y: everything above the shoulder (0.82 m) points along +x.
  JointVector q = JointVector::Zero(6);
  q[1] = kPi / 2;
  const Pose lifted = robot.tcpPose(q);
  EXPECT_LT((lifted.translation() - Eigen::Vector3d(0.82, 0, 0.2)).norm(), 1e-12);
  EXPECT_LT((lifted.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);

  spec.base = poseFromXyzRpy({0.5, -0.2, 0.1}, {0, 0, 1.0});
  Robot moved(spec);
  EXPECT_TRUE(approxEqual(moved.tcpPose(q), spec.base * lifted, 1e-12));
}

TEST(UrdfRobot, IkRoundTripOnRandomReachablePoses) {
  RobotSpec spec = arm6();
  spec.base = poseFromXyzRpy({0.1, 0.2, 0}, {0, 0, 0.5});
  Robot robot(spec);
  std::mt19937_64 rng(7);
  const int trials = 40;
  const int solved = ikRoundTrip(robot, rng, trials, 2);
  EXPECT_GE(solved, trials * 85 / 100) << solved << " of " << trials;
}

TEST(UrdfRobot, UnreachablePoseHasNoSolution) {
  Robot robot(arm6());
  std::mt19937_64 rng(3);
  EXPECT_TRUE(robot.inverseKinematics(poseFromXyzRpy({1.5, 0, 0.3}, {0, 0, 0}), rng).empty());
}

TEST(UrdfRobot, CopiesOwnIndependentSkeletons) {
  Robot a(arm6());
  JointVector q = JointVector::Constant(6, 0.3);
  const Pose at_q = a.tcpPose(q);
  Robot b(a);
  EXPECT_EQ(b.tcpBody()->getSkeleton(), b.skeleton());
  b.setPositions(JointVector::Zero(6));
  EXPECT_TRUE(approxEqual(a.tcpBody()->getWorldTransform() * a.tcpOffset(), at_q, 1e-12));
  EXPECT_TRUE(approxEqual(b.tcpPose(q), at_q, 1e-12));
}

TEST(UrdfRobot, BadInputIsAnInputErrorNamingTheProblem) {
  RobotSpec missing = arm6();
  missing.urdf = std::string(SAST_TEST_DATA) + "/no_such_arm.urdf";
  EXPECT_NE(test::robotLoadError(missing).find("no_such_arm.urdf"), std::string::npos)
      << test::robotLoadError(missing);

  RobotSpec joint = arm6();
  joint.arm_joints[1] = "shoulder_tilt";
  const std::string joint_error = test::robotLoadError(joint);
  EXPECT_NE(joint_error.find("arm_joints[1]"), std::string::npos) << joint_error;
  EXPECT_NE(joint_error.find("shoulder_tilt"), std::string::npos) << joint_error;

  RobotSpec fixed = arm6();
  fixed.arm_joints[5] = "tool_joint";
  EXPECT_NE(test::robotLoadError(fixed).find("tool_joint"), std::string::npos)
      << test::robotLoadError(fixed);

  RobotSpec twice = arm6();
  twice.arm_joints[5] = "elbow";
  EXPECT_NE(test::robotLoadError(twice).find("twice"), std::string::npos)
      << test::robotLoadError(twice);

  RobotSpec link = arm6();
  link.tcp_link = "flange";
  const std::string link_error = test::robotLoadError(link);
  EXPECT_NE(link_error.find("tcp_link"), std::string::npos) << link_error;
  EXPECT_NE(link_error.find("flange"), std::string::npos) << link_error;

  const auto garbage = std::filesystem::temp_directory_path() / "sast_test_garbage.urdf";
  std::ofstream(garbage) << "<robot name='x'><link name='a'></robot";
  RobotSpec malformed = arm6();
  malformed.urdf = garbage.string();
  EXPECT_NE(test::robotLoadError(malformed).find("sast_test_garbage.urdf"), std::string::npos);
  std::filesystem::remove(garbage);

  RobotSpec model;
  model.model = "ur5";
  EXPECT_NE(test::robotLoadError(model).find("ur5"), std::string::npos);
}

}  // namespace
}  // namespace sast
