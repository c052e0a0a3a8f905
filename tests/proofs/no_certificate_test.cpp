// SPDX-License-Identifier: BSD-3-Clause
// check_no_embedding on hand-made certificates: each kind accepted when its argument holds and rejected, with a
// reason, when one item is wrong. (Certificates from decide() and tampering with them: tests/embedding.)

#include <gtest/gtest.h>

#include "mrs/proofs/no_certificate.hpp"
#include "mrs/test_support/classic_designs.hpp"

namespace mrs::proofs {
namespace {

namespace ts = mrs::test_support;
using graph::ModuleId;

ModuleId m(std::uint32_t i) { return ModuleId{i}; }

NoCertificate counting(CountedClass c, std::size_t sub, std::size_t super, std::size_t degree = 0) {
  return {CountingCertificate{c, degree, sub, super}};
}

TEST(NoCertificateChecker, AcceptsAHubOfDegreeThreeIntoAPathAndRejectsAWrongCount) {
  const auto star = ts::star_design(3);
  const auto path = ts::path_design(5);
  EXPECT_TRUE(check_no_embedding(star, path, counting(CountedClass::degree_at_least, 1, 0, 3)).ok);
  const CheckResult wrong = check_no_embedding(star, path, counting(CountedClass::degree_at_least, 2, 0, 3));
  EXPECT_FALSE(wrong.ok);
  EXPECT_NE(wrong.reason.find("not 2"), std::string::npos) << wrong.reason;
  // Degree at least 2: one hub against three inner path modules is no shortage.
  EXPECT_FALSE(check_no_embedding(star, path, counting(CountedClass::degree_at_least, 1, 3, 2)).ok);
}

TEST(NoCertificateChecker, CountsCycleRankAndLeavesOnlyWhereTheyArgue) {
  EXPECT_TRUE(check_no_embedding(ts::cycle_design(4), ts::path_design(5), counting(CountedClass::cycle_rank, 1, 0)).ok);
  EXPECT_TRUE(check_no_embedding(ts::star_design(3), ts::path_design(5), counting(CountedClass::leaves, 3, 2)).ok);
  // The leaf argument needs two trees: a cycle has no leaves, but the star still does not fit... for another reason.
  EXPECT_FALSE(check_no_embedding(ts::star_design(3), ts::cycle_design(5), counting(CountedClass::leaves, 3, 0)).ok);
  EXPECT_FALSE(check_no_embedding(ts::path_design(2), ts::path_design(5), counting(CountedClass::modules, 2, 5)).ok);
}

TEST(NoCertificateChecker, AcceptsAClosedHallSetWithItsExactNeighbourhoodOnly) {
  const auto sub = ts::with_functions(ts::path_design(3), {{"grip"}, {}, {"grip"}});
  const auto super = ts::with_functions(ts::path_design(4), {{}, {"grip"}, {}, {}});
  EXPECT_TRUE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(2)}, {m(1)}}}).ok);
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0)}, {}}}).ok);            // not closed
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(2)}, {}}}).ok);      // 1 is compatible
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(2)}, {m(2)}}}).ok);  // 2 holds no member
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(0)}, {m(1)}}}).ok);  // listed twice
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(1), m(2)}, {m(0), m(1), m(2), m(3)}}}).ok);
}

graph::Design tree_of(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& links) {
  std::vector<graph::Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = graph::ModuleLabel(static_cast<std::uint64_t>(i));
  std::vector<graph::Link> l;
  for (const auto& [a, b] : links) l.push_back({m(a), m(b)});
  return graph::Design::with_links("tree", std::move(modules), std::move(l));
}

// The path 3-1-0-2-4 (rooted at its middle 0) into the spider 0-1, 0-2, 0-3-4: both of 0's children need a branch
// with room for one more module, and only one branch has it, at 0 (the leg 3-4) and at 3 (the side of 0). Every
// other R(0, w | ⊥) fails by a local rule (w has fewer than two branches); the checker derives every D itself.
graph::Design path5() { return tree_of(5, {{0, 1}, {0, 2}, {1, 3}, {2, 4}}); }
graph::Design spider() { return tree_of(5, {{0, 1}, {0, 2}, {0, 3}, {3, 4}}); }

