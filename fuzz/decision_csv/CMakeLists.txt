# SPDX-License-Identifier: BSD-3-Clause
mrs_add_fuzz_target(decision_csv LIBS mrs::decision)
