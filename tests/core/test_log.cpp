// SPDX-License-Identifier: BSD-3-Clause
// DART's coloured warnings reach the log (a file, with -v) as plain text: withCerrLogged()
// logs each line it captures through withoutAnsi().
#include <gtest/gtest.h>

#include "sast/core/log.h"

namespace sast {
namespace {

TEST(Log, AnsiEscapesAreRemoved) {
  EXPECT_EQ(withoutAnsi("\033[1;33mWarning [x.cpp:10]\033[0m rigid"), "Warning [x.cpp:10] rigid");
  EXPECT_EQ(withoutAnsi("plain [1;33m text"), "plain [1;33m text");
  EXPECT_EQ(withoutAnsi("cut \033[1;3"), "cut ");
  EXPECT_EQ(withoutAnsi(""), "");
}

}  // namespace
}  // namespace sast
