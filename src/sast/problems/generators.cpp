// SPDX-License-Identifier: BSD-3-Clause
#include "sast/problems/generators.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "sast/core/error.h"

namespace sast {
namespace {

// Every length is in metres; docs/problems.md describes the same numbers.
constexpr int kCubes = 6;
constexpr double kCube = 0.05;     // cube edge
constexpr double kCubeMass = 0.1;  // kg
constexpr double kGap = 0.003;     // between horizontal neighbours in a pyramid row
constexpr double kPitch = kCube + kGap;
constexpr double kCentreXMin = 0.45;  // structure centre (x, y) is uniform in this rectangle
constexpr double kCentreXMax = 0.60;
constexpr double kCentreYMin = -0.15;
constexpr double kCentreYMax = 0.15;
constexpr double kWorkspaceHalfX = 0.15;  // workspace: centre +- these, z in [0, top]
constexpr double kWorkspaceHalfY = 0.20;
constexpr double kWorkspaceTop = 0.35;
constexpr double kClearance = 0.02;     // tiles and bumps keep this far from any cube's footprint
constexpr double kSpacing = 0.01;       // tiles (bumps) keep this far from each other
constexpr int kPlacementAttempts = 50;  // rejection-sampling tries per tile or bump

/// std::mt19937_64 is specified exactly by the standard, its distributions are not: these are
/// implemented here so that a seed gives the same numbers with every standard library.
class PortableRng {
 public:
  explicit PortableRng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * unit;
  }

  /// Uniform integer in [lo, hi], unbiased (rejection of the incomplete last block).
  int uniformInt(int lo, int hi) {
    const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % range;
    std::uint64_t x;
    do {
      x = engine_();
    } while (x >= limit);
    return lo + static_cast<int>(x % range);
  }

  bool coin() { return uniformInt(0, 1) == 1; }

