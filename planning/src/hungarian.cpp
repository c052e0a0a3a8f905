// SPDX-License-Identifier: BSD-3-Clause
// The 32-bit column relaxation of the dense Hungarian (hungarian.hpp), cloned for AVX2 (eight lanes instead of
// SSE2's four) and the baseline; the loader picks the clone for the processor. Integer arithmetic, so both
// clones give the same results.
#include "hungarian.hpp"

namespace mrs::planning::detail {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
std::int32_t
relax_columns_int32(std::size_t m, const std::int32_t* row, std::int32_t barred, std::int32_t shift, std::int32_t step,
                    std::int32_t* mv, std::int32_t* wy, const std::int32_t* vv, const std::int32_t* us) {
  return relax_columns<std::int32_t>(m, row, barred, shift, step, mv, wy, vv, us);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
std::int32_t
relax_columns_int32(std::size_t m, const std::int16_t* row, std::int32_t barred, std::int32_t shift, std::int32_t step,
                    std::int32_t* mv, std::int32_t* wy, const std::int32_t* vv, const std::int32_t* us) {
  return relax_columns<std::int32_t>(m, row, barred, shift, step, mv, wy, vv, us);
}

}  // namespace mrs::planning::detail
