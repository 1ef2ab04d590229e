// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "sast/core/symmetry.h"

namespace sast {
namespace {

Pose at(double roll, double pitch, double yaw) {
  return poseFromXyzRpy({0.5, 0, 0.025}, {roll, pitch, yaw});
}

TEST(Symmetry, GroupsAreRotationsWithTheIdentityFirst) {
  EXPECT_EQ(symmetryRotations(Symmetry::None).size(), 1u);
  EXPECT_EQ(symmetryRotations(Symmetry::Box).size(), 4u);
  EXPECT_EQ(symmetryRotations(Symmetry::Cube).size(), 24u);
  for (Symmetry s : {Symmetry::None, Symmetry::Box, Symmetry::Cube}) {
    const auto& r = symmetryRotations(s);
    EXPECT_TRUE(r.front().isIdentity());
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_NEAR(r[i].determinant(), 1.0, 1e-12);
      EXPECT_TRUE((r[i] * r[i].transpose()).isIdentity(1e-12));
      for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(r[i].isApprox(r[j]));
    }
  }
}

TEST(Symmetry, TurnsTheObjectMakesTheSamePose) {
  const Pose a = at(0, 0, 0.3);
  const Pose quarter = at(0, 0, 0.3 + M_PI / 2);  // a cube turned a quarter about the vertical
  const Pose on_side = at(M_PI / 2, 0, 0.3);      // ... and onto another face
  EXPECT_NEAR(rotationAngle(Symmetry::None, a, quarter), M_PI / 2, 1e-12);
  EXPECT_NEAR(rotationAngle(Symmetry::Cube, a, quarter), 0, 1e-9);
  EXPECT_NEAR(rotationAngle(Symmetry::Cube, a, on_side), 0, 1e-9);
  EXPECT_TRUE(approxEqual(Symmetry::Cube, a, on_side, 1e-9));
  // A box (three different sides) looks the same only turned by half a turn.
  EXPECT_NEAR(rotationAngle(Symmetry::Box, a, quarter), M_PI / 2, 1e-12);
  EXPECT_NEAR(rotationAngle(Symmetry::Box, a, at(0, 0, 0.3 + M_PI)), 0, 1e-9);
  // The turn found makes b's frame that of a.
  const Pose b = turned(on_side, nearestSymmetry(Symmetry::Cube, a, on_side));
  EXPECT_TRUE(b.isApprox(a, 1e-9));
  // Distances: a small extra turn is all that is left.
  const Pose near = at(0, 0, 0.3 + M_PI / 2 + 0.1);
  EXPECT_NEAR(se3Distance(Symmetry::Cube, a, near), 0.1, 1e-9);
  EXPECT_NEAR(arrangementDistance({Symmetry::Cube, Symmetry::None}, {a, a}, {near, near}),
              0.1 + M_PI / 2 + 0.1, 1e-9);
  EXPECT_TRUE(approxEqual({Symmetry::Cube}, Arrangement{a}, Arrangement{quarter}, 1e-9));
  EXPECT_FALSE(approxEqual({Symmetry::None}, Arrangement{a}, Arrangement{quarter}, 1e-9));
}

}  // namespace
}  // namespace sast
