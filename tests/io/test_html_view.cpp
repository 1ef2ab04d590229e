// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sast/core/error.h"
#include "sast/io/html_view.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/motion/trajectory.h"
#include "sast/robot/robot.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Problem twoCubes() { return loadProblem(std::string(SAST_TEST_DATA) + "/two_cubes.yaml"); }

/// A hand-made plan for two_cubes.yaml (c0 aside, can to the centre, c0 onto it): Panda IK
/// solutions above, at and over each pick and place pose, joined by straight joint-space lines.
/// It shows the motions; it was not checked for collisions.
Plan twoCubesPlan(const Problem& problem) {
  return loadPlan(std::string(SAST_TEST_DATA) + "/two_cubes_plan.json", problem);
}

Pose poseOf(const json& j) {
  const std::vector<double> v = j;
  return poseFromXyzQuat(Eigen::Vector3d(v[0], v[1], v[2]),
                         Eigen::Quaterniond(v[6], v[3], v[4], v[5]));
}

/// Expects the flattened link poses of a frame to be the robot's link shapes at q.
void expectLinksAt(const json& frame, Robot& robot, const JointVector& q) {
  const std::vector<LinkShape> shapes = robot.linkShapes(q);
  ASSERT_EQ(frame["links"].size(), 7 * shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    json pose = json::array();
    for (std::size_t k = 0; k < 7; ++k) pose.push_back(frame["links"][7 * i + k]);
    EXPECT_TRUE(approxEqual(poseOf(pose), shapes[i].pose, 1e-4)) << shapes[i].link;
  }
}

