// SPDX-License-Identifier: BSD-3-Clause
// A URDF arm (tests/data/arm6.urdf: 6 DOF, primitive links, a mesh gripper, an unplanned finger
// joint) plans a pick and place on the real DART/OMPL.
#include <gtest/gtest.h>

#include <cmath>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "sast/io/problem_io.h"
#include "scenes.h"

namespace sast {
namespace {

using test::cubeAt;

Problem arm6Problem(const std::vector<Pose>& cubes) {
  Problem::Data d = test::cubeProblem(cubes).data();
  d.robot = RobotSpec{};
  d.robot.urdf = std::string(SAST_TEST_DATA) + "/arm6.urdf";
  d.robot.arm_joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  d.robot.tcp_link = "tool0";
  d.robot.tcp_offset = poseFromXyzRpy({0, 0, 0.05}, {0, 0, 0});
  d.robot.gripper = GripperSpec{0.06, 0.03};
  d.robot.start = std::vector<double>(6, 0.0);  // straight up
  return Problem(d);
}

TEST(UrdfMotion, Arm6CarriesACubePastATower) {
  const std::vector<Pose> cur{cubeAt(0.35, -0.15), cubeAt(0.35, 0.0), cubeAt(0.35, 0.0, 1),
                              cubeAt(0.35, 0.0, 2)};
  const Pose target = cubeAt(0.35, 0.15);
  const Problem p = arm6Problem(cur);
  MotionPlanner planner(p, test::generous());
  ASSERT_EQ(planner.robot().dof(), 6u);
  std::mt19937_64 rng(21);
  MotionFailure why;
  const auto confs = planner.sampleGraspConfs(cur, 0, target, rng, &why);
  ASSERT_TRUE(confs) << why.reason;

  const JointVector start = test::startOf(p);
  const auto transit = planner.transit(cur, start, confs->pick, &why);
  ASSERT_TRUE(transit) << why.reason;
  const auto transfer = planner.transfer(cur, 0, confs->grasp, confs->pick, confs->place, &why);
  ASSERT_TRUE(transfer) << why.reason;
  EXPECT_TRUE(transfer->front().isApprox(confs->pick));
  EXPECT_TRUE(transfer->back().isApprox(confs->place));
  // Every state along the transfer, at a tenth of the planning resolution, is free; the cube
  // ends at the target.
  for (std::size_t k = 1; k < transfer->size(); ++k)
    for (int i = 0; i <= 10; ++i) {
      const JointVector q = (*transfer)[k - 1] + ((*transfer)[k] - (*transfer)[k - 1]) * i / 10.0;
      std::string pair;
      ASSERT_TRUE(planner.scene().valid(q, &pair)) << pair;
    }
  EXPECT_TRUE(approxEqual(planner.robot().tcpPose(transfer->back()) * confs->grasp.inverse(),
                          target, 1e-5));
}

TEST(UrdfMotion, Arm6ReportsAnUnreachablePlace) {
  const std::vector<Pose> cur{cubeAt(0.35, -0.15)};
  const Problem p = arm6Problem(cur);
  MotionPlanner planner(p);
  std::mt19937_64 rng(22);
  MotionFailure why;
  EXPECT_FALSE(planner.sampleGraspConfs(cur, 0, cubeAt(1.5, 0.0), rng, &why));
  EXPECT_EQ(why.status, MotionStatus::Unreachable) << why.reason;
}

// The Panda-like URDF arm's fingers as the scene checks them: a pin through the outer face of
// the open left finger's pad collides with the empty hand and not with the hand closed on a 5 cm
// cube. Link meshes are surfaces to FCL (as in MoveIt): a pin wholly inside the pad, touching
// none of its triangles, would not collide, so the pin crosses the pad's outer face
// (docs/robot.md).
TEST(UrdfMotion, FingersOpenWhenEmptyAndCloseOnTheHeldObject) {
  Problem::Data d = loadProblem(std::string(SAST_TEST_DATA) + "/swap_panda_like.yaml").data();
  const JointVector q = Eigen::Map<const JointVector>(d.robot.start.data(), 7);
  const Pose tcp = Robot(d.robot).tcpPose(q);
  // Along the TCP's y the left pad spans [0.04, 0.0552] m open and [0.025, 0.0402] m closed on
  // the cube (tests/data/panda_like_description: the finger joint's travel plus the pad's box
  // in scripts/make_test_meshes); the pin spans [0.046, 0.058] m.
  d.obstacles.push_back({"pin", Shape::sphere(0.006), tcp * Eigen::Translation3d(0, 0.052, 0)});
  const Problem p(d);
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  const auto* finger = planner.robot().skeleton()->getJoint("panda_finger_joint1");
  const auto* mimic = planner.robot().skeleton()->getJoint("panda_finger_joint2");
  scene.setArrangement(p.start());
  scene.setHeld(-1);
  EXPECT_NEAR(finger->getPosition(0), 0.04, 1e-12);
  std::string pair;
  EXPECT_FALSE(scene.valid(q, &pair));
  EXPECT_NE(pair.find("panda_leftfinger"), std::string::npos) << pair;
  scene.setHeld(0, Pose::Identity());  // a0, 5 cm across the fingers
  EXPECT_NEAR(finger->getPosition(0), 0.025, 1e-12);
  EXPECT_NEAR(mimic->getPosition(0), 0.025, 1e-12);
  EXPECT_TRUE(scene.valid(q, &pair)) << pair;
  scene.setHeld(-1);
  EXPECT_FALSE(scene.valid(q));
}

}  // namespace
}  // namespace sast
