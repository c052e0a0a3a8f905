// SPDX-License-Identifier: BSD-3-Clause
// Whether this test binary is built with a sanitizer (the asan-ubsan preset): tests whose cost is the point
// (filling a 192 MiB budget, a thousand catalogue sizes) do less there; the release run does all of it.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define MRS_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define MRS_TEST_SANITIZED 1
#endif
#endif

namespace mrs::testing {
#if defined(MRS_TEST_SANITIZED)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
}  // namespace mrs::testing
