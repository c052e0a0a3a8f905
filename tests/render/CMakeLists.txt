# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(render LIBS mrs::render)
