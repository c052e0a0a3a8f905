// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/render/chart.hpp"
#include "mrs/render/svg.hpp"

namespace mrs::render {
namespace {

using graph::Cell;
using graph::Design;
using graph::FunctionSet;
using graph::Module;
using graph::ModuleId;
using graph::ModuleLabel;

// A tiny XML well-formedness check: every element closes in order, exactly one root <svg>, attribute quotes
// balanced, no stray '<' or '&' in text. Returns an empty string when well-formed, else what is wrong.
std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t roots = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '&') {
      const auto end = text.find(';', i);
      if (end == std::string::npos || end - i > 8) return "stray & at " + std::to_string(i);
      i = end + 1;
      continue;
    }
    if (text[i] != '<') {
      ++i;
      continue;
    }
    const auto end = text.find('>', i);
    if (end == std::string::npos) return "unclosed tag at " + std::to_string(i);
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    std::size_t quotes = 0;
    for (const char c : tag) quotes += c == '"' ? 1 : 0;
    if (quotes % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (tag.find('<') != std::string::npos) return "'<' inside <" + tag + ">";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (open.empty()) ++roots;
    if (open.empty() && name != "svg") return "root element is <" + name + ">";
    if (!self_closing) open.push_back(name);
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

// Cube faces drawn: <use> references to the per-colour face paths (ghost outlines excluded).
std::size_t faces(const std::string& svg) {
  return occurrences(svg, "<use xlink:href=\"#t") + occurrences(svg, "<use xlink:href=\"#l") +
         occurrences(svg, "<use xlink:href=\"#r");
}

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Design cubes(const std::vector<Cell>& cells, const std::vector<std::vector<std::string>>& functions = {},
             std::string name = "test") {
  std::vector<Module> modules(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    modules[i].label = ModuleLabel(std::uint64_t{i});
    modules[i].cell = cells[i];
    if (i < functions.size()) modules[i].functions = FunctionSet(functions[i]);
  }
  return Design::with_face_links(std::move(name), std::move(modules));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

std::vector<Cell> block(int a, int b, int c) {
  std::vector<Cell> cells;
  for (int z = 0; z < c; ++z)
    for (int y = 0; y < b; ++y)
      for (int x = 0; x < a; ++x) cells.push_back({x, y, z});
  return cells;
}

TEST(RenderSvg, IsWellFormedWithAViewBox) {
  const std::string svg = render_svg(graph::make_design("chair", 30));
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg.rfind("<svg ", 0), 0U);
  EXPECT_NE(svg.find("viewBox=\""), std::string::npos);
  EXPECT_NE(svg.find("chair — 30 modules"), std::string::npos);
}

TEST(RenderSvg, DrawsThreeFacesOfASingleCube) { EXPECT_EQ(faces(render_svg(cubes({{0, 0, 0}}))), 3U); }

TEST(RenderSvg, HidesFacesBetweenNeighbours) {
  // A 2x2x2 block shows 4 cells on each of its three visible sides: 12 faces, not 8 x 3 = 24.
  EXPECT_EQ(faces(render_svg(cubes(block(2, 2, 2)))), 12U);
  // A column of two: two left, two right, one top.
  EXPECT_EQ(faces(render_svg(cubes({{0, 0, 0}, {0, 0, 1}}))), 5U);
  // A 3x3x3 block: 9 per visible side.
  EXPECT_EQ(faces(render_svg(cubes(block(3, 3, 3)))), 27U);
}

TEST(RenderSvg, DependsOnlyOnTheDesignNotOnEarlierCallsOrWhereTheDesignCameFrom) {
  const Design design = graph::make_design("stroller", 200);
  const std::string first = render_svg(design);
  // Other pictures in between (other functions, other colours): nothing carries over from call to call.
  (void)render_svg(graph::make_design("boat", 50));
  (void)render_svg(cubes({{0, 0, 0}, {1, 0, 0}}, {{"sense", "wheel", "grip"}, {"zzz"}}));
  // The same modules, copied one by one into a design built afresh.
  std::vector<Module> modules(design.modules().begin(), design.modules().end());
  const Design copy = Design::with_face_links(design.name(), std::move(modules));
  EXPECT_EQ(render_svg(copy), first);
}

TEST(RenderSvg, DrawsTheSameFacesWhateverTheOrderOfTheModules) {
  // Cubes of equal depth never overlap on screen, so storing the modules in another order may only reorder
  // lines of equal depth: the multiset of drawn lines is the same.
  const Design design = graph::make_design("chair", 60);
  std::vector<Module> modules(design.modules().rbegin(), design.modules().rend());
  const Design reversed = Design::with_face_links(design.name(), std::move(modules));
  const auto lines = [](const std::string& svg) {
    std::multiset<std::string> out;
    std::size_t at = 0;
    while (at < svg.size()) {
      const std::size_t end = svg.find('\n', at);
      out.insert(svg.substr(at, end == std::string::npos ? std::string::npos : end - at));
      if (end == std::string::npos) break;
      at = end + 1;
    }
    return out;
  };
  const std::string a = render_svg(design);
  const std::string b = render_svg(reversed);
  EXPECT_EQ(faces(a), faces(b));
  EXPECT_EQ(lines(a), lines(b));
}

TEST(RenderSvg, LegendListsEveryFunctionSetWithItsCount) {
  const Design design = cubes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {{"grip"}, {"wheel", "sense"}, {}, {}});
  const std::string svg = render_svg(design);
  EXPECT_NE(svg.find(">grip (1)<"), std::string::npos);
  EXPECT_NE(svg.find(">sense+wheel (1)<"), std::string::npos);
  EXPECT_NE(svg.find(">plain (2)<"), std::string::npos);
  RenderOptions no_legend;
  no_legend.legend = false;
  EXPECT_EQ(render_svg(design, no_legend).find(">grip (1)<"), std::string::npos);
}

TEST(RenderSvg, DifferentFunctionsGetDifferentColours) {
  const Design design = cubes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{"grip"}, {"wheel"}, {}});
  const std::string svg = render_svg(design);
  // One set of three face paths per colour key.
  EXPECT_EQ(occurrences(svg, "<path id=\"t"), 3U);
  EXPECT_NE(svg.find(palette_colour(0)), std::string::npos);
  EXPECT_NE(svg.find(palette_colour(1)), std::string::npos);
}

