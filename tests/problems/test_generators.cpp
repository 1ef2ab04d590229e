// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <set>

#include "sast/core/error.h"
#include "sast/io/problem_io.h"
#include "sast/problems/generators.h"

namespace sast {
namespace {

constexpr int kSeeds = 20;
constexpr double kCube = 0.05;

Eigen::Vector2d xy(const Pose& p) { return p.translation().head<2>(); }

/// Half extent along world x and y of a cube's shadow on the table.
Eigen::Vector2d shadowHalf(const Pose& p) {
  return p.linear().topLeftCorner<2, 2>().cwiseAbs() * Eigen::Vector2d::Constant(kCube / 2);
}

class EveryFamily : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFamily, SameSeedSameTextDifferentSeedsDiffer) {
  std::set<std::string> texts;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const std::string text = problemToYaml(generate(GetParam(), seed));
    EXPECT_EQ(text, problemToYaml(generate(GetParam(), seed))) << "seed " << seed;
    texts.insert(text);
  }
  EXPECT_EQ(texts.size(), static_cast<std::size_t>(kSeeds));
}

TEST_P(EveryFamily, RoundTripsThroughYaml) {
  // Exact for every number but the quaternions, which the loader normalises (last-bit changes).
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Problem p = generate(GetParam(), seed);
    const Problem back = parseProblem(problemToYaml(p), "generated.yaml");
    EXPECT_EQ(back.name(), p.name());
    EXPECT_TRUE(approxEqual(back.start(), p.start(), 1e-15)) << "seed " << seed;
    EXPECT_TRUE(approxEqual(back.goal(), p.goal(), 1e-15)) << "seed " << seed;
    EXPECT_TRUE(back.workspace().min == p.workspace().min);
    EXPECT_TRUE(back.workspace().max == p.workspace().max);
    ASSERT_EQ(back.obstacles().size(), p.obstacles().size());
    for (std::size_t i = 0; i < p.obstacles().size(); ++i) {
      const Obstacle &a = back.obstacles()[i], &b = p.obstacles()[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.shape.type, b.shape.type);
      EXPECT_TRUE(a.shape.size == b.shape.size) << a.name;
      EXPECT_EQ(a.shape.radius, b.shape.radius) << a.name;
      EXPECT_EQ(a.shape.length, b.shape.length) << a.name;
      EXPECT_TRUE(approxEqual(a.pose, b.pose, 1e-15)) << a.name;  // yawed posts: quaternions
    }
  }
}

TEST_P(EveryFamily, InFrontOfAPandaInsideTheWorkspace) {
  // The paper's families are six 5 cm cubes; the ordinary-object families have their own shapes.
  const bool cubes = GetParam() == "reverse" || GetParam() == "transform" || GetParam() == "rotate";
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Problem p = generate(GetParam(), seed);
    // stacks names its number of cubes (6 by default)
    const std::string family = GetParam() == "stacks" ? "stacks-6" : GetParam();
    EXPECT_EQ(p.name(), family + "-seed" + std::to_string(seed));
    EXPECT_EQ(p.robot().model, "panda");
    EXPECT_EQ(p.robot().start, (std::vector<double>{0, -0.785, 0, -2.356, 0, 1.571, 0.785}));
    EXPECT_TRUE(p.robot().base.isApprox(Pose::Identity()));
    ASSERT_GE(p.objects().size(), 1u);
    if (cubes) {
      ASSERT_EQ(p.objects().size(), 6u);
      for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(p.objects()[i].name, "c" + std::to_string(i));
        EXPECT_EQ(p.objects()[i].shape.type, Shape::Type::Box);
        EXPECT_TRUE(p.objects()[i].shape.size.isApprox(Eigen::Vector3d::Constant(kCube)));
        EXPECT_DOUBLE_EQ(p.objects()[i].mass, 0.1);
      }
    }
    // The first object is at the structure's centre in every family (stack base, pyramid bottom
    // middle, the plank).
    const Eigen::Vector2d centre = xy(p.start()[0]);
    EXPECT_GE(centre.x(), 0.45);
    EXPECT_LE(centre.x(), 0.60);
    EXPECT_GE(centre.y(), -0.15);
    EXPECT_LE(centre.y(), 0.15);
    for (const Arrangement* a : {&p.start(), &p.goal()}) {
      for (const Pose& pose : *a) {
        const Eigen::Vector3d c = pose.translation();
        EXPECT_TRUE((c.array() >= p.workspace().min.array()).all() &&
                    (c.array() <= p.workspace().max.array()).all())
            << "seed " << seed << " " << c.transpose();
      }
    }
    ASSERT_FALSE(p.obstacles().empty());
    EXPECT_EQ(p.obstacles()[0].name, "table");
    const Obstacle& table = p.obstacles()[0];
    EXPECT_NEAR(table.pose.translation().z() + table.shape.size.z() / 2, 0.0, 1e-12);
    for (const Obstacle& o : p.obstacles()) {
      if (o.name == "table") continue;
      const Eigen::Vector2d c = xy(o.pose);
      const Eigen::Vector2d half = o.shape.halfExtents().head<2>();
      EXPECT_TRUE(((c - half).array() >= p.workspace().min.head<2>().array()).all() &&
                  ((c + half).array() <= p.workspace().max.head<2>().array()).all())
          << o.name << " of seed " << seed << " leaves the workspace";
      // Each obstacle rests on the table top or is half buried in it (spheres).
      const double bottom = o.pose.translation().z() - o.shape.halfExtents().z();
      EXPECT_LE(bottom, 1e-12) << o.name;
      EXPECT_GE(bottom, -o.shape.radius - 1e-12) << o.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Generators, EveryFamily, ::testing::ValuesIn(problemFamilies()),
                         [](const auto& info) { return info.param; });

