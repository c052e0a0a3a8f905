// SPDX-License-Identifier: BSD-3-Clause
// Certificates of no and saved embed answers, to and from JSON. Every read goes through JsonCursor, so a bad
// file names its JSON path; labels are resolved against the designs the answer is about.

#include "mrs/proofs/answer_json.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>

#include "mrs/graph/json.hpp"

namespace mrs::proofs {
namespace {

using graph::Design;
using graph::ModuleId;
using nlohmann::ordered_json;

ordered_json label(const Design& d, ModuleId m) { return ordered_json(graph::to_json(d.module(m).label)); }

ordered_json labels(const Design& d, const std::vector<ModuleId>& ids) {
  ordered_json out = ordered_json::array();
  for (const ModuleId m : ids) out.push_back(label(d, m));
  return out;
}

// An entry as one short array, [u, w, x or null, [hall], [reach]]: a no on a (2000, 4000) tree pair lists
// tens of thousands of them.
ordered_json entry_json(const Design& sub, const Design& super, const TreeTableEntry& e) {
  return {label(sub, e.sub), label(super, e.at), e.from ? label(super, *e.from) : ordered_json(nullptr),
          labels(sub, e.hall), labels(super, e.reach)};
}

ordered_json step_json(const Design& sub, const Design& super, const ExitStep& s) {
  ordered_json out;
  switch (s.kind) {
    case ExitStep::Kind::forced:
      out["forced"] = labels(sub, s.group);
      break;
    case ExitStep::Kind::short_group:
      out["short"] = labels(sub, s.group);
      break;
    case ExitStep::Kind::empty:
      out["empty"] = label(sub, s.sub);
      break;
    case ExitStep::Kind::exit:
      out["exit"] = {label(sub, s.sub), label(super, s.at)};
      out["hall"] = labels(sub, s.hall);
      break;
  }
  return out;
}

// A search step as one short array: ["place", u], ["to", v], ["finish", e], ["route", e], ["via", w], ["done"],
// ["fail-empty", u], ["fail-exits", u], ["fail-count"] (u a sub label, v and w super labels, e a link index).
struct SearchStepName {
  SearchStep::Kind kind;
  const char* name;
  int operand;  // 0 none, 1 sub module, 2 super module, 3 link index
};
constexpr SearchStepName kSearchSteps[] = {
    {SearchStep::Kind::place, "place", 1},
    {SearchStep::Kind::to, "to", 2},
    {SearchStep::Kind::finish, "finish", 3},
    {SearchStep::Kind::route, "route", 3},
    {SearchStep::Kind::via, "via", 2},
    {SearchStep::Kind::done, "done", 0},
    {SearchStep::Kind::fail_empty, "fail-empty", 1},
    {SearchStep::Kind::fail_exits, "fail-exits", 1},
    {SearchStep::Kind::fail_count, "fail-count", 0},
};

const SearchStepName& step_name(SearchStep::Kind kind) {
  for (const auto& n : kSearchSteps)
    if (n.kind == kind) return n;
  return kSearchSteps[5];
}

ordered_json search_step_json(const Design& sub, const Design& super, const SearchStep& s) {
  const SearchStepName& n = step_name(s.kind);
  ordered_json out = ordered_json::array({n.name});
  if (n.operand == 1) out.push_back(label(sub, ModuleId{s.value}));
  if (n.operand == 2) out.push_back(label(super, ModuleId{s.value}));
  if (n.operand == 3) out.push_back(s.value);
  return out;
}

ModuleId module_at(const JsonCursor& c, const Design& d, const char* which) {
  const graph::ModuleLabel l = graph::label_from_json(c);
  const auto id = d.find(l);
  if (!id) c.fail(std::string("no module ") + l.to_string() + " in the " + which + "-design");
  return *id;
}

std::vector<ModuleId> modules_at(const JsonCursor& c, const Design& d, const char* which) {
  const std::size_t n = c.expect_array();
  std::vector<ModuleId> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(module_at(c.at(i), d, which));
  return out;
}

std::size_t count_at(const JsonCursor& c) { return static_cast<std::size_t>(c.as_integer(0, std::int64_t{1} << 53)); }

TreeTableEntry entry_from_json(const JsonCursor& c, const Design& sub, const Design& super) {
  c.expect_array(5);
  TreeTableEntry e;
  e.sub = module_at(c.at(std::size_t{0}), sub, "sub");
  e.at = module_at(c.at(std::size_t{1}), super, "super");
  if (!c.at(std::size_t{2}).value().is_null()) e.from = module_at(c.at(std::size_t{2}), super, "super");
  e.hall = modules_at(c.at(std::size_t{3}), sub, "sub");
  e.reach = modules_at(c.at(std::size_t{4}), super, "super");
  return e;
}

ExitStep step_from_json(const JsonCursor& c, const Design& sub, const Design& super) {
  ExitStep s;
  if (c.has("forced")) {
    c.expect_object({"forced"});
    s.kind = ExitStep::Kind::forced;
    s.group = modules_at(c.at("forced"), sub, "sub");
  } else if (c.has("short")) {
    c.expect_object({"short"});
    s.kind = ExitStep::Kind::short_group;
    s.group = modules_at(c.at("short"), sub, "sub");
  } else if (c.has("empty")) {
    c.expect_object({"empty"});
    s.kind = ExitStep::Kind::empty;
    s.sub = module_at(c.at("empty"), sub, "sub");
  } else {
    c.expect_object({"exit", "hall"});
    s.kind = ExitStep::Kind::exit;
    const JsonCursor pair = c.at("exit");
    pair.expect_array(2);
    s.sub = module_at(pair.at(std::size_t{0}), sub, "sub");
    s.at = module_at(pair.at(std::size_t{1}), super, "super");
    s.hall = modules_at(c.at("hall"), sub, "sub");
  }
  return s;
}

SearchStep search_step_from_json(const JsonCursor& c, const Design& sub, const Design& super) {
  const std::size_t size = c.expect_array();
  if (size < 1 || size > 2) c.fail("expected a search step: [name] or [name, operand]");
  const std::string what = c.at(std::size_t{0}).as_string();
  for (const auto& n : kSearchSteps) {
    if (what != n.name) continue;
    if (size != (n.operand == 0 ? 1U : 2U))
      c.fail(std::string("the search step ") + n.name + " takes " + (n.operand == 0 ? "no operand" : "one operand"));
    SearchStep s;
    s.kind = n.kind;
    if (n.operand == 1) s.value = module_at(c.at(std::size_t{1}), sub, "sub").value;
    if (n.operand == 2) s.value = module_at(c.at(std::size_t{1}), super, "super").value;
    if (n.operand == 3) s.value = static_cast<std::uint32_t>(c.at(std::size_t{1}).as_integer(0, std::int64_t{1} << 31));
    return s;
  }
  c.at(std::size_t{0})
      .fail("expected a search step: place, to, finish, route, via, done, fail-empty, fail-exits or fail-count");
}

EmbeddingWitness witness_from_json(const JsonCursor& mapping, const JsonCursor& paths, const Design& sub,
                                   const Design& super) {
  EmbeddingWitness w;
  const std::size_t n = mapping.expect_array();
  if (n != sub.module_count()) {
    mapping.fail("expected one pair per sub module (" + std::to_string(sub.module_count()) + "), found " +
                 std::to_string(n));
  }
  w.image.assign(n, ModuleId{});
  std::vector<char> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonCursor pair = mapping.at(i);
    pair.expect_array(2);
    const ModuleId u = module_at(pair.at(std::size_t{0}), sub, "sub");
    if (seen[u.index()] != 0) pair.at(std::size_t{0}).fail("this sub module is mapped twice");
    seen[u.index()] = 1;
    w.image[u.index()] = module_at(pair.at(std::size_t{1}), super, "super");
  }
  const std::size_t m = paths.expect_array();
  for (std::size_t i = 0; i < m; ++i) {
    const JsonCursor p = paths.at(i);
    p.expect_array(3);
    w.paths.push_back(LinkPath{module_at(p.at(std::size_t{0}), sub, "sub"), module_at(p.at(std::size_t{1}), sub, "sub"),
                               modules_at(p.at(std::size_t{2}), super, "super")});
  }
  return w;
}

constexpr std::string_view kBase64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// The clausal certificate's binary proof as base64 (RFC 4648, padded), so that it fits a JSON string.
std::string base64_encode(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k) group = (group << 8U) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0U);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kBase64[(group >> (18 - 6 * k)) & 63U] : '=');
  }
  return out;
}