TEST(RenderSvg, ReadableAtFourThousandModules) {
  const Design design = graph::make_design("polycube", 4000, 1);
  const std::string svg = render_svg(design);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_LT(faces(svg), 3U * 4000U);  // hidden faces are skipped
  EXPECT_LT(svg.size(), 1'000'000U);
  // Outlines are hairlines (a twentieth of an edge or less), and when cubes shrink to a few pixels they go, so
  // that the picture does not turn into a mesh.
  EXPECT_NE(svg.find("stroke-width=\"0.45\""), std::string::npos);
  RenderOptions small;
  small.max_pixels = 200;
  EXPECT_EQ(render_svg(graph::make_design("wall", 4000), small).find("stroke-opacity"), std::string::npos);
  EXPECT_NE(render_svg(cubes({{0, 0, 0}})).find("stroke-opacity"), std::string::npos);
}

TEST(RenderSvg, EscapesTitles) {
  RenderOptions options;
  options.title = "a <b> & \"c\"";
  const std::string svg = render_svg(cubes({{0, 0, 0}}), options);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
}

TEST(RenderSvg, HighlightsTheGivenModules) {
  RenderOptions options;
  options.highlight = {ModuleId{1}};
  const std::string svg = render_svg(cubes({{0, 0, 0}, {1, 0, 0}}), options);
  EXPECT_NE(svg.find("#d81b60"), std::string::npos);
  EXPECT_NE(svg.find(">highlighted<"), std::string::npos);
  EXPECT_EQ(render_svg(cubes({{0, 0, 0}, {1, 0, 0}})).find("#d81b60"), std::string::npos);
}

