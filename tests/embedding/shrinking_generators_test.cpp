// SPDX-License-Identifier: BSD-3-Clause
// The shared rapidcheck generators (tests/support) draw the structure itself, so a failing property shrinks to
// a small counterexample (checked on a property that is false on purpose, run through rc::check); the
// permutation generators give permutations and relabel designs faithfully.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <vector>

#include "mrs/test_support/design_generators.hpp"

namespace {

namespace ts = mrs::test_support;
using mrs::graph::Design;
using mrs::graph::ModuleId;

RC_GTEST_PROP(ShrinkingGenerators, APermutationHoldsEveryIndexOnce, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(0, 60);
  std::vector<std::size_t> p = *ts::gen_permutation(n);
  std::sort(p.begin(), p.end());
  std::vector<std::size_t> identity(n);
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  RC_ASSERT(p == identity);
}

RC_GTEST_PROP(ShrinkingGenerators, APermutedDesignIsTheSameLabelledGraph, ()) {
  const Design d = *ts::gen_small_design(12);
  const auto [moved, permutation] = *ts::gen_permuted(d);
  RC_ASSERT(moved.module_count() == d.module_count());
  RC_ASSERT(moved.link_count() == d.link_count());
  for (std::size_t i = 0; i < d.module_count(); ++i) {
    RC_ASSERT(moved.modules()[permutation[i]] == d.modules()[i]);
  }
  for (const auto& l : d.links()) {
    RC_ASSERT(moved.has_link(ModuleId{static_cast<std::uint32_t>(permutation[l.a.index()])},
                             ModuleId{static_cast<std::uint32_t>(permutation[l.b.index()])}));
  }
}

// Listens to nothing: the failure below is expected, so rapidcheck must not list it for reproduction at exit.
class Unrecorded final : public rc::detail::TestListener {
 public:
  void onTestCaseFinished(const rc::detail::CaseDescription& /*description*/) override {}
  void onShrinkTried(const rc::detail::CaseDescription& /*shrink*/, bool /*accepted*/) override {}
  void onTestFinished(const rc::detail::TestMetadata& /*metadata*/, const rc::detail::TestResult& /*result*/) override {
  }
};

// "Every design has fewer than five modules" is false, and the smallest designs that break it have five.
// rapidcheck keeps the last failing input it tries as the counterexample it reports, so the last failing design
// seen is the shrunk one. The module count is a pick of the generator, so the counterexample shrinks to
// exactly five modules whatever the other picks; a generator fed a seed would shrink the seed and report
// whatever design the smaller seed happens to give. Run with the configured parameters (RC_PARAMS).
TEST(ShrinkingGenerators, ACounterexampleShrinksToTheSmallestModuleCountThatBreaksTheProperty) {
  std::optional<Design> first_failing;
  std::optional<Design> last_failing;
  rc::detail::TestMetadata metadata;
  metadata.id = metadata.description = "every design has fewer than five modules (false on purpose)";
  Unrecorded listener;
  const auto property = [&] {
    const Design d = *ts::gen_small_design(12);
    if (d.module_count() >= 5) {
      if (!first_failing) first_failing = d;
      last_failing = d;
    }
    RC_ASSERT(d.module_count() < 5U);
  };
  const rc::detail::TestResult result =
      rc::detail::checkTestable(property, metadata, rc::detail::configuration().testParams, listener);
  ASSERT_TRUE(result.is<rc::detail::FailureResult>());
  ASSERT_TRUE(last_failing.has_value());
  EXPECT_EQ(last_failing->module_count(), 5U)
      << "first failing: " << ts::describe(*first_failing) << "; reported: " << ts::describe(*last_failing);
}

}  // namespace
