// SPDX-License-Identifier: BSD-3-Clause
#include "catalogue_functions.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"

namespace mrs::graph::detail {
namespace {

// ---- Functions: one robot's modules per scenario (docs/design/model.md).
// -------------------------------------------------
//
// Functions are hardware, so the morphologies of one scenario at one count carry the same multiset of functions:
// the shape builders above lay out the geometry, then `assign_functions` strips their functions and hands out the
// scenario's budget (a count per function that depends only on μ) to the cells each morphology prefers for it.
// A rule ranks a cell into a group (e.g. one of four wheels) and a rank within it (smaller first); cells are taken
// round-robin over the groups so that, say, four wheels get equally many wheel modules. A module carries at most
// one function; if a morphology's preferred cells run out, the remaining plain cells are used in id order.

struct Extent {
  int x, y, z;  // the bounding box's highest coordinates (the lowest are 0)
};
struct Preference {
  int group;
  double rank;
};
using FunctionRank = std::function<std::optional<Preference>(Cell, const Extent&)>;

struct FunctionRule {
  std::string function;
  FunctionRank rank;
};

// The budget of a scenario at count n: (function, count) in the order they are handed out.
std::vector<std::pair<std::string, std::size_t>> function_budget(std::string_view scenario, std::size_t n) {
  if (scenario == "roombots") return {{"sense", 1}, {"grip", std::max<std::size_t>(2, n / 15)}};
  if (scenario == "mtran") {
    return {{"wheel", 4 * std::max<std::size_t>(1, n / 40)}, {"sense", 2}, {"grip", std::max<std::size_t>(2, n / 25)}};
  }
  return {{"sense", std::max<std::size_t>(1, n / 100)},
          {"propel", std::max<std::size_t>(1, n / 50)},
          {"wheel", std::max<std::size_t>(4, n / 5)}};
}

Design assign_functions(const Design& design, std::string_view scenario, const std::vector<FunctionRule>& rules) {
  std::vector<Module> modules(design.modules().begin(), design.modules().end());
  Extent e{0, 0, 0};
  for (Module& m : modules) {
    m.functions = FunctionSet{};
    e = {std::max(e.x, m.cell->x), std::max(e.y, m.cell->y), std::max(e.z, m.cell->z)};
  }
  std::vector<char> taken(modules.size(), 0);
  for (const auto& [function, count] : function_budget(scenario, modules.size())) {
    // A named copy: clang 14 cannot capture a structured binding in a lambda.
    const auto& wanted = function;
    const auto rule =
        std::find_if(rules.begin(), rules.end(), [&](const FunctionRule& r) { return r.function == wanted; });
    MRS_ASSERT(rule != rules.end(), "a morphology without a rule for a function of its scenario");
    std::map<int, std::vector<std::pair<double, std::size_t>>> groups;
    for (std::size_t i = 0; i < modules.size(); ++i) {
      if (taken[i]) continue;
      if (const auto p = rule->rank(*modules[i].cell, e)) groups[p->group].emplace_back(p->rank, i);
    }
    for (auto& [g, members] : groups) std::sort(members.begin(), members.end());
    std::vector<std::size_t> chosen;
    for (std::size_t round = 0; chosen.size() < count; ++round) {
      bool any = false;
      for (auto& [g, members] : groups) {
        if (round >= members.size() || chosen.size() >= count) continue;
        chosen.push_back(members[round].second);
        any = true;
      }
      if (!any) break;
    }
    for (std::size_t i = 0; i < modules.size() && chosen.size() < count; ++i) {
      if (!taken[i] && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
    }
    MRS_ASSERT(chosen.size() == count, "a catalogue shape has fewer modules than its function budget");
    for (const std::size_t i : chosen) {
      taken[i] = 1;
      modules[i].functions = FunctionSet({function});
    }
  }
  return Design::with_face_links(design.name(), std::move(modules));
}

double sq(double v) { return v * v; }
// Distance of c from the point (fx·e.x, fy·e.y, fz·e.z) of the bounding box.
double from(Cell c, const Extent& e, double fx, double fy, double fz) {
  return std::sqrt(sq(c.x - fx * e.x) + sq(c.y - fy * e.y) + sq(c.z - fz * e.z));
}
// Which quarter of the footprint (x, y) a cell lies in: the four legs or wheels.
int quadrant(Cell c, const Extent& e) { return (2 * c.x > e.x ? 1 : 0) + (2 * c.y > e.y ? 2 : 0); }
FunctionRule rule(std::string function, FunctionRank rank) { return {std::move(function), std::move(rank)}; }
std::optional<Preference> near(Cell c, const Extent& e, double fx, double fy, double fz, int group = 0) {
  return Preference{group, from(c, e, fx, fy, fz)};
}

std::vector<FunctionRule> rules_for(std::string_view kind) {
  using P = std::optional<Preference>;
  if (kind == "chair" || kind == "mtran-chair") {
    // Sense: the seat's centre (Roombots) or the top of the backrest (M-TRAN, two cameras); grip: the backrest's
    // top edge, a handle to carry the chair by; wheel: the feet.
    const bool mtran = kind == "mtran-chair";
    return {rule("sense",
                 [mtran](Cell c, const Extent& e) -> P {
                   if (mtran) return near(c, e, c.x * 2 > e.x ? 1.0 : 0.0, 0.0, 1.0, c.x * 2 > e.x ? 1 : 0);
                   return Preference{0, from(c, e, 0.5, 0.5, 0.0) + 100.0 * std::abs(c.z - e.z / 2.0)};
                 }),
            rule("grip", [](Cell c, const Extent& e) -> P { return near(c, e, 0.5, 0.0, 1.0); }),
            rule("wheel", [](Cell c, const Extent& e) -> P {
              return Preference{quadrant(c, e), c.z + 0.01 * from(c, e, 0.5, 0.5, 0.0)};
            })};
  }
  if (kind == "table") {
    // Sense: the top's centre; grip: the top's long edges.
    return {rule("sense", [](Cell c, const Extent& e) -> P { return near(c, e, 0.5, 0.5, 1.0); }),
            rule("grip", [](Cell c, const Extent& e) -> P {
              if (c.z != e.z) return std::nullopt;
              return Preference{c.y * 2 > e.y ? 1 : 0, std::min(c.y, e.y - c.y) + 0.01 * std::abs(c.x - e.x / 2.0)};
            })};
  }
  if (kind == "cane") {
    // Sense: the tip; grip: the handle arm, from its top.
    return {rule("sense",
                 [](Cell c, const Extent&) -> P {
                   return Preference{0, c.z + 0.01 * (c.x + c.y)};
                 }),
            rule("grip", [](Cell c, const Extent& e) -> P {
              return Preference{0, (e.z - c.z) + 0.01 * c.x};
            })};
  }
  if (kind == "wall") {
    // Wheels: the bottom row, in four stretches; sense: the two top corners; grip: the top edge's middle.
    return {rule("wheel",
                 [](Cell c, const Extent& e) -> P {
                   return Preference{std::min(3, 4 * c.x / std::max(1, e.x + 1)), c.z + 0.01 * c.y};
                 }),
            rule("sense",
                 [](Cell c, const Extent& e) -> P {
                   return near(c, e, c.x * 2 > e.x ? 1.0 : 0.0, 1.0, 1.0, c.x * 2 > e.x ? 1 : 0);
                 }),
            rule("grip", [](Cell c, const Extent& e) -> P { return near(c, e, 0.5, 1.0, 1.0); })};
  }
  if (kind == "stroller") {
    // Wheels: the four wheel discs from the ground up; sense: the two front corners of the rim; grip: the
    // handle's top, at the back (x = 0).
    return {rule("wheel",
                 [](Cell c, const Extent& e) -> P {
                   return Preference{quadrant(c, e), c.z + 0.01 * from(c, e, 0.5, 0.5, 0.0)};
                 }),
            rule("sense",
                 [](Cell c, const Extent& e) -> P {
                   if (c.x != e.x) return std::nullopt;
                   return Preference{c.y * 2 > e.y ? 1 : 0, -c.z + 0.01 * std::min(c.y, e.y - c.y)};
                 }),
            rule("grip", [](Cell c, const Extent& e) -> P {
              return Preference{0, c.x * 100.0 + (e.z - c.z) + 0.01 * c.y};
            })};
  }
  if (kind == "boat") {
    // Sense: the bow's keel; propel: the stern; wheel (the amphibious robot's rollers): the hull's bottom.
    return {rule("sense",
                 [](Cell c, const Extent& e) -> P {
                   return Preference{0, (e.x - c.x) * 10.0 + c.z + 0.1 * std::abs(c.y - e.y / 2.0)};
                 }),
            rule("propel",
                 [](Cell c, const Extent& e) -> P {
                   return Preference{0, c.x * 10.0 + c.z + 0.1 * std::abs(c.y - e.y / 2.0)};
                 }),
            rule("wheel", [](Cell c, const Extent& e) -> P {
              return Preference{quadrant(c, e), c.z + 0.01 * std::abs(c.x - e.x / 2.0)};
            })};
  }
  if (kind == "wheel") {
    // Sense: the hub; propel: the hub's neighbours (the motor); wheel: the rim, outermost first.
    return {rule("sense", [](Cell c, const Extent& e) -> P { return near(c, e, 0.5, 0.0, 0.5); }),
            rule("propel", [](Cell c, const Extent& e) -> P { return near(c, e, 0.5, 1.0, 0.5); }),
            rule("wheel", [](Cell c, const Extent& e) -> P {
              const double angle = std::atan2(c.z - e.z / 2.0, c.x - e.x / 2.0);
              return Preference{static_cast<int>(std::floor((angle + 3.14159265358979) / (3.14159265358979 / 2.0))) % 4,
                                -from(c, e, 0.5, c.y / std::max(1.0, static_cast<double>(e.y)), 0.5)};
            })};
  }
  // Snake: sense at the head's front (x = e.x), propel at the tail, wheels along the belly in four stretches.
  return {rule("sense",
               [](Cell c, const Extent& e) -> P {
                 return Preference{0, (e.x - c.x) * 100.0 - c.z};
               }),
          rule("propel",
               [](Cell c, const Extent&) -> P {
                 return Preference{0, c.x * 100.0 + c.z};
               }),
          rule("wheel", [](Cell c, const Extent& e) -> P {
            return Preference{std::min(3, 4 * c.x / std::max(1, e.x + 1)), c.z + 0.001 * c.x};
          })};
}

}  // namespace

Design with_scenario_functions(const Design& shape, std::string_view scenario, std::string_view kind) {
  return assign_functions(shape, scenario, rules_for(kind));
}

}  // namespace mrs::graph::detail