TreeTableCertificate path_into_spider() {
  TreeTableEntry at_hub{m(0), m(0), std::nullopt, {m(1), m(2)}, {m(3)}};
  TreeTableEntry at_knee{m(0), m(3), std::nullopt, {m(1), m(2)}, {m(0)}};
  return TreeTableCertificate{m(0), m(0), {at_hub, at_knee}};
}

TEST(NoCertificateChecker, ReplaysATreeTableAndRejectsItWithAnEntryMissingOrABranchLeftOut) {
  const CheckResult ok = check_no_embedding(path5(), spider(), {path_into_spider()});
  EXPECT_TRUE(ok.ok) << ok.reason;
  // K1,3 into a path needs no entry at all: three children never fit two branches.
  EXPECT_TRUE(check_no_embedding(ts::star_design(3), ts::path_design(5), {TreeTableCertificate{m(0), m(0), {}}}).ok);
  TreeTableCertificate missing = path_into_spider();
  missing.entries.pop_back();
  EXPECT_FALSE(check_no_embedding(path5(), spider(), {missing}).ok);
  TreeTableCertificate narrow = path_into_spider();
  narrow.entries[0].reach = {};  // the leg 3-4 is still open to both children
  const CheckResult r = check_no_embedding(path5(), spider(), {narrow});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("outside the reach"), std::string::npos) << r.reason;
  TreeTableCertificate needless = path_into_spider();
  needless.entries.push_back({m(0), m(1), std::nullopt, {m(1), m(2)}, {}});  // a leaf of the spider: local rule
  EXPECT_FALSE(check_no_embedding(path5(), spider(), {needless}).ok);
  // An entry below a module without entries is read by nothing (only a parent's Hall sets read a module's D).
  TreeTableCertificate unused = path_into_spider();
  unused.entries.insert(unused.entries.begin(), {m(3), m(0), std::nullopt, {}, {}});
  const CheckResult u = check_no_embedding(path5(), spider(), {unused});
  EXPECT_FALSE(u.ok);
  EXPECT_NE(u.reason.find("used by nothing"), std::string::npos) << u.reason;
  // The same table says nothing about a super-design with a cycle.
  EXPECT_FALSE(check_no_embedding(path5(), ts::cycle_design(5), {path_into_spider()}).ok);
}

TEST(NoCertificateChecker, ReplaysAnExitLogThatEndsInAContradictionOnly) {
  // Two grip modules into a super with one: the function group is short at once.
  const auto sub = ts::with_functions(ts::path_design(2), {{"grip"}, {"grip"}});
  const auto super = ts::with_functions(ts::path_design(3), {{"grip"}, {}, {}});
  ExitStep short_group;
  short_group.kind = ExitStep::Kind::short_group;
  short_group.group = {m(0), m(1)};
  EXPECT_TRUE(check_no_embedding(sub, super, {ExitCertificate{{short_group}}}).ok);
  ExitStep forced;
  forced.group = {m(0)};  // one candidate for module 0 alone: forced, then the log must still end in a contradiction
  EXPECT_FALSE(check_no_embedding(sub, super, {ExitCertificate{{forced}}}).ok);
  EXPECT_FALSE(check_no_embedding(sub, super, {ExitCertificate{{short_group, short_group}}}).ok);
}

SearchCertificate search_log(const std::vector<std::pair<SearchStep::Kind, std::uint32_t>>& steps) {
  SearchCertificate c;
  for (const auto& [kind, value] : steps) c.steps.push_back(SearchStep{kind, value});
  return c;
}

