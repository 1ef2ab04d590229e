// SPDX-License-Identifier: BSD-3-Clause
// Hostile URDFs (issue 33): each is an InputError naming the file and the element, never a crash
// in DART, a hang on a FIFO or an unbounded recursion; the range ends of docs/robot.md load.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "arm6.h"
#include "sast/core/error.h"
#include "sast/robot/robot.h"
#include "support/test_arms.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

class HostileUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sast_hostile_urdf_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    fs::copy_file(std::string(SAST_TEST_DATA) + "/arm6_gripper.stl", dir_ / "arm6_gripper.stl");
    std::ifstream in(std::string(SAST_TEST_DATA) + "/arm6.urdf");
    std::stringstream ss;
    ss << in.rdbuf();
    arm6_ = ss.str();
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// arm6.urdf with the first `from` replaced by `to`, written into the test's folder.
  RobotSpec variant(const std::string& from, const std::string& to) {
    std::string text = arm6_;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return withText(text);
  }
  RobotSpec withText(const std::string& text) {
    std::ofstream(dir_ / "arm.urdf") << text;
    RobotSpec spec = arm6();
    spec.urdf = (dir_ / "arm.urdf").string();
    return spec;
  }

  fs::path dir_;
  std::string arm6_;
};

/// Expects loading `spec` to throw an InputError whose message names the URDF and `element`.
void expectRefused(const RobotSpec& spec, const std::string& element) {
  const std::string error = test::robotLoadError(spec);
  EXPECT_NE(error.find("arm.urdf"), std::string::npos) << element << ": " << error;
  EXPECT_NE(error.find(element), std::string::npos) << element << ": " << error;
}

TEST_F(HostileUrdf, TheUnmodifiedCopyLoads) {
  EXPECT_EQ(test::robotLoadError(variant("arm6", "arm6")), "");
}

TEST_F(HostileUrdf, EmptyShapesAndScalesAreRefused) {
  expectRefused(variant(R"(<box size="0.06 0.06 0.3"/>)", R"(<box size="0 0 0"/>)"), "<box size>");
  expectRefused(variant(R"(<box size="0.06 0.06 0.3"/>)", R"(<box size="0.06 -1 0.3"/>)"),
                "<box size>");
  expectRefused(variant(R"(<box size="0.06 0.06 0.3"/>)", R"(<box size="0.06 0.06"/>)"),
                "<box size>");
  expectRefused(variant(R"(<sphere radius="0.05"/>)", R"(<sphere radius="0"/>)"),
                "<sphere radius>");
  expectRefused(variant(R"(radius="0.06" length="0.1")", R"(radius="0.06" length="nan")"),
                "<cylinder length>");
  for (const char* scale : {"0 0 0", "-1 -1 -1", "1e300 1 1"})
    expectRefused(variant(R"(filename="arm6_gripper.stl")",
                          std::string(R"(filename="arm6_gripper.stl" scale=")") + scale + "\""),
                  "<mesh scale>");
  // The range ends load.
  EXPECT_EQ(test::robotLoadError(
                variant(R"(<box size="0.06 0.06 0.3"/>)", R"(<box size="0.0001 0.0001 100"/>)")),
            "");
  EXPECT_EQ(test::robotLoadError(variant(R"(filename="arm6_gripper.stl")",
                                         R"(filename="arm6_gripper.stl" scale="1e-4 1e-4 1e-4")")),
            "");
}

TEST_F(HostileUrdf, HugeLimitsOriginsAndTinyVelocitiesAreRefused) {
  const std::string lift = R"(<limit lower="-2.0" upper="2.0" effort="100" velocity="2"/>)";
  expectRefused(variant(lift, R"(<limit lower="-1e300" upper="1e300" effort="100" velocity="2"/>)"),
                "<limit lower>");
  expectRefused(
      variant(R"(<limit lower="0.01" upper="0.04")", R"(<limit lower="0.01" upper="1e308")"),
      "<limit upper>");
  expectRefused(variant(lift, R"(<limit lower="-2" upper="2" effort="100" velocity="1e-300"/>)"),
                "<limit velocity>");
  expectRefused(variant(lift, R"(<limit lower="-2" upper="2" effort="100" velocity="1e4"/>)"),
                "<limit velocity>");
  expectRefused(variant(R"(<origin xyz="0 0 0.15"/>)", R"(<origin xyz="0 0 1e15"/>)"),
                "<origin xyz>");
  expectRefused(variant(R"(<origin xyz="0 0 0.15"/>)", R"(<origin xyz="0 0 1e300"/>)"),
                "<origin xyz>");
  expectRefused(variant(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 0 0"/>)"), "<axis xyz>");
  // The range ends load: limits of +-100 and velocities of 0.001 and 1000.
  EXPECT_EQ(test::robotLoadError(variant(
                lift, R"(<limit lower="-100" upper="100" effort="100" velocity="0.001"/>)")),
            "");
  EXPECT_EQ(test::robotLoadError(
                variant(lift, R"(<limit lower="-2" upper="2" effort="100" velocity="1000"/>)")),
            "");
}

