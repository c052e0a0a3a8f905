// SPDX-License-Identifier: BSD-3-Clause
// Parsing and expansion of mrs-campaign-1 files. Every check goes through JsonCursor so that each message names
// the file, the JSON path and what was expected, as for designs.
#include "mrs/campaign/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <set>

#include "mrs/core/assert.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/graph/catalogue.hpp"

namespace mrs::campaign {
namespace {

using nlohmann::json;

// At most 10^6 jobs (and values on one axis). Jobs are built when asked for (JobList): the list keeps 8 bytes a
// job, and the duplicate check 24 more while parsing (the old limit of 10^8 would have needed about 50 GB, and 10^6
// jobs held as values took 1 GB).
constexpr std::size_t kMaxJobs = 1'000'000;

std::string too_many_values(double count) {
  return fmt::format("expected at most 10^6 values in a range, found {:.0f}", count);
}

ParamSpec integer(std::string name, json def, double lo, double hi, std::string help) {
  return {std::move(name), ParamType::integer, std::move(def), {}, lo, hi, std::move(help)};
}
ParamSpec number(std::string name, json def, double lo, double hi, std::string help) {
  return {std::move(name), ParamType::number, std::move(def), {}, lo, hi, std::move(help)};
}
ParamSpec text(std::string name, json def, std::vector<std::string> choices, std::string help) {
  return {std::move(name), ParamType::text, std::move(def), std::move(choices), 0, 0, std::move(help)};
}
ParamSpec boolean(std::string name, bool def, std::string help) {
  return {std::move(name), ParamType::boolean, json(def), {}, 0, 0, std::move(help)};
}
ParamSpec design(std::string name, json def, std::string help) {
  return {std::move(name), ParamType::design, std::move(def), {}, 0, 0, std::move(help)};
}

// The embedding's own table: a campaign accepts exactly the names `mrs embed --algorithm` does.
const std::vector<std::string> kAlgorithms = names_of(embedding::kAlgorithms);
constexpr double kSeedMax = 9.2e18;

}  // namespace

std::string to_string(JobKind kind) { return name_of(kJobKinds, kind); }

std::optional<JobKind> job_kind_from_string(std::string_view name) { return value_named(kJobKinds, name); }

const std::vector<ParamSpec>& job_parameters(JobKind kind) {
  static const std::map<JobKind, std::vector<ParamSpec>> tables{
      {JobKind::embed,
       {design("sub", "contraction",
               "sub-design: a kind, \"contraction\" (a seeded contraction of super: embeds by construction) or "
               "{\"file\": ...}"),
        design("super", "polycube-tree", "super-design: a catalogue or generator kind, or {\"file\": ...}"),
        integer("sub_modules", nullptr, 1, 100000, "modules of a generated sub-design"),
        integer("super_modules", nullptr, 1, 100000, "modules of a generated super-design"),
        text("algorithm", "auto", kAlgorithms, "mrs embed --algorithm"),
        number("ts", 10.0, 0.001, 100, "FSET's Ts (percent)"),
        integer("seed", 1, 0, kSeedMax, "seeds the designs and the algorithm"),
        integer("node_limit", 50'000'000, 1, 1e15, "search nodes of the exact search"),
        number("time_limit", nullptr, 0.001, 1e9, "seconds (makes answers depend on the machine's speed)"),
        boolean("stop_after_candidates", false, "fset: stop after stage 1's candidates"),
        boolean("necessary_conditions", true, "cheap necessary conditions may answer no first")}},
      {JobKind::plan,
       {design("start", "chair", "start configuration: a kind or {\"file\": ...}"),
        design("goal", "table", "goal configuration: a kind or {\"file\": ...}"),
        integer("modules", nullptr, 1, 100000, "modules of generated configurations"),
        text("planner", "auto", names_of(planning::kPlanners), "mrs plan --planner"),
        text("placement", "overlap", names_of(planning::kPlacements), "mrs plan --place"),
        text("assignment", "mincost", names_of(planning::kAssignments), "mrs plan --assignment"),
        text("ompl_planner", "auto", names_of(planning::kOmplPlanners), "mrs plan --ompl-planner (planner ompl)"),
        text("rounds", "priced", names_of(planning::kRounds), "mrs plan --rounds"),
        integer("seed", 1, 0, kSeedMax, "seeds generated configurations and the planner"),
        number("time_limit", nullptr, 0.001, 1e9, "seconds (makes answers depend on the machine's speed)")}},
      {JobKind::cluster,
       {integer("modules", nullptr, 10, 10000, "μ: modules of the Roombots chair→table→…→table sequence"),
        integer("N", 3, 1, 1e6, "neighbour threshold"), integer("T", 6, 0, 1e9, "action threshold"),
        integer("n", 3, 1, 1000, "hops of spatial correlation"),
        text("accounting", "protocol", {"protocol", "thesis"}, "packet accounting"),
        text("medium", "links", {"links", "broadcast"}, "radio medium"),
        integer("seed", 1, 0, kSeedMax, "planner seed")}},
      {JobKind::decide,
       {number("epsilon", 0.5, 0.0, 1e6, "storage reduction ε (every detector)"),
        integer("periods", 10, 1, 100000, "periods of τ = 100 generated slots"),
        integer("seed", 1, 0, kSeedMax, "generator seed")}},
      {JobKind::mission,
       {text("mission", "roombots", {"sensing", "roombots", "mtran"}, "built-in mission"),
        integer("modules", 30, 10, 10000, "μ"), integer("seed", 1, 0, kSeedMax, "mission seed"),
        number("module_energy", nullptr, 0, 1e12, "initial energy per module (default: the mission's)"),
        number("time_limit", nullptr, 0.001, 1e9, "embedding seconds per transition (speed-dependent)")}},
      {JobKind::oracle_embed,
       {text("family", "tree", {"tree", "lattice", "graph"}, "random trees, polycubes or graphs"),
        integer("cases", 1000, 1, 1e9, "random pairs per job"),
        integer("sub_max", 5, 1, 7, "largest sub-design (modules)"),
        integer("super_max", 7, 1, 8, "largest super-design (modules)"),
        integer("functions", 2, 0, 3, "distinct function names drawn from (grip, sense, wheel)"),
        text("algorithm", "auto", kAlgorithms, "the algorithm checked (tree-only ones need family tree)"),
        integer("seed", 1, 0, kSeedMax, "seeds the pairs")}},
      {JobKind::oracle_plan,
       {integer("cases", 100, 1, 1e9, "random start/goal pairs per job"),
        integer("modules", 5, 2, 12, "modules of each random polycube"),
        text("planner", "astar", {"auto", "astar", "greedy"}, "planner checked"),
        integer("seed", 1, 0, kSeedMax, "seeds the pairs")}},
  };
  return tables.at(kind);
}

namespace {

const ParamSpec* find_spec(JobKind kind, std::string_view name) {
  for (const auto& s : job_parameters(kind))
    if (s.name == name) return &s;
  return nullptr;
}

std::string param_names(JobKind kind) {
  std::string out;
  for (const auto& s : job_parameters(kind)) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

std::string fmt_range(const ParamSpec& spec) {
  const auto show = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "expected " + spec.name + " from " + show(spec.min) + " to " + show(spec.max);
}

// Checks one value of parameter `spec` at `at`; returns it normalised (design files resolved).
json check_value(const ParamSpec& spec, const JsonCursor& at, const std::string& base_dir) {
  const json& v = at.value();
  switch (spec.type) {
    case ParamType::integer:
      return json(at.as_integer(static_cast<std::int64_t>(spec.min), static_cast<std::int64_t>(spec.max)));
    case ParamType::number: {
      const double d = at.as_number();
      if (d < spec.min || d > spec.max) at.fail(fmt_range(spec));
      return json(d);
    }
    case ParamType::boolean:
      return json(at.as_bool());
    case ParamType::text: {
      const std::string s = at.as_string();
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        at.fail("expected one of " + list + " for " + spec.name + ", got \"" + s + "\"");
      }
      return json(s);
    }
    case ParamType::design: {
      if (v.is_object()) {
        at.expect_object({"file"});
        const std::string file = at.at("file").as_string();
        const std::filesystem::path p(file);
        return json{
            {"file", p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).lexically_normal().string()}};
      }
      if (!v.is_string()) at.fail("expected a design: a catalogue or generator kind name, or {\"file\": \"path\"}");
      const std::string s = v.get<std::string>();
      if (s == "contraction") {
        if (spec.name != "sub") at.fail("\"contraction\" is only a sub-design (a contraction of the super-design)");
        return json(s);
      }
      if (!graph::find_kind(s)) {
        std::string list;
        for (const auto& e : graph::catalogue()) list += (list.empty() ? "" : ", ") + std::string(e.name);
        at.fail("expected a design kind (" + list + (spec.name == "sub" ? ", contraction" : "") +
                ") or {\"file\": \"path\"}, got \"" + s + "\"");
      }
      return json(s);
    }
  }
  return v;
}

// An axis: a non-empty list of values, or a range {"from", "to", "step"} of integers or numbers (inclusive).
std::vector<json> axis_values(const ParamSpec& spec, const JsonCursor& at, const std::string& base_dir) {
  std::vector<json> out;
  if (at.value().is_array()) {
    const std::size_t n = at.expect_array();
    if (n == 0) at.fail("expected a non-empty list of values for " + spec.name);
    for (std::size_t i = 0; i < n; ++i) out.push_back(check_value(spec, at.at(i), base_dir));
  } else if (at.value().is_object()) {
    if (spec.type != ParamType::integer && spec.type != ParamType::number)
      at.fail("a range {\"from\", \"to\", \"step\"} needs a numeric parameter; " + spec.name + " takes a list");
    at.expect_object({"from", "to", "step"});
    const json from = check_value(spec, at.at("from"), base_dir);
    const json to = check_value(spec, at.at("to"), base_dir);
    json step = json(1);
    if (auto s = at.find("step")) {
      step = spec.type == ParamType::integer ? json(s->as_integer(1, static_cast<std::int64_t>(1e15)))
                                             : json(s->as_number());
      if (step.get<double>() <= 0) s->fail("expected a step greater than 0");
    }
    if (from.get<double>() > to.get<double>()) at.fail("expected \"from\" <= \"to\" (an empty range)");
    if (spec.type == ParamType::integer) {
      const auto a = from.get<std::int64_t>(), b = to.get<std::int64_t>(), st = step.get<std::int64_t>();
      // Counted exactly before any value is built (10^8 + 1 values passed a check in doubles).
      const auto count = static_cast<std::uint64_t>(b - a) / static_cast<std::uint64_t>(st) + 1;
      if (count > kMaxJobs) at.fail(too_many_values(static_cast<double>(count)));
      out.reserve(static_cast<std::size_t>(count));
      for (std::uint64_t k = 0; k < count; ++k) out.push_back(json(a + static_cast<std::int64_t>(k) * st));
    } else {
      const double a = from.get<double>(), b = to.get<double>(), st = step.get<double>();
      // Values a + k·step for k = 0, 1, ... while within b (plus a relative 1e-9), counted before any is built
      // (a step of 1e-300 on an empty interval passed the old check, then made values without end).
      const double slack = 1e-9 * std::max(1.0, std::abs(b));
      const double quotient = std::floor((b + slack - a) / st);
      if (!(quotient < static_cast<double>(kMaxJobs)))
        at.fail(std::isfinite(quotient) ? too_many_values(quotient + 1)
                                        : std::string("expected at most 10^6 values in a range"));
      auto count = static_cast<std::size_t>(quotient) + 1;
      while (count > 1 && a + static_cast<double>(count - 1) * st > b + slack) --count;  // rounding of the division
      out.reserve(count);
      for (std::size_t k = 0; k < count; ++k) {
        out.push_back(json(a + static_cast<double>(k) * st));
        // a + k·step never decreases with k, so equal values are neighbours (a step below the spacing of doubles)
        if (k > 0 && out[k] == out[k - 1])
          at.fail("the value " + out[k].dump() + " appears twice on the axis " + spec.name);
      }
    }
    return out;  // an integer range's values differ by construction; no set of 10^6 strings (70 MB)
  } else {
    at.fail("expected a list of values or a range {\"from\": a, \"to\": b, \"step\": s} for " + spec.name);
  }
  std::set<std::string> seen;
  for (const auto& v : out)
    if (!seen.insert(v.dump()).second) at.fail("the value " + v.dump() + " appears twice on the axis " + spec.name);
  return out;
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object()) return v.at("file").get<std::string>();
  return v.dump();
}

