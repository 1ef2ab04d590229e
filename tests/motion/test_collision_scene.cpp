// SPDX-License-Identifier: BSD-3-Clause
// The collision scene's pair rules on the real Panda and DART/FCL.
#include <gtest/gtest.h>

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include "sast/core/error.h"
#include "sast/robot/capsules.h"
#include "scenes.h"

namespace sast {
namespace {

using test::cubeAt;
using test::cubeProblem;

// True when `why` names the pair a, b (in either order).
bool names(const std::string& why, const std::string& a, const std::string& b) {
  return why == a + " vs " + b || why == b + " vs " + a;
}

// A top-down grasp of a cube centred on it (TCP pose in the cube's frame).
Pose topDownGrasp(const Robot& robot) {
  for (const Pose& g : robot.grasps(Shape::box(Eigen::Vector3d::Constant(test::kCube))))
    if (g.linear().col(2).z() < -0.99) return g;
  ADD_FAILURE() << "no top-down grasp";
  return Pose::Identity();
}

TEST(CollisionScene, ReadyConfigurationIsFreeAndACubeOnALinkIsNot) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.3)});
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  const JointVector q = test::startOf(p);
  scene.setArrangement(p.start());
  std::string why;
  EXPECT_TRUE(scene.valid(q, &why)) << why;

  // Put the cube where link 4 is (the elbow, between its two joints).
  const Pose elbow = planner.robot().skeleton()->getBodyNode("panda_link4")->getWorldTransform();
  scene.setArrangement({elbow});
  EXPECT_FALSE(scene.valid(q, &why));
  EXPECT_NE(why.find("c0"), std::string::npos) << why;
}

// Building a scene calibrates its pair rules on random configurations of the arm; the arm is
// left where it was, for either collision model.
TEST(CollisionScene, BuildingItLeavesTheArmWhereItWas) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.3)});
  for (CollisionModel model : {CollisionModel::Exact, CollisionModel::Capsules}) {
    Robot robot(p.robot());
    JointVector q = test::startOf(p);
    q[0] = 0.4;
    q[3] = -1.9;
    robot.setPositions(q);
    const Eigen::VectorXd before = robot.skeleton()->getPositions();
    const CollisionScene scene(p, robot, 0.002, model);
    EXPECT_EQ(robot.skeleton()->getPositions(), before) << static_cast<int>(model);
  }
}

TEST(CollisionScene, SpheresAndCylindersCollideWithTheCapsuleLinks) {
  // FCL's contact-free primitive tests miss sphere and cylinder overlaps; the scene must not.
  const Problem base = cubeProblem({cubeAt(0.5, 0.3)});
  Robot robot(base.robot());
  const JointVector q = test::startOf(base);
  robot.setPositions(q);
  const Pose elbow = robot.skeleton()->getBodyNode("panda_link4")->getWorldTransform();
  for (const Shape& shape : {Shape::sphere(0.03), Shape::cylinder(0.02, 0.1)}) {
    Problem::Data d = base.data();
    d.obstacles.push_back({"post", shape, elbow});
    MotionPlanner planner{Problem(d)};
    planner.scene().setArrangement(d.start);
    std::string why;
    EXPECT_FALSE(planner.scene().valid(q, &why)) << shapeTypeName(shape.type);
    EXPECT_TRUE(names(why, "panda_link4", "post")) << why;
  }
}

TEST(CollisionScene, HeldCubeRestsOnTheTableButMustNotSinkIntoIt) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.0), cubeAt(0.5, 0.3)});
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  std::mt19937_64 rng(3);
  const Pose grasp = topDownGrasp(planner.robot());
  scene.setArrangement(p.start());
  scene.setHeld(0, grasp);
  // At rest on the table: the held cube touches it, and that is no collision.
  const auto rest = test::validIk(planner, p.start()[0] * grasp, rng);
  ASSERT_TRUE(rest);
  // 1 mm into the table: below the 2 mm tolerance; 5 mm: a collision with the table.
  for (const auto& [depth, expect_valid] : {std::pair{0.001, true}, std::pair{0.005, false}}) {
    const Pose sunk = test::cubeAt(0.5, 0.0) * Eigen::Translation3d(0, 0, -depth);
    bool any = false;
    std::string why;
    for (const JointVector& q : planner.robot().inverseKinematics(sunk * grasp, rng, 8)) {
      any = true;
      EXPECT_EQ(scene.valid(q, &why), expect_valid) << "depth " << depth << ": " << why;
      if (!expect_valid) {
        EXPECT_TRUE(names(why, "held c0", "table")) << why;
      }
    }
    EXPECT_TRUE(any);
  }
  // 1 mm into the table without the allowance (TRANSFER's free part): a collision.
  const Pose sunk = test::cubeAt(0.5, 0.0) * Eigen::Translation3d(0, 0, -0.001);
  const auto q = test::validIk(planner, sunk * grasp, rng);
  ASSERT_TRUE(q);
  scene.setHeldAllowance(false);
  std::string why;
  EXPECT_FALSE(scene.valid(*q, &why));
  EXPECT_TRUE(names(why, "held c0", "table")) << why;
  scene.setHeldAllowance(true);
  EXPECT_TRUE(scene.valid(*q));
}

