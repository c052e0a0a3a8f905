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
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0)}, {}}}).ok);             // not closed
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(2)}, {}}}).ok);       // 1 is compatible
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(2)}, {m(2)}}}).ok);   // 2 holds no member
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(0)}, {m(1)}}}).ok);   // listed twice
  EXPECT_FALSE(check_no_embedding(sub, super, {HallCertificate{{m(0), m(1), m(2)}, {m(0), m(1), m(2), m(3)}}}).ok);
}

// K1,3 (hub 0) into the path 0-1-2-3-4: at every w the three children need three branches, w has at most two.
TreeTableCertificate star_into_path() {
  const auto path = ts::path_design(5);
  TreeTableCertificate t{m(0), m(0), {}};
  for (std::uint32_t w = 0; w < 5; ++w) {
    TreeTableEntry e;
    e.sub = m(0);
    e.at = m(w);
    e.hall = {m(1), m(2), m(3)};
    for (const ModuleId y : path.neighbours(m(w))) e.reach.push_back(y);
    t.entries.push_back(e);
  }
  return t;
}

TEST(NoCertificateChecker, ReplaysATreeTableAndRejectsItWithAnEntryMissingOrABranchLeftOut) {
  const auto star = ts::star_design(3);
  const auto path = ts::path_design(5);
  const CheckResult ok = check_no_embedding(star, path, {star_into_path()});
  EXPECT_TRUE(ok.ok) << ok.reason;
  TreeTableCertificate missing = star_into_path();
  missing.entries.pop_back();
  EXPECT_FALSE(check_no_embedding(star, path, {missing}).ok);
  TreeTableCertificate narrow = star_into_path();
  narrow.entries[2].reach.pop_back();  // a branch still open to the children is left out of the reach
  const CheckResult r = check_no_embedding(star, path, {narrow});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("outside the reach"), std::string::npos) << r.reason;
  // The same table says nothing about a super-design with a cycle.
  EXPECT_FALSE(check_no_embedding(star, ts::cycle_design(5), {star_into_path()}).ok);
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

}  // namespace
}  // namespace mrs::proofs
