// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <random>

#include "sast/planner/sampler.h"
#include "sast/planner/tree.h"

namespace sast {
namespace {

Arrangement randomArrangement(std::size_t objects, std::mt19937_64& rng) {
  Arrangement a(objects);
  for (Pose& p : a) p = uniformPose(Workspace{}, rng);
  return a;
}

TEST(ArrangementTree, GnatNearestAgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  ArrangementTree tree(randomArrangement(4, rng), std::nullopt);
  // Enough vertices for GNAT to split into several levels (50 points per leaf).
  for (int i = 1; i < 600; ++i) {
    std::uniform_int_distribution<int> parent(0, i - 1);
    tree.add(randomArrangement(4, rng), parent(rng), TreeEdge{});
  }
  for (int q = 0; q < 200; ++q) {
    const Arrangement query = randomArrangement(4, rng);
    int best = 0;
    for (int i = 1; i < static_cast<int>(tree.size()); ++i) {
      if (arrangementDistance(tree[i].arrangement, query) <
          arrangementDistance(tree[best].arrangement, query)) {
        best = i;
      }
    }
    EXPECT_EQ(tree.nearest(query), best) << "query " << q;
  }
}

TEST(ArrangementTree, PrecedingConfIsTheRootsOrTheEdgesPlaceConfiguration) {
  std::mt19937_64 rng(3);
  const JointVector q0 = JointVector::Constant(7, 0.1);
  ArrangementTree start(randomArrangement(2, rng), q0);
  ArrangementTree goal(randomArrangement(2, rng), std::nullopt);
  TreeEdge edge;
  edge.object = 1;
  edge.pick = JointVector::Constant(7, 0.2);
  edge.place = JointVector::Constant(7, 0.3);
  const int child = start.add(randomArrangement(2, rng), 0, edge);
  const int grandchild = start.add(randomArrangement(2, rng), child, edge);
  goal.add(randomArrangement(2, rng), 0, edge);

  ASSERT_TRUE(start.precedingConf(0).has_value());
  EXPECT_EQ(*start.precedingConf(0), q0);
  EXPECT_EQ(*start.precedingConf(child), edge.place);
  EXPECT_FALSE(goal.precedingConf(0).has_value());
  EXPECT_EQ(*goal.precedingConf(1), edge.place);
  EXPECT_EQ(start.pathToRoot(grandchild), (std::vector<int>{grandchild, child, 0}));
  EXPECT_EQ(start[grandchild].stable_without, (std::vector<signed char>{-1, -1}));
}

TEST(UniformPose, StaysInTheWorkspaceAndCoversRotations) {
  std::mt19937_64 rng(11);
  const Workspace ws;
  Eigen::Vector3d mean_axis = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Pose p = uniformPose(ws, rng);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.translation()[k], ws.min[k]);
      EXPECT_LE(p.translation()[k], ws.max[k]);
    }
    EXPECT_NEAR(p.linear().determinant(), 1.0, 1e-9);
    mean_axis += p.linear().col(2);
  }
  // A uniform rotation sends the z axis uniformly over the sphere: mean 0, standard error of
  // each component 1/sqrt(3n) ~ 0.009.
  EXPECT_LT((mean_axis / n).norm(), 0.05);
}

}  // namespace
}  // namespace sast
