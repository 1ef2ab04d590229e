// SPDX-License-Identifier: BSD-3-Clause
// Reading the files sast takes (problem, plan) and writing those it produces (problem, plan,
// HTML replay, benchmark log and summary).
#pragma once

#include <cstddef>
#include <string>

namespace sast {

/// The largest input file read (256 MiB): far above any problem or plan, and a bound on what a
/// file that never ends (a device) could make sast read.
inline constexpr std::size_t kMaxInputBytes = std::size_t(256) << 20;

/// The whole content of the input file `path`. Throws InputError naming the file when it cannot
/// be opened, is not a regular file (a directory, FIFO or device: reading one may block or never
/// end), is larger than kMaxInputBytes or cannot be read.
std::string readInputFile(const std::string& path);

/// Throws InputError (naming `path` and `option`, the flag that named it) when `path` could not
/// be written: its directory does not exist or is not writable, or it is a directory. Commands
/// check every output before the work starts, so that hours of work are not lost at the end.
void checkOutputPath(const std::string& path, const std::string& option);

/// Writes `text` to `path` so that a reader never sees a partial file and concurrent writers do
/// not collide: into a fresh temporary file beside the target (mkstemp, ".NAME.XXXXXX"),
/// renamed onto it. A symbolic link is followed (its target is replaced, not the link); a target
/// that exists and is not a regular file (a device such as /dev/stdout, a FIFO) is written
/// directly, never replaced. Throws InputError when the file cannot be written; no temporary
/// file is left behind.
void writeFileAtomically(const std::string& path, const std::string& text);

/// A file written in pieces, as writeFileAtomically() writes it whole (it is one piece): into a
/// temporary file beside the target, renamed onto it by commit(); a device or FIFO is written
/// directly. Destroyed without commit() (an exception, an error) it removes its temporary file.
/// Each call throws InputError naming the file when it cannot be written. One at a time.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::string& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(const std::string& text);
  /// Closes the file and renames it onto the target.
  void commit();

 private:
  [[noreturn]] void discard(const std::string& what);

  std::string path_, target_, tmp_;
  int fd_ = -1;
};

/// Removes the temporary file of the AtomicFileWriter being written, if any; async-signal-safe,
/// for the handlers of the signals that end the process (SIGINT, SIGTERM, SIGHUP).
void removePendingTemporaryFile() noexcept;

}  // namespace sast
