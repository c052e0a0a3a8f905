# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(graph LIBS mrs::graph)
