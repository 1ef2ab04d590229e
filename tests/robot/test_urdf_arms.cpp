// SPDX-License-Identifier: BSD-3-Clause
// The test arms with mesh links, package:// URIs and prismatic fingers (tests/data/*_description):
// package resolution, fingers, SRDF pairs, the closed-form and the generic IK.
#include <gtest/gtest.h>

#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <filesystem>
#include <fstream>

#include "ik_round_trip.h"
#include "sast/core/error.h"
#include "sast/io/problem_io.h"
#include "sast/robot/robot.h"
#include "support/test_arms.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
const std::string kData = SAST_TEST_DATA;

JointVector randomIn(const Robot& robot, std::mt19937_64& rng) {
  JointVector q(robot.dof());
  for (std::size_t i = 0; i < robot.dof(); ++i)
    q[i] =
        std::uniform_real_distribution<double>(robot.lowerLimits()[i], robot.upperLimits()[i])(rng);
  return q;
}

TEST(UrdfArms, PandaLikeIsTheBuiltInPandaKinematically) {
  Robot urdf(test::pandaLikeSpec());
  RobotSpec builtin_spec;
  builtin_spec.model = "panda";
  Robot builtin(builtin_spec);
  ASSERT_EQ(urdf.dof(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(urdf.lowerLimits()[i], builtin.lowerLimits()[i]);
    EXPECT_DOUBLE_EQ(urdf.upperLimits()[i], builtin.upperLimits()[i]);
  }
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const JointVector q = randomIn(builtin, rng);
    EXPECT_TRUE(approxEqual(urdf.tcpPose(q), builtin.tcpPose(q), 1e-9)) << q.transpose();
  }
}

TEST(UrdfArms, PackageUrisResolveAsRosUsersExpect) {
  // Walking up from the URDF: the folder named after the package (it has a package.xml too).
  EXPECT_EQ(test::robotLoadError(test::pandaLikeSpec()), "");
  // robot.packages: a copy of the package under another name, given explicitly.
  const fs::path tmp = fs::temp_directory_path() / "sast_test_packages";
  fs::remove_all(tmp);
  fs::create_directories(tmp / "urdf");
  fs::create_directories(tmp / "elsewhere");
  fs::create_directories(tmp / "problems");
  fs::copy(kData + "/arm6_description/meshes", tmp / "elsewhere" / "meshes",
           fs::copy_options::recursive);
  fs::copy_file(kData + "/arm6_description/urdf/arm6_mesh.urdf", tmp / "urdf" / "arm6_mesh.urdf");
  RobotSpec moved = test::arm6MeshSpec();
  moved.urdf = (tmp / "urdf" / "arm6_mesh.urdf").string();
  const std::string missing = test::robotLoadError(moved);
  EXPECT_NE(missing.find("'package://arm6_description/meshes/base.stl'"), std::string::npos)
      << missing;
  EXPECT_EQ(missing.find('\n'), std::string::npos) << missing;
  moved.packages["arm6_description"] = (tmp / "elsewhere").string();
  EXPECT_EQ(test::robotLoadError(moved), "");
  // The problem file's folder: a subfolder named after the package.
  moved.packages.clear();
  fs::rename(tmp / "elsewhere", tmp / "problems" / "arm6_description");
  moved.problem_dir = (tmp / "problems").string();
  EXPECT_EQ(test::robotLoadError(moved), "");
  // A package that exists but lacks the file: the URI and the path looked for.
  fs::remove(tmp / "problems" / "arm6_description" / "meshes" / "hand.stl");
  const std::string no_file = test::robotLoadError(moved);
  EXPECT_NE(no_file.find("package://arm6_description/meshes/hand.stl"), std::string::npos)
      << no_file;
  fs::remove_all(tmp);
}