TEST(RenderSvg, DrawsAbstractDesignsAsNodesAndLinks) {
  const Design tree = graph::make_design("tree", 12, 3);
  const std::string svg = render_svg(tree);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, "<circle "), 12U);
  const auto path = svg.find("<path d=\"");
  ASSERT_NE(path, std::string::npos);
  const std::string d = svg.substr(path + 9, svg.find('"', path + 9) - path - 9);
  EXPECT_EQ(occurrences(d, "M"), 11U);  // one segment per link
  EXPECT_EQ(faces(svg), 0U);
  // Large abstract designs too.
  const std::string big = render_svg(graph::make_design("tree", 2000, 3));
  EXPECT_EQ(xml_problem(big), "");
  EXPECT_EQ(occurrences(big, "<circle "), 2000U);
}

TEST(RenderSvg, DrawsAnEmptyDesignAsATitle) {
  const std::string svg = render_svg(Design{});
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, "<circle "), 0U);
}

TEST(RenderFrames, HighlightsTheMovedModuleAndTheCellItLeft) {
  const Design a = cubes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "plan");
  const Design b = cubes({{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}, {}, "plan");  // module 2 climbed onto module 1
  const std::string svg = render_frames_svg({a, b});
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find(">step 0<"), std::string::npos);
  EXPECT_NE(svg.find(">step 1<"), std::string::npos);
  EXPECT_NE(svg.find("moved since the previous frame"), std::string::npos);
  EXPECT_EQ(occurrences(svg, "<use xlink:href=\"#ghost\""), 1U);
  // The highlight colour is defined once (one key), used by the moved module's three faces.
  const std::string svg_static = render_frames_svg({a, a});
  EXPECT_EQ(svg_static.find("moved since the previous frame"), std::string::npos);
}

TEST(RenderFrames, SamplesLongPlansKeepingFirstAndLast) {
  std::vector<Design> frames;
  for (int k = 0; k < 100; ++k)
    frames.push_back(cubes({{0, 0, 0}, {1, 0, 0}, {k % 2 == 0 ? 2 : 1, 0, k % 2}}, {}, "p"));
  FramesOptions options;
  options.max_frames = 10;
  const std::string svg = render_frames_svg(frames, options);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, ">step "), 10U);
  EXPECT_NE(svg.find(">step 0<"), std::string::npos);
  EXPECT_NE(svg.find(">step 99<"), std::string::npos);
}

// A long plan's strip is streamed, frame by frame, from a source that builds each frame on demand.
TEST(RenderFrames, StreamedFramesGiveTheSameStripAndOnePiecePerFrame) {
  std::vector<Design> frames;
  for (int k = 0; k < 7; ++k) frames.push_back(cubes({{0, 0, 0}, {1, 0, 0}, {k % 2 == 0 ? 2 : 1, 0, k % 2}}, {}, "p"));
  FramesOptions options;
  options.frame.title = "seven";
  std::size_t visits = 0;
  std::vector<std::string> pieces;
  write_frames_svg(
      [&](const FrameVisitor& visit) {
        for (const Design& frame : frames) {
          ++visits;
          visit(Design(frame));  // a temporary: the frame lives only during the call
        }
      },
      options, [&](std::string_view piece) { pieces.emplace_back(piece); });
  std::string streamed;
  for (const auto& piece : pieces) streamed += piece;
  EXPECT_EQ(streamed, render_frames_svg(frames, options));
  EXPECT_EQ(visits, 2 * frames.size());         // one pass to size the view, one to draw
  EXPECT_EQ(pieces.size(), frames.size() + 2);  // the header, one piece per frame, the legend and end
  EXPECT_EQ(occurrences(pieces[1], ">step "), 1U);
  EXPECT_EQ(xml_problem(streamed), "");
}