struct Rule {
  std::string left, op, right;
  std::string path;
};

bool holds(const Rule& r, const json& params, JobKind kind, const JsonCursor& root) {
  const auto value_of = [&](const std::string& name) -> json {
    if (params.contains(name)) return params.at(name);
    const ParamSpec* spec = find_spec(kind, name);
    if (spec != nullptr && !spec->default_value.is_null()) return spec->default_value;
    root.fail("require: parameter " + name + " has no value in this job");
  };
  const json a = value_of(r.left);
  json b;
  if (find_spec(kind, r.right) != nullptr) {
    b = value_of(r.right);
  } else {
    b = json::parse(r.right, nullptr, false);
  }
  if (!a.is_number() || !b.is_number()) {
    if (r.op == "==") return a == b;
    if (r.op == "!=") return a != b;
    root.fail("require: " + r.op + " compares numbers only");
  }
  const double x = a.get<double>(), y = b.get<double>();
  if (r.op == "<") return x < y;
  if (r.op == "<=") return x <= y;
  if (r.op == ">") return x > y;
  if (r.op == ">=") return x >= y;
  if (r.op == "==") return x == y;
  return x != y;
}

double weight_of(const json& params, JobKind kind) {
  const auto num = [&](const char* name, double def) {
    if (params.contains(name) && params.at(name).is_number()) return params.at(name).get<double>();
    const ParamSpec* spec = find_spec(kind, name);
    if (spec != nullptr && spec->default_value.is_number()) return spec->default_value.get<double>();
    return def;
  };
  switch (kind) {
    case JobKind::embed:
      return num("sub_modules", 1) * num("super_modules", 1);
    case JobKind::plan:
    case JobKind::cluster:
    case JobKind::mission:
      return num("modules", 30);
    case JobKind::decide:
      return num("periods", 10);
    case JobKind::oracle_embed:
    case JobKind::oracle_plan:
      return num("cases", 1);
  }
  return 1;
}

}  // namespace

