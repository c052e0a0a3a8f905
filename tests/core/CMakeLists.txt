# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(core LIBS mrs::core)
