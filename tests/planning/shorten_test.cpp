// SPDX-License-Identifier: BSD-3-Clause
// The shortening post-pass (planning/src/shorten.hpp): shortened plans pass the labelled checker of proofs/, are
// never longer, and lose known loops and inserted detours.
#include "shorten.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "mrs/graph/generators.hpp"
#include "mrs/graph/hard_pairs.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
namespace planning = mrs::planning;
using planning::Move;
using planning::MoveKind;

// The labelled check of proofs/ on `moves` with the placement and assignment of `r`; empty when accepted.
std::string problem(const Configuration& start, const Configuration& goal, const planning::PlanResult& r,
                    const std::vector<Move>& moves) {
  planning::Plan p = r.plan;
  p.moves = moves;
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : moves) ++p.actions[m.module.index()];
  const auto check = mrs::proofs::check_plan(start, goal, p.placement, p.assignment, planning::to_steps(p), p.actions);
  return check.ok ? std::string{} : check.reason;
}

// After move k (module m from A to B), m goes back to A and again to B: legal, since every move is reversible and
// the configuration before move k comes back.
std::vector<Move> with_detour(const std::vector<Move>& moves, std::size_t k) {
  std::vector<Move> out(moves.begin(), moves.begin() + static_cast<std::ptrdiff_t>(k + 1));
  const Move& m = moves[k];
  out.push_back({m.module, m.to, m.from, m.kind});
  out.push_back(m);
  out.insert(out.end(), moves.begin() + static_cast<std::ptrdiff_t>(k + 1), moves.end());
  return out;
}

std::pair<Configuration, Configuration> labelled_pair(std::size_t n, std::size_t each, std::uint64_t seed) {
  const Configuration a = Configuration::from_design(mrs::graph::random_polycube(n, seed));
  const Configuration b = Configuration::from_design(mrs::graph::random_polycube(n, seed + 1000));
  return {mrs::graph::with_functions(a, each, seed + 7),
          planning::place_goal(a, mrs::graph::with_functions(b, each, seed + 13), planning::Placement::overlap)};
}

// A line of three; the end module walks onto the top and back (four moves, a loop), then the other end climbs.
TEST(Shorten, DropsAKnownLoop) {
  const Configuration start = Configuration::from_cells("line", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const Configuration goal = Configuration::from_cells("goal", {{1, 0, 0}, {2, 0, 0}, {1, 0, 1}});
  const ModuleId end{2};
  const std::vector<Move> moves{
      {end, {2, 0, 0}, {1, 0, 1}, MoveKind::convex},         {end, {1, 0, 1}, {0, 0, 1}, MoveKind::slide},
      {end, {0, 0, 1}, {1, 0, 1}, MoveKind::slide},          {end, {1, 0, 1}, {2, 0, 0}, MoveKind::convex},
      {ModuleId{0}, {0, 0, 0}, {1, 0, 1}, MoveKind::convex},
  };
  planning::PlanResult r;
  r.plan.assignment = {ModuleId{1}, ModuleId{2}, ModuleId{0}};
  ASSERT_EQ(problem(start, goal, r, moves), "");
  planning::detail::ShortenStats stats;
  const std::vector<Move> shorter = planning::detail::shorten_moves(start, moves, {}, &stats);
  EXPECT_EQ(problem(start, goal, r, shorter), "");
  ASSERT_EQ(shorter.size(), 1U);
  EXPECT_EQ(shorter.front(), moves.back());
  EXPECT_EQ(stats.loops, 1U);
}

// Nested loops that depend on each other: module 4 climbs onto (1,0,1), module 0 slides up along it to (0,0,1)
// and back, then 4 climbs down. Module 4's loop cannot go first (module 0's slide needs it on (1,0,1) as a
// support: the replay rejects that cut); module 0's loop can, and then module 4's in the next pass.
TEST(Shorten, CutsTheInnerLoopBeforeTheOuterOne) {
  const Configuration start =
      Configuration::from_cells("square", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}});
  const ModuleId climber{4};
  const std::vector<Move> moves{
      {climber, {2, 0, 0}, {1, 0, 1}, MoveKind::convex},
      {ModuleId{0}, {0, 0, 0}, {0, 0, 1}, MoveKind::slide},
      {ModuleId{0}, {0, 0, 1}, {0, 0, 0}, MoveKind::slide},
      {climber, {1, 0, 1}, {2, 0, 0}, MoveKind::convex},
  };
  planning::PlanResult r;
  r.plan.assignment = {ModuleId{0}, ModuleId{1}, ModuleId{2}, ModuleId{3}, ModuleId{4}};
  ASSERT_EQ(problem(start, start, r, moves), "");
  // Without module 4 on (1,0,1), module 0's slide has no support: the outer cut alone is not valid.
  const std::vector<Move> outer_cut{moves[1], moves[2]};
  EXPECT_NE(problem(start, start, r, outer_cut), "");
  planning::detail::ShortenStats stats;
  const std::vector<Move> shorter = planning::detail::shorten_moves(start, moves, {}, &stats);
  EXPECT_EQ(problem(start, start, r, shorter), "");
  EXPECT_TRUE(shorter.empty());
  EXPECT_EQ(stats.loops, 2U);
  EXPECT_EQ(stats.passes, 3U);  // two that cut, one that finds nothing more
}

