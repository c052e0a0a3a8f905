// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The three channels for things going wrong (docs/style.md rule 6):
/// - a broken precondition is a bug: MRS_ASSERT (see assert.hpp);
/// - an expected outcome (no, undecided) is a value in a result;
/// - bad input throws mrs::InputError, caught once in the `mrs` tool, which prints it and exits with code 2.

#include <stdexcept>
#include <string>

namespace mrs {

/// Bad input: a file, a position in it (a JSON path such as `modules[3].cell`, or `line 4, column 2`) and what
/// was expected there. `what()` is the whole one-line message: `FILE: POSITION: EXPECTED`.
class InputError : public std::runtime_error {
 public:
  /// \param source the file name as the user gave it (`-` or `<stdin>` for standard input, `<string>` for text)
  /// \param position where in the source: a JSON path, `line L, column C`, or empty for the whole input
  /// \param message what was expected, or what is wrong, in the user's terms
  InputError(std::string source, std::string position, std::string message);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::string& position() const noexcept { return position_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string source_;
  std::string position_;
  std::string message_;
};

/// Exit codes of the `mrs` tool (docs/cli.md).
enum class ExitCode : int { success = 0, no = 1, input_error = 2, undecided = 3 };

}  // namespace mrs