TEST(UrdfArms, FingersFoundBelowTheHandOpenAndCloseWithTheirMimic) {
  Robot robot(test::pandaLikeSpec());
  EXPECT_EQ(robot.fingerJoints(),
            (std::vector<std::string>{"panda_finger_joint1", "panda_finger_joint2"}));
  EXPECT_NEAR(robot.gripper().max_opening, 0.08, 1e-12);  // 2 x 0.04 from the limits
  const auto skel = robot.skeleton();
  const auto* left = skel->getJoint("panda_finger_joint1");
  const auto* right = skel->getJoint("panda_finger_joint2");
  EXPECT_NEAR(left->getPosition(0), 0.04, 1e-12);  // open at rest
  EXPECT_NEAR(right->getPosition(0), 0.04, 1e-12);
  robot.setFingerOpening(0.05);
  EXPECT_NEAR(left->getPosition(0), 0.025, 1e-12);
  EXPECT_NEAR(right->getPosition(0), 0.025, 1e-12);
  // The pads, 5 cm apart, at the TCP's y = +-0.025.
  const Pose tcp = robot.tcpBody()->getWorldTransform() * robot.tcpOffset();
  const Pose l = tcp.inverse() * skel->getBodyNode("panda_leftfinger")->getWorldTransform();
  const Pose r = tcp.inverse() * skel->getBodyNode("panda_rightfinger")->getWorldTransform();
  EXPECT_NEAR(l.translation().y() - r.translation().y(), 0.05, 1e-12);
  // The hand: hand, fingers and TCP link, although the TCP link is the fingers' sibling.
  for (const char* b : {"panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_grasptarget"})
    EXPECT_EQ(std::count(robot.handBodies().begin(), robot.handBodies().end(), b), 1) << b;
  EXPECT_EQ(std::count(robot.handBodies().begin(), robot.handBodies().end(), "panda_link7"), 0);
  // The opening while holding: the object's extent across the grasp's closing axis.
  const Shape cube = Shape::box({0.05, 0.04, 0.03});
  EXPECT_NEAR(robot.graspWidth(cube, poseFromXyzRpy({0, 0, 0}, {0, 0, 0})), 0.04, 1e-12);
  EXPECT_NEAR(robot.graspWidth(cube, poseFromXyzRpy({0, 0, 0}, {0, 0, 1.5707963267948966})), 0.05,
              1e-12);
  EXPECT_NEAR(robot.graspWidth(Shape::box({0.2, 0.2, 0.2}), Pose::Identity()), 0.08, 1e-12);
}

TEST(UrdfArms, NamedFingersAndTheirErrors) {
  RobotSpec spec = test::arm6MeshSpec();
  spec.fingers = {"left_finger_joint"};
  Robot robot(spec);
  EXPECT_EQ(robot.fingerJoints(),
            (std::vector<std::string>{"left_finger_joint", "right_finger_joint"}));
  EXPECT_NEAR(robot.gripper().max_opening, 0.06, 1e-12);
  spec.gripper = GripperSpec{0.05, 0.02};  // given: used as it is
  EXPECT_NEAR(Robot(spec).gripper().max_opening, 0.05, 1e-12);
  spec.fingers = {"elbow"};
  EXPECT_NE(test::robotLoadError(spec).find("robot.fingers[0]"), std::string::npos)
      << test::robotLoadError(spec);
  spec.fingers = {"thumb"};
  EXPECT_NE(test::robotLoadError(spec).find("thumb"), std::string::npos)
      << test::robotLoadError(spec);
}

TEST(UrdfArms, SrdfPairsAreNeverColliding) {
  Robot robot(test::pandaLikeSpec());
  const auto pairs = robot.neverCollidingPairs();
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].first->getName(), "panda_link1");
  EXPECT_EQ(pairs[0].second->getName(), "panda_link3");

  const fs::path bad = fs::temp_directory_path() / "sast_test_bad.srdf";
  std::ofstream(bad) << "<robot name='x'>\n<disable_collisions link1='panda_link1' "
                        "link2='panda_link9' reason='Never'/>\n</robot>\n";
  RobotSpec spec = test::pandaLikeSpec();
  spec.srdf = bad.string();
  const std::string error = test::robotLoadError(spec);
  EXPECT_NE(error.find("robot.srdf"), std::string::npos) << error;
  EXPECT_NE(error.find("line 2"), std::string::npos) << error;
  EXPECT_NE(error.find("panda_link9"), std::string::npos) << error;
  fs::remove(bad);
}

