// SPDX-License-Identifier: BSD-3-Clause
// Scenes of boxes and cylinders that the simulator must judge right with any shapes present,
// shared by the simulator's tests and bench/bench_sim (docs/simulator.md): each rests or falls
// in reality, whatever the detector.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sast/core/problem.h"
#include "sast/sim/simulator.h"

namespace sast::test {

constexpr double kCubeSide = 0.05;  ///< m, the 5 cm cube of the paper's families
constexpr double kCanRadius = 0.03, kCanHeight = 0.08;  ///< m, a can of soup

/// A rigid body of a scene: its shape, where it is and its mass.
struct Body {
  Shape shape;
  Pose pose;
  double mass = 0.1;
};

inline Body cube(double x, double y, double z) {
  return {Shape::box(Eigen::Vector3d::Constant(kCubeSide)),
          poseFromXyzRpy({x, y, z}, Eigen::Vector3d::Zero()), 0.1};
}

/// A can standing (axis along z) with its centre at (x, y, z).
inline Body can(double x, double y, double z) {
  return {Shape::cylinder(kCanRadius, kCanHeight),
          poseFromXyzRpy({x, y, z}, Eigen::Vector3d::Zero()), 0.2};
}

/// A table whose top is z = 0 (x 0..1, y -0.6..0.6) and `bodies` as objects b0, b1, ...;
/// start = goal = their poses. `extra` obstacles are added beside the table.
inline Problem scene(const std::string& name, const std::vector<Body>& bodies,
                     const std::vector<Obstacle>& extra = {}) {
  Problem::Data d;
  d.name = name;
  d.robot.model = "panda";
  d.robot.start = std::vector<double>(7, 0.0);
  d.obstacles.push_back({"table", Shape::box({1.0, 1.2, 0.1}),
                         poseFromXyzRpy({0.5, 0, -0.05}, Eigen::Vector3d::Zero())});
  for (const Obstacle& o : extra) d.obstacles.push_back(o);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    d.objects.push_back({"b" + std::to_string(i), bodies[i].shape, bodies[i].mass});
    d.start.push_back(bodies[i].pose);
  }
  d.goal = d.start;
  return Problem(d);
}

/// A scene and what it does in reality.
struct ShapeCase {
  std::string name;
  Problem problem;
  bool rests;  ///< true: every object stays (drift well below the tolerance); false: one falls
  /// A second detector that gets this case right too (docs/simulator.md), if there is one.
  std::optional<CollisionBackend> cross_check = CollisionBackend::Bullet;
};

/// A can lying on its side (axis along x) on a 15° slope that descends along -y: it rolls.
inline Problem canOnSlope() {
  const double tilt = 15.0 * M_PI / 180.0, thick = 0.02;
  const Pose slope = poseFromXyzRpy({0.5, 0, 0.1}, {tilt, 0, 0});
  const Eigen::Vector3d normal = slope.linear() * Eigen::Vector3d::UnitZ();
  Pose at = slope;
  at.translation() += normal * (thick / 2 + kCanRadius);
  at.linear() = slope.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  return scene("can on its side on a slope", {{Shape::cylinder(kCanRadius, kCanHeight), at, 0.2}},
               {{"slope", Shape::box({0.3, 0.3, thick}), slope}});
}

/// The cases of issue 11: stacks of cans and cubes that rest, overhangs that fall. "60 % over
/// an edge": 60 % of the upper object's width lies beyond its support's edge, so its centre of
/// mass is a tenth of its width beyond it.
inline std::vector<ShapeCase> shapeCases() {
  const double x = 0.5, y = 0, h = kCanHeight, s = kCubeSide;
  return {
      {"can alone", scene("can alone", {can(x, y, h / 2)}), true},
      {"can on can", scene("can on can", {can(x, y, h / 2), can(x, y, 1.5 * h)}), true},
      {"3-can tower",
       scene("3-can tower", {can(x, y, h / 2), can(x, y, 1.5 * h), can(x, y, 2.5 * h)}), true},
      {"cube on can", scene("cube on can", {can(x, y, h / 2), cube(x, y, h + s / 2)}), true},
      // Bullet lets the can fall off (0.25 m), FCL lets it slide (17 mm): no second opinion.
      {"can on cube", scene("can on cube", {cube(x, y, s / 2), can(x, y, s + h / 2)}), true,
       std::nullopt},
      {"can on its side on a slope", canOnSlope(), false},
      {"can 60% over a cube's edge",
       scene("can over an edge",
             {cube(x, y, s / 2), can(x + s / 2 + 0.2 * kCanRadius, y, s + h / 2)}),
       false},
      {"cube 60% over a can's rim",
       scene("cube over a rim", {can(x, y, h / 2), cube(x + kCanRadius + 0.1 * s, y, h + s / 2)}),
       false},
  };
}

/// Six objects stacked: cube, can, cube, can, cube, can (with_cylinders) or six cubes.
inline Problem stackOfSix(bool with_cylinders) {
  std::vector<Body> bodies;
  double z = 0;
  for (int i = 0; i < 6; ++i) {
    const bool is_can = with_cylinders && i % 2 == 1;
    const double height = is_can ? kCanHeight : kCubeSide;
    bodies.push_back(is_can ? can(0.5, 0, z + height / 2) : cube(0.5, 0, z + height / 2));
    z += height;
  }
  return scene(with_cylinders ? "3 cubes and 3 cans" : "6 cubes", bodies);
}

}  // namespace sast::test