namespace innards {

// Everything a job is built from: job g of the grids' concatenated points overlays `fixed` with one value of each
// axis of its grid. `kept` lists the points the `require` rules let through, in order: job i is point kept[i].
struct Expansion {
  JobKind kind = JobKind::embed;
  std::string kind_name;
  json fixed;
  struct Grid {
    std::vector<std::pair<std::string, std::vector<json>>> axes;
    std::size_t first = 0;  // global index of its first point
    std::size_t points = 1;
  };
  std::vector<Grid> grids;  // none: one job of the fixed values
  std::vector<std::uint64_t> kept;

  [[nodiscard]] json params_of_point(std::size_t g) const {
    json params = fixed;
    if (grids.empty()) return params;
    const auto grid = std::prev(
        std::upper_bound(grids.begin(), grids.end(), g, [](std::size_t x, const Grid& a) { return x < a.first; }));
    std::size_t rest = g - grid->first;
    for (std::size_t a = grid->axes.size(); a-- > 0;) {  // the last axis varies fastest
      const auto& [name, values] = grid->axes[a];
      params[name] = values[rest % values.size()];
      rest /= values.size();
    }
    return params;
  }

  [[nodiscard]] std::string id_of(const json& params) const {
    std::string id = kind_name + ":";
    bool first = true;
    for (const auto& [key, value] : params.items()) {  // nlohmann::json keeps keys sorted
      id += (first ? "" : ",") + key + "=" + value_text(value);
      first = false;
    }
    return id;
  }

