// SPDX-License-Identifier: BSD-3-Clause
// The library's messages, and those of the libraries under it, through spdlog.
#pragma once

#include <functional>
#include <string>

namespace sast {

/// sast logs through spdlog's default logger (stderr unless the application installs another,
/// at spdlog's level: info unless set). Its own messages and those of DART and OMPL are at debug
/// or trace level, so a library user sees none of them unless asking for them (`sast -v`,
/// spdlog::set_level). Messages are prefixed with their source: "dart: ", "ompl: " (the motion
/// module routes OMPL's messages: docs/formats.md, logging).
///
/// Runs `f` with what it prints on std::cerr (DART's dtwarn and dterr write there) logged at
/// debug level, one message per line, prefixed with "dart: ". std::cerr is one per process:
/// every caller goes through one lock, so that two threads never swap its buffer at once, and
/// the buffer is restored even when `f` throws.
void withCerrLogged(const std::function<void()>& f);

/// `line` without ANSI escape sequences (the colours DART gives its warnings), so that the log
/// stays plain text in a file; withCerrLogged() logs DART's lines through it.
std::string withoutAnsi(const std::string& line);

/// Makes spdlog's default logger write bare messages ("%v") to stderr, as a logger named "sast",
/// unless an application installed a default logger of its own: spdlog's own (unnamed) writes
/// to stdout, where the `sast` command prints its results. The command and the Python module
/// call it before they log anything.
void logToStderr();

}  // namespace sast
