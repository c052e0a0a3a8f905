// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/test_support/sanitized.hpp"

namespace mrs::graph {
namespace {

const std::vector<std::string> kMorphologies{"chair",    "table", "cane",  "mtran-chair", "wall",
                                             "stroller", "boat",  "wheel", "snake"};

// Everything a catalogue design promises: the count, connectivity, distinct cells, labels 0..n-1, the name.
void expect_valid(const Design& design, std::string_view kind, std::size_t n) {
  SCOPED_TRACE(std::string(kind) + " with " + std::to_string(n) + " modules");
  ASSERT_EQ(design.module_count(), n);
  EXPECT_EQ(design.name(), kind);
  EXPECT_TRUE(is_connected(design));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(design.modules()[i].label, ModuleLabel(std::uint64_t{i}));
  if (design.has_cells()) {
    std::set<Cell> cells;
    for (const auto& m : design.modules()) cells.insert(*m.cell);
    EXPECT_EQ(cells.size(), n);
    EXPECT_TRUE(design.links_are_face_adjacency() || kind == "polycube-tree");
  }
}

std::set<std::string> functions_of(const Design& design) {
  std::set<std::string> names;
  for (const auto& m : design.modules())
    for (const auto& f : m.functions.names()) names.insert(f);
  return names;
}

std::size_t count_with(const Design& design, const std::string& function) {
  return static_cast<std::size_t>(std::count_if(design.modules().begin(), design.modules().end(),
                                                [&](const Module& m) { return m.functions.contains(function); }));
}

// The number of face-connected groups of occupied cells in layer z (e.g. the legs of a chair at z = 0).
std::size_t groups_in_layer(const Design& design, int z) {
  std::set<Cell> layer;
  for (const auto& m : design.modules())
    if (m.cell->z == z) layer.insert(*m.cell);
  std::size_t groups = 0;
  while (!layer.empty()) {
    ++groups;
    std::vector<Cell> stack{*layer.begin()};
    layer.erase(layer.begin());
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (const Cell d : kDirections) {
        if (d.z != 0) continue;
        if (const auto it = layer.find(c + d); it != layer.end()) {
          stack.push_back(*it);
          layer.erase(it);
        }
      }
    }
  }
  return groups;
}

TEST(Catalogue, ListsEveryScenarioMorphologyAndGeneratorOnce) {
  std::set<std::string> names;
  for (const auto& entry : catalogue()) {
    EXPECT_TRUE(names.insert(std::string(entry.name)).second) << entry.name;
    EXPECT_LE(entry.min_modules, entry.max_modules);
    EXPECT_FALSE(entry.description.empty());
    ASSERT_TRUE(find_kind(entry.name).has_value());
    EXPECT_EQ(find_kind(entry.name)->name, entry.name);
  }
  for (const auto& kind : kMorphologies) EXPECT_EQ(names.count(kind), 1U) << kind;
  for (const auto* kind : {"chain", "tree", "polycube", "polycube-tree"}) EXPECT_EQ(names.count(kind), 1U) << kind;
  EXPECT_FALSE(find_kind("sofa").has_value());
}

TEST(Catalogue, ScalableKindsCoverTenToFourThousandModules) {
  for (const auto& entry : catalogue()) {
    EXPECT_LE(entry.min_modules, 10U) << entry.name;
    EXPECT_GE(entry.max_modules, 4000U) << entry.name;
  }
}

TEST(Catalogue, EveryMorphologyIsValidAtRepresentativeCounts) {
  for (const auto& kind : kMorphologies) {
    const auto entry = *find_kind(kind);
    // The range ends, the thesis' sizes (30/50/100 Roombots, about 52 for Fig. 5.1, 4000 for chapter 5), and a
    // few arbitrary counts.
    for (const std::size_t n : {entry.min_modules, entry.min_modules + 1, std::size_t{11}, std::size_t{17},
                                std::size_t{30}, std::size_t{50}, std::size_t{52}, std::size_t{100}, std::size_t{263},
                                std::size_t{1234}, std::size_t{2999}, std::size_t{4000}, entry.max_modules}) {
      expect_valid(make_design(kind, n), kind, n);
    }
  }
}

TEST(Catalogue, MorphologiesAreDeterministicAndIgnoreTheSeed) {
  for (const auto& kind : kMorphologies) {
    EXPECT_EQ(make_design(kind, 137, 1), make_design(kind, 137, 1)) << kind;
    EXPECT_EQ(make_design(kind, 137, 1), make_design(kind, 137, 99)) << kind;
  }
}

TEST(Catalogue, GeneratorKindsHaveTheirShapeAndFollowTheSeed) {
  for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{10}, std::size_t{4000}}) {
    const Design chain_design = make_design("chain", n);
    expect_valid(chain_design, "chain", n);
    EXPECT_EQ(chain_design.link_count(), n - 1);

    const Design tree_design = make_design("tree", n, 7);
    expect_valid(tree_design, "tree", n);
    EXPECT_TRUE(is_tree(tree_design));
    EXPECT_FALSE(n > 1 && tree_design.has_cells());
    EXPECT_LE(degree_stats(tree_design).max, 4U);

    const Design polycube = make_design("polycube", n, 7);
    expect_valid(polycube, "polycube", n);
    EXPECT_TRUE(polycube.has_cells());

    const Design polycube_tree = make_design("polycube-tree", n, 7);
    expect_valid(polycube_tree, "polycube-tree", n);
    EXPECT_TRUE(is_tree(polycube_tree));
    EXPECT_TRUE(polycube_tree.has_cells());
  }
  EXPECT_EQ(make_design("polycube", 300, 5), make_design("polycube", 300, 5));
  EXPECT_NE(make_design("polycube", 300, 5), make_design("polycube", 300, 6));
  EXPECT_NE(make_design("tree", 300, 5), make_design("tree", 300, 6));
}