  [[nodiscard]] Job job_of_point(std::size_t g) const {
    json params = params_of_point(g);
    std::string id = id_of(params);
    const double w = weight_of(params, kind);
    return {std::move(id), std::move(params), w};
  }
};

}  // namespace innards

JobList::JobList(std::shared_ptr<const innards::Expansion> expansion) : expansion_(std::move(expansion)) {}

std::size_t JobList::size() const { return expansion_ ? expansion_->kept.size() : 0; }

Job JobList::operator[](std::size_t i) const {
  MRS_ASSERT(i < size(), "job index out of range");
  return expansion_->job_of_point(static_cast<std::size_t>(expansion_->kept[i]));
}

Job JobList::at(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("JobList::at: job " + std::to_string(i) + " of " + std::to_string(size()));
  return (*this)[i];
}

namespace {

// The spec of parameter `key` of the kind; an unknown one fails at `at`.
const ParamSpec& spec_at(JobKind kind, const std::string& kind_name, const JsonCursor& at, const std::string& key) {
  const ParamSpec* spec = find_spec(kind, key);
  if (spec == nullptr)
    at.fail("unknown parameter \"" + key + "\" for kind " + kind_name + " (expected one of " + param_names(kind) + ")");
  return *spec;
}

// "params": the values every job shares, each checked against its spec.
json fixed_params(const JsonCursor& root, JobKind kind, const std::string& kind_name, const std::string& base_dir) {
  json fixed = json::object();
  if (auto p = root.find("params")) {
    if (!p->value().is_object()) p->fail("expected an object of parameter values");
    for (const auto& [key, value] : p->value().items()) {
      const JsonCursor at = p->at(key);
      fixed[key] = check_value(spec_at(kind, kind_name, at, key), at, base_dir);
    }
  }
  return fixed;
}

// Grids: one object or a non-empty list of objects.
std::vector<JsonCursor> grids_of(const JsonCursor& root) {
  std::vector<JsonCursor> grids;
  if (auto g = root.find("grid")) {
    if (g->value().is_array()) {
      const std::size_t n = g->expect_array();
      if (n == 0) g->fail("expected a non-empty list of grids");
      for (std::size_t i = 0; i < n; ++i) grids.push_back(g->at(i));
    } else {
      grids.push_back(*g);
    }
  }
  return grids;
}

// "require": rules [left, op, right] over the parameters.
std::vector<Rule> rules_of(const JsonCursor& root, JobKind kind, const std::string& kind_name) {
  std::vector<Rule> rules;
  if (auto r = root.find("require")) {
    const std::size_t n = r->expect_array();
    for (std::size_t i = 0; i < n; ++i) {
      const JsonCursor rule = r->at(i);
      rule.expect_array(3);
      Rule x{rule.at(std::size_t{0}).as_string(), rule.at(1).as_string(), "", rule.path()};
      const JsonCursor rhs = rule.at(2);
      x.right = rhs.value().is_string() && find_spec(kind, rhs.value().get<std::string>()) != nullptr
                    ? rhs.value().get<std::string>()
                    : rhs.value().dump();
      (void)spec_at(kind, kind_name, rule.at(std::size_t{0}), x.left);
      static const std::set<std::string> ops{"<", "<=", ">", ">=", "==", "!="};
      if (ops.count(x.op) == 0) rule.at(1).fail("expected one of <, <=, >, >=, ==, !=");
      rules.push_back(std::move(x));
    }
  }
  return rules;
}

// Two jobs with the same id: the first job whose id an earlier one already had, as expansion meets it. `hashes`
// holds (hash of the id, job index) and is sorted here.
std::optional<std::size_t> first_duplicate(std::vector<std::pair<std::uint64_t, std::size_t>>& hashes,
                                           const innards::Expansion& expansion) {
  std::sort(hashes.begin(), hashes.end());
  std::optional<std::size_t> duplicate;
  for (std::size_t i = 0; i < hashes.size();) {
    std::size_t j = i + 1;
    while (j < hashes.size() && hashes[j].first == hashes[i].first) ++j;
    for (std::size_t a = i; a < j; ++a)  // a run of equal hashes (almost always one or two entries)
      for (std::size_t b = a + 1; b < j; ++b) {
        const std::size_t later = std::max(hashes[a].second, hashes[b].second);
        if ((!duplicate || later < *duplicate) && expansion.job_of_point(expansion.kept[hashes[a].second]).id ==
                                                      expansion.job_of_point(expansion.kept[hashes[b].second]).id)
          duplicate = later;
      }
    i = j;
  }
  return duplicate;
}

}  // namespace

