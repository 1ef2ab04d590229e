// SPDX-License-Identifier: BSD-3-Clause
// The straight segments of TRANSIT (approach, retreat) and TRANSFER (lift, descent) on the real
// Panda, DART and OMPL.
#include <gtest/gtest.h>

#include <cmath>

#include "scenes.h"

namespace sast {
namespace {

using test::cubeAt;
using test::cubeProblem;

// Waypoints of a straight segment of distance d: ceil(d / straight_step) steps.
std::size_t segmentSteps(double distance, const MotionParams& params) {
  return static_cast<std::size_t>(std::ceil(distance / params.straight_step - 1e-9));
}

// Every state of `path` from waypoint `first` to `last`, at ten per segment, has its TCP within
// `tol` of the line from `a` to `b` (positions) and of a's orientation; the waypoints move
// monotonically from a to b, ending exactly there.
void expectStraight(MotionPlanner& planner, const JointPath& path, std::size_t first,
                    std::size_t last, const Pose& a, const Pose& b, double tol) {
  const Eigen::Vector3d u = (b.translation() - a.translation()).normalized();
  double along = -1;
  for (std::size_t k = first; k <= last; ++k) {
    const Pose tcp = planner.robot().tcpPose(path[k]);
    const double s = (tcp.translation() - a.translation()).dot(u);
    EXPECT_GT(s, along) << "waypoint " << k << " goes back";
    along = s;
    for (int i = 0; k < last && i < 10; ++i) {
      const Pose t = planner.robot().tcpPose(path[k] + (path[k + 1] - path[k]) * i / 10.0);
      const Eigen::Vector3d d = t.translation() - a.translation();
      EXPECT_LT((d - d.dot(u) * u).norm(), tol) << "waypoint " << k << " + " << i << "/10";
      EXPECT_LT(Eigen::AngleAxisd(t.linear() * a.linear().transpose()).angle(), tol);
    }
  }
  EXPECT_TRUE(approxEqual(planner.robot().tcpPose(path[first]), a, 1e-6));
  EXPECT_TRUE(approxEqual(planner.robot().tcpPose(path[last]), b, 1e-6));
}

// Every state along the path, at a tenth of the planning resolution, is free in the scene as
// last set, and no joint moves more than waypoint_step between waypoints.
void expectFree(MotionPlanner& planner, const JointPath& path) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const JointVector d = path[k] - path[k - 1];
    EXPECT_LE(d.cwiseAbs().maxCoeff(), planner.params().waypoint_step + 1e-12);
    const int n =
        static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() * 10 / planner.params().resolution));
    std::string why;
    for (int i = 0; i <= n; ++i)
      ASSERT_TRUE(planner.scene().valid(path[k - 1] + d * i / std::max(n, 1), &why)) << why;
  }
}

Pose shifted(const Pose& p, const Eigen::Vector3d& by) {
  Pose out = p;
  out.translation() += by;
  return out;
}

// c0 on the table to be moved, c1 and a 2-stack c2, c3 around it.
std::vector<Pose> scene() {
  return {cubeAt(0.45, -0.2), cubeAt(0.45, 0.2), cubeAt(0.6, 0.0), cubeAt(0.6, 0.0, 1)};
}

