# SPDX-License-Identifier: BSD-3-Clause
if(TARGET mrs::campaign)
  mrs_add_fuzz_target(results_reader LIBS mrs::campaign mrs::core)
endif()