/// The bytes of padded base64, or nothing if `text` is not that.
std::optional<std::string> base64_decode(const std::string& text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t group = 0;
    std::size_t pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char ch = text[i + k];
      std::size_t digit = 0;
      if (ch == '=' && i + 4 == text.size() && k >= 2) {
        ++pad;
      } else if (pad > 0 || (digit = kBase64.find(ch)) == std::string_view::npos) {
        return std::nullopt;
      }
      group = (group << 6U) | static_cast<std::uint32_t>(digit);
    }
    for (std::size_t k = 0; k + pad < 3; ++k) out.push_back(static_cast<char>((group >> (16 - 8 * k)) & 255U));
  }
  return out;
}

}  // namespace

ordered_json to_json(const Design& sub, const Design& super, const NoCertificate& certificate) {
  ordered_json out;
  out["kind"] = kind_name(certificate);
  if (const auto* c = std::get_if<CountingCertificate>(&certificate.argument)) {
    out["class"] = to_string(c->counted);
    if (c->counted == CountedClass::degree_at_least) out["degree"] = c->degree;
    out["sub"] = c->sub_count;
    out["super"] = c->super_count;
  } else if (const auto* h = std::get_if<HallCertificate>(&certificate.argument)) {
    out["sub"] = labels(sub, h->sub);
    out["super"] = labels(super, h->super);
  } else if (const auto* t = std::get_if<TreeTableCertificate>(&certificate.argument)) {
    out["root"] = label(sub, t->root);
    out["refuted"] = label(sub, t->refuted);
    ordered_json entries = ordered_json::array();
    for (const TreeTableEntry& e : t->entries) entries.push_back(entry_json(sub, super, e));
    out["entries"] = std::move(entries);
  } else if (const auto* e = std::get_if<ExitCertificate>(&certificate.argument)) {
    ordered_json steps = ordered_json::array();
    for (const ExitStep& s : e->steps) steps.push_back(step_json(sub, super, s));
    out["steps"] = std::move(steps);
  } else if (const auto* l = std::get_if<SearchCertificate>(&certificate.argument)) {
    ordered_json steps = ordered_json::array();
    for (const SearchStep& s : l->steps) steps.push_back(search_step_json(sub, super, s));
    out["steps"] = std::move(steps);
  } else if (const auto* f = std::get_if<FaceOrderCertificate>(&certificate.argument)) {
    out["walk"] = labels(super, f->walk);
    out["cases"] = f->cases;
  } else {
    out["proof"] = base64_encode(std::get<ClausalCertificate>(certificate.argument).proof);
  }
  return out;
}

