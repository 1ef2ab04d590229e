// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sast/core/problem_io.h"
#include "sast/io/html_view.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Problem twoCubes() { return loadProblem(std::string(SAST_TEST_DATA) + "/two_cubes.yaml"); }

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
  const std::vector<double> v = j;
  const Pose back = poseFromXyzQuat(Eigen::Vector3d(v[0], v[1], v[2]),
                                    Eigen::Quaterniond(v[6], v[3], v[4], v[5]));
  EXPECT_TRUE(approxEqual(back, p, 1e-4)) << j.dump();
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
  // Nothing was written: only bad.yaml is in the directory (no partial or temporary file).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace sast