TEST(Generators, UnknownFamilyIsAnInputError) {
  try {
    generate("shuffle", 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shuffle"), std::string::npos) << e.what();
  }
}

TEST(Generators, SeedsAreDrawnPortably) {
  // Pinned values: any change of RNG or distribution (for example std::uniform_real_distribution,
  // whose output differs between standard libraries) changes them.
  const Pose c0 = generateReverse(1).start()[0];
  EXPECT_DOUBLE_EQ(c0.translation().x(), 0.47008149660187992);
  EXPECT_DOUBLE_EQ(c0.translation().y(), -0.10907788909014082);
  EXPECT_EQ(generateTransform(1).obstacles().size(), 6 + 1u);
  EXPECT_EQ(generateRotate(1).obstacles().size(), 14 + 1u);
}

TEST(Generators, ReverseReversesTheStackInPlace) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Problem p = generateReverse(seed);
    EXPECT_EQ(p.obstacles().size(), 1u);  // the table only
    for (int k = 0; k < 6; ++k) {
      EXPECT_TRUE(xy(p.start()[k]).isApprox(xy(p.start()[0])));
      EXPECT_TRUE(xy(p.goal()[k]).isApprox(xy(p.start()[0])));
      EXPECT_NEAR(p.start()[k].translation().z(), 0.025 + 0.05 * k, 1e-12);
      EXPECT_NEAR(p.goal()[k].translation().z(), 0.025 + 0.05 * (5 - k), 1e-12);
      EXPECT_TRUE(p.start()[k].linear().isIdentity(0.0));
      EXPECT_TRUE(p.goal()[k].linear().isIdentity(0.0));
    }
  }
}

