// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// MRS_ASSERT(cond, message): a precondition or invariant. A failure is a bug in mrs or in the caller, never
/// bad input (that is mrs::InputError). Checked in debug and sanitizer builds (when NDEBUG is not defined, or
/// MRS_ALWAYS_ASSERT is), compiled away in release builds.

namespace mrs::detail {
[[noreturn]] void assertion_failed(const char* condition, const char* message, const char* file, int line);
}

#if !defined(NDEBUG) || defined(MRS_ALWAYS_ASSERT)
#define MRS_ASSERT(condition, message)                                                          \
  do {                                                                                          \
    if (!(condition)) ::mrs::detail::assertion_failed(#condition, message, __FILE__, __LINE__); \
  } while (false)
#else
#define MRS_ASSERT(condition, message) \
  do {                                 \
    (void)sizeof(condition);           \
  } while (false)
#endif