TEST(StraightSegments, TransitApproachesTheGraspAndRetreatsFromThePlaceAlongTheApproachAxis) {
  const std::vector<Pose> cur = scene();
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p, test::generous());
  const MotionParams& params = planner.params();
  std::mt19937_64 rng(22);
  MotionFailure why;
  const auto confs = planner.sampleGraspConfs(cur, 0, cubeAt(0.45, 0.0), rng, &why);
  ASSERT_TRUE(confs) << why.reason;

  // From the ready configuration (not a grasp: no retreat) to the pick.
  const JointVector start = test::startOf(p);
  const auto transit = planner.transit(cur, start, confs->pick, &why);
  ASSERT_TRUE(transit) << why.reason;
  expectFree(planner, *transit);
  const std::size_t n = segmentSteps(params.approach_distance, params);
  ASSERT_GT(transit->size(), n + 1);
  const Pose grasp_tcp = planner.robot().tcpPose(confs->pick);
  const Pose pre_grasp = shifted(grasp_tcp, -params.approach_distance * grasp_tcp.linear().col(2));
  expectStraight(planner, *transit, transit->size() - 1 - n, transit->size() - 1, pre_grasp,
                 grasp_tcp, params.straight_tolerance);
  EXPECT_TRUE(transit->front().isApprox(start));

  // After the place, to c1's pick: a retreat from the place, an approach to the pick.
  std::vector<Pose> placed = cur;
  placed[0] = cubeAt(0.45, 0.0);
  const auto next = planner.sampleGraspConfs(placed, 1, cubeAt(0.45, -0.2), rng, &why);
  ASSERT_TRUE(next) << why.reason;
  const auto between = planner.transit(placed, confs->place, next->pick, &why);
  ASSERT_TRUE(between) << why.reason;
  expectFree(planner, *between);
  ASSERT_GT(between->size(), 2 * n + 1);
  const Pose place_tcp = planner.robot().tcpPose(confs->place);
  expectStraight(planner, *between, 0, n, place_tcp,
                 shifted(place_tcp, -params.approach_distance * place_tcp.linear().col(2)),
                 params.straight_tolerance);
  const Pose pick_tcp = planner.robot().tcpPose(next->pick);
  expectStraight(planner, *between, between->size() - 1 - n, between->size() - 1,
                 shifted(pick_tcp, -params.approach_distance * pick_tcp.linear().col(2)), pick_tcp,
                 params.straight_tolerance);
}

// Lift and descent of cube `o` to `target` with a side or a top grasp (the first of
// Robot::grasps with collision-free IK solutions at both ends): the cube rises lift_distance
// straight up, orientation kept, and comes straight down onto its target.
void expectLiftAndDescent(int o, const Pose& target, bool side_grasp) {
  const std::vector<Pose> cur = scene();
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p, test::generous());
  const MotionParams& params = planner.params();
  std::mt19937_64 rng(22);
  std::optional<GraspConfs> confs;
  planner.scene().setArrangement(cur);
  for (const Pose& grasp : planner.robot().grasps(p.objects()[static_cast<std::size_t>(o)].shape)) {
    // The approach axis (TCP z) horizontal for a side grasp, down for a top grasp.
    const double z = (cur[static_cast<std::size_t>(o)] * grasp).linear()(2, 2);
    if (!(side_grasp ? std::abs(z) < 1e-6 : z < -1 + 1e-6)) continue;
    planner.scene().setHeld(o, grasp);
    const auto pick = test::validIk(planner, cur[static_cast<std::size_t>(o)] * grasp, rng);
    const auto place = test::validIk(planner, target * grasp, rng);
    if (pick && place) {
      confs = GraspConfs{grasp, *pick, *place};
      break;
    }
  }
  ASSERT_TRUE(confs) << "no " << (side_grasp ? "side" : "top") << " grasp found";

  MotionFailure why;
  const auto transfer = planner.transfer(cur, o, confs->grasp, confs->pick, confs->place, &why);
  ASSERT_TRUE(transfer) << why.reason;
  expectFree(planner, *transfer);
  const std::size_t n = segmentSteps(params.lift_distance, params);
  ASSERT_GT(transfer->size(), 2 * n + 1);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * params.lift_distance;
  const auto held = [&](const JointVector& q) {
    return planner.robot().tcpPose(q) * confs->grasp.inverse();
  };
  EXPECT_TRUE(
      approxEqual(held((*transfer)[n]), shifted(cur[static_cast<std::size_t>(o)], up), 1e-6));
  EXPECT_TRUE(approxEqual(held((*transfer)[transfer->size() - 1 - n]), shifted(target, up), 1e-6));
  const Pose pick_tcp = planner.robot().tcpPose(confs->pick);
  const Pose place_tcp = planner.robot().tcpPose(confs->place);
  expectStraight(planner, *transfer, 0, n, pick_tcp, shifted(pick_tcp, up),
                 params.straight_tolerance);
  expectStraight(planner, *transfer, transfer->size() - 1 - n, transfer->size() - 1,
                 shifted(place_tcp, up), place_tcp, params.straight_tolerance);
}

