# SPDX-License-Identifier: BSD-3-Clause
# The oracle of tests/support is compiled in here directly: the fuzz preset builds without tests, so the shared
# test-support library (which also needs rapidcheck) does not exist there.
add_library(mrs_fuzz_embed_oracle STATIC ${PROJECT_SOURCE_DIR}/tests/support/src/embedding_oracle.cpp)
target_include_directories(mrs_fuzz_embed_oracle PUBLIC ${PROJECT_SOURCE_DIR}/tests/support/include)
target_link_libraries(mrs_fuzz_embed_oracle PUBLIC mrs::graph PRIVATE mrs_warnings)
if(MRS_BUILD_FUZZ)
  target_compile_options(mrs_fuzz_embed_oracle PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
mrs_add_fuzz_target(embed LIBS mrs::embedding mrs::proofs mrs_fuzz_embed_oracle)
