// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/io/problem_io.h"

namespace sast {
namespace {

const std::string kFile = std::string(SAST_TEST_DATA) + "/two_cubes.yaml";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The error message of parsing `yaml`, or "" when it parses.
std::string parseError(const std::string& yaml) {
  try {
    parseProblem(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The test problem's text with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = readText(kFile);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expectError(const std::string& yaml, const std::string& key, const std::string& what) {
  const std::string msg = parseError(yaml);
  ASSERT_FALSE(msg.empty()) << "expected an error about " << key;
  EXPECT_EQ(msg.rfind("bad.yaml: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(key), std::string::npos) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

TEST(ProblemIo, LoadsEveryPart) {
  const Problem p = loadProblem(kFile);
  EXPECT_EQ(p.name(), "two-cubes");
  EXPECT_EQ(p.robot().model, "panda");
  ASSERT_EQ(p.robot().start.size(), 7u);
  EXPECT_DOUBLE_EQ(p.robot().start[3], -2.356);
  ASSERT_EQ(p.obstacles().size(), 3u);
  EXPECT_EQ(p.obstacles()[1].shape.type, Shape::Type::Sphere);
  EXPECT_DOUBLE_EQ(p.obstacles()[2].shape.length, 0.1);
  EXPECT_NEAR(rotationAngle(p.obstacles()[2].pose, Pose::Identity()), 0.3, 1e-12);
  ASSERT_EQ(p.objects().size(), 2u);
  EXPECT_EQ(p.objectIndex("can"), 1);
  EXPECT_EQ(p.objectIndex("nope"), -1);
  EXPECT_DOUBLE_EQ(p.objects()[1].mass, 0.2);
  EXPECT_NEAR(p.goal()[0].translation().z(), 0.125, 1e-15);
  // quat [0, 0, sin(pi/8), cos(pi/8)] is a 45 degree yaw.
  EXPECT_NEAR(rotationAngle(p.start()[1], Pose::Identity()), M_PI / 4, 1e-6);
  EXPECT_DOUBLE_EQ(p.workspace().max.z(), 0.35);
}

TEST(ProblemIo, DefaultsWhenOptionalSectionsAreAbsent) {
  std::string yaml = readText(kFile);
  const auto from = yaml.find("physics:"), to = yaml.find("obstacles:");
  yaml.erase(from, to - from);
  const Problem p = parseProblem(yaml, "x.yaml");
  EXPECT_DOUBLE_EQ(p.physics().time_step, 0.001);
  EXPECT_DOUBLE_EQ(p.physics().settle_time, 1.0);
  EXPECT_DOUBLE_EQ(p.physics().displacement_tolerance, 0.005);
  EXPECT_DOUBLE_EQ(p.physics().friction, 0.8);
  EXPECT_DOUBLE_EQ(p.workspace().min.x(), 0.30);
}

TEST(ProblemIo, RoundTripGivesTheSameProblem) {
  const Problem a = loadProblem(kFile);
  const std::string path =
      (std::filesystem::temp_directory_path() / "sast_roundtrip.yaml").string();
  saveProblem(a, path);
  const Problem b = loadProblem(path);
  // Exact to rounding: rotations pass through a quaternion on the way.
  EXPECT_EQ(b.name(), a.name());
  EXPECT_EQ(b.robot().start, a.robot().start);
  EXPECT_TRUE(approxEqual(b.start(), a.start(), 1e-12));
  EXPECT_TRUE(approxEqual(b.goal(), a.goal(), 1e-12));
  ASSERT_EQ(b.obstacles().size(), a.obstacles().size());
  for (std::size_t i = 0; i < a.obstacles().size(); ++i) {
    EXPECT_EQ(b.obstacles()[i].name, a.obstacles()[i].name);
    EXPECT_TRUE(approxEqual(b.obstacles()[i].pose, a.obstacles()[i].pose, 1e-12));
    EXPECT_EQ(b.obstacles()[i].shape.halfExtents(), a.obstacles()[i].shape.halfExtents());
  }
  EXPECT_EQ(b.objects()[1].mass, a.objects()[1].mass);
  EXPECT_EQ(b.objects()[1].shape.type, Shape::Type::Cylinder);
  EXPECT_TRUE(approxEqual(b.robot().base, a.robot().base, 1e-12));
  EXPECT_EQ(b.physics().friction, a.physics().friction);
  EXPECT_EQ(b.workspace().min, a.workspace().min);
  std::filesystem::remove(path);
}

// Numbers are written in the fewest digits that read back exactly: 0.05, not
// 0.050000000000000003; 0.1 + 0.2 keeps its 17 digits, since 0.3 is another double.
TEST(ProblemIo, WritesTheShortestNumbersThatReadBackExactly) {
  Problem::Data d = loadProblem(std::string(SAST_TEST_DATA) + "/planner/swap2.yaml").data();
  d.objects[0].mass = 0.1 + 0.2;
  const std::string text = problemToYaml(Problem(d));
  EXPECT_NE(text.find("size: [0.05, 0.05, 0.05]"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.050000000000000003"), std::string::npos) << text;
  EXPECT_NE(text.find("start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]"), std::string::npos);
  EXPECT_NE(text.find("mass: 0.30000000000000004"), std::string::npos) << text;
  const Problem back = parseProblem(text, "back.yaml");
  EXPECT_EQ(back.objects()[0].mass, 0.1 + 0.2);
  EXPECT_EQ(problemToYaml(back), text);
}

TEST(ProblemIo, UrdfRobotPathIsRelativeToTheFile) {
  const std::string yaml = edited("model: panda", R"(urdf: robots/arm.urdf
  arm_joints: [j1, j2]
  tcp_link: tool0
  tcp_offset: {xyz: [0, 0, 0.1]}
  gripper: {max_opening: 0.06})");
  std::string fixed = yaml;
  fixed.replace(fixed.find("[0, -0.785, 0, -2.356, 0, 1.571, 0.785]"), 39, "[0, 0.5]");
  const Problem p = parseProblem(fixed, "/data/problems/p.yaml");
  EXPECT_EQ(p.robot().urdf, "/data/problems/robots/arm.urdf");
  EXPECT_EQ(p.robot().arm_joints.size(), 2u);
  EXPECT_NEAR(p.robot().tcp_offset.translation().z(), 0.1, 1e-15);
  ASSERT_TRUE(p.robot().gripper.has_value());
  EXPECT_DOUBLE_EQ(p.robot().gripper->max_opening, 0.06);
  EXPECT_DOUBLE_EQ(p.robot().gripper->finger_depth, 0.04);
  const Problem q = parseProblem(problemToYaml(p), "/elsewhere/q.yaml");
  EXPECT_EQ(q.robot().urdf, p.robot().urdf);
}

TEST(ProblemIo, MalformedYaml) {
  expectError("name: x\nrobot: {model: panda\n", "line", "YAML syntax error");
  expectError("- just\n- a list\n", "top level", "expected a mapping");
}

// Found by scripts/fuzz: a name with bytes 0xFF loaded, and came back from its own YAML as
// another name. Text that is not UTF-8 is an error naming the key; UTF-8 names round-trip.
TEST(ProblemIo, StringsMustBeUtf8) {
  expectError(edited("name: two-cubes\n", "name: two-cubes\xff\xff\x12\n"), "name",
              "not valid UTF-8");
  expectError(edited("{name: c0, shape: box, ", "{name: c\xc0\x80, shape: box, "),
              "objects[0].name", "not valid UTF-8");  // an overlong NUL
  expectError(edited("{name: c0, shape: box, ", "{name: c\xed\xa0\x80, shape: box, "),
              "objects[0].name", "not valid UTF-8");  // a surrogate
  expectError(edited("name: two-cubes\n", "name: two-cubes\xe2\x82\n"), "name",
              "not valid UTF-8");  // cut short
  const Problem p =
      parseProblem(edited("name: two-cubes\n", "name: w\xc3\xbcrfel \xe2\x9c\x93\n"), "utf8.yaml");
  EXPECT_EQ(p.name(), "w\xc3\xbcrfel \xe2\x9c\x93");
  EXPECT_EQ(parseProblem(problemToYaml(p), "utf8.yaml").name(), p.name());
}

TEST(ProblemIo, TruncatedFile) {
  const std::string text = readText(kFile);
  expectError(text.substr(0, text.find("start:\n  c0")), "start", "missing required key");
  expectError(text.substr(0, text.find("  can: {xyz: [0.5, 0.0")), "goal.can",
              "object has no pose");
}

TEST(ProblemIo, MissingKeys) {
  expectError(edited("name: two-cubes\n", ""), "name", "missing required key");
  expectError(edited("{name: c0, shape: box, ", "{shape: box, "), "objects[0].name",
              "missing required key");
  expectError(edited("size: [0.05, 0.05, 0.05], mass: 0.1", "mass: 0.1"), "objects[0].size",
              "missing required key");
  expectError(edited("pose: {xyz: [0.5, 0, -0.05]}", "pose: {rpy: [0, 0, 0]}"),
              "obstacles[0].pose.xyz", "missing required key");
}

TEST(ProblemIo, UnknownKeys) {
  expectError(edited("friction: 0.8", "fricton: 0.8"), "physics.fricton", "unknown key");
  expectError(edited("name: two-cubes", "name: two-cubes\ncolour: red"), "colour", "unknown key");
  expectError(edited("mass: 0.2", "mass: 0.2, colour: red"), "objects[1].colour", "unknown key");
  expectError(edited("model: panda", "model: kuka"), "robot.model", "unknown built-in model");
  expectError(edited("shape: sphere", "shape: cone"), "obstacles[1].shape", "unknown shape");
  expectError(edited("  c0: {xyz: [0.5, 0.0, 0.125]}", "  c9: {xyz: [0.5, 0.0, 0.125]}"), "goal.c9",
              "no object of that name");
}

TEST(ProblemIo, WrongTypes) {
  expectError(edited("time_step: 0.001", "time_step: fast"), "physics.time_step",
              "expected a number");
  expectError(edited("size: [1.0, 1.2, 0.1]", "size: 1.0"), "obstacles[0].size",
              "expected a sequence");
  expectError(edited("size: [1.0, 1.2, 0.1]", "size: [1.0, 1.2]"), "obstacles[0].size",
              "expected 3 numbers");
  expectError(edited("name: two-cubes", "name: [a, b]"), "name", "expected a string");
  expectError(edited("quat: [0, 0, 0.3826834, 0.9238795]", "quat: [0, 0, 0]"), "start.can.quat",
              "expected 4 numbers");
  expectError(edited("start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]", "start: [0, 1]"),
              "robot.start", "expected 7 joint values");
}

TEST(ProblemIo, BadValues) {
  expectError(edited("size: [0.05, 0.05, 0.05]", "size: [0.05, -0.05, 0.05]"), "objects[0].size",
              "-0.05 is outside the valid range [0.001, 100] m");
  expectError(edited("radius: 0.015", "radius: 0"), "obstacles[1].radius", "valid range");
  expectError(edited("mass: 0.2", "mass: -1"), "objects[1].mass", "valid range");
  expectError(edited("xyz: [0.5, 0.0, 0.025]", "xyz: [0.5, .nan, 0.025]"), "start.c0.xyz[1]",
              "finite");
  expectError(edited("friction: 0.8", "friction: .inf"), "physics.friction", "finite");
  expectError(edited("quat: [0, 0, 0.3826834, 0.9238795]", "quat: [0, 0, 0, 0]"), "start.can.quat",
              "norm");
  expectError(edited("{xyz: [0.5, 0.0, 0.125]}",
                     "{xyz: [0.5, 0.0, 0.125], rpy: [0, 0, 0], quat: [0, 0, 0, 1]}"),
              "goal.c0", "not both");
  expectError(edited("min: [0.30, -0.35, 0.00]", "min: [0.80, -0.35, 0.00]"), "workspace",
              "min must not exceed max");
}

// Values the physics cannot honour (issue 15: DART aborts, hangs, step counts that overflow):
// each is an error naming its key, before anything is simulated.
TEST(ProblemIo, ValuesOutsideTheirRanges) {
  const auto range = [](const std::string& from, const std::string& to, const std::string& key) {
    expectError(edited(from, to), key, "outside the valid range");
  };
  range("mass: 0.1", "mass: 1e-12", "objects[0].mass");
  range("mass: 0.1", "mass: 1e-9", "objects[0].mass");
  range("mass: 0.2", "mass: 1e300", "objects[1].mass");
  range("size: [0.05, 0.05, 0.05]", "size: [0.05, 1e20, 0.05]", "objects[0].size");
  range("size: [1.0, 1.2, 0.1]", "size: [1.0, 1.2, 1e308]", "obstacles[0].size");
  range("radius: 0.03", "radius: 0.0001", "objects[1].radius");
  range("length: 0.1, mass", "length: 200, mass", "objects[1].length");
  range("time_step: 0.001", "time_step: 1e-6", "physics.time_step");
  range("time_step: 0.001", "time_step: 1e-300", "physics.time_step");
  range("time_step: 0.001", "time_step: 0.1", "physics.time_step");
  range("settle_time: 1.0", "settle_time: 1e16", "physics.settle_time");
  range("settle_time: 1.0", "settle_time: 1e6", "physics.settle_time");
  range("settle_time: 1.0", "settle_time: 0.0001", "physics.settle_time");  // < time_step
  range("displacement_tolerance: 0.005", "displacement_tolerance: 5",
        "physics.displacement_tolerance");
  range("friction: 0.8", "friction: 1e9", "physics.friction");
  range("friction: 0.8", "friction: -0.1", "physics.friction");
  // Issue 33: a second document after the problem, a package given twice.
  expectError(readText(kFile) + "---\nname: other\n", "second YAML document", "");
  std::string arm6 = readText(std::string(SAST_TEST_DATA) + "/swap_arm6.yaml");
  arm6.replace(arm6.find("arm6_description}"), 17, "arm6_description, arm6_description: x}");
  expectError(arm6, "robot.packages.arm6_description", "duplicate key");
  // Issue 33: the lower ends DART cannot run (the replay's LCP NaN; a resting cube unstable).
  for (const char* low : {"0", "1e-12", "1e-6", "0.001", "0.0099"})
    range("friction: 0.8", std::string("friction: ") + low, "physics.friction");
  range("displacement_tolerance: 0.005", "displacement_tolerance: 1e-6",
        "physics.displacement_tolerance");
  range("displacement_tolerance: 0.005", "displacement_tolerance: 0.00099",
        "physics.displacement_tolerance");
  EXPECT_NO_THROW(parseProblem(edited("friction: 0.8", "friction: 0.01"), "x.yaml"));
  EXPECT_NO_THROW(parseProblem(
      edited("displacement_tolerance: 0.005", "displacement_tolerance: 0.001"), "x.yaml"));
  range("xyz: [0.5, 0.0, 0.025]", "xyz: [0.5, 0.0, 1e300]", "start.c0.xyz");
  range("xyz: [0.5, 0.0, 0.125]", "xyz: [1e15, 0.0, 0.125]", "goal.c0.xyz");
  range("pose: {xyz: [0.5, 0, -0.05]}", "pose: {xyz: [0.5, 0, -101]}", "obstacles[0].pose.xyz");
  range("max: [0.75,  0.35, 0.35]", "max: [0.75,  0.35, 1e9]", "workspace.max");
  range("start: [0, -0.785", "start: [1e6, -0.785", "robot.start[0]");
  range("base: {xyz: [0, 0, 0]}", "base: {xyz: [0, 0, 500]}", "robot.base.xyz");
  expectError(edited("rpy: [0, 0, 0.3]", "rpy: [0, 0, 1e300]"), "obstacles[2].pose.rpy",
              "angles must lie within [-10, 10] rad");
}

// A quaternion whose norm overflows normalises to zero, which would be read as the identity.
TEST(ProblemIo, QuaternionsThatCannotBeNormalised) {
  expectError(edited("quat: [0, 0, 0.3826834, 0.9238795]", "quat: [0, 1e200, 0, 1e200]"),
              "start.can.quat", "quaternion norm inf is outside the valid range [1e-06, 1e+06]");
  expectError(edited("quat: [0, 0, 0.3826834, 0.9238795]", "quat: [0, 0, 1e-7, 0]"),
              "start.can.quat", "cannot be normalised");
  // Within the range the quaternion is normalised: [0, 0, 2 sin(pi/8), 2 cos(pi/8)] is 45 deg.
  const Problem p = parseProblem(
      edited("quat: [0, 0, 0.3826834, 0.9238795]", "quat: [0, 0, 0.7653668, 1.847759]"), "x.yaml");
  EXPECT_NEAR(rotationAngle(p.start()[1], Pose::Identity()), M_PI / 4, 1e-6);
}

TEST(ProblemIo, TooManyObjects) {
  std::string objects, start, goal;
  for (std::size_t i = 0; i <= limits::kMaxObjects; ++i) {
    const std::string name = "o" + std::to_string(i);
    objects += "  - {name: " + name + ", shape: sphere, radius: 0.01}\n";
    start += "  " + name + ": {xyz: [0, 0, 0]}\n";
  }
  std::string text = readText(kFile);
  text = text.substr(0, text.find("objects:")) + "objects:\n" + objects + "start:\n" + start +
         "goal:\n" + start;
  expectError(text, "objects", "1001 objects, at most 1000 are supported");
}

// Names and keys from the file are echoed shortened and on one line.
TEST(ProblemIo, LongAndMultilineNamesAreShortenedInMessages) {
  const std::string name(100000, 'x');
  const std::string unknown = parseError(edited("shape: sphere", "shape: " + name));
  EXPECT_LT(unknown.size(), 200u) << unknown;
  EXPECT_NE(unknown.find("obstacles[1].shape: unknown shape 'xxx"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("...xxx"), std::string::npos) << unknown;
  const std::string multiline = parseError(edited("friction: 0.8", "\"a\\nb\": 0.8"));
  EXPECT_NE(multiline.find("physics.a\\nb: unknown key"), std::string::npos) << multiline;
  EXPECT_EQ(multiline.find('\n'), std::string::npos) << multiline;
}

TEST(ProblemIo, UrdfThatIsNoRegularFile) {
  expectError(edited("model: panda", "urdf: /dev/zero\n  arm_joints: [j1]\n  tcp_link: t"),
              "robot.urdf", "'/dev/zero' is not a regular file");
}

TEST(ProblemIo, DuplicateNames) {
  expectError(edited("{name: can,", "{name: c0,"), "objects[1].name", "duplicate name 'c0'");
  expectError(edited("{name: bump0,", "{name: table,"), "obstacles[1].name",
              "duplicate name 'table'");
  expectError(edited("{name: c0,", "{name: table,"), "objects[0].name", "duplicate name 'table'");
}

TEST(ProblemIo, DuplicateKeys) {
  expectError(edited("name: two-cubes", "name: two-cubes\nname: again"), "name", "duplicate key");
  expectError(edited("mass: 0.1", "mass: 0.1, mass: 0.2"), "objects[0].mass", "duplicate key");
  expectError(edited("  c0: {xyz: [0.5, 0.0, 0.125]}",
                     "  c0: {xyz: [0.5, 0.0, 0.125]}\n  c0: {xyz: [0.5, 0.0, 0.2]}"),
              "goal.c0", "duplicate key");
}

TEST(ProblemIo, ObjectWithoutStartOrGoalPose) {
  expectError(edited("  c0: {xyz: [0.5, 0.0, 0.025]}\n", ""), "start.c0", "object has no pose");
  expectError(edited("  can: {xyz: [0.5, 0.0, 0.05]}\n", ""), "goal.can", "object has no pose");
}

TEST(ProblemIo, DirectoryIsNoProblemFile) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    loadProblem(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a file");
  }
}

TEST(ProblemIo, MissingFile) {
  try {
    loadProblem("/nonexistent/p.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/p.yaml: cannot open file"),
              std::string::npos);
  }
}

// The optional `symmetry` key of an object: read, written back, and checked against its shape.
TEST(ProblemIo, SymmetryKey) {
  const std::string head = R"(name: s
robot: {model: panda, start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
obstacles: []
objects:
)";
  const std::string tail = R"(
start: {c0: {xyz: [0.5, 0, 0.025]}}
goal: {c0: {xyz: [0.5, 0, 0.025]}}
)";
  const Problem p = parseProblem(
      head + "  - {name: c0, shape: box, size: [0.05, 0.05, 0.05], symmetry: cube}" + tail,
      "s.yaml");
  EXPECT_EQ(p.objects()[0].symmetry, Symmetry::Cube);
  EXPECT_EQ(parseProblem(problemToYaml(p), "back.yaml").objects()[0].symmetry, Symmetry::Cube);
  const auto error = [&](const std::string& object) {
    try {
      parseProblem(head + object + tail, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("  - {name: c0, shape: box, size: [0.05, 0.05, 0.05], symmetry: round}")
                .find("objects[0].symmetry"),
            std::string::npos);
  EXPECT_NE(error("  - {name: c0, shape: box, size: [0.05, 0.05, 0.1], symmetry: cube}")
                .find("three equal sides"),
            std::string::npos);
  EXPECT_NE(error("  - {name: c0, shape: sphere, radius: 0.02, symmetry: box}").find("needs a box"),
            std::string::npos);
}

}  // namespace
}  // namespace sast