TEST(StraightSegments, TopGraspLiftsTheCubeStraightUpAndLowersItOntoTheStack) {
  expectLiftAndDescent(0, cubeAt(0.6, 0.0, 2), false);
}

// Side grasps reach cubes above the table only (the lower finger would be in it).
TEST(StraightSegments, SideGraspLiftsTheCubeStraightUpToo) {
  expectLiftAndDescent(3, cubeAt(0.45, 0.2, 1), true);
}

// Whatever SampleGraspConfs returns, the motions that execute it have their straight segments:
// the approach and the lift at the pick, the descent and the retreat at the place.
TEST(StraightSegments, SampledGraspConfigurationsAreExecutable) {
  const std::vector<Pose> cur = scene();
  const Problem p = cubeProblem(cur);
  MotionPlanner planner(p, test::generous());
  std::mt19937_64 rng(24);
  const std::vector<std::pair<int, Pose>> moves{{0, cubeAt(0.45, 0.2, 1)}, {0, cubeAt(0.6, 0.0, 2)},
                                                {3, cubeAt(0.45, 0.2, 1)}, {3, cubeAt(0.35, -0.3)},
                                                {1, cubeAt(0.7, 0.25)},    {3, cubeAt(0.6, 0.3)}};
  int sampled = 0;
  for (const auto& [o, target] : moves)
    for (int k = 0; k < 3; ++k) {
      MotionFailure why;
      const auto confs = planner.sampleGraspConfs(cur, o, target, rng, &why);
      if (!confs) continue;
      ++sampled;
      std::vector<Pose> next = cur;
      next[static_cast<std::size_t>(o)] = target;
      const auto transit = planner.transit(cur, test::startOf(p), confs->pick, &why);
      EXPECT_TRUE(transit || why.status != MotionStatus::StraightInfeasible) << why.reason;
      const auto transfer = planner.transfer(cur, o, confs->grasp, confs->pick, confs->place, &why);
      EXPECT_TRUE(transfer || why.status != MotionStatus::StraightInfeasible) << why.reason;
      const auto away = planner.transit(next, confs->place, test::startOf(p), &why);
      EXPECT_TRUE(away || why.status != MotionStatus::StraightInfeasible) << why.reason;
    }
  EXPECT_GE(sampled, 12);
}

TEST(StraightSegments, PlateAboveTheCubeBlocksTheLift) {
  // A fixed 7 cm plate 1.5 cm above c3, on top of the 2-stack: a side grasp reaches c3, but c3
  // cannot rise.
  Problem::Data d = cubeProblem(scene()).data();
  d.obstacles.push_back({"plate", Shape::box({0.07, 0.07, 0.01}), test::at(0.6, 0.0, 0.12)});
  const Problem p(d);
  MotionPlanner planner(p, test::generous());
  std::mt19937_64 rng(23);
  MotionFailure why;
  // Without the lift, a side grasp slides the cube out from under the plate.
  MotionParams no_lift = test::generous();
  no_lift.lift_distance = 0;
  MotionPlanner sliding(p, no_lift);
  const auto confs = sliding.sampleGraspConfs(p.start(), 3, cubeAt(0.45, 0.2, 1), rng, &why);
  ASSERT_TRUE(confs) << why.reason;
  EXPECT_TRUE(sliding.transfer(p.start(), 3, confs->grasp, confs->pick, confs->place, &why))
      << why.reason;
  // With it, TRANSFER fails on the lift, and SampleGraspConfs, which checks the lift, returns no
  // such grasp configurations at all.
  EXPECT_FALSE(planner.transfer(p.start(), 3, confs->grasp, confs->pick, confs->place, &why));
  EXPECT_EQ(why.status, MotionStatus::StraightInfeasible) << why.reason;
  EXPECT_NE(why.reason.find("lift collides"), std::string::npos) << why.reason;
  EXPECT_NE(why.reason.find("plate"), std::string::npos) << why.reason;
  EXPECT_FALSE(planner.sampleGraspConfs(p.start(), 3, cubeAt(0.45, 0.2, 1), rng, &why));
  EXPECT_EQ(why.status, MotionStatus::StraightInfeasible) << why.reason;
}

}  // namespace
}  // namespace sast