TEST_F(HostileUrdf, EmptyDeepAndLongInputIsRefused) {
  expectRefused(withText(""), "arm.urdf");
  expectRefused(withText("<robot"), "arm.urdf");
  expectRefused(withText("<notarobot/>"), "<robot>");
  std::string deep = "<robot name='x'>";
  for (int i = 0; i < 200000; ++i) deep += "<a>";
  expectRefused(withText(deep), "arm.urdf");
  expectRefused(variant(R"(filename="arm6_gripper.stl")",
                        "filename=\"package://" + std::string(200000, 'p') + "/x.stl\""),
                "<mesh filename>");
  expectRefused(variant(R"(filename="arm6_gripper.stl")", R"(filename="http://x/y.stl")"),
                "http://x/y.stl");
}

TEST_F(HostileUrdf, AMeshWithANanOrFarVertexIsRefused) {
  for (const char* vertex : {"nan 0.04 -0.01", "-0.02 0.04 1e15"}) {
    std::ifstream in(dir_ / "arm6_gripper.stl");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string stl = ss.str();
    stl.replace(stl.find("-0.02 0.04 -0.01"), 16, vertex);
    std::ofstream(dir_ / "bad.stl") << stl;
    const RobotSpec spec = variant(R"(filename="arm6_gripper.stl")", R"(filename="bad.stl")");
    const std::string error = test::robotLoadError(spec);
    EXPECT_NE(error.find("bad.stl"), std::string::npos) << vertex << ": " << error;
    EXPECT_NE(error.find("link 'tool0'"), std::string::npos) << vertex << ": " << error;
  }
}

TEST_F(HostileUrdf, FifosAreRefusedNotOpened) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  // The mesh.
  const std::string mesh_error =
      test::robotLoadError(variant(R"(filename="arm6_gripper.stl")", R"(filename="fifo")"));
  EXPECT_NE(mesh_error.find("not a regular file"), std::string::npos) << mesh_error;
  // The URDF itself.
  RobotSpec urdf = arm6();
  urdf.urdf = (dir_ / "fifo").string();
  EXPECT_NE(test::robotLoadError(urdf).find("not a regular file"), std::string::npos);
  // The SRDF.
  RobotSpec srdf = variant("arm6", "arm6");
  srdf.srdf = (dir_ / "fifo").string();
  EXPECT_NE(test::robotLoadError(srdf).find("not a regular file"), std::string::npos);
  // A package.xml met while resolving package:// (walking up from the URDF).
  fs::create_directories(dir_ / "pkg" / "urdf");
  ASSERT_EQ(::mkfifo((dir_ / "pkg" / "package.xml").c_str(), 0600), 0);
  fs::copy_file(dir_ / "arm6_gripper.stl", dir_ / "pkg" / "gripper.stl");
  std::string text = arm6_;
  text.replace(text.find("arm6_gripper.stl"), 16, "package://mypkg/gripper.stl");
  std::ofstream(dir_ / "pkg" / "urdf" / "arm.urdf") << text;
  RobotSpec package = arm6();
  package.urdf = (dir_ / "pkg" / "urdf" / "arm.urdf").string();
  package.packages["mypkg"] = (dir_ / "pkg").string();
  EXPECT_EQ(test::robotLoadError(package), "");  // given: package.xml is not read
  package.packages.clear();
  EXPECT_NE(test::robotLoadError(package).find("no package 'mypkg'"), std::string::npos)
      << test::robotLoadError(package);
}

}  // namespace
}  // namespace sast
