// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Certificates of no (docs/design/embedding.md, "Certificates of no") and their independent checker. A certificate
/// names the argument that refutes every embedding of the sub-design in the super-design and holds the data that lets
/// check_no_embedding re-derive it from the two original designs alone. The checker shares no code with embedding/
/// (docs/style.md rule 8): it re-counts, re-computes compatible sets and replays table entries itself.
///
/// Every kind is written in a canonical form, so that changing any one item (a count, a set member, a table entry,
/// a log step) makes the checker reject it: counts are recomputed and must be equal, a Hall set comes with its
/// exact neighbourhood and must be closed, a tree table may hold no entry that nothing uses.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mrs/core/name_table.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::proofs {

/// What a counting certificate counts. Each is implied by Def. 3, so the sub needing more than the super has is
/// a complete no.
enum class CountedClass { modules, links, degree_at_least, cycle_rank, largest_component, leaves };

/// Every counted class with its name (JSON) and why it refutes embedding.
inline constexpr auto kCountedClasses = std::to_array<NameRow<CountedClass>>({
    {CountedClass::modules, "modules", "h is injective, so |M1| ≤ |M2|"},
    {CountedClass::links, "links", "paths of distinct links share no link, so |L1| ≤ |L2|"},
    {CountedClass::degree_at_least, "degree-at-least",
     "deg(h(m)) ≥ deg(m) and h is injective: modules of degree ≥ k cannot be fewer in the super"},
    {CountedClass::cycle_rank, "cycle-rank",
     "the paths form a subdivision of S1 inside S2: |L| − |M| + components cannot grow into a subgraph"},
    {CountedClass::largest_component, "largest-component", "a connected sub part lies in one super component"},
    {CountedClass::leaves, "leaves",
     "two trees: the paths form a subtree whose leaves extend to distinct leaves of the super-tree"},
});

/// `counted` of the sub-design is `sub_count`, of the super-design `super_count` < sub_count. `degree` is k for
/// degree_at_least (0 otherwise).
struct CountingCertificate {
  CountedClass counted = CountedClass::modules;
  std::size_t degree = 0;
  std::size_t sub_count = 0;
  std::size_t super_count = 0;
  friend bool operator==(const CountingCertificate&, const CountingCertificate&) = default;
};

/// A Hall violator of the compatibility graph (u ~ v iff functions(u) ⊆ functions(v) and deg(v) ≥ deg(u)):
/// `sub` is a set X of sub modules, `super` exactly the super modules compatible with some member of X, fewer
/// than |X|. Canonical: X is closed (every sub module whose compatible modules all lie in `super` is in X).
struct HallCertificate {
  std::vector<graph::ModuleId> sub;
  std::vector<graph::ModuleId> super;
  friend bool operator==(const HallCertificate&, const HallCertificate&) = default;
};

/// One false entry R(sub, at | from) of SET's tables (docs/design/embedding.md), S1 rooted at
/// TreeTableCertificate::root: subtree(sub) does not embed in B(at | from) with sub ↦ at (`from` empty is ⊥). Refuted
/// by a Hall set `hall` of children of sub whose possible branches `reach` (the neighbours y ≠ from of at with D(c, y |
/// at) not derived false for some c in hall, exactly) are fewer than |hall|; hall is closed (every child whose possible
/// branches all lie in reach is in it).
struct TreeTableEntry {
  graph::ModuleId sub;
  graph::ModuleId at;
  std::optional<graph::ModuleId> from;
  std::vector<graph::ModuleId> hall;   ///< sub modules (children of `sub`)
  std::vector<graph::ModuleId> reach;  ///< super modules (neighbours of `at`)
  friend bool operator==(const TreeTableEntry&, const TreeTableEntry&) = default;
};