// Issue 12: a cube put down 0.74 mm into the cube beside it passed a uniformly shrunk check,
// and the physics replay then pushed the neighbour 11 mm. The allowance is vertical only.
TEST(CollisionScene, HeldCubeMayRestOnASupportButNotSinkIntoANeighbourBesideIt) {
  const double side = test::kCube;
  const Problem p = cubeProblem({cubeAt(0.5, 0.3), cubeAt(0.5, 0.0)});
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  std::mt19937_64 rng(5);
  const Pose grasp = topDownGrasp(planner.robot());
  scene.setArrangement(p.start());
  scene.setHeld(0, grasp);
  // Beside c1 on the table, away from it across the fingers' closing direction (TCP y): 0.74 mm
  // into it (a collision), 1 mm clear of it (none).
  const Eigen::Vector3d across = grasp.linear().col(0);
  for (const auto& [gap, expect_valid] : {std::pair{-0.00074, false}, std::pair{0.001, true}}) {
    const Pose beside = cubeAt(0.5, 0.0) * Eigen::Translation3d((side + gap) * across);
    bool any = false;
    std::string why;
    for (const JointVector& q : planner.robot().inverseKinematics(beside * grasp, rng, 8)) {
      any = true;
      EXPECT_EQ(scene.valid(q, &why), expect_valid) << "gap " << gap << ": " << why;
      if (!expect_valid) {
        EXPECT_TRUE(names(why, "held c0", "c1")) << why;
      }
    }
    EXPECT_TRUE(any);
  }
  // On top of c1, 1 mm into it: resting contact, no collision.
  const Pose on = cubeAt(0.5, 0.0) * Eigen::Translation3d(0, 0, side - 0.001);
  const auto q = test::validIk(planner, on * grasp, rng);
  EXPECT_TRUE(q);
}

TEST(CollisionScene, HeldCubeIsCheckedAgainstOtherCubesNotAgainstTheHand) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.0), cubeAt(0.5, 0.3)});
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  std::mt19937_64 rng(4);
  const Pose grasp = topDownGrasp(planner.robot());
  const Pose lifted = test::cubeAt(0.5, 0.0, 2);
  scene.setArrangement(p.start());
  scene.setHeld(0, grasp);
  const auto q = test::validIk(planner, lifted * grasp, rng);
  ASSERT_TRUE(q) << "the held cube between the open fingers, in the air, is free";
  // The other cube moved 2 cm into the held one's place, across the closing direction (clear
  // of the fingers); c0's own copy in the world is ignored.
  const Eigen::Vector3d across = (lifted * grasp).linear().col(0);
  scene.setArrangement({cubeAt(0.5, 0.0), Eigen::Translation3d(0.02 * across) * lifted});
  std::string why;
  EXPECT_FALSE(scene.valid(*q, &why));
  EXPECT_TRUE(names(why, "held c0", "c1")) << why;
  // Released (TRANSIT), the same configuration is free: only the held cube touched c1.
  scene.setHeld(-1);
  EXPECT_TRUE(scene.valid(*q, &why)) << why;
}

TEST(CollisionScene, SelfCollisionIsCheckedButNotBetweenAdjacentLinks) {
  const Problem p = cubeProblem({});
  MotionPlanner planner(p);
  CollisionScene& scene = planner.scene();
  scene.setArrangement({});
  // Random configurations: many are free (adjacent links overlap at their joints and never
  // count), some collide with themselves (the Panda can fold its hand onto its own links).
  std::mt19937_64 rng(5);
  const Robot& robot = planner.robot();
  int free = 0, self = 0;
  for (int k = 0; k < 300; ++k) {
    const JointVector q = randomConfiguration(robot, rng);
    std::string why;
    if (scene.valid(q, &why)) {
      ++free;
    } else if (why.rfind("panda_", 0) == 0 && why.find(" vs panda_") != std::string::npos) {
      ++self;
    }
  }
  EXPECT_GT(free, 100);
  EXPECT_GT(self, 10);
  // Leaning far forward, link 3's capsule overlaps link 1's; the model declares that pair
  // never colliding (the real links do not touch).
  JointVector forward = test::startOf(p);
  forward[1] = 1.4;
  forward[3] = -0.1;
  forward[5] = 1.5;
  std::string why;
  EXPECT_TRUE(scene.valid(forward, &why)) << why;
}

TEST(CollisionScene, MisuseThrows) {
  const Problem p = cubeProblem({cubeAt(0.5, 0.0)});
  MotionPlanner planner(p);
  EXPECT_THROW(planner.scene().setArrangement({}), InputError);
  EXPECT_THROW(planner.scene().setHeld(1), InputError);
}

}  // namespace
}  // namespace sast
