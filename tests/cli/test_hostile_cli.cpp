// SPDX-License-Identifier: BSD-3-Clause
// Issue 33 through the `sast` command: a robot that cannot be loaded is bad input (exit 2) for
// `check` as for `plan`, and results that cannot be written to stdout are an error, not exit 0.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_sast.h"

namespace sast {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(SAST_TEST_DATA) + "/";

class HostileCli : public test::CliTest {
 protected:
  /// A problem with the arm6 test arm whose URDF is `urdf` (written by the caller).
  std::string problemWithUrdf(const fs::path& urdf) const {
    std::string text = test::readText(kData + "swap_arm6.yaml");
    const auto replaceLine = [&](const std::string& key, const std::string& line) {
      const std::size_t at = text.find(key);
      text.replace(at, text.find('\n', at) - at, line);
    };
    replaceLine("urdf:", "urdf: '" + urdf.string() + "'");
    replaceLine("packages:", "# no packages");
    replaceLine("tcp_link:", "tcp_link: tool0");
    replaceLine("fingers:", "fingers: [finger_joint]");
    const fs::path problem = dir_ / "problem.yaml";
    std::ofstream(problem) << text;
    return problem.string();
  }

  /// `sast ARGS` with stdout to /dev/full: the exit status, stderr in `err`.
  int toFullDevice(const std::string& args, std::string& err) const {
    const std::string cmd = "'" + std::string(SAST_EXECUTABLE) + "' " + args + " >/dev/full 2>'" +
                            (dir_ / "err").string() + "'";
    const int raw = std::system(cmd.c_str());
    err = test::readText(dir_ / "err");
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
};

TEST_F(HostileCli, ARobotThatCannotBeLoadedIsBadInputForCheckAndPlan) {
  std::ifstream in(kData + "arm6.urdf");
  std::stringstream arm6;
  arm6 << in.rdbuf();
  std::string far = arm6.str();
  far.replace(far.find(R"(<origin xyz="0 0 0.15"/>)"), 24, R"(<origin xyz="0 0 1e300"/>)");
  fs::copy_file(kData + "arm6_gripper.stl", dir_ / "arm6_gripper.stl");
  std::ofstream(dir_ / "far.urdf") << far;
  std::ofstream(dir_ / "empty.urdf") << "";
  for (const auto& [urdf, mention] :
       {std::pair<fs::path, std::string>{dir_ / "missing.urdf", "missing.urdf"},
        {dir_ / "empty.urdf", "empty.urdf"},
        {dir_ / "far.urdf", "<origin xyz>"}}) {
    const std::string problem = problemWithUrdf(urdf);
    for (const std::string command : {"check", "plan --timeout 5"}) {
      const test::CliResult r = sast(command + " '" + problem + "'");
      EXPECT_EQ(r.status, 2) << command << " " << urdf << ": " << r.out << r.err;
      EXPECT_NE(r.err.find(mention), std::string::npos) << command << " " << urdf << ": " << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    }
  }
  // The intact arm: check loads it and judges the arrangements (valid) and the objects (this
  // test's fingers, finger_joint alone at tool0, grasp none of them: exit 1, not 2).
  const test::CliResult ok = sast("check '" + problemWithUrdf(kData + "arm6.urdf") + "'");
  EXPECT_EQ(ok.status, 1) << ok.out << ok.err;
  EXPECT_EQ(ok.out.rfind("start: valid\ngoal: valid\na0: invalid: no grasp", 0), 0u) << ok.out;
}

TEST_F(HostileCli, ResultsThatCannotBeWrittenToStdoutAreAnError) {
  const std::string plan = kData + "two_cubes_plan.json", problem = kData + "two_cubes.yaml";
  for (const std::string& args :
       {std::string("generate reverse --seed 1"), "check '" + problem + "' --json",
        "validate '" + problem + "' '" + plan + "' --json --no-execute",
        "trajectory '" + problem + "' '" + plan + "'", std::string("params")}) {
    std::string err;
    EXPECT_EQ(toFullDevice(args, err), 2) << args << ": " << err;
    EXPECT_NE(err.find("cannot write to stdout"), std::string::npos) << args << ": " << err;
  }
  // A file argument that is the full device: written directly, and the error seen.
  const test::CliResult r = sast("trajectory '" + problem + "' '" + plan + "' -o /dev/full");
  EXPECT_EQ(r.status, 2) << r.err;
}

// A long export streams to its file: its memory stays far below the file's size (9.3 M points
// took 7.5 GB as one string), and SIGTERM during it leaves no temporary file.
TEST_F(HostileCli, TrajectoryExportStreamsAndCleansUpOnSignals) {
  const std::string args = "trajectory '" + kData + "two_cubes.yaml' '" + kData +
                           "two_cubes_plan.json' --period 0.0001 --format ros-json -o '" +
                           (dir_ / "out.csv").string() + "'";
#if defined(__SANITIZE_ADDRESS__)
  // Under ASan the children hold freed memory in its quarantine (256 MB by default): without it,
  // their RSS measures what the program itself holds again (the shadow of that too).
  const char* asan = std::getenv("ASAN_OPTIONS");
  ASSERT_EQ(::setenv("ASAN_OPTIONS",
                     (std::string(asan ? asan : "") + ":quarantine_size_mb=0").c_str(), 1),
            0);
#endif
  // The same export at the timing's own points (a few hundred) gives the baseline.
  const std::string small =
      args.substr(0, args.find(" --period")) + " -o '" + (dir_ / "small.json").string() + "'";
  ASSERT_EQ(sast(small).status, 0);
  struct rusage base {};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &base), 0);
  const test::CliResult r = sast(args);
  ASSERT_EQ(r.status, 0) << r.err;
  struct rusage peak {};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &peak), 0);
  const double size = static_cast<double>(fs::file_size(dir_ / "out.csv"));
  RecordProperty("json_bytes", std::to_string(size));
  RecordProperty("max_rss_kb", std::to_string(peak.ru_maxrss));
  RecordProperty("base_rss_kb", std::to_string(base.ru_maxrss));
  EXPECT_GT(size, 50e6);  // large enough for the bound below to tell streaming from not
  // The text alone, held whole, was the file's size (and the points as much again).
  EXPECT_LT(static_cast<double>(peak.ru_maxrss - base.ru_maxrss) * 1024, 0.25 * size)
      << peak.ru_maxrss << " kB against " << base.ru_maxrss << " kB for " << size << " bytes";
  for (const char* signal : {"TERM", "HUP"}) {
    fs::remove(dir_ / "out.csv");
    const std::string tmp_glob = "'" + dir_.string() + "'/.out.csv.*";
    const std::string cmd = "'" + std::string(SAST_EXECUTABLE) + "' " + args + " 2>/dev/null & " +
                            "pid=$!; while ! ls " + tmp_glob + " >/dev/null 2>&1; do sleep 0.01; " +
                            "done; kill -" + signal + " $pid; wait $pid";
    const int raw = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 128 + (signal[0] == 'T'   ? 15
                                                             : signal[0] == 'I' ? 2
                                                                                : 1))
        << signal << ": " << raw;
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_EQ(entry.path().filename().string().rfind(".out.csv.", 0), std::string::npos)
          << signal << ": " << entry.path();
    EXPECT_FALSE(fs::exists(dir_ / "out.csv")) << signal;
  }
}

