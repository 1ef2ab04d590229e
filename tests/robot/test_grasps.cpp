// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>
#include <dart/collision/CollisionGroup.hpp>
#include <dart/collision/bullet/BulletCollisionDetector.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <set>

#include "sast/robot/robot.h"

namespace sast {
namespace {

Robot panda() {
  RobotSpec spec;
  spec.model = "panda";
  return Robot(spec);
}

// Every grasp is a proper rotation with the closing direction y normal to the approach z.
void expectProperFrames(const std::vector<Pose>& grasps) {
  for (const auto& g : grasps) {
    EXPECT_NEAR(g.linear().determinant(), 1.0, 1e-12);
    EXPECT_TRUE((g.linear().transpose() * g.linear()).isIdentity(1e-12));
  }
}

// Number of distinct grasps (rotation and position, to 1e-9).
std::size_t distinct(const std::vector<Pose>& grasps) {
  std::set<std::vector<long>> keys;
  for (const auto& g : grasps) {
    std::vector<long> key;
    for (int i = 0; i < 16; ++i) key.push_back(std::lround(g.matrix().data()[i] * 1e9));
    keys.insert(key);
  }
  return keys.size();
}

TEST(Grasps, CubeHasFourRotationsOnEachFace) {
  const Robot robot = panda();
  const double depth = robot.gripper().finger_depth / 2;
  const auto grasps = robot.grasps(Shape::box({0.05, 0.05, 0.05}));
  ASSERT_EQ(grasps.size(), 24u);
  EXPECT_EQ(distinct(grasps), 24u);
  expectProperFrames(grasps);
  // The first ones approach the object's top face downwards (top-down when it stands upright).
  EXPECT_TRUE(grasps[0].linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  for (const auto& g : grasps) {
    const Eigen::Vector3d z = g.linear().col(2);
    EXPECT_NEAR(z.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // along a face normal, into the cube
    // The TCP sits on the face's centre line, half the finger depth inside the face.
    EXPECT_LT((g.translation() - (-z) * (0.025 - depth)).norm(), 1e-12);
    EXPECT_NEAR(g.linear().col(1).cwiseAbs().maxCoeff(), 1.0, 1e-12);
  }
}

TEST(Grasps, WideBoxIsOnlyGraspedAcrossItsNarrowSides) {
  const Robot robot = panda();
  const auto grasps = robot.grasps(Shape::box({0.10, 0.05, 0.05}));
  // +-x faces: close along y or z (4 each); +-y and +-z faces: close along the other 5 cm side,
  // at the middle of the 10 cm side and near both its ends (6 each).
  ASSERT_EQ(grasps.size(), 32u);
  EXPECT_EQ(distinct(grasps), 32u);
  expectProperFrames(grasps);
  const double end = 0.05 - robot.fingerHalfWidth() - 0.001;  // the fingers 1 mm inside the edge
  int x_faces = 0, near_ends = 0;
  for (const auto& g : grasps) {
    EXPECT_LT(std::abs(g.linear().col(1).x()), 1e-12) << "closing across the 10 cm side";
    if (std::abs(g.linear().col(2).x()) > 0.5) {
      ++x_faces;
      EXPECT_NEAR(std::abs(g.translation().x()), 0.05 - robot.gripper().finger_depth / 2, 1e-12);
    } else if (std::abs(g.translation().x()) > 1e-12) {
      ++near_ends;
      EXPECT_NEAR(std::abs(g.translation().x()), end, 1e-12);
      EXPECT_NEAR(std::abs(g.linear().col(0).x()), 1.0, 1e-12);  // the fingers' width along x
    }
  }
  EXPECT_EQ(x_faces, 8);
  EXPECT_EQ(near_ends, 16);
  EXPECT_TRUE(robot.grasps(Shape::box({0.1, 0.1, 0.1})).empty());
  // A 1 cm plate, 10 cm wide: only closing across its thickness, from its four edges (middle
  // and ends); from above it is too thin for the fingers to hold.
  const auto plate = robot.grasps(Shape::box({0.1, 0.1, 0.01}));
  EXPECT_EQ(plate.size(), 24u);
  for (const auto& g : plate) EXPECT_NEAR(std::abs(g.linear().col(1).z()), 1.0, 1e-12);
}

TEST(Grasps, PandaHandGeometry) {
  const Robot robot = panda();
  // The fingertips (franka_description's tip plates) 2.25 cm beyond the TCP; the fingers 1.8 cm
  // wide.
  EXPECT_NEAR(robot.fingertipReach(), 0.0225, 1e-4);
  EXPECT_NEAR(robot.fingerHalfWidth(), 0.009, 1e-4);
  // Top-down at TCP height z the hand's lowest point is the fingertips; horizontal, the palm
  // (a capsule of radius 4 cm about the closing axis) reaches 4 cm below the TCP.
  EXPECT_NEAR(robot.handLowestZ(poseFromXyzRpy({0.5, 0, 0.1}, {M_PI, 0, 0})), 0.1 - 0.0225, 1e-4);
  EXPECT_NEAR(robot.handLowestZ(poseFromXyzRpy({0.5, 0, 0.1}, {0, M_PI / 2, 0})), 0.1 - 0.04, 1e-4);
}

// The grasps approaching the object's +z face (top-down when it lies flat).
std::vector<Pose> fromAbove(const std::vector<Pose>& grasps) {
  std::vector<Pose> out;
  for (const auto& g : grasps)
    if (g.linear().col(2).z() < -0.999) out.push_back(g);
  return out;
}

TEST(Grasps, LowBoxesAreHeldByTheFingertipsAboveTheirSupport) {
  const Robot robot = panda();
  const double clearance = robot.params().fingertip_clearance;
  for (double height : {0.015, 0.02, 0.03, 0.04, 0.05}) {
    const auto top = fromAbove(robot.grasps(Shape::box({0.16, 0.05, height})));
    ASSERT_EQ(top.size(), 6u) << height;  // across the 5 cm width, middle and both ends
    for (const auto& g : top) {
      const double tips = g.translation().z() - robot.fingertipReach();
      EXPECT_GE(tips, -height / 2 + clearance - 1e-12) << height;  // above the bottom face
      // Half the finger depth inside the face where the object is tall enough, else as deep as
      // the clearance lets the fingertips go.
      const double tip = robot.fingertipReach(), palm = robot.gripper().finger_depth;
      EXPECT_NEAR(height / 2 - g.translation().z(), std::min(palm / 2, height - clearance - tip),
                  1e-12);
      // The fingers (from the palm to the tips) hold at least grasp_min_contact of the height.
      EXPECT_GE(std::min(height / 2, g.translation().z() + palm) - std::max(-height / 2, tips),
                robot.params().grasp_min_contact - 1e-9);
    }
  }
  // Below 1.5 cm the fingertips, 5 mm above the table, would hold less than 1 cm.
  EXPECT_TRUE(fromAbove(robot.grasps(Shape::box({0.05, 0.05, 0.014}))).empty());
}

TEST(Grasps, CylinderTopDownAndAroundTheAxis) {
  const Robot robot = panda();
  const double depth = robot.gripper().finger_depth / 2;
  const int n = robot.params().cylinder_grasp_angles;
  const auto grasps = robot.grasps(Shape::cylinder(0.03, 0.10));
  // Both end faces at n yaws, and n side grasps closing tangentially both ways (the 10 cm
  // length does not fit the 8 cm opening), at mid-height and near both ends.
  ASSERT_EQ(grasps.size(), static_cast<std::size_t>(8 * n));
  EXPECT_EQ(distinct(grasps), grasps.size());
  expectProperFrames(grasps);
  int top_down = 0;
  std::set<long> heights;
  for (const auto& g : grasps) {
    const Eigen::Vector3d z = g.linear().col(2), y = g.linear().col(1);
    EXPECT_LT(std::abs(y.z()), 1e-12);  // never along the axis
    if (std::abs(z.z()) > 0.5) {
      ++top_down;
      EXPECT_LT((g.translation() - (-z) * (0.05 - depth)).norm(), 1e-12);
    } else {
      EXPECT_LT(std::abs(z.z()), 1e-12);  // radial approach
      const Eigen::Vector3d radial(g.translation().x(), g.translation().y(), 0);
      EXPECT_LT((radial - (-z) * (0.03 - depth)).norm(), 1e-12);
      heights.insert(std::lround(g.translation().z() * 1e9));
    }
  }
  EXPECT_EQ(top_down, 2 * n);
  // The fingers (along the axis) 1 mm inside the ends.
  const long end = std::lround((0.05 - robot.fingerHalfWidth() - 0.001) * 1e9);
  EXPECT_EQ(heights, (std::set<long>{-end, 0, end}));
  // Too wide across (10 cm), short enough along the axis: only side grasps closing axially.
  const auto squat = robot.grasps(Shape::cylinder(0.05, 0.06));
  ASSERT_EQ(squat.size(), static_cast<std::size_t>(2 * n));
  for (const auto& g : squat) EXPECT_NEAR(std::abs(g.linear().col(1).z()), 1.0, 1e-12);
}

TEST(Grasps, SphereAndUrdfGripper) {
  EXPECT_EQ(panda().grasps(Shape::sphere(0.025)).size(), 24u);
  EXPECT_TRUE(panda().grasps(Shape::sphere(0.045)).empty());
  RobotSpec spec;
  spec.urdf = std::string(SAST_TEST_DATA) + "/arm6.urdf";
  spec.arm_joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  spec.tcp_link = "tool0";
  spec.gripper = GripperSpec{0.053, 0.03};
  const Robot arm(spec);
  // 5 cm + 2 x 2 mm clearance does not fit a 5.3 cm opening.
  EXPECT_TRUE(arm.grasps(Shape::box({0.05, 0.05, 0.05})).empty());
  const auto grasps = arm.grasps(Shape::box({0.045, 0.045, 0.045}));
  ASSERT_EQ(grasps.size(), 24u);
  // With tool0 as the TCP, its mesh gripper reaches 6 cm beyond it: the TCP stays 2 cm above
  // the face, so that the fingertips end 5 mm above the opposite one.
  EXPECT_NEAR(arm.fingertipReach(), 0.06, 1e-3);
  EXPECT_NEAR(grasps[0].translation().z(),
              0.0225 - std::min(0.015, 0.045 - 0.005 - arm.fingertipReach()), 1e-12);
}

// A fixed box body in its own skeleton, for collision checks against the robot.
dart::dynamics::SkeletonPtr boxSkeleton(const Eigen::Vector3d& size, const Pose& pose) {
  auto skel = dart::dynamics::Skeleton::create("box");
  dart::dynamics::WeldJoint::Properties joint;
  joint.mT_ParentBodyToJoint = pose;
  auto* body = skel->createJointAndBodyNodePair<dart::dynamics::WeldJoint>(nullptr, joint).second;
  body->createShapeNodeWith<dart::dynamics::CollisionAspect>(
      std::make_shared<dart::dynamics::BoxShape>(size));
  return skel;
}

TEST(Grasps, PandaReachesTopDownGraspOfACubeWithoutTouchingIt) {
  Robot robot = panda();
  const Pose cube = poseFromXyzRpy({0.5, 0.1, 0.025}, {0, 0, 0.3});
  const auto grasps = robot.grasps(Shape::box({0.05, 0.05, 0.05}));
  auto detector = dart::collision::BulletCollisionDetector::create();
  auto robot_group = detector->createCollisionGroup(robot.skeleton().get());
  const auto fitting = boxSkeleton({0.05, 0.05, 0.05}, cube);
  const auto wide = boxSkeleton({0.09, 0.09, 0.05}, cube);
  auto fitting_group = detector->createCollisionGroup(fitting.get());
  auto wide_group = detector->createCollisionGroup(wide.get());
  std::mt19937_64 rng(5);
  int reached = 0;
  for (std::size_t i = 0; i < 4; ++i) {  // the four top-down grasps
    const Pose tcp = cube * grasps[i];
    ASSERT_LT(tcp.linear().col(2).z(), -0.999);
    const auto solutions = robot.inverseKinematics(tcp, rng, 4);
    if (solutions.empty()) continue;
    ++reached;
    robot.setPositions(solutions.front());
    // The open fingers and the palm clear the cube; a cube 9 cm wide would hit the fingers.
    EXPECT_FALSE(robot_group->collide(fitting_group.get()));
    EXPECT_TRUE(robot_group->collide(wide_group.get()));
  }
  EXPECT_EQ(reached, 4);
}

}  // namespace
}  // namespace sast
