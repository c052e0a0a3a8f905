// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Strict validators for numeric flags. CLI11 converts "-1" into a huge unsigned number, "1e20" into 2^64 − 1 and
// "nan" into a double that passes every range check; these validators see the text before CLI11 converts it and
// accept only what they promise, so that no value is ever wrapped, clamped or replaced by a default. Their
// messages read `--modules: expected an integer from 1 to 10000000, got -1` (CLI11 puts the option's name first).
// Also what every command builds from its options before reading: the deadline, and the one-reader rule of stdin.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>

#include "mrs/core/deadline.hpp"
#include "mrs/core/error.hpp"

namespace mrs::cli {

/// Shortens what the user typed for a message: a 10^6-digit number must not echo itself.
inline std::string shown(const std::string& text) {
  constexpr std::size_t kShown = 40;
  return text.size() <= kShown ? text : text.substr(0, kShown) + "...";
}

/// A whole number in [lo, hi], written in decimal digits (a leading minus only when lo < 0).
inline CLI::Validator integer_in(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const std::string expected = fmt::format("expected an integer from {} to {}, got {}", lo, hi, shown(text));
        std::size_t i = text.size() > 0 && text[0] == '-' ? 1 : 0;
        if (i == text.size()) return expected;
        for (std::size_t k = i; k < text.size(); ++k)
          if (text[k] < '0' || text[k] > '9') return expected;
        // Compare as text first so that 10^6 digits cannot overflow the conversion.
        const std::string digits = text.substr(i);
        const std::size_t first = digits.find_first_not_of('0');
        const std::string significant = first == std::string::npos ? "0" : digits.substr(first);
        if (significant.size() > 18) return expected;
        const std::int64_t magnitude = std::stoll(significant);
        const std::int64_t value = i == 1 ? -magnitude : magnitude;
        if (value < lo || value > hi) return expected;
        return {};
      },
      fmt::format("INT in [{}, {}]", lo, hi));
}

/// The largest value a seed option accepts (seeds are 64-bit, but 2^63 − 1 keeps the text check simple).
inline constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();

/// A finite decimal number in [lo, hi] (no nan, no inf, no hexadecimal); `positive` excludes lo itself.
inline CLI::Validator real_in(double lo, double hi, bool exclude_lo = false) {
  const auto bound = [](double v) { return fmt::format("{:g}", v); };
  const std::string range = exclude_lo ? fmt::format("greater than {} and at most {}", bound(lo), bound(hi))
                                       : fmt::format("from {} to {}", bound(lo), bound(hi));
  return CLI::Validator(
      [lo, hi, exclude_lo, range](std::string& text) -> std::string {
        const std::string expected = fmt::format("expected a number {}, got {}", range, shown(text));
        if (text.empty()) return expected;
        for (const char c : text)
          if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' ||
                c == 'E'))
            return expected;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || !std::isfinite(value)) return expected;
        if (value < lo || value > hi || (exclude_lo && value == lo)) return expected;
        return {};
      },
      exclude_lo ? fmt::format("NUMBER in ({}, {}]", bound(lo), bound(hi))
                 : fmt::format("NUMBER in [{}, {}]", bound(lo), bound(hi)));
}

/// The largest finite value a "no upper limit" real option accepts, printed short.
inline constexpr double kLargeReal = 1e300;

/// A command's deadline from its `--time-limit` (none: never), built once as the command's handler starts, before
/// it reads its inputs: the limit covers the whole command, reading and checking included, and the library's
/// layers share it (mrs/core/deadline.hpp).
inline mrs::Deadline command_deadline(std::optional<double> seconds) {
  return seconds ? mrs::Deadline::after(*seconds) : mrs::Deadline{};
}

/// Throws mrs::InputError (source `<stdin>`) when more than one of a command's `inputs` is `-`: standard input can
/// be read only once. Called before any input is read, so that the message names the cause rather than the second
/// reader's parse error. Empty inputs (options not given) never count.
inline void refuse_stdin_twice(std::initializer_list<std::string> inputs) {
  if (std::count(inputs.begin(), inputs.end(), std::string("-")) < 2) return;
  throw mrs::InputError("<stdin>", "",
                        inputs.size() == 2 ? "standard input can be read only once; give a file for the other input"
                                           : "standard input can be read only once; give files for the other inputs");
}

}  // namespace mrs::cli
