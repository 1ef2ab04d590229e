// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "sast/core/pose.h"

namespace sast {
namespace {

TEST(Pose, RpyIsFixedAxisXyz) {
  // Roll then pitch then yaw about the fixed axes equals Rz(yaw) * Ry(pitch) * Rx(roll).
  const Pose p = poseFromXyzRpy({1, 2, 3}, {0.1, 0.2, 0.3});
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(p.linear().isApprox(expected, 1e-12));
  EXPECT_EQ(p.translation(), Eigen::Vector3d(1, 2, 3));
}

TEST(Pose, Se3DistanceSumsTranslationAndAngle) {
  const Pose a = poseFromXyzRpy({0, 0, 0}, {0, 0, 0});
  const Pose b = poseFromXyzRpy({3, 4, 0}, {0, 0, 0.5});
  EXPECT_NEAR(se3Distance(a, b), 5.0 + 0.5, 1e-12);
  EXPECT_NEAR(se3Distance(b, a), 5.5, 1e-12);
  EXPECT_NEAR(rotationAngle(a, poseFromXyzRpy({0, 0, 0}, {0, 0, 1e-7})), 1e-7, 1e-15);
}

TEST(Pose, ArrangementDistanceIsSummedPerObject) {
  const Arrangement a{poseFromXyzRpy({0, 0, 0}, {0, 0, 0}), poseFromXyzRpy({1, 0, 0}, {0, 0, 0})};
  const Arrangement b{poseFromXyzRpy({0, 0, 1}, {0, 0, 0}), poseFromXyzRpy({1, 0, 0}, {0.2, 0, 0})};
  EXPECT_NEAR(arrangementDistance(a, b), 1.2, 1e-12);
  EXPECT_TRUE(approxEqual(a, a));
  EXPECT_FALSE(approxEqual(a, b, 1e-3));
}

}  // namespace
}  // namespace sast