TEST(SearchLogChecker, ReplaysATriangleIntoAPathAndRejectsEachBrokenStep) {
  // The triangle's modules have degree 2; only the path's middle module has degree 2, so once 0 takes it, 1 has
  // no candidate.
  using K = SearchStep::Kind;
  const auto triangle = ts::cycle_design(3);
  const auto path = ts::path_design(3);
  const auto ok = search_log({{K::place, 0}, {K::to, 1}, {K::fail_empty, 1}, {K::done, 0}});
  EXPECT_TRUE(check_no_embedding(triangle, path, {ok}).ok) << check_no_embedding(triangle, path, {ok}).reason;
  // The end module 0 is no candidate (degree 1), 1 tried twice, the closing done missing, a step too many.
  EXPECT_FALSE(
      check_no_embedding(triangle, path, {search_log({{K::place, 0}, {K::to, 0}, {K::fail_empty, 1}, {K::done, 0}})})
          .ok);
  EXPECT_FALSE(
      check_no_embedding(
          triangle, path,
          {search_log({{K::place, 0}, {K::to, 1}, {K::fail_empty, 1}, {K::to, 1}, {K::fail_empty, 1}, {K::done, 0}})})
          .ok);
  EXPECT_FALSE(check_no_embedding(triangle, path, {search_log({{K::place, 0}, {K::to, 1}, {K::fail_empty, 1}})}).ok);
  EXPECT_FALSE(
      check_no_embedding(triangle, path,
                         {search_log({{K::place, 0}, {K::to, 1}, {K::fail_empty, 1}, {K::done, 0}, {K::done, 0}})})
          .ok);
  // A candidate never tried: with no branch at all the placement of 0 is not exhausted.
  EXPECT_FALSE(check_no_embedding(triangle, path, {search_log({{K::place, 0}, {K::done, 0}})}).ok);
  // Fail rules that do not hold: 3 unplaced against 3 free modules; 0 is not placed.
  EXPECT_FALSE(check_no_embedding(triangle, path, {search_log({{K::fail_count, 0}})}).ok);
  EXPECT_FALSE(check_no_embedding(triangle, path, {search_log({{K::fail_exits, 0}})}).ok);
  // An empty log, and a module index outside the sub-design.
  EXPECT_FALSE(check_no_embedding(triangle, path, {SearchCertificate{}}).ok);
  EXPECT_FALSE(check_no_embedding(triangle, path, {search_log({{K::place, 7}, {K::done, 0}})}).ok);
}

TEST(SearchLogChecker, RejectsALogThatHidesAnEmbedding) {
  // A link into a path of three: placing both ends next to each other and finishing the link is an embedding.
  using K = SearchStep::Kind;
  const auto link = ts::path_design(2);
  const auto path = ts::path_design(3);
  const CheckResult r = check_no_embedding(
      link, path,
      {search_log({{K::place, 0}, {K::to, 0}, {K::place, 1}, {K::to, 1}, {K::finish, 0}, {K::fail_count, 0}})});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("embedding"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace mrs::proofs

namespace mrs::proofs {
namespace {

NoCertificate clausal(std::string proof) { return {ClausalCertificate{std::move(proof)}}; }

TEST(ClausalChecker, AcceptsAnEmptyProofOnlyWhereTheFormulaRefutesItself) {
  // A hub of degree 3 has no image in a path: its exactly-one clause is empty, so no lemma is needed.
  EXPECT_TRUE(check_no_embedding(ts::star_design(3), ts::path_design(5), clausal("")).ok);
  // A 5-cycle does not fit in a 4-cycle either (five modules), but unit propagation alone does not show it: a
  // pigeonhole. (A triangle into a path it does show, through the counts of used links.)
  EXPECT_TRUE(check_no_embedding(ts::cycle_design(3), ts::path_design(5), clausal("")).ok);
  const CheckResult empty = check_no_embedding(ts::cycle_design(5), ts::cycle_design(4), clausal(""));
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.reason.find("without the empty clause"), std::string::npos) << empty.reason;
}

TEST(ClausalChecker, RejectsTheBareEmptyClauseMalformedBytesAndAnyProofForAPairThatEmbeds) {
  const std::string bare_empty("a\0", 2);
  const CheckResult bare = check_no_embedding(ts::cycle_design(5), ts::cycle_design(4), clausal(bare_empty));
  EXPECT_FALSE(bare.ok);
  EXPECT_NE(bare.reason.find("unit propagation"), std::string::npos) << bare.reason;
  EXPECT_FALSE(check_no_embedding(ts::cycle_design(5), ts::cycle_design(4), clausal("x")).ok);
  EXPECT_FALSE(check_no_embedding(ts::cycle_design(5), ts::cycle_design(4), clausal("a\x02")).ok);  // unterminated
  // A path of two embeds in a path of five: its CNF has a model, so the empty clause never follows.
  EXPECT_FALSE(check_no_embedding(ts::path_design(2), ts::path_design(5), clausal(bare_empty)).ok);
  // A unit lemma on a variable the formula does not have.
  const std::string unknown("a\xfe\x7f\0a\0", 6);
  EXPECT_FALSE(check_no_embedding(ts::path_design(2), ts::path_design(5), clausal(unknown)).ok);
}

}  // namespace
}  // namespace mrs::proofs