/// The scene JSON embedded in a page.
json embeddedScene(const std::string& html) {
  const std::string open = "<script id=\"sast-scene\" type=\"application/json\">";
  const auto begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = html.find("</script>", begin);
  return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

void expectPose(const json& j, const Pose& p) {
  ASSERT_EQ(j.size(), 7u);
  EXPECT_TRUE(approxEqual(poseOf(j), p, 1e-4)) << j.dump();
}

TEST(HtmlView, ProblemSceneHoldsShapesPosesAndStartGoalFrames) {
  const Problem problem = twoCubes();
  const json scene = json::parse(sceneJson(problem));
  EXPECT_EQ(scene["format"], "sast-view/1");
  EXPECT_EQ(scene["problem"], "two-cubes");
  ASSERT_EQ(scene["obstacles"].size(), 3u);
  EXPECT_EQ(scene["obstacles"][0]["shape"]["type"], "box");
  EXPECT_EQ(scene["obstacles"][1]["shape"]["radius"], 0.015);
  EXPECT_EQ(scene["obstacles"][2]["shape"]["length"], 0.1);
  expectPose(scene["obstacles"][2]["pose"], problem.obstacles()[2].pose);
  ASSERT_EQ(scene["objects"].size(), 2u);
  EXPECT_EQ(scene["objects"][1]["name"], "can");
  EXPECT_EQ(scene["objects"][1]["shape"]["type"], "cylinder");
  EXPECT_TRUE(scene["plan"].is_null());
  ASSERT_EQ(scene["arrangements"].size(), 2u);
  for (int o = 0; o < 2; ++o) {
    expectPose(scene["arrangements"][0][o], problem.start()[o]);
    expectPose(scene["arrangements"][1][o], problem.goal()[o]);
    expectPose(scene["start"][o], problem.start()[o]);
    expectPose(scene["goal"][o], problem.goal()[o]);
  }
  ASSERT_EQ(scene["frames"].size(), 2u);
  EXPECT_EQ(scene["frames"][0]["phase"], "start");
  EXPECT_EQ(scene["frames"][1]["arrangement"], 1);
  EXPECT_EQ(scene["frames"][1]["step"], -1);
  // The robot stands at q_start in both frames, its primitives named after their links.
  Robot robot(problem.robot());
  const JointVector q_start = Eigen::Map<const Eigen::VectorXd>(problem.robot().start.data(), 7);
  ASSERT_EQ(scene["robot"]["links"].size(), robot.linkShapes(q_start).size());
  EXPECT_EQ(scene["robot"]["links"][0]["link"], robot.linkShapes(q_start)[0].link);
  expectLinksAt(scene["frames"][0], robot, q_start);
  expectLinksAt(scene["frames"][1], robot, q_start);
  EXPECT_FALSE(scene["frames"][0].contains("held"));
}

TEST(HtmlView, PlanFramesFollowTheMotionsWithTheHeldObjectInTheHand) {
  const Problem problem = twoCubes();
  const Plan plan = twoCubesPlan(problem);
  HtmlViewParams params;
  params.max_joint_step = 0.05;
  const json scene = json::parse(sceneJson(problem, &plan, params));
  Robot robot(problem.robot());

  ASSERT_EQ(scene["arrangements"].size(), 4u);
  expectPose(scene["arrangements"][1][0], plan.arrangements[1][0]);
  EXPECT_EQ(scene["plan"]["solved"], true);
  EXPECT_EQ(scene["plan"]["stats"]["nodes"], 4);
  const json& steps = scene["plan"]["steps"];
  ASSERT_EQ(steps.size(), 3u);
  const json& frames = scene["frames"];
  EXPECT_EQ(frames.front()["phase"], "start");
  EXPECT_EQ(frames.back()["phase"], "goal");
  EXPECT_EQ(frames.back()["arrangement"], 3);

  // Frame count: each segment split into ceil(largest joint move / max_joint_step) frames.
  std::size_t expected = 2;
  JointVector last = plan.steps[0].transit.front();
  for (const PlanStep& step : plan.steps) {
    for (const JointPath* path : {&step.transit, &step.transfer}) {
      for (const JointVector& q : *path) {
        expected += std::ceil((q - last).cwiseAbs().maxCoeff() / params.max_joint_step);
        last = q;
      }
    }
  }
  EXPECT_EQ(frames.size(), expected);
  EXPECT_GT(expected, 50u);

  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    EXPECT_EQ(steps[k]["object"], step.object);
    // c0 from the table to the table, the can from the table to the table, c0 onto the can.
    EXPECT_EQ(steps[k]["from_on"], "table");
    EXPECT_EQ(steps[k]["to_on"], k == 2 ? "can" : "table");
    const std::size_t pick = steps[k]["transfer_frame"].get<std::size_t>() - 1;
    // The last TRANSIT frame is at the pick configuration, empty-handed, in arrangement k.
    EXPECT_EQ(frames[pick]["phase"], "transit");
    EXPECT_EQ(frames[pick]["arrangement"], k);
    EXPECT_FALSE(frames[pick].contains("held"));
    expectLinksAt(frames[pick], robot, step.transit.back());
    // Every TRANSFER frame holds the object at TCP * grasp^-1; the last one at the place pose.
    std::size_t f = pick + 1;
    for (; f < frames.size() && frames[f]["phase"] == "transfer"; ++f) {
      ASSERT_TRUE(frames[f].contains("held"));
      EXPECT_EQ(frames[f]["step"], k);
    }
    const json& place = frames[f - 1];
    expectLinksAt(place, robot, step.transfer.back());
    expectPose(place["held"], robot.tcpPose(step.transfer.back()) * step.grasp.inverse());
    EXPECT_LT(se3Distance(poseOf(place["held"]), plan.arrangements[k + 1][step.object]), 1e-4);
    // The first TRANSFER frame has the object still close to where it was picked.
    const Pose first = poseOf(frames[pick + 1]["held"]);
    EXPECT_LT((first.translation() - plan.arrangements[k][step.object].translation()).norm(), 0.06);
  }

  // Finer sampling, more frames.
  params.max_joint_step = 0.01;
  EXPECT_GT(json::parse(sceneJson(problem, &plan, params))["frames"].size(), 4 * frames.size());
}