Campaign parse_campaign(std::string_view text, const std::string& source, const std::string& base_dir) {
  const json doc = parse_json(text, source);
  const JsonCursor root(doc, source);
  root.expect_object({"format", "name", "kind", "description", "params", "grid", "require"});
  const JsonCursor format = root.at("format");
  if (format.as_string() != kCampaignFormat)
    format.fail("expected \"" + std::string(kCampaignFormat) + "\", got \"" + format.as_string() + "\"");
  Campaign c;
  c.source = source;
  c.name = root.has("name") ? root.at("name").as_string() : std::string("campaign");
  if (root.has("description")) (void)root.at("description").as_string();
  const JsonCursor kind_at = root.at("kind");
  const std::string kind_name = kind_at.as_string();
  const std::optional<JobKind> kind = job_kind_from_string(kind_name);
  if (!kind) kind_at.fail("expected a job kind: " + name_list(kJobKinds) + ", got \"" + kind_name + "\"");
  c.kind = *kind;

  const json fixed = fixed_params(root, c.kind, kind_name, base_dir);
  const std::vector<JsonCursor> grids = grids_of(root);
  const std::vector<Rule> rules = rules_of(root, c.kind, kind_name);

  // Expansion: every grid point is built once here, to check it and apply the rules, and then dropped; the list
  // keeps its index and the hash of its id. Ids are compared exactly where hashes meet.
  auto expansion = std::make_shared<innards::Expansion>();
  expansion->kind = c.kind;
  expansion->kind_name = kind_name;
  expansion->fixed = fixed;
  std::vector<std::pair<std::uint64_t, std::size_t>> hashes;  // (hash of the id, job index)
  std::vector<const JsonCursor*> where_of;                    // the grid of each job, for messages
  const auto add_job = [&](const json& params, std::size_t point, const JsonCursor& where) {
    for (const auto& rule : rules)
      if (!holds(rule, params, c.kind, root)) return;
    if (expansion->kept.size() >= kMaxJobs) where.fail("expected at most 10^6 jobs");
    hashes.emplace_back(std::hash<std::string>{}(expansion->id_of(params)), expansion->kept.size());
    where_of.push_back(&where);
    expansion->kept.push_back(point);
  };
  const auto require_all = [&](const json& params, const JsonCursor& where) {
    for (const auto& spec : job_parameters(c.kind)) {
      if (spec.default_value.is_null() && spec.name != "time_limit" && spec.name != "module_energy" &&
          !params.contains(spec.name))
        where.fail("parameter " + spec.name + " has no value (give it in \"params\" or on a grid axis): " + spec.help);
    }
  };

  if (grids.empty()) {
    require_all(fixed, root);
    add_job(fixed, 0, root);
  }
  std::size_t first_point = 0;
  for (const JsonCursor& grid : grids) {
    if (!grid.value().is_object()) grid.fail("expected a grid: an object of parameter axes");
    innards::Expansion::Grid axes;
    axes.first = first_point;
    for (const auto& [key, value] : grid.value().items()) {
      const JsonCursor at = grid.at(key);
      const ParamSpec& spec = spec_at(c.kind, kind_name, at, key);
      if (fixed.contains(key)) at.fail("parameter " + key + " is both in \"params\" and on a grid axis");
      axes.axes.emplace_back(key, axis_values(spec, at, base_dir));
      axes.points *= axes.axes.back().second.size();
      if (axes.points > kMaxJobs) at.fail("expected at most 10^6 jobs");
    }
    expansion->grids.push_back(std::move(axes));
    const innards::Expansion::Grid& added = expansion->grids.back();
    // Every point of a grid has the same keys: the required parameters are checked on its first.
    require_all(expansion->params_of_point(added.first), grid);
    for (std::size_t n = 0; n < added.points; ++n) {
      add_job(expansion->params_of_point(added.first + n), added.first + n, grid);
    }
    first_point += added.points;
  }
  // Two jobs with the same id: the first job whose id an earlier one already had is reported, as expansion meets it.
  const std::optional<std::size_t> duplicate = first_duplicate(hashes, *expansion);
  if (duplicate) {
    where_of[*duplicate]->fail("two jobs have the same parameters (" +
                               expansion->job_of_point(expansion->kept[*duplicate]).id + ")");
  }
  expansion->kept.shrink_to_fit();
  c.jobs = JobList(std::move(expansion));
  return c;
}

Campaign read_campaign(const std::string& path) {
  const std::string text = read_file(path);
  const std::filesystem::path parent = std::filesystem::path(path == "-" ? "." : path).parent_path();
  return parse_campaign(text, source_name(path), parent.empty() ? "." : parent.string());
}

nlohmann::json param(const Job& job, JobKind kind, std::string_view name) {
  const std::string key(name);
  if (job.params.contains(key)) return job.params.at(key);
  const ParamSpec* spec = find_spec(kind, name);
  return spec != nullptr ? spec->default_value : json();
}

}  // namespace mrs::campaign