TEST(Generators, StacksReverseEveryStackInPlaceAtAnyScale) {
  for (const int n : {2, 4, 6, 7, 12, 18, 27}) {
    const Problem p = generate("stacks", 3, n);
    SCOPED_TRACE("stacks of " + std::to_string(n));
    EXPECT_EQ(p.name(), "stacks-" + std::to_string(n) + "-seed3");
    ASSERT_EQ(p.objects().size(), static_cast<std::size_t>(n));
    EXPECT_EQ(p.obstacles().size(), 1u);  // the table only
    // Cubes on one spot form one stack: bottom-up c_i, c_i+1, ... in the start, reversed in the
    // goal, two or three to a stack.
    std::vector<std::vector<int>> stacks;
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(p.objects()[i].name, "c" + std::to_string(i));
      EXPECT_EQ(p.objects()[i].symmetry, Symmetry::Cube);
      EXPECT_TRUE(p.start()[i].linear().isIdentity(0.0));
      EXPECT_TRUE(p.goal()[i].linear().isIdentity(0.0));
      if (stacks.empty() || !xy(p.start()[i]).isApprox(xy(p.start()[stacks.back()[0]])))
        stacks.emplace_back();
      stacks.back().push_back(i);
      for (const Arrangement* a : {&p.start(), &p.goal()}) {
        const Eigen::Vector3d c = (*a)[i].translation();
        EXPECT_TRUE((c.array() >= p.workspace().min.array()).all() &&
                    (c.array() <= p.workspace().max.array()).all())
            << "c" << i << " at " << c.transpose();
      }
    }
    EXPECT_EQ(stacks.size(), static_cast<std::size_t>(n / 3 + (n % 3 != 0)));
    for (const std::vector<int>& s : stacks) {
      ASSERT_GE(s.size(), 2u);
      ASSERT_LE(s.size(), 3u);
      for (std::size_t level = 0; level < s.size(); ++level) {
        const int i = s[level], reversed = s[s.size() - 1 - level];
        EXPECT_NEAR(p.start()[i].translation().z(), kCube / 2 + kCube * level, 1e-12);
        EXPECT_TRUE(p.goal()[reversed].translation().isApprox(p.start()[i].translation()));
      }
    }
    // Neighbouring stacks stand 15 cm apart, within the Panda's reach.
    for (std::size_t a = 0; a < stacks.size(); ++a) {
      const Eigen::Vector2d pa = xy(p.start()[stacks[a][0]]);
      EXPECT_LT(pa.norm(), 0.72);
      for (std::size_t b = a + 1; b < stacks.size(); ++b)
        EXPECT_GE((pa - xy(p.start()[stacks[b][0]])).norm(), 0.15 - 1e-12);
    }
  }
  EXPECT_EQ(problemToYaml(generate("stacks", 4)), problemToYaml(generate("stacks", 4, 6)));
}

TEST(Generators, OnlyStacksTakesANumberOfObjects) {
  for (const int n : {kMinStackObjects - 1, kMaxStackObjects + 1})
    EXPECT_THROW(generate("stacks", 1, n), InputError) << n;
  EXPECT_THROW(generate("reverse", 1, 7), InputError);
  EXPECT_THROW(generate("cans", 1, 6), InputError);
  EXPECT_EQ(generate("reverse", 1, 6).objects().size(), 6u);  // its own number is accepted
  EXPECT_EQ(generate("cans", 1, 3).objects().size(), 3u);
}

/// Checks a 3-2-1 pyramid of cubes 0-2 (bottom), 3-4 (middle), 5 (top) with its row along
/// `row`, centred on `centre`, and returns nothing; failures name `what`.
void expectPyramid(const Arrangement& a, const Eigen::Vector2d& centre, const Eigen::Vector2d& row,
                   const std::string& what) {
  const double z[6] = {0.025, 0.025, 0.025, 0.075, 0.075, 0.125};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a[i].translation().z(), z[i], 1e-12) << what << " c" << i;
    // Every cube lies on the row's vertical plane through the centre.
    const Eigen::Vector2d d = xy(a[i]) - centre;
    EXPECT_NEAR(d.x() * row.y() - d.y() * row.x(), 0.0, 1e-12) << what << " c" << i;
  }
  EXPECT_TRUE(xy(a[0]).isApprox(centre, 1e-12)) << what;
  EXPECT_TRUE(xy(a[5]).isApprox(centre, 1e-12)) << what;
  // Neighbours in a row leave a 2-5 mm gap (face to face along the row).
  for (auto [i, j] : {std::pair{1, 0}, {0, 2}, {3, 4}}) {
    const double along = (xy(a[j]) - xy(a[i])).dot(row);
    EXPECT_GT(along - kCube, 0.002) << what << " c" << i << "-c" << j;
    EXPECT_LT(along - kCube, 0.005) << what << " c" << i << "-c" << j;
  }
  // Each upper cube sits midway between the two below it.
  EXPECT_TRUE(xy(a[3]).isApprox((xy(a[1]) + xy(a[0])) / 2, 1e-12)) << what;
  EXPECT_TRUE(xy(a[4]).isApprox((xy(a[0]) + xy(a[2])) / 2, 1e-12)) << what;
  EXPECT_TRUE(xy(a[5]).isApprox((xy(a[3]) + xy(a[4])) / 2, 1e-12)) << what;
}