NoCertificate certificate_from_json(const JsonCursor& cursor, const Design& sub, const Design& super) {
  if (!cursor.value().is_object()) cursor.fail("expected a certificate object");
  const std::string kind = cursor.at("kind").as_string();
  if (kind == "counting") {
    cursor.expect_object({"kind", "class", "degree", "sub", "super"});
    CountingCertificate c;
    const JsonCursor cls = cursor.at("class");
    const auto counted = value_named(kCountedClasses, cls.as_string());
    if (!counted) cls.fail("expected a counted class: " + name_list(kCountedClasses));
    c.counted = *counted;
    if (const auto d = cursor.find("degree")) c.degree = count_at(*d);
    c.sub_count = count_at(cursor.at("sub"));
    c.super_count = count_at(cursor.at("super"));
    return {c};
  }
  if (kind == "hall") {
    cursor.expect_object({"kind", "sub", "super"});
    return {HallCertificate{modules_at(cursor.at("sub"), sub, "sub"), modules_at(cursor.at("super"), super, "super")}};
  }
  if (kind == "tree-table") {
    cursor.expect_object({"kind", "root", "refuted", "entries"});
    TreeTableCertificate t;
    t.root = module_at(cursor.at("root"), sub, "sub");
    t.refuted = module_at(cursor.at("refuted"), sub, "sub");
    const JsonCursor entries = cursor.at("entries");
    const std::size_t n = entries.expect_array();
    t.entries.reserve(n);
    for (std::size_t i = 0; i < n; ++i) t.entries.push_back(entry_from_json(entries.at(i), sub, super));
    return {t};
  }
  if (kind == "exit") {
    cursor.expect_object({"kind", "steps"});
    ExitCertificate e;
    const JsonCursor steps = cursor.at("steps");
    const std::size_t n = steps.expect_array();
    for (std::size_t i = 0; i < n; ++i) e.steps.push_back(step_from_json(steps.at(i), sub, super));
    return {e};
  }
  if (kind == "search") {
    cursor.expect_object({"kind", "steps"});
    SearchCertificate l;
    const JsonCursor steps = cursor.at("steps");
    const std::size_t n = steps.expect_array();
    l.steps.reserve(n);
    for (std::size_t i = 0; i < n; ++i) l.steps.push_back(search_step_from_json(steps.at(i), sub, super));
    return {l};
  }
  if (kind == "face-order") {
    cursor.expect_object({"kind", "walk", "cases"});
    FaceOrderCertificate f;
    const JsonCursor walk = cursor.at("walk");
    const std::size_t n = walk.expect_array();
    for (std::size_t i = 0; i < n; ++i) f.walk.push_back(module_at(walk.at(i), super, "super"));
    f.cases = count_at(cursor.at("cases"));
    return {f};
  }
  if (kind == "clausal") {
    cursor.expect_object({"kind", "proof"});
    const JsonCursor proof = cursor.at("proof");
    std::optional<std::string> bytes = base64_decode(proof.as_string());
    if (!bytes) proof.fail("expected base64 (A-Z a-z 0-9 + /, padded with =)");
    return {ClausalCertificate{std::move(*bytes)}};
  }
  cursor.at("kind").fail(
      "expected a certificate kind: counting, hall, tree-table, exit, search, face-order or clausal");
}

