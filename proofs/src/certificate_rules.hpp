// SPDX-License-Identifier: BSD-3-Clause
// proofs/src/certificate_rules.hpp (private to proofs/): the small rules every checker of a certificate of no
// shares (verdicts, names for messages, components, the compatibility of docs/design/embedding.md's necessary
// conditions), and the replays of the two long certificates, each in its own file (tree_table_replay.cpp,
// exit_replay.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "mrs/proofs/no_certificate.hpp"

namespace mrs::proofs::detail {

using graph::Design;
using graph::ModuleId;

inline CheckResult fail(std::string reason) { return {false, std::move(reason)}; }
inline CheckResult pass() { return {true, {}}; }

inline std::string name(const Design& d, ModuleId m) { return d.module(m).label.to_string(); }

inline bool valid(const Design& d, ModuleId m) { return m.index() < d.module_count(); }

/// Component label of every module (breadth-first search, our own: graph's helpers are not needed).
inline std::vector<std::size_t> components(const Design& d, std::size_t& count) {
  std::vector<std::size_t> label(d.module_count(), SIZE_MAX);
  count = 0;
  std::vector<ModuleId> queue;
  for (std::size_t s = 0; s < d.module_count(); ++s) {
    if (label[s] != SIZE_MAX) continue;
    label[s] = count;
    queue.assign(1, ModuleId{static_cast<std::uint32_t>(s)});
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const ModuleId n : d.neighbours(queue[head])) {
        if (label[n.index()] == SIZE_MAX) {
          label[n.index()] = count;
          queue.push_back(n);
        }
      }
    }
    ++count;
  }
  return label;
}

inline bool is_tree(const Design& d) {
  std::size_t count = 0;
  (void)components(d, count);
  return d.module_count() > 0 && count == 1 && d.link_count() + 1 == d.module_count();
}

inline bool compatible(const Design& sub, ModuleId u, const Design& super, ModuleId v) {
  return super.degree(v) >= sub.degree(u) && sub.module(u).functions.subset_of(super.module(v).functions);
}

/// Distinct valid ids, as a membership vector; empty on failure with `why` set.
inline std::vector<char> members(const Design& d, const std::vector<ModuleId>& ids, const char* what,
                                 std::string& why) {
  std::vector<char> in(d.module_count(), 0);
  for (const ModuleId m : ids) {
    if (!valid(d, m)) {
      why = std::string(what) + ": module index " + std::to_string(m.value) + " is not in the design";
      return {};
    }
    if (in[m.index()] != 0) {
      why = std::string(what) + ": module " + name(d, m) + " is listed twice";
      return {};
    }
    in[m.index()] = 1;
  }
  return in;
}

/// Whether a short list (a Hall set or a reach, at most a degree long) holds distinct valid ids; O(k²), no
/// allocation, since a certificate has a million such lists on a (2000, 4000) pair.
inline bool distinct_valid(const Design& d, const std::vector<ModuleId>& ids, const char* what, std::string& why) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!valid(d, ids[i])) {
      why = std::string(what) + ": module index " + std::to_string(ids[i].value) + " is not in the design";
      return false;
    }
    if (std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(i), ids[i]) !=
        ids.begin() + static_cast<std::ptrdiff_t>(i)) {
      why = std::string(what) + ": module " + name(d, ids[i]) + " is listed twice";
      return false;
    }
  }
  return true;
}

inline bool contains(const std::vector<ModuleId>& ids, ModuleId m) {
  return std::find(ids.begin(), ids.end(), m) != ids.end();
}

/// SET's tables re-derived from the leaves (tree_table_replay.cpp).
[[nodiscard]] CheckResult replay_tree_table(const Design& sub, const Design& super, const TreeTableCertificate& c);
/// The exit condition's log replayed (exit_replay.cpp).
[[nodiscard]] CheckResult replay_exit_log(const Design& sub, const Design& super, const ExitCertificate& c);
/// The complete search's proof log replayed (search_replay.cpp).
[[nodiscard]] CheckResult replay_search_log(const Design& sub, const Design& super, const SearchCertificate& c);
/// The face-order argument re-run on the certificate's face walk (face_order_replay.cpp).
[[nodiscard]] CheckResult replay_face_order(const Design& sub, const Design& super, const FaceOrderCertificate& c);
/// The clausal certificate: the CNF rebuilt (clausal_encoding.cpp) and the DRAT proof checked (clausal_check.cpp).
[[nodiscard]] CheckResult check_clausal(const Design& sub, const Design& super, const ClausalCertificate& c);

/// The embedding CNF of ClausalCertificate, built from the two designs by proofs/ alone: its variable count and
/// its clauses, each ended by 0.
struct ClausalFormula {
  int variables = 0;
  std::vector<int> literals;
};
[[nodiscard]] ClausalFormula embedding_formula(const Design& sub, const Design& super);

}  // namespace mrs::proofs::detail