/// True when the cube shadows of start and goal and the xy box [lo, hi] do not overlap.
bool clearOfCubes(const Problem& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (const Arrangement* a : {&p.start(), &p.goal()}) {
    for (const Pose& cube : *a) {
      const Eigen::Vector2d c = xy(cube), h = shadowHalf(cube);
      const bool apart =
          (lo.array() >= (c + h).array()).any() || (hi.array() <= (c - h).array()).any();
      if (!apart) return false;
    }
  }
  return true;
}

TEST(Generators, TransformBuildsAPyramidAmongTiles) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Problem p = generateTransform(seed);
    const Eigen::Vector2d centre = xy(p.start()[0]);
    for (int k = 0; k < 6; ++k) {
      EXPECT_TRUE(xy(p.start()[k]).isApprox(centre));
      EXPECT_NEAR(p.start()[k].translation().z(), 0.025 + 0.05 * k, 1e-12);
    }
    expectPyramid(p.goal(), centre, Eigen::Vector2d::UnitY(), "seed " + std::to_string(seed));
    ASSERT_GE(p.obstacles().size(), 4u) << "seed " << seed << ": too few tiles";
    std::set<double> heights;
    for (std::size_t i = 1; i < p.obstacles().size(); ++i) {
      const Obstacle& tile = p.obstacles()[i];
      EXPECT_EQ(tile.name, "tile" + std::to_string(i - 1));
      ASSERT_EQ(tile.shape.type, Shape::Type::Box);
      EXPECT_LE(tile.shape.size.z(), 0.025);
      heights.insert(tile.shape.size.z());
      const Eigen::Vector2d c = xy(tile.pose), h = tile.shape.size.head<2>() / 2;
      EXPECT_TRUE(clearOfCubes(p, c - h, c + h)) << tile.name << " of seed " << seed;
    }
    EXPECT_EQ(heights.size(), p.obstacles().size() - 1) << "tile heights are random";
  }
}

TEST(Generators, RotateTurnsADiagonalPyramidAmongBumps) {
  const double s = std::sqrt(0.5);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Problem p = generateRotate(seed);
    const Eigen::Vector2d centre = xy(p.start()[0]);
    const std::string what = "seed " + std::to_string(seed);
    expectPyramid(p.start(), centre, {s, s}, what + " start");
    expectPyramid(p.goal(), centre, {-s, s}, what + " goal");
    for (const Arrangement* a : {&p.start(), &p.goal()})
      for (const Pose& cube : *a)
        EXPECT_NEAR(rotationAngle(cube, Pose::Identity()), M_PI / 4, 1e-12) << what;
    ASSERT_GE(p.obstacles().size(), 6u) << what << ": too few bumps";
    int spheres = 0;
    for (std::size_t i = 1; i < p.obstacles().size(); ++i) {
      const Obstacle& bump = p.obstacles()[i];
      EXPECT_EQ(bump.name, "bump" + std::to_string(i - 1));
      ASSERT_NE(bump.shape.type, Shape::Type::Cylinder) << "the simulator's detector lacks them";
      const bool sphere = bump.shape.type == Shape::Type::Sphere;
      spheres += sphere;
      // Posts: square, upright, standing on the table.
      if (!sphere) {
        EXPECT_DOUBLE_EQ(bump.shape.size.x(), bump.shape.size.y()) << bump.name << " of " << what;
        EXPECT_NEAR((bump.pose.linear() * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-12);
      }
      // The radius of the bump's footprint (a post's circumscribed circle).
      const double radius = sphere ? bump.shape.radius : bump.shape.size.x() / std::sqrt(2.0);
      // No bump under a cube: its centre is farther than its radius from every cube's square.
      for (const Arrangement* a : {&p.start(), &p.goal()}) {
        for (const Pose& cube : *a) {
          const Eigen::Vector3d local = cube.inverse() * bump.pose.translation();
          const Eigen::Vector2d outside =
              (local.head<2>().cwiseAbs().array() - kCube / 2).cwiseMax(0.0).matrix();
          EXPECT_GT(outside.norm(), radius) << bump.name << " of " << what;
        }
      }
    }
    EXPECT_GT(spheres, 0) << what;
    EXPECT_LT(spheres, static_cast<int>(p.obstacles().size()) - 1) << what << ": no posts";
  }
}

}  // namespace
}  // namespace sast
