// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/core/error.hpp"

#include <cstdio>
#include <cstdlib>

#include "mrs/core/assert.hpp"

namespace mrs {
namespace {
std::string compose(const std::string& source, const std::string& position, const std::string& message) {
  std::string out = source;
  if (!position.empty()) out += ": " + position;
  out += ": " + message;
  return out;
}
}  // namespace

InputError::InputError(std::string source, std::string position, std::string message)
    : std::runtime_error(compose(source, position, message)),
      source_(std::move(source)),
      position_(std::move(position)),
      message_(std::move(message)) {}

namespace detail {
void assertion_failed(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "mrs: internal error: assertion `%s` failed at %s:%d: %s\n", condition, file, line, message);
  std::abort();
}
}  // namespace detail
}  // namespace mrs
