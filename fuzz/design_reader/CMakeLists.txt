# SPDX-License-Identifier: BSD-3-Clause
mrs_add_fuzz_target(design_reader LIBS mrs::graph)