 private:
  std::mt19937_64 engine_;
};

/// An axis-aligned rectangle in the table plane.
struct Rect {
  Eigen::Vector2d min, max;
};

/// Gap between two rectangles (0 when they touch or overlap).
double gap(const Rect& a, const Rect& b) {
  const Eigen::Vector2d d =
      (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(Eigen::Vector2d::Zero());
  return d.norm();
}

/// Distance from a point to a rectangle (0 inside).
double distance(const Eigen::Vector2d& p, const Rect& r) {
  return (r.min - p).cwiseMax(p - r.max).cwiseMax(Eigen::Vector2d::Zero()).norm();
}

/// Yaw of 45 degrees, written with square roots only (exactly rounded everywhere, unlike cos).
Eigen::Matrix3d yaw45() {
  const double s = std::sqrt(0.5);
  Eigen::Matrix3d r;
  r << s, -s, 0, s, s, 0, 0, 0, 1;
  return r;
}

Pose makePose(const Eigen::Vector3d& xyz, const Eigen::Matrix3d& rotation) {
  Pose p = Pose::Identity();
  p.linear() = rotation;
  p.translation() = xyz;
  return p;
}

/// Centre height of a cube at `level` (0 = on the table top at z = 0).
double levelZ(int level) { return kCube / 2 + kCube * level; }

/// A stack of all cubes at (x, y); `order[k]` is the cube at level k.
Arrangement stack(const Eigen::Vector2d& centre, const std::array<int, kCubes>& order) {
  Arrangement a(kCubes);
  for (int level = 0; level < kCubes; ++level)
    a[order[level]] =
        makePose({centre.x(), centre.y(), levelZ(level)}, Eigen::Matrix3d::Identity());
  return a;
}

/// A 3-2-1 pyramid in the vertical plane through `centre` along the unit vector `row`, cube i in
/// slot i: 0 bottom centre (at `centre`), 1 bottom at -row, 2 bottom at +row, 3 middle at
/// -row/2, 4 middle at +row/2, 5 top. Every cube is rotated by `rotation`.
Arrangement pyramid(const Eigen::Vector2d& centre, const Eigen::Vector2d& row,
                    const Eigen::Matrix3d& rotation) {
  constexpr std::array<double, kCubes> offset{0, -1, 1, -0.5, 0.5, 0};
  constexpr std::array<int, kCubes> level{0, 0, 0, 1, 1, 2};
  Arrangement a(kCubes);
  for (int i = 0; i < kCubes; ++i) {
    const Eigen::Vector2d xy = centre + offset[i] * kPitch * row;
    a[i] = makePose({xy.x(), xy.y(), levelZ(level[i])}, rotation);
  }
  return a;
}

/// Footprints (axis-aligned bounds of each cube's shadow on the table) of the given arrangements.
std::vector<Rect> footprints(const std::vector<const Arrangement*>& arrangements) {
  std::vector<Rect> out;
  for (const Arrangement* a : arrangements) {
    for (const Pose& p : *a) {
      const Eigen::Vector2d half =
          (p.linear().topLeftCorner<2, 2>().cwiseAbs() * Eigen::Vector2d::Constant(kCube / 2));
      const Eigen::Vector2d c = p.translation().head<2>();
      out.push_back({c - half, c + half});
    }
  }
  return out;
}

/// What every family shares: robot, table, `cubes` cubes, the workspace around `centre`.
Problem::Data baseProblem(const std::string& family, std::uint64_t seed,
                          const Eigen::Vector2d& centre, int cubes = kCubes) {
  Problem::Data d;
  d.name = family + "-seed" + std::to_string(seed);
  d.robot.model = "panda";
  d.robot.start = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
  d.workspace.min = {centre.x() - kWorkspaceHalfX, centre.y() - kWorkspaceHalfY, 0.0};
  d.workspace.max = {centre.x() + kWorkspaceHalfX, centre.y() + kWorkspaceHalfY, kWorkspaceTop};
  // Table top at z = 0, x in [0.2, 1.0] (clear of the robot base), y in [-0.5, 0.5].
  d.obstacles.push_back({"table", Shape::box({0.8, 1.0, 0.1}),
                         makePose({0.6, 0.0, -0.05}, Eigen::Matrix3d::Identity())});
  // Plain cubes: every face looks alike (Symmetry::Cube).
  for (int i = 0; i < cubes; ++i)
    d.objects.push_back({"c" + std::to_string(i), Shape::box(Eigen::Vector3d::Constant(kCube)),
                         kCubeMass, Symmetry::Cube});
  return d;
}

Eigen::Vector2d randomCentre(PortableRng& rng) {
  const double x = rng.uniform(kCentreXMin, kCentreXMax);
  const double y = rng.uniform(kCentreYMin, kCentreYMax);
  return {x, y};
}

/// The rectangle of the table the obstacles cover: the workspace's xy bounds.
Rect obstacleArea(const Problem::Data& d) {
  return {d.workspace.min.head<2>(), d.workspace.max.head<2>()};
}

/// Random tiles: thin boxes standing on the table, clear of the cubes and of each other.
void addTiles(Problem::Data& d, PortableRng& rng) {
  const std::vector<Rect> keepOut = footprints({&d.start, &d.goal});
  const Rect area = obstacleArea(d);
  std::vector<Rect> placed;
  const int count = rng.uniformInt(6, 10);
  for (int t = 0; t < count; ++t) {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const double sx = rng.uniform(0.04, 0.12);
      const double sy = rng.uniform(0.04, 0.12);
      const double height = rng.uniform(0.005, 0.025);
      const double x = rng.uniform(area.min.x() + sx / 2, area.max.x() - sx / 2);
      const double y = rng.uniform(area.min.y() + sy / 2, area.max.y() - sy / 2);
      const Rect r{{x - sx / 2, y - sy / 2}, {x + sx / 2, y + sy / 2}};
      bool clear = true;
      for (const Rect& k : keepOut) clear = clear && gap(r, k) >= kClearance;
      for (const Rect& k : placed) clear = clear && gap(r, k) >= kSpacing;
      if (!clear) continue;
      placed.push_back(r);
      d.obstacles.push_back({"tile" + std::to_string(placed.size() - 1),
                             Shape::box({sx, sy, height}),
                             makePose({x, y, height / 2}, Eigen::Matrix3d::Identity())});
      break;
    }
  }
}

/// Random bumps: half-buried spheres and upright square posts, clear of the cubes and each other.
/// Posts rather than cylinders: DART's own collision detector handles boxes and spheres, and with
/// a cylinder in the world the simulator falls back to FCL, whose contacts with cylinders keep
/// cubes rocking (SampleArrangement took over 10 s a round, docs/problems.md).
void addBumps(Problem::Data& d, PortableRng& rng) {
  const std::vector<Rect> keepOut = footprints({&d.start, &d.goal});
  const Rect area = obstacleArea(d);
  std::vector<std::pair<Eigen::Vector2d, double>> placed;  // centre, radius of the footprint
  const int count = rng.uniformInt(10, 16);
  for (int b = 0; b < count; ++b) {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const bool sphere = rng.coin();
      const double half = sphere ? rng.uniform(0.01, 0.02) : rng.uniform(0.008, 0.015);
      const double height = sphere ? half : rng.uniform(0.01, 0.03);
      const double yaw = sphere ? 0.0 : rng.uniform(0.0, M_PI / 2);
      const double radius = sphere ? half : half * std::sqrt(2.0);  // circumscribes a post
      const Eigen::Vector2d c{rng.uniform(area.min.x() + radius, area.max.x() - radius),
                              rng.uniform(area.min.y() + radius, area.max.y() - radius)};
      bool clear = true;
      for (const Rect& k : keepOut) clear = clear && distance(c, k) >= radius + kClearance;
      for (const auto& [pc, pr] : placed)
        clear = clear && (c - pc).norm() >= radius + pr + kSpacing;
      if (!clear) continue;
      placed.emplace_back(c, radius);
      const std::string name = "bump" + std::to_string(placed.size() - 1);
      // A sphere's centre is on the table top (a hemisphere shows); a post stands on it.
      const Eigen::Matrix3d rotation =
          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      d.obstacles.push_back(
          {name, sphere ? Shape::sphere(half) : Shape::box({2 * half, 2 * half, height}),
           makePose({c.x(), c.y(), sphere ? 0.0 : height / 2}, rotation)});
      break;
    }
  }
}