TEST(HtmlView, APlanThatDoesNotFitTheProblemIsAnInputError) {
  const Problem problem = twoCubes();
  Plan plan = twoCubesPlan(problem);
  Plan bad = plan;
  bad.steps[1].object = 2;
  EXPECT_THROW(sceneJson(problem, &bad), InputError);
  bad = plan;
  bad.steps[2].transfer[1].resize(6);
  EXPECT_THROW(sceneJson(problem, &bad), InputError);
  bad = plan;
  bad.arrangements.pop_back();
  EXPECT_THROW(sceneJson(problem, &bad), InputError);
  HtmlViewParams params;
  params.max_joint_step = 0;
  EXPECT_THROW(sceneJson(problem, &plan, params), InputError);
}

// Issue 33: a timed plan whose last point is at 1e9 s (the plan file's range) would need 3e10
// frames; the count overflowed into an internal error (exit 4) instead of this InputError.
TEST(HtmlView, ATimedPlanTooLongToReplayIsAnInputError) {
  const Problem problem = twoCubes();
  Plan plan = twoCubesPlan(problem);
  plan.timing = timePlan(problem, plan);
  EXPECT_NO_THROW(sceneJson(problem, &plan));
  plan.timing.back().transfer.back().time = 1e9;
  plan.timing.back().open.start = 1e9;
  plan.timing.back().open.end = 1e9 + 1;
  try {
    sceneJson(problem, &plan);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames"), std::string::npos) << e.what();
  }
}

TEST(HtmlView, PageEmbedsSceneAndViewerAndNamesCannotCloseTheScript) {
  Problem::Data data = twoCubes().data();
  data.name = "a </script><b>bold</b> & more";
  data.objects[0].name = "</script>";
  const std::string html = htmlView(Problem(data));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>sast: a &lt;/script&gt;&lt;b&gt;bold&lt;/b&gt; &amp; more</title>"),
            std::string::npos);
  // Exactly two script elements: the data and the viewer.
  std::size_t closes = 0;
  for (auto at = html.find("</script"); at != std::string::npos;
       at = html.find("</script", at + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 2u);
  const json scene = embeddedScene(html);
  EXPECT_EQ(scene["problem"], data.name);
  EXPECT_EQ(scene["objects"][0]["name"], "</script>");
  EXPECT_NE(html.find("sastViewer"), std::string::npos);  // the bundled viewer is in the page
  EXPECT_GT(html.size(), 100000u);                        // and three.js with it
}

/// Runs the sast executable with `args`; its exit status.
int runSast(const std::string& args) {
  const int raw = std::system((std::string(SAST_EXECUTABLE) + " " + args + " 2>/dev/null").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

class ViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sast_view_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ViewCli, WritesTheReplay) {
  const fs::path out = dir_ / "view.html";
  EXPECT_EQ(runSast("view " + std::string(SAST_TEST_DATA) + "/two_cubes.yaml -o " + out.string()),
            0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(embeddedScene(text.str())["problem"], "two-cubes");
  EXPECT_EQ(runSast("view " + std::string(SAST_TEST_DATA) + "/two_cubes.yaml " +
                    std::string(SAST_TEST_DATA) + "/two_cubes_plan.json -o " + out.string()),
            0);
  std::ifstream again(out);
  std::stringstream plan_text;
  plan_text << again.rdbuf();
  EXPECT_EQ(embeddedScene(plan_text.str())["plan"]["steps"].size(), 3u);
}

TEST_F(ViewCli, BadInputIsStatusTwoAndLeavesNoFile) {
  const fs::path out = dir_ / "view.html";
  EXPECT_EQ(runSast("view " + (dir_ / "missing.yaml").string() + " -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "name: x\nrobot: [\n";
  EXPECT_EQ(runSast("view " + bad.string() + " -o " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(runSast("view " + std::string(SAST_TEST_DATA) + "/two_cubes.yaml -o " +
                    (dir_ / "no" / "such" / "dir.html").string()),
            2);
  EXPECT_EQ(runSast("view " + std::string(SAST_TEST_DATA) + "/two_cubes.yaml"), 2);  // no -o
  EXPECT_EQ(runSast("view " + std::string(SAST_TEST_DATA) + "/two_cubes.yaml " + bad.string() +
                    " -o " + out.string()),
            2);  // a plan file that is not JSON
  // Nothing was written: only bad.yaml is in the directory (no partial or temporary file).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace sast
