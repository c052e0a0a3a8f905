// SPDX-License-Identifier: BSD-3-Clause
// check_no_embedding: re-derives a certificate of no from the two designs alone. Written from docs/design/embedding.md
// and the certificate's definition (no_certificate.hpp), never from the embedding layer's code: counts are counted
// again, compatible sets computed again, table entries and log steps replayed one at a time against what is already
// established, each by the plain rule that justifies it. The counting and Hall checks are here; the two replays have a
// file each.

#include "mrs/proofs/no_certificate.hpp"

#include <set>
#include <utility>

#include "certificate_rules.hpp"

namespace mrs::proofs {
namespace {

using namespace detail;

std::size_t count_of(const Design& d, CountedClass counted, std::size_t degree) {
  switch (counted) {
    case CountedClass::modules:
      return d.module_count();
    case CountedClass::links:
      return d.link_count();
    case CountedClass::degree_at_least: {
      std::size_t n = 0;
      for (std::size_t i = 0; i < d.module_count(); ++i)
        n += d.degree(ModuleId{static_cast<std::uint32_t>(i)}) >= degree;
      return n;
    }
    case CountedClass::cycle_rank: {
      std::size_t parts = 0;
      (void)components(d, parts);
      return d.link_count() + parts - d.module_count();
    }
    case CountedClass::largest_component: {
      std::size_t parts = 0;
      const std::vector<std::size_t> label = components(d, parts);
      std::vector<std::size_t> size(parts, 0);
      for (const std::size_t c : label) ++size[c];
      return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
    }
    case CountedClass::leaves: {
      std::size_t n = 0;
      for (std::size_t i = 0; i < d.module_count(); ++i) n += d.degree(ModuleId{static_cast<std::uint32_t>(i)}) == 1;
      return n;
    }
  }
  return 0;
}

CheckResult check(const Design& sub, const Design& super, const CountingCertificate& c) {
  if ((c.counted == CountedClass::degree_at_least) != (c.degree > 0)) {
    return fail("a degree threshold belongs to the degree-at-least class only, and it needs one of at least 1");
  }
  if (c.counted == CountedClass::leaves && !(is_tree(sub) && is_tree(super) && sub.module_count() >= 2)) {
    return fail("the leaf count argues only between two trees of at least two sub modules");
  }
  const std::string what = to_string(c.counted) + (c.degree > 0 ? " " + std::to_string(c.degree) : "");
  const std::size_t s = count_of(sub, c.counted, c.degree);
  const std::size_t t = count_of(super, c.counted, c.degree);
  if (s != c.sub_count) {
    return fail("counting: the sub-design has " + std::to_string(s) + " (" + what + "), not " +
                std::to_string(c.sub_count));
  }
  if (t != c.super_count) {
    return fail("counting: the super-design has " + std::to_string(t) + " (" + what + "), not " +
                std::to_string(c.super_count));
  }
  if (s <= t) return fail("counting: the sub-design does not need more than the super-design has (" + what + ")");
  return pass();
}

CheckResult check(const Design& sub, const Design& super, const HallCertificate& c) {
  std::string why;
  const std::vector<char> in_x = members(sub, c.sub, "hall set", why);
  if (!why.empty()) return fail(why);
  const std::vector<char> in_n = members(super, c.super, "hall neighbourhood", why);
  if (!why.empty()) return fail(why);
  if (c.sub.empty()) return fail("hall: the set is empty");
  if (c.super.size() >= c.sub.size()) {
    return fail("hall: " + std::to_string(c.sub.size()) + " sub modules with " + std::to_string(c.super.size()) +
                " compatible super modules is no violation");
  }
  // Compatibility depends on (functions, degree) only: group both sides so the work is classes × classes.
  std::vector<ModuleId> super_ids;
  for (std::size_t i = 0; i < super.module_count(); ++i) super_ids.push_back(ModuleId{static_cast<std::uint32_t>(i)});
  std::vector<char> reached(super.module_count(), 0);
  std::set<std::pair<std::vector<std::string>, std::size_t>> done;
  for (const ModuleId u : c.sub) {
    if (!done.emplace(sub.module(u).functions.names(), sub.degree(u)).second) continue;
    for (const ModuleId v : super_ids) {
      if (reached[v.index()] == 0 && compatible(sub, u, super, v)) {
        if (in_n[v.index()] == 0) {
          return fail("hall: super module " + name(super, v) + " can hold sub module " + name(sub, u) +
                      " but is not in the neighbourhood");
        }
        reached[v.index()] = 1;
      }
    }
  }
  for (const ModuleId v : c.super) {
    if (reached[v.index()] == 0) {
      return fail("hall: super module " + name(super, v) + " is in the neighbourhood but holds no member");
    }
  }
  // Closed: a sub module outside X whose compatible modules all lie in the neighbourhood belongs in X.
  for (std::size_t i = 0; i < sub.module_count(); ++i) {
    const ModuleId u{static_cast<std::uint32_t>(i)};
    if (in_x[i] != 0) continue;
    bool inside = true;
    for (const ModuleId v : super_ids) {
      if (in_n[v.index()] == 0 && compatible(sub, u, super, v)) {
        inside = false;
        break;
      }
    }
    if (inside) return fail("hall: sub module " + name(sub, u) + " fits only the neighbourhood but is not in the set");
  }
  return pass();
}

}  // namespace

std::string to_string(CountedClass counted) { return name_of(kCountedClasses, counted); }

std::string kind_name(const NoCertificate& certificate) {
  switch (certificate.argument.index()) {
    case 0:
      return "counting";
    case 1:
      return "hall";
    case 2:
      return "tree-table";
    case 3:
      return "exit";
    case 4:
      return "search";
    case 5:
      return "face-order";
    default:
      return "clausal";
  }
}

CheckResult check_no_embedding(const Design& sub, const Design& super, const NoCertificate& certificate) {
  if (const auto* c = std::get_if<CountingCertificate>(&certificate.argument)) return check(sub, super, *c);
  if (const auto* c = std::get_if<HallCertificate>(&certificate.argument)) return check(sub, super, *c);
  if (const auto* c = std::get_if<TreeTableCertificate>(&certificate.argument))
    return replay_tree_table(sub, super, *c);
  if (const auto* c = std::get_if<ExitCertificate>(&certificate.argument)) return replay_exit_log(sub, super, *c);
  if (const auto* c = std::get_if<SearchCertificate>(&certificate.argument)) return replay_search_log(sub, super, *c);
  if (const auto* c = std::get_if<FaceOrderCertificate>(&certificate.argument))
    return replay_face_order(sub, super, *c);
  return check_clausal(sub, super, std::get<ClausalCertificate>(certificate.argument));
}

}  // namespace mrs::proofs