TEST(Catalogue, GeneratorKindsReachTheirMaximum) {
  for (const auto* kind : {"chain", "polycube"}) {
    const std::size_t max = find_kind(kind)->max_modules;
    expect_valid(make_design(kind, max, 3), kind, max);
  }
}

TEST(Catalogue, UnknownKindIsAnInputErrorListingTheKinds) {
  try {
    (void)make_design("sofa", 30);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "generate");
    EXPECT_EQ(e.position(), "");
    EXPECT_NE(e.message().find("unknown kind 'sofa'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("chair (10..10000)"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("polycube-tree"), std::string::npos) << e.message();
  }
}

TEST(Catalogue, CountOutsideTheRangeIsAnInputErrorNamingTheRange) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{9}, std::size_t{10'001}}) {
    try {
      (void)make_design("chair", n);
      FAIL() << "no error for " << n;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "generate");
      EXPECT_NE(e.message().find("'chair' takes 10..10000 modules, not " + std::to_string(n)), std::string::npos)
          << e.message();
    }
  }
  EXPECT_THROW((void)make_design("chain", 0), InputError);
}

TEST(Catalogue, ChairAndTableStandOnFourLegs) {
  for (const std::size_t n : {30, 50, 100, 1000, 4000}) {
    for (const auto* kind : {"chair", "table", "mtran-chair"}) {
      const Design d = make_design(kind, n);
      EXPECT_EQ(groups_in_layer(d, 0), 4U) << kind << " " << n;
      // Above the legs there is a layer with a single group covering the whole footprint (the seat or the top).
      const auto box = *bounding_box(d);
      bool slab = false;
      for (int z = 1; z <= box.high.z && !slab; ++z) {
        std::size_t cells = 0;
        for (const auto& m : d.modules()) cells += m.cell->z == z ? 1 : 0;
        slab = groups_in_layer(d, z) == 1 && cells >= static_cast<std::size_t>((box.high.x + 1) * (box.high.y + 1));
      }
      EXPECT_TRUE(slab) << kind << " " << n;
    }
  }
}

TEST(Catalogue, ChairHasABackrestAboveItsSeatAndTableDoesNot) {
  const Design chair = make_design("chair", 100);
  const Design table = make_design("table", 100);
  const auto chair_box = *bounding_box(chair);
  const auto table_box = *bounding_box(table);
  // The backrest makes the chair taller than deep; the table is wider than tall.
  EXPECT_GT(chair_box.high.z, chair_box.high.y);
  EXPECT_GT(table_box.high.x, table_box.high.z);
}

TEST(Catalogue, CaneIsTallWithAGripHandleAndASensingTip) {
  for (const std::size_t n : {30, 50, 100, 4000}) {
    const Design cane = make_design("cane", n);
    const auto box = *bounding_box(cane);
    EXPECT_GT(box.high.z, 2 * box.high.x) << n;
    EXPECT_GT(count_with(cane, "grip"), 0U);
    for (const auto& m : cane.modules()) {
      if (m.functions.contains("sense")) {
        EXPECT_EQ(m.cell->z, 0);
      }
      if (m.functions.contains("grip")) {
        EXPECT_GT(m.cell->z, box.high.z / 2);
      }
    }
  }
}

TEST(Catalogue, WallIsAThinVerticalSlab) {
  const Design wall = make_design("wall", 1000);
  const auto box = *bounding_box(wall);
  EXPECT_EQ(box.high.y, 0);
  EXPECT_GT(box.high.z, 10);
  EXPECT_EQ(count_with(wall, "sense"), 2U);
}

TEST(Catalogue, WheelIsARingWithAHole) {
  for (const std::size_t n : {100, 1000, 4000}) {
    const Design wheel = make_design("wheel", n);
    const auto box = *bounding_box(wheel);
    // Some cell of the wheel's plane (y = 0) inside the bounding box is empty: the gaps between the spokes.
    std::size_t empty = 0;
    for (int x = 0; x <= box.high.x; ++x)
      for (int z = 0; z <= box.high.z; ++z) empty += wheel.module_at({x, 0, z}) ? 0 : 1;
    EXPECT_GT(empty, 4U) << n;
    EXPECT_GE(count_with(wheel, "wheel"), n / 5) << n;
    EXPECT_NEAR(box.high.x, box.high.z, 2) << n;
  }
}