// A plan of plan() with an A -> B -> A detour inserted gets shorter again, and checks.
TEST(Shorten, RemovesAnInsertedDetour) {
  const auto [start, goal] = labelled_pair(60, 3, 5);
  const planning::PlanResult r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_GT(r.plan.moves.size(), 4U);
  const std::vector<Move> longer = with_detour(r.plan.moves, r.plan.moves.size() / 2);
  ASSERT_EQ(problem(start, goal, r, longer), "");
  const std::vector<Move> shorter = planning::detail::shorten_moves(start, longer, {});
  EXPECT_EQ(problem(start, goal, r, shorter), "");
  EXPECT_LE(shorter.size(), r.plan.moves.size());
}

// plan() records the pass among its attempts, and its answer is never longer than the attempt that produced it.
TEST(Shorten, IsRecordedInThePortfolioAboveItsThreshold) {
  // The pass runs on plans above kShortenAbove times their bound and is then an attempt of the answer.
  int above = 0, below = 0;
  for (const std::uint64_t seed : {3U, 4U, 5U}) {
    const auto [start, goal] = labelled_pair(120, 6, seed);
    const planning::PlanResult r = planning::plan(start, goal);
    ASSERT_EQ(r.status, planning::Status::solved) << r.note;
    const auto it = std::find_if(r.attempts.begin(), r.attempts.end(),
                                 [](const planning::PlanAttempt& a) { return a.name == "shorten"; });
    ASSERT_GT(r.plan.lower_bound, 0U);
    // What the pass saw: its input's moves (its note starts with them), else the answer's.
    const std::size_t input = it == r.attempts.end() ? r.plan.moves.size() : std::stoul(it->note);
    const bool runs =
        static_cast<double>(input) > planning::detail::kShortenAbove * static_cast<double>(r.plan.lower_bound);
    EXPECT_EQ(it != r.attempts.end(), runs) << input << " moves, bound " << r.plan.lower_bound;
    if (it != r.attempts.end()) {
      EXPECT_EQ(it->moves, r.plan.moves.size());
    }
    (runs ? above : below) += 1;
    EXPECT_EQ(problem(start, goal, r, r.plan.moves), "");
  }
  RecordProperty("plans_above_threshold", above);
  RecordProperty("plans_below_threshold", below);
}

// Random labelled pairs, with random detours inserted into plan()'s answer: the shortened plan checks, is never
// longer than its input and is shorter than the plan with detours.
RC_GTEST_PROP(Shorten, ShortenedPlansCheckAndAreNeverLonger, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 50);
  const auto each = *rc::gen::inRange<std::size_t>(0, n / 10 + 1);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const auto [start, goal] = labelled_pair(n, each, seed);
  const planning::PlanResult r = planning::plan(start, goal);
  RC_ASSERT(r.status == planning::Status::solved);
  const std::vector<Move> again = planning::detail::shorten_moves(start, r.plan.moves, {});
  RC_ASSERT(again.size() <= r.plan.moves.size());
  RC_ASSERT(problem(start, goal, r, again).empty());
  if (r.plan.moves.empty()) return;
  std::vector<Move> longer = r.plan.moves;
  std::mt19937_64 rng(seed);
  const auto detours = *rc::gen::inRange<std::size_t>(1, 4);
  for (std::size_t i = 0; i < detours; ++i) longer = with_detour(longer, rng() % longer.size());
  RC_ASSERT(problem(start, goal, r, longer).empty());
  const std::vector<Move> shorter = planning::detail::shorten_moves(start, longer, {});
  RC_ASSERT(problem(start, goal, r, shorter).empty());
  RC_ASSERT(shorter.size() < longer.size());
}

