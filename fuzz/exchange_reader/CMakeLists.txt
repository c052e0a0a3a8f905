# SPDX-License-Identifier: BSD-3-Clause
mrs_add_fuzz_target(exchange_reader LIBS mrs::graph)