TEST(Catalogue, SnakeIsLongWithSensorsAtItsHead) {
  for (const std::size_t n : {30, 100, 4000}) {
    const Design snake = make_design("snake", n);
    const auto box = *bounding_box(snake);
    EXPECT_GT(box.high.x, 4 * std::max(box.high.y, box.high.z)) << n;
    EXPECT_GT(count_with(snake, "sense"), 0U);
    for (const auto& m : snake.modules())
      if (m.functions.contains("sense")) {
        EXPECT_EQ(m.cell->x, box.high.x);
      }
  }
}

TEST(Catalogue, StrollerRollsOnFourWheelsAndHasAGrip) {
  for (const std::size_t n : {52, 100, 4000}) {
    const Design stroller = make_design("stroller", n);
    EXPECT_EQ(groups_in_layer(stroller, 0), 4U) << n;
    for (const auto& m : stroller.modules())
      if (m.cell->z == 0) {
        EXPECT_TRUE(m.functions.contains("wheel"));
      }
    EXPECT_GT(count_with(stroller, "grip"), 0U);
    EXPECT_EQ(count_with(stroller, "sense"), 2U);
  }
}

// One robot: every M-TRAN morphology has the stroller's functions, with the same counts.
TEST(Catalogue, MtranMorphologiesShareOneRobotsFunctions) {
  const Design chair = make_design("mtran-chair", 52);
  const Design wall = make_design("wall", 52);
  const Design stroller = make_design("stroller", 52);
  EXPECT_EQ(functions_of(chair), functions_of(stroller));
  EXPECT_EQ(functions_of(wall), functions_of(stroller));
  for (const auto* f : {"wheel", "grip", "sense"}) {
    EXPECT_GT(count_with(stroller, f), 0U) << f;
    EXPECT_EQ(count_with(chair, f), count_with(stroller, f)) << f;
    EXPECT_EQ(count_with(wall, f), count_with(stroller, f)) << f;
  }
}

// docs/design/model.md: functions are hardware, so the morphologies of one scenario at one count are the same robot's
// modules (the same multiset of functions), and a morphology keeps its proportions as the count grows: the ratio of its
// two longest bounding-box sides stays within a factor 3 over 10..1000 modules (a cane that turns into a 6 x 1 x 39
// pole at one count fails it).
TEST(Catalogue, ScenarioMorphologiesCarryTheSameFunctionsAndKeepTheirProportionsFromTenToAThousand) {
  const std::vector<std::vector<std::string>> scenarios{
      {"chair", "table", "cane"}, {"mtran-chair", "wall", "stroller"}, {"boat", "wheel", "snake"}};
  std::map<std::string, std::pair<double, double>> band;  // kind -> (lowest, highest) long/middle side ratio
  // Every μ in release; every 7th under the sanitizers (seven minutes otherwise), the ends included.
  const std::size_t stride = mrs::testing::kSanitized ? 7 : 1;
  for (std::size_t n = 10; n <= 1000; n = (n < 1000 && n + stride > 1000) ? 1000 : n + stride) {
    for (const auto& kinds : scenarios) {
      std::map<std::string, std::size_t> first;
      for (const auto& kind : kinds) {
        const Design d = make_design(kind, n);
        std::map<std::string, std::size_t> functions;
        for (const auto& m : d.modules())
          for (const auto& f : m.functions.names()) ++functions[f];
        if (kind == kinds.front()) {
          first = functions;
        } else {
          ASSERT_EQ(functions, first) << kind << " vs " << kinds.front() << " at " << n << " modules";
        }
        const auto box = *bounding_box(d);
        std::array<double, 3> sides{box.high.x + 1.0, box.high.y + 1.0, box.high.z + 1.0};
        std::sort(sides.begin(), sides.end());
        const double ratio = sides[2] / sides[1];
        auto& [low, high] = band.try_emplace(kind, ratio, ratio).first->second;
        low = std::min(low, ratio);
        high = std::max(high, ratio);
      }
    }
  }
  for (const auto& [kind, range] : band) {
    EXPECT_LE(range.second, 3.0 * range.first) << kind << ": long/middle side " << range.first << ".." << range.second;
  }
  EXPECT_LE(band.at("cane").second, 4.0);  // a cane, not a pole
}

RC_GTEST_PROP(Catalogue, EveryMorphologyHasExactlyTheAskedCountAndIsConnected, ()) {
  const auto kind = *rc::gen::elementOf(kMorphologies);
  const auto n = *rc::gen::inRange<std::size_t>(10, 2001);
  const Design d = make_design(kind, n);
  RC_ASSERT(d.module_count() == n);
  RC_ASSERT(is_connected(d));
  RC_ASSERT(d.has_cells());
  std::set<Cell> cells;
  for (const auto& m : d.modules()) cells.insert(*m.cell);
  RC_ASSERT(cells.size() == n);
}

}  // namespace
}  // namespace mrs::graph