// Catching up (shorten.cpp): on plan()'s answers for labelled 300-module pairs, the shortened plans check, the
// catching-up cuts are among the cuts, and some are made (a module that waited walks to where the input has it).
TEST(Shorten, CatchingUpCutsCheck) {
  std::size_t caught_up = 0;
  for (const std::uint64_t seed : {1, 3}) {
    const auto [start, goal] = labelled_pair(300, 15, seed);
    const planning::PlanResult r = planning::plan(start, goal);
    ASSERT_EQ(r.status, planning::Status::solved) << r.note;
    planning::detail::ShortenStats stats;
    const std::vector<Move> shorter = planning::detail::shorten_moves(start, r.plan.moves, {}, &stats);
    EXPECT_TRUE(problem(start, goal, r, shorter).empty());
    EXPECT_LE(shorter.size(), r.plan.moves.size());
    EXPECT_LE(stats.caught_up, stats.cuts);
    caught_up += stats.caught_up;
  }
  RecordProperty("caught_up", static_cast<int>(caught_up));
  EXPECT_GT(caught_up, 0U);
}

// A cut must replay the walks that earlier cuts inserted right after its own move: they come after its walk in the
// output, and were checked with the module's move made. The data: moves 726..2586 of a 2900-move plan (labelled
// 1000-module pair seed 7, greedy then digging) from the configuration before them. Module 847's waiting cut put
// its walk after move 1181 of the window (module 219's); 219's early cut there then moved the pivot of 847's
// convex move away, unchecked ("no legal convex transition from (-5, 5, 1) to (-4, 4, 1)").
TEST(Shorten, ReplaysTheWalksInsertedAfterTheCutMove) {
  std::ifstream in(std::string(MRS_SOURCE_DIR) + "/tests/planning/data/shorten_inserts_after_cut.txt");
  ASSERT_TRUE(in) << "tests/planning/data/shorten_inserts_after_cut.txt";
  std::string line;
  while (in.peek() == '#') std::getline(in, line);
  std::size_t modules = 0, count = 0;
  in >> modules >> count;
  std::vector<Cell> cells(modules);
  for (Cell& c : cells) in >> c.x >> c.y >> c.z;
  std::vector<Move> moves(count);
  for (Move& m : moves) {
    std::size_t module = 0;
    char kind = 0;
    in >> module >> m.from.x >> m.from.y >> m.from.z >> m.to.x >> m.to.y >> m.to.z >> kind;
    m.module = ModuleId{static_cast<std::uint32_t>(module)};
    m.kind = kind == 's' ? MoveKind::slide : MoveKind::convex;
  }
  ASSERT_TRUE(in) << "truncated data";
  const Configuration start = Configuration::from_cells("window", cells);
  std::vector<Cell> end_cells = cells;
  for (const Move& m : moves) end_cells[m.module.index()] = m.to;
  const Configuration end = Configuration::from_cells("end of window", end_cells);
  const auto problem_of = [&](const std::vector<Move>& ms) {
    planning::Plan p;
    p.moves = ms;
    p.actions.assign(modules, 0);
    for (const Move& m : ms) ++p.actions[m.module.index()];
    const auto check = mrs::proofs::check_plan(start, end, planning::to_steps(p), p.actions);
    return check.ok ? std::string{} : check.reason;
  };
  ASSERT_EQ(problem_of(moves), "");
  planning::detail::ShortenStats stats;
  const std::vector<Move> shorter = planning::detail::shorten_moves(start, moves, {}, &stats);
  EXPECT_EQ(problem_of(shorter), "");
  EXPECT_LT(shorter.size(), moves.size());
  RecordProperty("moves_after", static_cast<int>(shorter.size()));
}

// The deadline: a stop function that is already true leaves the moves as they are.
TEST(Shorten, StopsAtOnce) {
  const auto [start, goal] = labelled_pair(40, 2, 9);
  const planning::PlanResult r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  const std::vector<Move> longer = with_detour(r.plan.moves, 0);
  planning::detail::ShortenStats stats;
  const std::vector<Move> same = planning::detail::shorten_moves(
      start, longer, [] { return true; }, &stats);
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(same, longer);
}

}  // namespace
