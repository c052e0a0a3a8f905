// SPDX-License-Identifier: BSD-3-Clause
// The clausal certificate's check: the DRAT proof against the CNF that clausal_encoding.cpp builds. Forward
// checking: every lemma, in order, must be a reverse-unit-propagation consequence of the clauses present (the
// formula, the lemmas before it, minus the deletions so far): assigning its literals false and propagating must
// give a conflict. Unit propagation by two watched literals with blockers, the clauses in one arena. Units found at the
// top level stay: every clause ever present follows from the formula when every lemma is RUP (the check accepts no RAT
// lemma), so keeping them is sound. The proof holds when the empty clause is derived.
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "certificate_rules.hpp"

namespace mrs::proofs::detail {
namespace {

/// Literal codes: 2·var for var, 2·var + 1 for ¬var.
using Lit = std::uint32_t;
inline Lit code(int lit) { return lit > 0 ? 2U * static_cast<Lit>(lit) : 2U * static_cast<Lit>(-lit) + 1U; }

class Propagator {
 public:
  explicit Propagator(int variables)
      : value_(2 * static_cast<std::size_t>(variables) + 2, 0), mark_(value_.size(), 0), watches_(value_.size()) {}

  /// Adds a clause (codes); returns false if it has a literal beyond the variables.
  bool add(std::vector<Lit> lits) {
    for (const Lit l : lits)
      if (l >= value_.size()) return false;
    std::sort(lits.begin(), lits.end());
    lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
    const auto id = static_cast<std::uint32_t>(clauses_.size());
    by_key_.emplace(key(lits), id);
    clauses_.push_back({static_cast<std::uint32_t>(arena_.size()), static_cast<std::uint32_t>(lits.size())});
    deleted_.push_back(0);
    arena_.insert(arena_.end(), lits.begin(), lits.end());
    attach(id);
    return true;
  }
  /// Removes one present clause with exactly these literals (none: ignored, as drat-trim does). The stored
  /// clause's literals are in watch order, not sorted: they are compared as sets (both are free of duplicates).
  void remove(std::vector<Lit> lits) {
    std::sort(lits.begin(), lits.end());
    lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
    for (const Lit l : lits)
      if (l < mark_.size()) mark_[l] = 1;
    auto [from, to] = by_key_.equal_range(key(lits));
    for (auto it = from; it != to; ++it) {
      const std::uint32_t id = it->second;
      if (deleted_[id] == 0 && same_literals(id, lits.size())) {
        // A clause that is the reason of a top-level unit keeps the unit (sound, see above); its watches go lazily.
        deleted_[id] = 1;
        by_key_.erase(it);
        break;
      }
    }
    for (const Lit l : lits)
      if (l < mark_.size()) mark_[l] = 0;
  }
  /// Whether the clause follows by unit propagation.
  bool rup(const std::vector<Lit>& lits) {
    if (top_conflict_) return true;
    for (const Lit l : lits)
      if (l >= value_.size()) return false;
    const std::size_t mark = trail_.size();
    bool conflict = false;
    for (const Lit l : lits) {
      if (value_[l] == 1) {
        conflict = true;  // already true at the top: the clause is satisfied
        break;
      }
      if (value_[l] == 0) assign(l ^ 1U);
    }
    if (!conflict) conflict = !propagate();
    undo(mark);
    return conflict;
  }
  [[nodiscard]] bool top_conflict() const { return top_conflict_; }