TEST(RenderFrames, AnimatesWithOneAnimationPerFrame) {
  const Design a = cubes({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "plan");
  const Design b = cubes({{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}, {}, "plan");
  FramesOptions options;
  options.animate = true;
  const std::string svg = render_frames_svg({a, b, a}, options);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, "<animate "), 3U);
  EXPECT_EQ(occurrences(svg, "visibility=\"hidden\">"), 2U);  // the last frame shows without SMIL
}

TEST(FunctionKey, JoinsFunctionsOrNamesPlainModules) {
  Module plain;
  EXPECT_EQ(function_key(plain), "plain");
  Module both;
  both.functions = FunctionSet({"wheel", "grip"});
  EXPECT_EQ(function_key(both), "grip+wheel");
}

TEST(LineChart, IsWellFormedWithOneLinePerSeriesAndALegend) {
  LineChart chart;
  chart.title = "Time <s>";
  chart.x_label = "modules";
  chart.y_label = "seconds";
  chart.series = {{"SET", {{500, 0.8}, {950, 1.9}, {2000, 4.1}}}, {"FSET", {{500, 0.6}, {950, 1.3}}}};
  const std::string svg = line_chart_svg(chart);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, "<polyline "), 2U);
  EXPECT_EQ(occurrences(svg, "<circle "), 5U);
  EXPECT_NE(svg.find(">SET<"), std::string::npos);
  EXPECT_NE(svg.find(">FSET<"), std::string::npos);
  EXPECT_NE(svg.find("Time &lt;s&gt;"), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 640 400\""), std::string::npos);
}

TEST(LineChart, LogAxesSkipNonPositivePointsAndEmptyChartsStillDraw) {
  LineChart chart;
  chart.log_x = true;
  chart.log_y = true;
  chart.series = {{"a", {{0, 1}, {10, 0}, {10, 5}, {1000, 50}, {std::nan(""), 3}}}};
  const std::string svg = line_chart_svg(chart);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(occurrences(svg, "<circle "), 2U);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(xml_problem(line_chart_svg(LineChart{})), "");
}

TEST(BarChart, DrawsOneBarPerSeriesAndCategory) {
  BarChart chart;
  chart.title = "Actions per transition";
  chart.categories = {"30", "50", "100"};
  chart.series = {{"RUN", {75, 155, 327}}, {"VP", {110, 190, 400}}};
  chart.value_labels = true;
  const std::string svg = bar_chart_svg(chart);
  EXPECT_EQ(xml_problem(svg), "");
  // Bars + legend swatches + the white background + the frame.
  EXPECT_EQ(occurrences(svg, "<rect "), 6U + 2U + 2U);
  EXPECT_NE(svg.find(">327<"), std::string::npos);
  EXPECT_NE(svg.find(">RUN<"), std::string::npos);
}

TEST(Palette, CyclesThroughTenDistinctColours) {
  std::set<std::string> colours;
  for (std::size_t i = 0; i < 10; ++i) colours.insert(palette_colour(i));
  EXPECT_EQ(colours.size(), 10U);
  EXPECT_EQ(palette_colour(10), palette_colour(0));
}

RC_GTEST_PROP(RenderSvg, EveryCubeShowsAtMostThreeFacesAndThePictureIsWellFormed, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 300);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  const Design design = graph::make_design("polycube", n, seed);
  const std::string svg = render_svg(design);
  RC_ASSERT(xml_problem(svg).empty());
  const std::size_t drawn = faces(svg);
  RC_ASSERT(drawn <= 3 * n);
  RC_ASSERT(drawn >= 3);
  // Exactly the faces whose neighbour cell is empty.
  std::size_t expected = 0;
  for (const auto& m : design.modules()) {
    const Cell c = *m.cell;
    expected += design.module_at({c.x + 1, c.y, c.z}) ? 0 : 1;
    expected += design.module_at({c.x, c.y + 1, c.z}) ? 0 : 1;
    expected += design.module_at({c.x, c.y, c.z + 1}) ? 0 : 1;
  }
  RC_ASSERT(drawn == expected);
}

}  // namespace
}  // namespace mrs::render