/// SET's refutation on two trees: with S1 rooted at `root`, R(refuted, w | ⊥) is false for every super module w,
/// so subtree(refuted), a subgraph of S1, embeds nowhere. The checker re-derives the tables from the leaves up:
/// for each sub module in post-order, R(u, w | x) is false when functions(u) ⊄ functions(w), when u has more
/// children than w has branches besides x, or when `entries` lists it (its Hall set checked against the children's
/// derived D); D(u, y | w) is false when R(u, y | w) is and every D(u, z | y), z ≠ w, is. Only the entries none of
/// these local rules gives are listed, each needed by the claim, so dropping or moving one is rejected.
struct TreeTableCertificate {
  graph::ModuleId root;
  graph::ModuleId refuted;
  std::vector<TreeTableEntry> entries;
  friend bool operator==(const TreeTableCertificate&, const TreeTableCertificate&) = default;
};

/// One step of the exit condition's argument, replayed on domains D(u) that start as the compatible super
/// modules (functions ⊇, degree ≥) and a forced set F that starts empty:
/// - forced: `group` has exactly |group| candidate images in all: they are its images in every embedding, so
///   they join F and leave every other domain (the step must change F or a domain);
/// - exit: `at` leaves D(sub): `hall` is a set of neighbours x of sub whose usable exits at `at` (neighbours w
///   of `at` with w ∈ D(x), or w ∉ F in a component of S2 − F − at that holds a module of D(x) \ {at} or
///   touches one in F) are fewer than |hall|;
/// - empty: D(sub) is empty (a contradiction, the last step);
/// - short: `group` has fewer candidate images than members (a contradiction, the last step).
struct ExitStep {
  enum class Kind { forced, exit, empty, short_group };
  Kind kind = Kind::forced;
  std::vector<graph::ModuleId> group;  ///< forced, short_group: sub modules
  graph::ModuleId sub;                 ///< exit, empty
  graph::ModuleId at;                  ///< exit: a super module
  std::vector<graph::ModuleId> hall;   ///< exit: sub modules, neighbours of `sub`
  friend bool operator==(const ExitStep&, const ExitStep&) = default;
};

/// The exit condition's refutation: a log of steps ending in a contradiction.
struct ExitCertificate {
  std::vector<ExitStep> steps;
  friend bool operator==(const ExitCertificate&, const ExitCertificate&) = default;
};

/// One line of the complete search's proof log (docs/design/embedding.md, `search`). The log is the search tree in
/// preorder; the checker replays it on its own state (images h, the modules inside finished paths, the path being
/// routed) and derives every rule itself:
/// - `place u`: branch on the image of the unplaced sub module u; then one `to v` per candidate, each followed by
///   the subtree of that choice, then `done`. The `to` values must be exactly u's candidates: the free super
///   modules v compatible with u (functions ⊇, degree ≥) with at least deg(u) usable neighbours (free, or images
///   of u's neighbours) whose free component touches the image of every placed neighbour of u; when u is a leaf
///   whose neighbour x is placed, only those of them a breadth-first search from h(x) through free incompatible
///   modules reaches (a leaf moved to the first compatible module of its path keeps an embedding).
/// - after `to v`, the links from u to placed neighbours are routed one after another in increasing link index,
///   each as a path from h(u) extended one module at a time: `finish e` when the path's tip is a neighbour of the
///   target image (finishing there uses a subset of any longer completion's modules), else `route e`, then one
///   `via w` per extension, each followed by its subtree, then `done`; the `via` values must be exactly the free
///   neighbours w of the tip adjacent to no other module of the path (chordless) that reach the target through
///   free modules.
/// - `fail empty u`: the unplaced u has no candidate; `fail exits u`: the image of the placed u has fewer free
///   neighbours than u has unplaced neighbours; `fail count`: fewer free super modules than unplaced sub modules.
/// A subtree in which every sub module is placed and every link routed would be an embedding: rejected.
struct SearchStep {
  enum class Kind { place, to, finish, route, via, done, fail_empty, fail_exits, fail_count };
  Kind kind = Kind::done;
  std::uint32_t value = 0;  ///< place, fail_*: a sub module; to, via: a super module; finish, route: a link index
  friend bool operator==(const SearchStep&, const SearchStep&) = default;
};