// Ordinary objects (docs/problems.md): a plank, cans, a tray.
const Eigen::Vector3d kPlank{0.05, 0.16, 0.03};  // lying flat, its long side along y
constexpr double kPlankMass = 0.15;
constexpr double kCanRadius = 0.03;
constexpr double kCanHeight = 0.08;
constexpr double kCanMass = 0.15;
const Eigen::Vector3d kTray{0.07, 0.20, 0.02};  // its short side (across the fingers) along x
constexpr double kTrayMass = 0.2;
constexpr double kTrayShift = 0.12;  // along y, towards y = 0

Pose at(double x, double y, double z) { return makePose({x, y, z}, Eigen::Matrix3d::Identity()); }

Object cube(const std::string& name) {
  return {name, Shape::box(Eigen::Vector3d::Constant(kCube)), kCubeMass};
}

Object can(const std::string& name) {
  return {name, Shape::cylinder(kCanRadius, kCanHeight), kCanMass};
}

/// The table, robot and workspace of every family around a random centre (drawn first, into
/// `centre`), with `objects` instead of the six cubes.
Problem::Data ordinaryProblem(const std::string& family, std::uint64_t seed,
                              std::vector<Object> objects, Eigen::Vector2d& centre) {
  PortableRng rng(seed);
  centre = randomCentre(rng);
  Problem::Data d = baseProblem(family, seed, centre);
  d.objects = std::move(objects);
  return d;
}

// Stacks (docs/problems.md): N cubes in stacks of three on a grid, each reversed in place.
constexpr double kStackPitch = 0.15;    // between neighbouring stacks' axes, along x and y
constexpr int kStacksPerRow = 3;        // along y; rows follow each other along x
constexpr double kStacksJitter = 0.03;  // the grid's centre: (0.51, 0) +- this in x and y
constexpr double kStacksMargin = 0.10;  // workspace beyond the outer stacks' axes
constexpr double kStacksCentreX = 0.51;

