// SPDX-License-Identifier: BSD-3-Clause
// The "clustering" section of `mrs demo` (order 50): the thesis' Roombots scenario for RUN, VP and the
// centralised baseline (μ = 30 with --quick, else 30, 50 and 100), its figures (like Fig. 4.3–4.6) and its table
// beside the thesis' numbers. The scenario code lives in scenario_roombots.cpp, shared with `mrs scenario roombots`.
#if defined(MRS_HAVE_CLUSTERING) && defined(MRS_HAVE_PLANNING) && defined(MRS_HAVE_CONTROLLER)

#include "registry.hpp"

namespace mrs::cli {
// Defined in scenario_roombots.cpp (no header: the two command files are the only users).
void run_roombots_demo(DemoContext& context);
}  // namespace mrs::cli

namespace {

const mrs::cli::DemoRegistrar kClusteringDemo{
    "clustering", 50, [](mrs::cli::DemoContext& context) { mrs::cli::run_roombots_demo(context); }};

}  // namespace

#endif