TEST(UrdfArms, ClosedFormIkOfThePandaLikeArm) {
  Robot robot(test::pandaLikeSpec());
  std::mt19937_64 rng(11);
  const int trials = 100;
  EXPECT_GE(ikRoundTrip(robot, rng, trials, 8), trials * 95 / 100);
}

TEST(UrdfArms, GenericIkOnSevenAndSixJoints) {
  RobotParams numeric;
  numeric.closed_form_ik = false;
  Robot seven(test::pandaLikeSpec(), numeric);
  Robot six(test::arm6MeshSpec());
  std::mt19937_64 rng(12);
  const int trials = 40;
  EXPECT_GE(ikRoundTrip(seven, rng, trials, 2), trials * 85 / 100);
  EXPECT_GE(ikRoundTrip(six, rng, trials, 2), trials * 85 / 100);
  // Eight, as the motion planner asks: the seeds, the restarts and the self-motion walks.
  EXPECT_GE(ikRoundTrip(seven, rng, 20, 8), 20 * 85 / 100);
}

// One restart, random (no seeds): every solution beyond the first comes from walking the
// 7-DOF arm's self-motion, and each is distinct, within limits and on the target.
TEST(UrdfArms, GenericIkWalksTheSelfMotionOfARedundantArm) {
  RobotParams p;
  p.closed_form_ik = false;
  p.ik_restarts = 1;
  p.ik_seed_table = 0;
  p.ik_iterations = 200;
  p.ik_stall_window = 0;
  Robot robot(test::pandaLikeSpec(), p);
  std::mt19937_64 rng(13);
  int walked = 0;
  for (int t = 0; t < 20; ++t) {
    JointVector q(robot.dof());
    for (std::size_t i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    const Pose target = robot.tcpPose(q);
    const auto solutions = robot.inverseKinematics(target, rng, 8);
    EXPECT_LE(solutions.size(), 1u + p.ik_self_motion_steps);
    if (solutions.size() > 1) ++walked;
    for (std::size_t a = 0; a < solutions.size(); ++a) {
      EXPECT_TRUE(robot.withinLimits(solutions[a]));
      const Pose reached = robot.tcpPose(solutions[a]);
      EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
      EXPECT_LT(rotationAngle(reached, target), 1e-6);
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_GE((solutions[a] - solutions[b]).cwiseAbs().maxCoeff(), p.ik_distinct);
    }
  }
  EXPECT_GE(walked, 5);
  // The 6-DOF arm has no self-motion: one restart, at most one solution.
  Robot six(test::arm6MeshSpec(), p);
  for (int t = 0; t < 5; ++t) {
    JointVector q(six.dof());
    for (std::size_t i = 0; i < six.dof(); ++i)
      q[i] =
          std::uniform_real_distribution<double>(six.lowerLimits()[i], six.upperLimits()[i])(rng);
    EXPECT_LE(six.inverseKinematics(six.tcpPose(q), rng, 8).size(), 1u);
  }
}

TEST(UrdfArms, ProblemFileKeys) {
  const Problem p = loadProblem(kData + "/swap_arm6.yaml");
  EXPECT_EQ(p.robot().fingers, std::vector<std::string>{"left_finger_joint"});
  EXPECT_EQ(p.robot().packages.at("arm6_description"), kData + "/arm6_description");
  EXPECT_DOUBLE_EQ(p.robot().gripper->max_opening, 0.0);  // from the finger limits
  const Problem q = loadProblem(kData + "/swap_panda_like.yaml");
  EXPECT_EQ(q.robot().srdf, kData + "/panda_like_description/srdf/panda_like.srdf");
  EXPECT_EQ(Robot(q.robot()).fingerJoints().size(), 2u);
}

}  // namespace
}  // namespace sast
