// SPDX-License-Identifier: BSD-3-Clause
// Every witness decide() returns passes the independent checker, and every mutation of a good witness (a path
// dropped, a module reused, injectivity broken, a function removed) is rejected.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "mrs/embedding/embed.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace mrs::embedding {
namespace {

namespace ts = mrs::test_support;

/// A yes-instance with its witness: super from any family, sub a minor of it, decided by `auto`.
struct YesCase {
  graph::Design sub;
  graph::Design super;
  proofs::EmbeddingWitness witness;
};

/// decide() on a pair; the yes-instance with its witness, or nullopt when the answer is not yes.
std::optional<YesCase> yes_case(const ts::DesignPair& pair, std::uint64_t solver_seed) {
  EmbedParams p;
  p.seed = solver_seed;
  p.deadline = mrs::Deadline::after(5.0);
  EmbedResult r = decide(pair.sub, pair.super, p);
  if (r.answer != Answer::yes) return std::nullopt;
  return YesCase{pair.sub, pair.super, *r.witness};
}

/// The same from a fixed seed (for the loop over seeds below).
std::optional<YesCase> yes_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return yes_case(ts::random_design_pair(rng, 7, 12), seed);
}

/// rapidcheck: a pair drawn by gen_design_pair (so a counterexample shrinks the designs) and a solver seed.
std::optional<YesCase> arbitrary_yes_case() {
  const auto pair = *ts::gen_design_pair(7, 12);
  return yes_case(pair, *rc::gen::inRange<std::uint64_t>(0, 1000));
}

// decide() itself gates every yes through proofs::check_embedding; this property is the test of that gate: it
// checks the witness against the caller's own designs (a gate that checked an intermediate tree or a relabelled
// copy would pass itself and fail here). Other tests of decide() do not repeat the check.
RC_GTEST_PROP(WitnessChecker, EveryYesFromDecideCarriesAWitnessTheCheckerAccepts, ()) {
  const auto pair = *ts::gen_design_pair(7, 12);
  EmbedParams p;
  p.seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
  p.deadline = mrs::Deadline::after(5.0);
  const EmbedResult r = decide(pair.sub, pair.super, p);
  RC_TAG(to_string(r.answer));
  RC_ASSERT(r.witness.has_value() == (r.answer == Answer::yes));
  if (r.witness) {
    const proofs::CheckResult check = proofs::check_embedding(pair.sub, pair.super, *r.witness);
    if (!check) RC_FAIL(check.reason + " (" + pair.family + ", solver seed " + std::to_string(p.seed) + ")");
  }
}

RC_GTEST_PROP(WitnessChecker, RejectsAWitnessWithAPathDropped, ()) {
  const auto c = arbitrary_yes_case();
  RC_PRE(c.has_value() && !c->witness.paths.empty());
  proofs::EmbeddingWitness w = c->witness;
  w.paths.erase(w.paths.begin() + *rc::gen::inRange<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(w.paths.size())));
  RC_ASSERT(!proofs::check_embedding(c->sub, c->super, w).ok);
}

RC_GTEST_PROP(WitnessChecker, RejectsAWitnessWhosePathReusesAnImage, ()) {
  const auto c = arbitrary_yes_case();
  RC_PRE(c.has_value() && c->sub.module_count() >= 2);
  proofs::EmbeddingWitness w = c->witness;
  // Route the path of a link through the image of a module that is not one of its ends.
  const std::size_t p = *rc::gen::inRange<std::size_t>(0, w.paths.size());
  RC_PRE(p < w.paths.size());
  auto& lp = w.paths[p];
  std::optional<graph::ModuleId> other;
  for (std::size_t i = 0; i < w.image.size(); ++i) {
    if (i != lp.sub_a.index() && i != lp.sub_b.index()) other = w.image[i];
  }
  RC_PRE(other.has_value());
  lp.path.insert(lp.path.begin() + 1, *other);
  RC_ASSERT(!proofs::check_embedding(c->sub, c->super, w).ok);
}

TEST(WitnessChecker, RejectsAWitnessWhosePathsShareAModule) {
  // Witnesses with a path of length two or more are a minority, so walk fixed seeds until 100 are mutated.
  std::size_t mutated = 0;
  for (std::uint64_t seed = 0; seed < 20000 && mutated < 100; ++seed) {
    const auto c = yes_case(seed);
    if (!c || c->witness.paths.size() < 2) continue;
    proofs::EmbeddingWitness w = c->witness;
    std::optional<std::size_t> donor;
    for (std::size_t p = 0; p < w.paths.size(); ++p) {
      if (w.paths[p].path.size() >= 3) donor = p;
    }
    if (!donor) continue;
    // Copy an interior module of one path into the interior of another.
    const graph::ModuleId shared = w.paths[*donor].path[1];
    const std::size_t victim = (*donor + 1) % w.paths.size();
    w.paths[victim].path.insert(w.paths[victim].path.begin() + 1, shared);
    ASSERT_FALSE(proofs::check_embedding(c->sub, c->super, w).ok) << "seed " << seed;
    ++mutated;
  }
  EXPECT_EQ(mutated, 100U);
}

RC_GTEST_PROP(WitnessChecker, RejectsAWitnessThatIsNotInjective, ()) {
  const auto c = arbitrary_yes_case();
  RC_PRE(c.has_value() && c->sub.module_count() >= 2);
  proofs::EmbeddingWitness w = c->witness;
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, w.image.size());
  const std::size_t j = (i + 1) % w.image.size();
  w.image[j] = w.image[i];
  RC_ASSERT(!proofs::check_embedding(c->sub, c->super, w).ok);
}

RC_GTEST_PROP(WitnessChecker, RejectsAWitnessOnceTheImageLosesAFunction, ()) {
  const auto c = arbitrary_yes_case();
  RC_PRE(c.has_value());
  std::optional<std::size_t> with_function;
  for (std::size_t i = 0; i < c->sub.module_count(); ++i) {
    if (!c->sub.modules()[i].functions.empty()) with_function = i;
  }
  RC_PRE(with_function.has_value());
  const std::string lost = c->sub.modules()[*with_function].functions.names().front();
  std::vector<graph::Module> modules(c->super.modules().begin(), c->super.modules().end());
  auto& target = modules[c->witness.image[*with_function].index()];
  std::vector<std::string> names = target.functions.names();
  names.erase(std::find(names.begin(), names.end(), lost));
  target.functions = graph::FunctionSet(names);
  const graph::Design weaker = graph::Design::with_links(
      c->super.name(), modules, std::vector<graph::Link>(c->super.links().begin(), c->super.links().end()));
  RC_ASSERT(proofs::check_embedding(c->sub, c->super, c->witness).ok);
  RC_ASSERT(!proofs::check_embedding(c->sub, weaker, c->witness).ok);
}

}  // namespace
}  // namespace mrs::embedding