/// The sizes of the stacks of `objects` cubes: threes, and twos where three does not divide
/// (a single cube would have nothing to reverse).
std::vector<int> stackSizes(int objects) {
  std::vector<int> sizes(static_cast<std::size_t>(objects / 3), 3);
  if (objects % 3 == 2) sizes.push_back(2);
  if (objects % 3 == 1) {  // 3 + 1 = 2 + 2
    sizes.back() = 2;
    sizes.push_back(2);
  }
  return sizes;
}

}  // namespace

const std::vector<std::string>& problemFamilies() {
  static const std::vector<std::string> families{"reverse", "transform", "rotate", "plank",
                                                 "cans",    "tray",      "stacks"};
  return families;
}

std::string problemFamilyList() {
  std::string list;
  for (const std::string& f : problemFamilies()) list += (list.empty() ? "" : ", ") + f;
  return list;
}

Problem generateReverse(std::uint64_t seed) {
  PortableRng rng(seed);
  const Eigen::Vector2d centre = randomCentre(rng);
  Problem::Data d = baseProblem("reverse", seed, centre);
  d.start = stack(centre, {0, 1, 2, 3, 4, 5});
  d.goal = stack(centre, {5, 4, 3, 2, 1, 0});
  return Problem(std::move(d));
}

Problem generateTransform(std::uint64_t seed) {
  PortableRng rng(seed);
  const Eigen::Vector2d centre = randomCentre(rng);
  Problem::Data d = baseProblem("transform", seed, centre);
  d.start = stack(centre, {0, 1, 2, 3, 4, 5});
  d.goal = pyramid(centre, Eigen::Vector2d::UnitY(), Eigen::Matrix3d::Identity());
  addTiles(d, rng);
  return Problem(std::move(d));
}

Problem generateRotate(std::uint64_t seed) {
  PortableRng rng(seed);
  const Eigen::Vector2d centre = randomCentre(rng);
  Problem::Data d = baseProblem("rotate", seed, centre);
  // Both pyramids' cubes are yawed by 45 degrees, so that their faces line up with either
  // diagonal: the start row runs along (1, 1), the goal row along (-1, 1).
  const double s = std::sqrt(0.5);
  d.start = pyramid(centre, {s, s}, yaw45());
  d.goal = pyramid(centre, {-s, s}, yaw45());
  addBumps(d, rng);
  return Problem(std::move(d));
}

Problem generatePlank(std::uint64_t seed) {
  Eigen::Vector2d c;
  Problem::Data d = ordinaryProblem(
      "plank", seed, {{"plank", Shape::box(kPlank), kPlankMass}, cube("c0"), cube("c1")}, c);
  // The cubes under the plank's ends (their outer faces flush with them), then on them.
  const double end = kPlank.y() / 2 - kCube / 2;
  constexpr double kShift = 0.10;  // the plank's goal, towards the robot
  d.start = {at(c.x(), c.y(), kCube + kPlank.z() / 2), at(c.x(), c.y() - end, kCube / 2),
             at(c.x(), c.y() + end, kCube / 2)};
  const double x = c.x() - kShift;
  d.goal = {at(x, c.y(), kPlank.z() / 2), at(x, c.y() - end, kPlank.z() + kCube / 2),
            at(x, c.y() + end, kPlank.z() + kCube / 2)};
  return Problem(std::move(d));
}

Problem generateCans(std::uint64_t seed) {
  Eigen::Vector2d c;
  Problem::Data d = ordinaryProblem("cans", seed, {can("can0"), can("can1"), can("can2")}, c);
  const auto level = [&](int k) { return at(c.x(), c.y(), (k + 0.5) * kCanHeight); };
  d.start = {level(0), level(1), level(2)};
  d.goal = {level(2), level(1), level(0)};
  return Problem(std::move(d));
}

