// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <new>
#include <random>
#include <stdexcept>

#include "sast/core/error.h"

namespace sast {

namespace fs = std::filesystem;

namespace {

/// "<path>: <what>" with the path shortened for a one-line message.
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(printable(path) + ": " + what);
}

std::string errnoText() { return std::strerror(errno); }

/// Closes a file descriptor when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  /// Closes now, reporting close()'s result (a write error may only show there).
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

/// Writes all of `text` to `fd`; false (errno set) on failure.
bool writeAll(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Where `path` leads: its status with symbolic links followed, and, for a regular file or
/// none, the path of the file to replace or create, symbolic links resolved (a dangling link
/// leads to the file it names).
struct Destination {
  fs::file_status status;
  fs::path file;
};

Destination destination(const std::string& path) {
  std::error_code ec;
  Destination d{fs::status(path, ec), fs::path(path)};
  if (fs::is_regular_file(d.status)) {
    d.file = fs::canonical(path, ec);
    if (ec) d.file = path;
  } else if (!fs::exists(d.status) && fs::is_symlink(fs::symlink_status(path, ec))) {
    d.file = fs::weakly_canonical(path, ec);
    if (ec) d.file = path;
  }
  return d;
}

/// The directory a new file `file` goes into.
fs::path directoryOf(const fs::path& file) {
  return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

/// Creates a new file `prefix` + 6 random characters, as mkstemp does but with the permissions
/// of any new file (0666 less the umask), and stores its name in `name`; -1 (errno set) when
/// that fails.
int createUnique(const fs::path& prefix, std::string& name) {
  static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 random{std::random_device{}() ^
                                      static_cast<std::uint64_t>(::getpid())};
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = prefix.string();
    for (int i = 0; i < 6; ++i) name += kChars[random() % (sizeof kChars - 1)];
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

}  // namespace

std::string readInputFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO without a writer must not block (it is rejected below).
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) fail(path, "cannot open file: " + errnoText());
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail(path, "cannot read file: " + errnoText());
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode)) fail(path, "is not a regular file (a FIFO, socket or device)");
  if (static_cast<std::size_t>(st.st_size) > kMaxInputBytes)
    fail(path, "is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB");
  std::string text;
  try {
    text.resize(static_cast<std::size_t>(st.st_size));
  } catch (const std::bad_alloc&) {
    fail(path, "out of memory reading " + std::to_string(st.st_size) + " bytes");
  }
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd.get(), &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, "cannot read file: " + errnoText());
    if (n == 0) break;  // shrank while being read
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

void checkOutputPath(const std::string& path, const std::string& option) {
  const auto bad = [&](const std::string& what) { fail(path, option + ": " + what); };
  if (path.empty()) bad("empty file name");
  const Destination d = destination(path);
  if (fs::is_directory(d.status)) bad("is a directory");
  if (fs::exists(d.status)) {
    if (::access(path.c_str(), W_OK) != 0) bad("cannot write: " + errnoText());
    if (!fs::is_regular_file(d.status)) return;  // a device or FIFO, written directly
  }
  const fs::path dir = directoryOf(d.file);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) bad("directory " + printable(dir.string()) + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    bad("cannot write in directory " + printable(dir.string()) + ": " + errnoText());
}

namespace {
// The temporary file of the AtomicFileWriter alive, for removePendingTemporaryFile() to remove
// from a signal handler: a fixed buffer, set before `pending` is raised.
char pending_name[4096];
volatile std::sig_atomic_t pending = 0;
}  // namespace

void removePendingTemporaryFile() noexcept {
  if (pending) ::unlink(pending_name);
}

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path) {
  const Destination d = destination(path);
  if (fs::is_directory(d.status)) fail(path, "cannot write file: is a directory");
  if (fs::exists(d.status) && !fs::is_regular_file(d.status)) {
    // A device (/dev/stdout, /dev/null) or a FIFO: renaming over it would replace it.
    fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail(path, "cannot write file: " + errnoText());
    return;
  }
  target_ = d.file.string();
  fd_ = createUnique(directoryOf(d.file) / ("." + d.file.filename().string() + "."), tmp_);
  if (fd_ < 0) fail(path, "cannot write file: " + errnoText());
  if (tmp_.size() < sizeof pending_name) {
    std::memcpy(pending_name, tmp_.c_str(), tmp_.size() + 1);
    pending = 1;
  }
  // A replaced file keeps its permissions (a new one gets 0666 less the umask).
  if (fs::exists(d.status) && ::fchmod(fd_, static_cast<mode_t>(d.status.permissions())) != 0)
    discard("cannot write file: " + errnoText());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  pending = 0;
}

void AtomicFileWriter::discard(const std::string& what) {
  ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
  pending = 0;
  fail(path_, what);
}

void AtomicFileWriter::write(const std::string& text) {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::write after commit");
  if (!writeAll(fd_, text)) discard("write failed: " + errnoText());
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::commit twice");
  if (::close(fd_) != 0) {
    fd_ = -1;
    discard("write failed: " + errnoText());
  }
  fd_ = -1;
  if (tmp_.empty()) return;  // a device
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) discard("cannot write file: " + errnoText());
  tmp_.clear();
  pending = 0;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFileWriter file(path);
  file.write(text);
  file.commit();
}

}  // namespace sast
