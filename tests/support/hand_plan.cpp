// SPDX-License-Identifier: BSD-3-Clause
#include "hand_plan.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sast::test {

JointPath densify(const std::vector<JointVector>& via, double max_step) {
  JointPath path{via.front()};
  for (std::size_t i = 1; i < via.size(); ++i) {
    const JointVector& a = via[i - 1];
    const JointVector& b = via[i];
    const int n =
        std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / max_step)));
    for (int s = 1; s <= n; ++s) path.push_back(a + (b - a) * (static_cast<double>(s) / n));
  }
  return path;
}

JointVector ikNear(Robot& robot, const Pose& tcp, const JointVector& near, std::mt19937_64& rng) {
  const std::vector<JointVector> solutions = robot.inverseKinematics(tcp, rng, 16);
  EXPECT_FALSE(solutions.empty()) << "no IK for TCP at " << tcp.translation().transpose();
  if (solutions.empty()) return near;
  const JointVector* best = &solutions[0];
  for (const JointVector& q : solutions)
    if ((q - near).cwiseAbs().maxCoeff() < (*best - near).cwiseAbs().maxCoeff()) best = &q;
  return *best;
}

Pose topDownGrasp(const Robot& robot, const Shape& shape) {
  for (const Pose& g : robot.grasps(shape))
    if (g.linear().col(2).z() < -0.999) return g;
  ADD_FAILURE() << "no top-down grasp";
  return Pose::Identity();
}

Pose raised(const Pose& pose, double dz) {
  Pose p = pose;
  p.translation().z() += dz;
  return p;
}

Plan handPlan(const Problem& problem, const std::vector<Arrangement>& arrangements,
              double clearance, double max_step) {
  Robot robot(problem.robot());
  std::mt19937_64 rng(1);
  Plan plan;
  plan.problem = problem.name();
  plan.solved = true;
  plan.joint_names = robot.jointNames();
  plan.arrangements = arrangements;
  JointVector q =
      Eigen::Map<const Eigen::VectorXd>(problem.robot().start.data(), problem.robot().start.size());
  std::vector<JointVector> retreat;  // back up above the last place
  for (std::size_t k = 0; k + 1 < arrangements.size(); ++k) {
    int o = 0;
    while (approxEqual(arrangements[k][o], arrangements[k + 1][o], 1e-9)) ++o;
    PlanStep step;
    step.object = o;
    step.grasp = topDownGrasp(robot, problem.objects()[o].shape);
    const Pose pick = arrangements[k][o] * step.grasp;
    const Pose place = arrangements[k + 1][o] * step.grasp;
    const JointVector above_pick = ikNear(robot, raised(pick, clearance), q, rng);
    const JointVector q_pick = ikNear(robot, pick, above_pick, rng);
    const JointVector above_place = ikNear(robot, raised(place, clearance), above_pick, rng);
    const JointVector q_place = ikNear(robot, place, above_place, rng);
    std::vector<JointVector> via{q};
    via.insert(via.end(), retreat.begin(), retreat.end());
    via.insert(via.end(), {above_pick, q_pick});
    step.transit = densify(via, max_step);
    step.transfer = densify({q_pick, above_pick, above_place, q_place}, max_step);
    q = q_place;
    retreat = {above_place};
    plan.steps.push_back(step);
  }
  plan.stats.length = plan.stats.raw_length = static_cast<int>(plan.steps.size());
  return plan;
}

}  // namespace sast::test
