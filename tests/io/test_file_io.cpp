// SPDX-License-Identifier: BSD-3-Clause
// Reading inputs and writing outputs (issue 15): only regular files are read, outputs go
// through a unique temporary file beside the target, devices and FIFOs are written directly and
// symbolic links followed, never replaced.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "sast/core/error.h"
#include "sast/io/file_io.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sast-FileIo-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The InputError message of `f()`, "" when it throws none.
  template <class F>
  static std::string error(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// The names of the files in dir_.
  std::vector<std::string> files() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir_)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

  fs::path dir_;
};

TEST_F(FileIo, ReadsRegularFilesOnly) {
  const fs::path file = dir_ / "p.yaml";
  std::ofstream(file) << "name: x\n";
  EXPECT_EQ(readInputFile(file.string()), "name: x\n");
  EXPECT_EQ(error([&] { readInputFile(dir_.string()); }),
            dir_.string() + ": is a directory, not a file");
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Neither blocks: a FIFO without a writer, a device that never ends.
  EXPECT_NE(error([&] { readInputFile(fifo.string()); }).find("is not a regular file"),
            std::string::npos);
  EXPECT_EQ(error([] { readInputFile("/dev/zero"); }),
            "/dev/zero: is not a regular file (a FIFO, socket or device)");
  EXPECT_NE(error([&] {
              readInputFile((dir_ / "missing").string());
            }).find("missing: cannot open file: No such file or directory"),
            std::string::npos);
}

TEST_F(FileIo, WritesThroughATemporaryFileAndKeepsPermissions) {
  const fs::path file = dir_ / "out.json";
  writeFileAtomically(file.string(), "one");
  EXPECT_EQ(read(file), "one");
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  writeFileAtomically(file.string(), "two");
  EXPECT_EQ(read(file), "two");
  EXPECT_EQ(fs::status(file).permissions(), fs::perms(0640));
  EXPECT_EQ(files(), std::vector<std::string>{"out.json"});
}

// Every writer used path + ".tmp": concurrent writers of one file failed (13 of 200 rounds).
TEST_F(FileIo, ConcurrentWritersDoNotCollide) {
  const fs::path file = dir_ / "same.yaml";
  std::vector<std::thread> writers;
  std::vector<std::string> errors(8);
  for (int w = 0; w < 8; ++w)
    writers.emplace_back([&, w] {
      for (int round = 0; round < 50; ++round) try {
          writeFileAtomically(file.string(), std::string(10000, static_cast<char>('a' + w)));
        } catch (const InputError& e) {
          errors[w] = e.what();
        }
    });
  for (std::thread& t : writers) t.join();
  for (const std::string& e : errors) EXPECT_EQ(e, "");
  const std::string text = read(file);
  ASSERT_EQ(text.size(), 10000u);
  EXPECT_EQ(text.find_first_not_of(text[0]), std::string::npos) << "one writer's whole text";
  EXPECT_EQ(files(), std::vector<std::string>{"same.yaml"});
}

TEST_F(FileIo, FollowsSymbolicLinksAndWritesDevicesDirectly) {
  const fs::path real = dir_ / "real.json", link = dir_ / "link.json";
  std::ofstream(real) << "old";
  fs::create_symlink(real, link);
  writeFileAtomically(link.string(), "new");
  EXPECT_TRUE(fs::is_symlink(link)) << "the link stays a link";
  EXPECT_EQ(read(real), "new");
  // A link to a device: the device is written, neither it nor the link replaced.
  const fs::path null_link = dir_ / "null.json";
  fs::create_symlink("/dev/null", null_link);
  writeFileAtomically(null_link.string(), "discarded");
  EXPECT_TRUE(fs::is_symlink(null_link));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  writeFileAtomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(files(), (std::vector<std::string>{"link.json", "null.json", "real.json"}));
}

TEST_F(FileIo, ChecksOutputPathsBeforeTheWork) {
  EXPECT_EQ(error([&] { checkOutputPath((dir_ / "ok.json").string(), "-o"); }), "");
  EXPECT_EQ(error([] { checkOutputPath("/dev/null", "-o"); }), "");
  EXPECT_NE(error([&] {
              checkOutputPath((dir_ / "missing" / "x.html").string(), "--html");
            }).find("x.html: --html: directory "),
            std::string::npos);
  EXPECT_EQ(error([&] { checkOutputPath(dir_.string(), "--log"); }),
            dir_.string() + ": --log: is a directory");
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path ro = dir_ / "ro";
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(error([&] {
                checkOutputPath((ro / "s.md").string(), "--summary");
              }).find("cannot write in directory"),
              std::string::npos);
  }
  EXPECT_EQ(files(), std::vector<std::string>{}) << "checking writes nothing";
}

TEST_F(FileIo, WriteFailuresLeaveNoTemporaryFile) {
  EXPECT_NE(error([&] {
              writeFileAtomically((dir_ / "no" / "x").string(), "t");
            }).find("cannot write file"),
            std::string::npos);
  EXPECT_NE(error([&] { writeFileAtomically(dir_.string(), "t"); }).find("is a directory"),
            std::string::npos);
  // /dev/full fails every write.
  if (fs::exists("/dev/full")) {
    EXPECT_NE(error([] { writeFileAtomically("/dev/full", "t"); }).find("write failed"),
              std::string::npos);
  }
  EXPECT_EQ(files(), std::vector<std::string>{});
}

}  // namespace
}  // namespace sast
