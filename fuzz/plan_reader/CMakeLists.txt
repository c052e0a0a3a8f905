# SPDX-License-Identifier: BSD-3-Clause
mrs_add_fuzz_target(plan_reader LIBS mrs::planning mrs::core)
