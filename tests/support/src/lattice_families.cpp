// SPDX-License-Identifier: BSD-3-Clause
// The lattice families: see lattice_families.hpp for what each contains and why its answer is known.
#include "mrs/test_support/lattice_families.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "mrs/core/random.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace mrs::test_support {
namespace {

using graph::Cell;
using graph::Design;
using graph::ModuleId;

constexpr std::size_t kPlantedPerFamily = 6;
constexpr std::size_t kNoPerFamily = 3;

/// The super-design of size n: a random polycube with functions on about 5 % of its modules per function.
Design planted_super(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return with_random_functions(graph::random_polycube(n, seed), rng, 0.05).renamed("polycube-" + std::to_string(n));
}

/// The modules of a random connected piece of `shape` with `k` modules (random growth from a random module).
std::vector<ModuleId> random_piece(const Design& shape, std::size_t k, std::mt19937_64& rng) {
  std::vector<ModuleId> piece{ModuleId{static_cast<std::uint32_t>(mrs::uniform_index(rng, shape.module_count()))}};
  std::set<ModuleId> in{piece.front()};
  std::vector<std::pair<ModuleId, ModuleId>> frontier;
  const auto open = [&](ModuleId m) {
    for (const ModuleId w : shape.neighbours(m)) frontier.emplace_back(m, w);
  };
  open(piece.front());
  while (piece.size() < k && !frontier.empty()) {
    const std::size_t pick = mrs::uniform_index(rng, frontier.size());
    const ModuleId to = frontier[pick].second;
    frontier[pick] = frontier.back();
    frontier.pop_back();
    if (!in.insert(to).second) continue;
    piece.push_back(to);
    open(to);
  }
  return piece;
}

/// The piece as a lattice design: cells moved by `placement`, functions a random subset of the super module's,
/// ids shuffled (so that no solver is helped by the order of the super's ids).
Design piece_design(const Design& super, std::vector<ModuleId> piece, const graph::Pose& placement,
                    std::mt19937_64& rng) {
  mrs::shuffle(piece.begin(), piece.end(), rng);
  std::vector<graph::Module> modules;
  for (const ModuleId m : piece) {
    graph::Module module;
    module.label = graph::ModuleLabel(std::uint64_t{modules.size()});
    module.cell = placement.apply(*super.module(m).cell);
    std::vector<std::string> kept;
    for (const auto& f : super.module(m).functions.names()) {
      if (mrs::uniform_index(rng, 4) != 0) kept.push_back(f);
    }
    module.functions = graph::FunctionSet(kept);
    modules.push_back(std::move(module));
  }
  return Design::with_face_links("piece", std::move(modules));
}

graph::Pose random_placement(std::mt19937_64& rng) {
  const auto rotations = graph::lattice_rotations();
  const std::size_t span = 50;
  const auto offset = [&] { return static_cast<int>(mrs::uniform_index(rng, span)) - static_cast<int>(span / 2); };
  const graph::Rotation rotation = rotations[1 + mrs::uniform_index(rng, rotations.size() - 1)];
  const int x = offset();
  const int y = offset();
  const int z = offset();
  return graph::Pose{rotation, Cell{x, y, z}};
}

std::size_t piece_size(std::size_t n, std::mt19937_64& rng) {
  return n / 5 + mrs::uniform_index(rng, 2 * n / 5 + 1);  // 20 % .. 60 %
}

std::vector<LatticePair> planted(std::size_t n, bool rotated) {
  std::vector<LatticePair> pairs;
  for (std::size_t i = 0; i < kPlantedPerFamily; ++i) {
    const std::uint64_t seed = 1000 * n + i + (rotated ? 500 : 0);
    std::mt19937_64 rng(seed);
    Design super = planted_super(n, seed);
    const auto piece = random_piece(super, piece_size(n, rng), rng);
    const graph::Pose placement = rotated ? random_placement(rng) : graph::Pose{};
    Design sub = piece_design(super, piece, placement, rng);
    pairs.push_back({"", "seed " + std::to_string(seed), std::move(sub), std::move(super), "yes"});
  }
  return pairs;
}

/// A planted piece in which the rarest function of the super occurs once more than in the whole super.
std::vector<LatticePair> no_function(std::size_t n) {
  std::vector<LatticePair> pairs;
  for (std::size_t i = 0; i < kNoPerFamily; ++i) {
    const std::uint64_t seed = 7000 * n + i;
    std::mt19937_64 rng(seed);
    Design super = planted_super(n, seed);
    std::map<std::string, std::size_t> count;
    for (const auto& m : super.modules())
      for (const auto& f : m.functions.names()) ++count[f];
    std::string rare = "sense";
    std::size_t c = 0;
    if (!count.empty()) {
      const auto it = std::min_element(count.begin(), count.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
      rare = it->first;
      c = it->second;
    }
    const auto piece = random_piece(super, std::max(piece_size(n, rng), c + 1), rng);
    const Design base = piece_design(super, piece, random_placement(rng), rng);
    std::vector<graph::Module> modules(base.modules().begin(), base.modules().end());
    for (std::size_t k = 0; k < modules.size() && k <= c; ++k) {
      std::vector<std::string> names = modules[k].functions.names();
      names.push_back(rare);
      modules[k].functions = graph::FunctionSet(names);
    }
    Design sub = Design::with_face_links("piece-" + rare + "-too-many", std::move(modules));
    pairs.push_back({"", "seed " + std::to_string(seed), std::move(sub), std::move(super), "no"});
  }
  return pairs;
}

/// A planted piece (abstract links) whose module of largest degree gets new leaves (without cells) until its
/// degree is one more than the largest degree of the super.
std::vector<LatticePair> no_degree(std::size_t n) {
  std::vector<LatticePair> pairs;
  for (std::size_t i = 0; i < kNoPerFamily; ++i) {
    const std::uint64_t seed = 9000 * n + i;
    std::mt19937_64 rng(seed);
    Design super = planted_super(n, seed);
    std::size_t max_degree = 0;
    for (const ModuleId m : super.ids()) max_degree = std::max(max_degree, super.degree(m));
    const Design base = piece_design(super, random_piece(super, piece_size(n, rng), rng), graph::Pose{}, rng);
    ModuleId hub{0};
    for (const ModuleId m : base.ids()) {
      if (base.degree(m) > base.degree(hub)) hub = m;
    }
    std::vector<graph::Module> modules(base.modules().begin(), base.modules().end());
    std::vector<graph::Link> links(base.links().begin(), base.links().end());
    for (std::size_t d = base.degree(hub); d <= max_degree; ++d) {
      graph::Module leaf;
      leaf.label = graph::ModuleLabel(std::uint64_t{modules.size()});
      links.push_back({hub, ModuleId{static_cast<std::uint32_t>(modules.size())}});
      modules.push_back(std::move(leaf));
    }
    Design sub = Design::with_links("piece-hub-too-high", std::move(modules), std::move(links));
    pairs.push_back({"", "seed " + std::to_string(seed), std::move(sub), std::move(super), "no"});
  }
  return pairs;
}

std::vector<LatticePair> catalogue_pairs() {
  std::vector<LatticePair> pairs;
  for (const char* kind : {"chair", "table", "cane", "mtran-chair", "wall", "stroller"}) {
    for (const std::size_t small : {30, 40}) {
      for (const std::size_t large : {100, 120}) {
        pairs.push_back({"", std::string(kind) + " " + std::to_string(small) + " in " + std::to_string(large),
                         graph::make_design(kind, small), graph::make_design(kind, large), ""});
      }
    }
  }
  return pairs;
}

}  // namespace

std::vector<std::string> lattice_family_names() {
  std::vector<std::string> names{"catalogue"};
  for (const std::size_t n : {100, 300, 1000}) {
    const std::string s = std::to_string(n);
    names.push_back("planted-" + s + "-placed");
    names.push_back("planted-" + s + "-rotated");
    names.push_back("no-function-" + s);
    names.push_back("no-degree-" + s);
  }
  return names;
}

std::vector<LatticePair> lattice_family(const std::string& name) {
  std::vector<LatticePair> pairs;
  if (name == "catalogue") {
    pairs = catalogue_pairs();
  } else {
    const std::size_t dash = name.rfind('-');
    const auto number = [&](const std::string& text) { return static_cast<std::size_t>(std::stoul(text)); };
    if (name.starts_with("planted-")) {
      const std::string rest = name.substr(8);  // "N-placed" / "N-rotated"
      const std::size_t cut = rest.find('-');
      if (cut == std::string::npos) throw std::invalid_argument("unknown lattice family " + name);
      pairs = planted(number(rest.substr(0, cut)), rest.substr(cut + 1) == "rotated");
    } else if (name.starts_with("no-function-")) {
      pairs = no_function(number(name.substr(dash + 1)));
    } else if (name.starts_with("no-degree-")) {
      pairs = no_degree(number(name.substr(dash + 1)));
    } else {
      throw std::invalid_argument("unknown lattice family " + name);
    }
  }
  for (auto& p : pairs) p.family = name;
  return pairs;
}

graph::Design subdivision(const graph::Design& design, std::uint64_t seed, double extra) {
  std::mt19937_64 rng(seed);
  std::vector<graph::Module> modules;
  for (const auto& m : design.modules()) modules.push_back({m.label, m.functions, std::nullopt, std::nullopt});
  std::vector<std::pair<std::size_t, std::size_t>> links;
  for (const auto& link : design.links()) {
    std::size_t previous = link.a.index();
    const std::size_t inner = 1 + rng() % 3;
    for (std::size_t k = 0; k < inner; ++k) {
      graph::Module m;
      m.label = graph::ModuleLabel("s" + std::to_string(modules.size()));
      links.emplace_back(previous, modules.size());
      previous = modules.size();
      modules.push_back(std::move(m));
    }
    links.emplace_back(previous, link.b.index());
  }
  std::set<std::pair<std::size_t, std::size_t>> present;
  for (const auto& [a, b] : links) present.insert({std::min(a, b), std::max(a, b)});
  const auto wanted = static_cast<std::size_t>(extra * static_cast<double>(links.size()));
  for (std::size_t added = 0, tries = 0; added < wanted && tries < 100 * (wanted + 1); ++tries) {
    const std::size_t a = rng() % modules.size(), b = rng() % modules.size();
    if (a == b || !present.insert({std::min(a, b), std::max(a, b)}).second) continue;
    links.emplace_back(a, b);
    ++added;
  }
  std::vector<std::size_t> order(modules.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), rng);  // order[new id] = old id
  std::vector<std::size_t> new_id(modules.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_id[order[i]] = i;
  std::vector<graph::Module> shuffled;
  for (const std::size_t old : order) shuffled.push_back(modules[old]);
  std::vector<graph::Link> out;
  for (const auto& [a, b] : links) {
    out.push_back({graph::ModuleId{static_cast<std::uint32_t>(new_id[a])},
                   graph::ModuleId{static_cast<std::uint32_t>(new_id[b])}});
  }
  return graph::Design::with_links(design.name() + "-subdivided", std::move(shuffled), std::move(out));
}

}  // namespace mrs::test_support