Problem generateTray(std::uint64_t seed) {
  Eigen::Vector2d c;
  Problem::Data d = ordinaryProblem(
      "tray", seed, {{"tray", Shape::box(kTray), kTrayMass}, can("can"), cube("cube")}, c);
  const auto carried = [&](double y) {
    return Arrangement{at(c.x(), y, kTray.z() / 2), at(c.x(), y, kTray.z() + kCanHeight / 2),
                       at(c.x(), y, kTray.z() + kCanHeight + kCube / 2)};
  };
  d.start = carried(c.y());
  d.goal = carried(c.y() + (c.y() > 0 ? -kTrayShift : kTrayShift));
  return Problem(std::move(d));
}

Problem generateStacks(std::uint64_t seed, int objects) {
  if (objects < kMinStackObjects || objects > kMaxStackObjects)
    throw InputError(fmt::format("family 'stacks': {} objects: must be in [{}, {}]", objects,
                                 kMinStackObjects, kMaxStackObjects));
  PortableRng rng(seed);
  const Eigen::Vector2d centre{kStacksCentreX + rng.uniform(-kStacksJitter, kStacksJitter),
                               rng.uniform(-kStacksJitter, kStacksJitter)};
  const std::vector<int> sizes = stackSizes(objects);
  const int count = static_cast<int>(sizes.size());
  const int rows = (count + kStacksPerRow - 1) / kStacksPerRow;
  const int columns = std::min(count, kStacksPerRow);
  Problem::Data d = baseProblem(fmt::format("stacks-{}", objects), seed, centre, objects);
  const Eigen::Vector2d half{kStackPitch * (rows - 1) / 2 + kStacksMargin,
                             kStackPitch * (columns - 1) / 2 + kStacksMargin};
  d.workspace.min.head<2>() = centre - half;
  d.workspace.max.head<2>() = centre + half;
  d.start.resize(static_cast<std::size_t>(objects));
  d.goal.resize(static_cast<std::size_t>(objects));
  int first = 0;  // the bottom cube of stack k; its cubes are numbered bottom to top
  for (int k = 0; k < count; ++k) {
    const int row = k / kStacksPerRow, column = k % kStacksPerRow;
    const int in_row = std::min(kStacksPerRow, count - row * kStacksPerRow);
    const Eigen::Vector2d axis =
        centre + kStackPitch * Eigen::Vector2d{row - (rows - 1) / 2.0, column - (in_row - 1) / 2.0};
    const int size = sizes[static_cast<std::size_t>(k)];
    for (int level = 0; level < size; ++level) {
      const Eigen::Vector3d xyz{axis.x(), axis.y(), levelZ(level)};
      d.start[static_cast<std::size_t>(first + level)] = makePose(xyz, Eigen::Matrix3d::Identity());
      d.goal[static_cast<std::size_t>(first + size - 1 - level)] =
          makePose(xyz, Eigen::Matrix3d::Identity());
    }
    first += size;
  }
  return Problem(std::move(d));
}

namespace {

Problem generateFixed(const std::string& family, std::uint64_t seed) {
  if (family == "reverse") return generateReverse(seed);
  if (family == "transform") return generateTransform(seed);
  if (family == "rotate") return generateRotate(seed);
  if (family == "plank") return generatePlank(seed);
  if (family == "cans") return generateCans(seed);
  if (family == "tray") return generateTray(seed);
  throw InputError("family '" + family + "': unknown problem family (expected one of " +
                   problemFamilyList() + ")");
}

}  // namespace

Problem generate(const std::string& family, std::uint64_t seed, int objects) {
  if (family == "stacks") return generateStacks(seed, objects == 0 ? kCubes : objects);
  Problem problem = generateFixed(family, seed);
  if (objects != 0 && static_cast<std::size_t>(objects) != problem.objects().size())
    throw InputError(
        fmt::format("family '{}': {} objects: it has {} (only 'stacks' takes a number)", family,
                    objects, problem.objects().size()));
  return problem;
}

}  // namespace sast
