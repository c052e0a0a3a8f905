// SPDX-License-Identifier: BSD-3-Clause
// mrs::InputError's one-line message (docs/design/model.md: every error names the file, the position and what was
// expected) and the tool's exit codes (docs/cli.md).
#include <gtest/gtest.h>

#include <string>

#include "mrs/core/error.hpp"

namespace {

TEST(InputError, TheMessageIsFilePositionAndWhatWasExpected) {
  const mrs::InputError e("chair.json", "modules[3].cell", "three integers");
  EXPECT_EQ(std::string(e.what()), "chair.json: modules[3].cell: three integers");
  EXPECT_EQ(e.source(), "chair.json");
  EXPECT_EQ(e.position(), "modules[3].cell");
  EXPECT_EQ(e.message(), "three integers");
}

TEST(InputError, AnEmptyPositionIsLeftOut) {
  const mrs::InputError e("-", "", "a JSON document");
  EXPECT_EQ(std::string(e.what()), "-: a JSON document");
}

TEST(InputError, IsARuntimeError) {
  try {
    throw mrs::InputError("f", "line 2, column 5", "a digit");
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "f: line 2, column 5: a digit");
    return;
  }
  ADD_FAILURE() << "not caught as std::runtime_error";
}

TEST(ExitCode, MatchesTheSpec) {
  EXPECT_EQ(static_cast<int>(mrs::ExitCode::success), 0);
  EXPECT_EQ(static_cast<int>(mrs::ExitCode::no), 1);
  EXPECT_EQ(static_cast<int>(mrs::ExitCode::input_error), 2);
  EXPECT_EQ(static_cast<int>(mrs::ExitCode::undecided), 3);
}

}  // namespace