SavedAnswer saved_answer_from_json(const JsonCursor& cursor, const Design& sub, const Design& super) {
  cursor.expect_object({"embeds", "algorithm", "stage", "mapping", "paths", "verified", "stats", "exact", "note",
                        "certificate", "certificate_missing"});
  SavedAnswer a;
  const JsonCursor embeds = cursor.at("embeds");
  if (!embeds.value().is_null()) a.embeds = embeds.as_bool();
  if (a.embeds == true) {
    a.witness = witness_from_json(cursor.at("mapping"), cursor.at("paths"), sub, super);
  } else if (a.embeds == false) {
    if (const auto c = cursor.find("certificate"); c && !c->value().is_null()) {
      a.certificate = certificate_from_json(*c, sub, super);
    }
  }
  return a;
}

CheckResult check_saved_answer(const Design& sub, const Design& super, const SavedAnswer& answer) {
  if (!answer.embeds) return {false, "the answer is undecided: there is nothing to verify"};
  if (*answer.embeds) {
    CheckResult r = check_embedding(sub, super, *answer.witness);
    if (!r.ok) r.reason = "the yes witness does not hold: " + r.reason;
    return r;
  }
  if (!answer.certificate) return {false, "the no carries no certificate, so it cannot be verified"};
  CheckResult r = check_no_embedding(sub, super, *answer.certificate);
  if (!r.ok) r.reason = "the " + kind_name(*answer.certificate) + " certificate does not hold: " + r.reason;
  return r;
}

}  // namespace mrs::proofs
