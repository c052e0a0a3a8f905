// SPDX-License-Identifier: BSD-3-Clause
// The clausal certificate's check: the DRAT proof against the CNF that clausal_encoding.cpp builds. Forward
// checking: every lemma, in order, must be a reverse-unit-propagation consequence of the clauses present (the
// formula, the lemmas before it, minus the deletions so far): assigning its literals false and propagating must
// give a conflict. Unit propagation by two watched literals. Units found at the top level stay: every clause ever
// present follows from the formula when every lemma is RUP (the check accepts no RAT lemma), so keeping them is
// sound. The proof holds when the empty clause is derived.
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
      : value_(2 * static_cast<std::size_t>(variables) + 2, 0), watches_(value_.size()) {}

  /// Adds a clause (codes); returns false if it has a literal beyond the variables.
  bool add(std::vector<Lit> lits) {
    for (const Lit l : lits)
      if (l >= value_.size()) return false;
    std::sort(lits.begin(), lits.end());
    lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
    const std::uint32_t id = static_cast<std::uint32_t>(clauses_.size());
    by_key_.emplace(key(lits), id);
    clauses_.push_back({std::move(lits), false});
    attach(id);
    return true;
  }
  /// Removes one present clause with exactly these literals (none: ignored, as drat-trim does).
  void remove(std::vector<Lit> lits) {
    std::sort(lits.begin(), lits.end());
    lits.erase(std::unique(lits.begin(), lits.end()), lits.end());
    auto [from, to] = by_key_.equal_range(key(lits));
    for (auto it = from; it != to; ++it) {
      Clause& c = clauses_[it->second];
      if (c.lits == lits && !c.deleted) {
        // A clause that is the reason of a top-level unit keeps the unit (sound, see above); only its watches go.
        c.deleted = true;
        by_key_.erase(it);
        return;
      }
    }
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
    if (!conflict) conflict = !propagate(mark);
    undo(mark);
    return conflict;
  }
  [[nodiscard]] bool top_conflict() const { return top_conflict_; }

 private:
  struct Clause {
    std::vector<Lit> lits;
    bool deleted;
  };
  static std::uint64_t key(const std::vector<Lit>& lits) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const Lit l : lits) h = (h ^ l) * 1099511628211ULL;
    return h;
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
    std::vector<Lit>& c = clauses_[id].lits;
    std::size_t free = 0;
    for (std::size_t i = 0; i < c.size() && free < 2; ++i) {
      if (value_[c[i]] != -1) std::swap(c[free++], c[i]);
    }
    if (c.size() >= 2) {
      watches_[c[0]].push_back(id);
      watches_[c[1]].push_back(id);
    }
    if (free == 0) {
      if (c.empty() || value_[c[0]] == -1) top_conflict_ = true;
      return;
    }
    if (free == 1 && value_[c[0]] == 0) {
      assign(c[0]);
      if (!propagate(0)) top_conflict_ = true;
    }
  }
  /// Propagates the trail from head_; false on a conflict. Literals below `mark` are top-level ones.
  bool propagate(std::size_t mark) {
    (void)mark;
    while (head_ < trail_.size()) {
      const Lit falsified = trail_[head_++] ^ 1U;
      std::vector<std::uint32_t>& ws = watches_[falsified];
      std::size_t keep = 0;
      bool ok = true;
      for (std::size_t i = 0; i < ws.size(); ++i) {
        const std::uint32_t id = ws[i];
        Clause& cl = clauses_[id];
        if (cl.deleted) continue;  // lazily unwatched
        std::vector<Lit>& c = cl.lits;
        if (!ok) {
          ws[keep++] = id;
          continue;
        }
        if (c[0] == falsified) std::swap(c[0], c[1]);
        if (value_[c[0]] == 1) {
          ws[keep++] = id;
          continue;
        }
        bool moved = false;
        for (std::size_t k = 2; k < c.size(); ++k) {
          if (value_[c[k]] != -1) {
            std::swap(c[1], c[k]);
            watches_[c[1]].push_back(id);
            moved = true;
            break;
          }
        }
        if (moved) continue;
        ws[keep++] = id;
        if (value_[c[0]] == -1) {
          ok = false;
        } else {
          assign(c[0]);
        }
      }
      ws.resize(keep);
      if (!ok) return false;
    }
    return true;
  }

  std::vector<std::int8_t> value_;  // per literal code: 1 true, -1 false, 0 unassigned
  std::vector<std::vector<std::uint32_t>> watches_;
  std::vector<Clause> clauses_;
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