// A start equal to the goal: plan writes a plan of no steps, and trajectory exports it as one
// point, the arm at rest at robot.start (it was an error: no timing to export).
TEST_F(HostileCli, APlanOfNoStepsExportsOnePointAtRest) {
  std::string text = test::readText(kData + "two_cubes.yaml");
  const std::size_t start = text.find("start:\n  c0"), goal = text.find("goal:\n  c0");
  text = text.substr(0, goal) + "goal:" + text.substr(start + 6, goal - start - 6);
  std::ofstream(dir_ / "same.yaml") << text;
  const std::string problem = (dir_ / "same.yaml").string(), plan = (dir_ / "plan.json").string();
  const test::CliResult solved = sast("plan '" + problem + "' --seed 1 -o '" + plan + "'");
  ASSERT_EQ(solved.status, 0) << solved.out << solved.err;
  ASSERT_NE(solved.out.find(": 0 steps"), std::string::npos) << solved.out;
  const test::CliResult csv = sast("trajectory '" + problem + "' '" + plan + "' --format csv");
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 2) << csv.out;  // header, point
  EXPECT_EQ(csv.out.substr(csv.out.find('\n') + 1, 4), "0.0,") << csv.out;
  const test::CliResult ros = sast("trajectory '" + problem + "' '" + plan + "' --period 0.01");
  EXPECT_EQ(ros.status, 0) << ros.err;
  EXPECT_NE(ros.out.find("points:\n  - positions: "), std::string::npos) << ros.out;
}

}  // namespace
}  // namespace sast
