// SPDX-License-Identifier: BSD-3-Clause
// The capsule model is conservative: on random configurations of the families' scenes, every
// configuration the validator's independent FCL scene finds in collision collides here too; and
// the extra (false-positive) collisions stay few.
#include <gtest/gtest.h>

#include <iostream>

#include "sast/io/problem_io.h"
#include "sast/motion/capsule_scene.h"
#include "sast/problems/generators.h"
#include "sast/robot/capsules.h"
#include "sast/validate/scene.h"
#include "scenes.h"

namespace sast {
namespace {

struct Counts {
  int configurations = 0;
  int validator_collisions = 0;
  int missed = 0;                 // the validator collides, the capsules do not: never allowed
  int false_positives = 0;        // the capsules collide, the validator does not
  int exact_false_positives = 0;  // the same for the planner's exact (FCL) scene
  std::string first_missed;
  std::vector<std::string> false_pairs;  // the capsules' first pair of the first few

  double falsePositiveShare() const {
    const int free = configurations - validator_collisions;
    return free ? static_cast<double>(false_positives) / free : 0.0;
  }
  double exactFalsePositiveShare() const {
    const int free = configurations - validator_collisions;
    return free ? static_cast<double>(exact_false_positives) / free : 0.0;
  }
};

// The scenes compared: the validator's, the capsules and, for reference, the planner's exact
// scene (objects at full size where the validator shrinks them by its contact tolerance).
struct Scenes {
  ValidationScene& validator;
  CapsuleScene& capsules;
  CollisionScene& exact;
};

// Compares the scenes at q, the held object `held` (or -1) at `grasp`.
void compare(Scenes& scenes, const Arrangement& a, int held, const Pose& grasp,
             const JointVector& q, Counts& counts) {
  ValidationScene& exact = scenes.validator;
  CapsuleScene& capsules = scenes.capsules;
  exact.setMotion(a, held, grasp);
  capsules.setHeld(held, grasp);
  scenes.exact.setHeld(held, grasp);
  const std::optional<std::string> hit = exact.motionCollision(q);
  std::string why;
  const bool free = capsules.valid(q, &why);
  ++counts.configurations;
  counts.validator_collisions += hit.has_value();
  if (hit && free) {
    if (!counts.missed++) counts.first_missed = *hit;
  }
  if (!hit && !free && counts.false_positives++ < 3) counts.false_pairs.push_back(why);
  counts.exact_false_positives += !hit && !scenes.exact.valid(q);
}

// Configurations at an object's grasps, moved a little (within 0.15 rad per joint): the hand
// among the objects, where contacts are decided by millimetres; half of them holding it.
void nearObjects(const Problem& problem, Robot& robot, Scenes& scenes, int n, std::mt19937_64& rng,
                 Counts& near_free, Counts& near_held) {
  std::uniform_int_distribution<std::size_t> pick(0, problem.objects().size() - 1);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  for (int k = 0; k < n;) {
    const std::size_t o = pick(rng);
    const std::vector<Pose> grasps = robot.grasps(problem.objects()[o].shape);
    const Pose& grasp =
        grasps[std::uniform_int_distribution<std::size_t>(0, grasps.size() - 1)(rng)];
    for (const JointVector& ik : robot.inverseKinematics(problem.start()[o] * grasp, rng, 4)) {
      JointVector q = ik;
      for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += k % 3 ? jitter(rng) : 0.0;
      q = q.cwiseMax(robot.lowerLimits()).cwiseMin(robot.upperLimits());
      const bool holding = k % 2;
      compare(scenes, problem.start(), holding ? static_cast<int>(o) : -1, grasp, q,
              holding ? near_held : near_free);
      ++k;
    }
  }
}

void report(const std::string& what, const Counts& c) {
  std::cout << what << ": " << c.configurations << " configurations, " << c.validator_collisions
            << " in collision (validator), " << c.missed << " missed, " << c.false_positives
            << " false positives (" << 100 * c.falsePositiveShare()
            << " % of the free ones; the exact scene: " << 100 * c.exactFalsePositiveShare()
            << " %)";
  for (const std::string& why : c.false_pairs) std::cout << "; " << why;
  std::cout << "\n";
}

// Random configurations and configurations at grasps in `problem`'s start arrangement: no
// collision missed, few extra ones.
void expectConservative(const Problem& problem, std::uint64_t seed, int uniform, int near) {
  Robot robot(problem.robot());
  ValidationScene exact(problem, robot, 1e-3, 2e-3);
  CapsuleScene capsules(problem, robot, 2e-3);
  capsules.setArrangement(problem.start());
  Robot exact_robot(problem.robot());
  CollisionScene planner_exact(problem, exact_robot, 2e-3, CollisionModel::Exact);
  planner_exact.setArrangement(problem.start());
  Scenes scenes{exact, capsules, planner_exact};
  std::mt19937_64 rng(seed);
  Counts random, near_free, near_held;
  for (int k = 0; k < uniform; ++k)
    compare(scenes, problem.start(), -1, Pose::Identity(), randomConfiguration(robot, rng), random);
  nearObjects(problem, robot, scenes, near, rng, near_free, near_held);
  const std::string name = problem.name();
  report(name + " uniform", random);
  report(name + " at grasps, empty hand", near_free);
  report(name + " at grasps, holding", near_held);
  for (const Counts* c : {&random, &near_free, &near_held}) {
    EXPECT_EQ(c->missed, 0) << name << ": first missed collision " << c->first_missed;
    // Both kinds of configurations contain collisions and free ones: the test can fail.
    EXPECT_GT(c->validator_collisions, 0) << name;
    EXPECT_LT(c->validator_collisions, c->configurations) << name;
    // Extra collisions: few beyond those of the planner's exact scene (which holds the object at
    // full size, raised, where the validator shrinks it: 30-40 % of the free configurations
    // holding one in a stack).
    EXPECT_LT(c->falsePositiveShare() - c->exactFalsePositiveShare(), 0.1) << name;
  }
}

TEST(CapsuleScene, ConservativeOnTheFamiliesScenes) {
  for (const std::string& family : problemFamilies())
    for (const std::uint64_t seed : {1, 2})
      expectConservative(generate(family, seed), seed, 2000, 1000);
}

// URDF arms keep the exact model (CollisionScene's comment says why), the built-in Panda gets
// the capsules.
TEST(CapsuleScene, UrdfArmsFallBackToTheExactModel) {
  for (const char* file : {"swap_panda_like.yaml", "swap_arm6.yaml", "swap_panda.yaml"}) {
    const Problem problem = loadProblem(std::string(SAST_TEST_DATA) + "/" + file);
    Robot robot(problem.robot());
    const CollisionScene scene(problem, robot);
    EXPECT_EQ(scene.model(),
              problem.robot().urdf.empty() ? CollisionModel::Capsules : CollisionModel::Exact)
        << file;
  }
}

}  // namespace
}  // namespace sast