/// The complete search's refutation: its whole search tree as a proof log.
struct SearchCertificate {
  std::vector<SearchStep> steps;
  friend bool operator==(const SearchCertificate&, const SearchCertificate&) = default;
};

/// The face-order condition's refutation (docs/design/embedding.md, `face-order`). `walk` is a cyclic sequence of super
/// modules (a module may occur more than once) that is a face walk of a planar drawing of S2; the checker verifies it
/// by testing S2 plus a wheel (one new vertex per corner, joined in a cycle in the walk's order, each to its corner's
/// module, and a hub joined to all of them) for planarity: then the region inside the wheel's rim is a disc that S2's
/// drawing avoids and touches at the corners in that order. Then it cuts the walk into arcs (maximal runs of corners
/// where the same function classes of S1 may go; corners where none may go are left out), and enumerates every
/// assignment of S1's function modules to an arc holding a corner of a compatible module, or to "off" (a compatible
/// module without a corner), within each class's capacity (distinct compatible modules with a corner in the arc, or off
/// the walk); each assignment using three arcs or more must make S1 plus the gadget (a vertex per used arc, joined in a
/// cycle in the arcs' order, an apex joined to them, each assigned module joined to its arc's vertex) non-planar, since
/// an embedding would draw it inside the disc. `cases` is the number of complete assignments, which the checker must
/// count the same.
struct FaceOrderCertificate {
  std::vector<graph::ModuleId> walk;
  std::size_t cases = 0;
  friend bool operator==(const FaceOrderCertificate&, const FaceOrderCertificate&) = default;
};

/// The SAT stage's refutation (docs/design/embedding.md, `clausal`): a DRAT proof, in the binary format of
/// drat-trim and CaDiCaL (`a` lemma / `d` deletion, each literal 2·var + sign in 7-bit groups, 0 ends a clause),
/// that the embedding CNF of the two designs is unsatisfiable. The checker builds that CNF itself from the designs
/// (variables: x(u, v) for compatible pairs; per sub link p(a, v) inside its path and e(a, v, v') its steps; the
/// counters of the at-most-one constraints: clausal_encoding.cpp states the numbering), then checks every lemma
/// by reverse unit propagation, honouring deletions, and requires the empty clause. A model of the CNF would be an
/// embedding, so its unsatisfiability is a complete no.
struct ClausalCertificate {
  std::string proof;  ///< binary DRAT bytes
  friend bool operator==(const ClausalCertificate&, const ClausalCertificate&) = default;
};

/// A certificate of no: one of the kinds above.
struct NoCertificate {
  std::variant<CountingCertificate, HallCertificate, TreeTableCertificate, ExitCertificate, SearchCertificate,
               FaceOrderCertificate, ClausalCertificate>
      argument;
  friend bool operator==(const NoCertificate&, const NoCertificate&) = default;
};

/// The kind's name in JSON: "counting", "hall", "tree-table", "exit", "search", "face-order" or "clausal".
[[nodiscard]] std::string kind_name(const NoCertificate& certificate);
/// The name of a counted class in kCountedClasses.
[[nodiscard]] std::string to_string(CountedClass counted);

/// Verifies that `certificate` proves that `sub` does not embed in `super` (thesis Def. 3), from the two designs
/// alone; ok, or the first failed step in words. Time: counting O(|M| + |L|); hall O(|M1| + |M2|) per class pair;
/// tree-table O(|M1|·|M2|·d + entries · d²); exit O(steps · (|M2| + |L2| + |M1|·d·|M2|)); search
/// O(steps · (|M1| + |M2| + |L2|) · d); face-order O(cases · (|M1| + |L1|)) plus one planarity test of S2;
/// clausal O(|M1| |M2| + |L1| |L2|) for the CNF plus one unit propagation per lemma.
[[nodiscard]] CheckResult check_no_embedding(const graph::Design& sub, const graph::Design& super,
                                             const NoCertificate& certificate);

}  // namespace mrs::proofs