 private:
  /// A clause: its literals are arena_[start .. start + size), the two watched ones first.
  struct Clause {
    std::uint32_t start;
    std::uint32_t size;
  };
  /// A watch: the clause and a literal of it (the other watched one when attached); when the blocker is true the
  /// clause is satisfied and is not visited.
  struct Watch {
    std::uint32_t id;
    Lit blocker;
  };
  static std::uint64_t key(const std::vector<Lit>& lits) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const Lit l : lits) h = (h ^ l) * 1099511628211ULL;
    return h;
  }
  /// Whether clause `id` has `size` literals, all marked in mark_.
  [[nodiscard]] bool same_literals(std::uint32_t id, std::size_t size) const {
    const Clause c = clauses_[id];
    if (c.size != size) return false;
    for (std::uint32_t i = 0; i < c.size; ++i)
      if (mark_[arena_[c.start + i]] == 0) return false;
    return true;
  }
  void assign(Lit l) {
    value_[l] = 1;
    value_[l ^ 1U] = -1;
    trail_.push_back(l);
  }
  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      value_[trail_.back()] = 0;
      value_[trail_.back() ^ 1U] = 0;
      trail_.pop_back();
    }
    head_ = std::min(head_, mark);
  }
  /// Puts two non-false literals first and watches them; at the top level a unit is assigned and propagated,
  /// and an all-false clause is a conflict.
  void attach(std::uint32_t id) {
    Lit* c = arena_.data() + clauses_[id].start;
    const std::uint32_t size = clauses_[id].size;
    std::uint32_t free = 0;
    for (std::uint32_t i = 0; i < size && free < 2; ++i) {
      if (value_[c[i]] != -1) std::swap(c[free++], c[i]);
    }
    if (size >= 2) {
      watches_[c[0]].push_back({id, c[1]});
      watches_[c[1]].push_back({id, c[0]});
    }
    if (free == 0) {
      if (size == 0 || value_[c[0]] == -1) top_conflict_ = true;
      return;
    }
    if (free == 1 && value_[c[0]] == 0) {
      assign(c[0]);
      if (!propagate()) top_conflict_ = true;
    }
  }
  /// Visits clause `w.id`, watched by `falsified`, which just became false; returns false on a conflict. Keeps
  /// the watch (ws[keep++]) unless the clause moved it to another literal.
  bool visit(Watch w, Lit falsified, std::vector<Watch>& ws, std::size_t& keep) {
    Lit* c = arena_.data() + clauses_[w.id].start;
    const std::uint32_t size = clauses_[w.id].size;
    if (c[0] == falsified) std::swap(c[0], c[1]);
    if (value_[c[0]] == 1) {
      ws[keep++] = {w.id, c[0]};
      return true;
    }
    for (std::uint32_t k = 2; k < size; ++k) {
      if (value_[c[k]] != -1) {
        std::swap(c[1], c[k]);
        watches_[c[1]].push_back({w.id, c[0]});  // c[1] is not false, so this is not ws
        return true;
      }
    }
    ws[keep++] = {w.id, c[0]};
    if (value_[c[0]] == -1) return false;
    assign(c[0]);
    return true;
  }
  /// Propagates the trail from head_; false on a conflict.
  bool propagate() {
    while (head_ < trail_.size()) {
      const Lit falsified = trail_[head_++] ^ 1U;
      std::vector<Watch>& ws = watches_[falsified];
      std::size_t keep = 0;
      bool ok = true;
      for (std::size_t i = 0; i < ws.size(); ++i) {
        const Watch w = ws[i];
        if (deleted_[w.id] != 0) continue;  // lazily unwatched
        if (!ok || value_[w.blocker] == 1) {
          ws[keep++] = w;
          continue;
        }
        if (clauses_[w.id].size == 2) {  // the blocker is the other literal: no need to read the clause
          ws[keep++] = w;
          if (value_[w.blocker] == -1) {
            ok = false;
          } else {
            assign(w.blocker);
          }
          continue;
        }
        ok = visit(w, falsified, ws, keep);
      }
      ws.resize(keep);
      if (!ok) return false;
    }
    return true;
  }

  std::vector<std::int8_t> value_;  // per literal code: 1 true, -1 false, 0 unassigned
  std::vector<std::uint8_t> mark_;  // per literal code: in the clause being deleted
  std::vector<std::vector<Watch>> watches_;
  std::vector<Clause> clauses_;
  std::vector<std::uint8_t> deleted_;  // per clause
  std::vector<Lit> arena_;
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_key_;
  std::vector<Lit> trail_;
  std::size_t head_ = 0;
  bool top_conflict_ = false;
};

/// Reads one clause of binary DRAT at `at` (after its `a`/`d` byte) into `lits` (codes); false if malformed.
bool read_clause(const std::string& proof, std::size_t& at, std::vector<Lit>& lits) {
  lits.clear();
  for (;;) {
    std::uint64_t value = 0;
    int shift = 0;
    for (;;) {
      if (at >= proof.size() || shift > 28) return false;
      const auto byte = static_cast<unsigned char>(proof[at++]);
      value |= static_cast<std::uint64_t>(byte & 0x7FU) << shift;
      shift += 7;
      if ((byte & 0x80U) == 0) break;
    }
    if (value == 0) return true;
    if (value < 2) return false;
    lits.push_back(static_cast<Lit>(value));
  }
}

}  // namespace

CheckResult check_clausal(const Design& sub, const Design& super, const ClausalCertificate& c) {
  const ClausalFormula formula = embedding_formula(sub, super);
  Propagator db(formula.variables);
  std::vector<Lit> lits;
  for (const int lit : formula.literals) {
    if (lit != 0) {
      lits.push_back(code(lit));
      continue;
    }
    (void)db.add(lits);
    lits.clear();
  }
  // An empty clause in the formula (a sub module without a compatible image) or a conflict of unit propagation on
  // it alone needs no lemma; CaDiCaL then writes an empty proof.
  if (db.top_conflict()) return pass();
  std::size_t at = 0;
  std::size_t lemma = 0;
  while (at < c.proof.size()) {
    const char kind = c.proof[at++];
    if (kind != 'a' && kind != 'd') return fail("clausal: byte " + std::to_string(at - 1) + " is neither a nor d");
    if (!read_clause(c.proof, at, lits)) return fail("clausal: a malformed clause at byte " + std::to_string(at));
    if (kind == 'd') {
      db.remove(lits);
      continue;
    }
    ++lemma;
    if (!db.rup(lits)) {
      return fail("clausal: lemma " + std::to_string(lemma) + " (" + std::to_string(lits.size()) +
                  " literals) does not follow by unit propagation");
    }
    if (lits.empty()) return pass();
    if (!db.add(lits)) return fail("clausal: lemma " + std::to_string(lemma) + " names an unknown variable");
  }
  return fail("clausal: the proof ends without the empty clause (" + std::to_string(lemma) + " lemmas)");
}

}  // namespace mrs::proofs::detail
