// SPDX-License-Identifier: BSD-3-Clause
// Isometric and node-link pictures of designs. Cube faces are <use> references to three small paths per colour
// defined once in <defs>, which keeps a 4000-module picture small; everything is laid out in user units (a cube
// edge is kEdge units) and the width/height attributes scale it to the asked pixel size.
#include "mrs/render/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/render/chart.hpp"
#include "svg_text.hpp"

namespace mrs::render {
namespace {

using graph::Cell;
using graph::CellHash;
using graph::Design;
using graph::ModuleId;
using innards::escape;
using innards::num;
using innards::text_width;

constexpr double kEdge = 10.0;                 // user units per cube edge
constexpr double kCos30 = 0.8660254037844386;  // isometric x step
constexpr double kTextPixels = 13.0;           // legend and caption text, in screen pixels
constexpr double kMaxEdgePixels = 36.0;        // small robots are not blown up beyond this
constexpr const char* kPlainColour = "#b4b4b4";
constexpr const char* kHighlightColour = "#d81b60";
constexpr const char* kHighlightKey = "moved";

struct Point {
  double x = 0.0;
  double y = 0.0;
};

Point project(double x, double y, double z) { return {(x - y) * kCos30 * kEdge, ((x + y) * 0.5 - z) * kEdge}; }

struct Box {
  double left = 1e300, top = 1e300, right = -1e300, bottom = -1e300;
  void include(Point p) {
    left = std::min(left, p.x);
    right = std::max(right, p.x);
    top = std::min(top, p.y);
    bottom = std::max(bottom, p.y);
  }
  void include(const Box& b) {
    if (b.empty()) return;
    include(Point{b.left, b.top});
    include(Point{b.right, b.bottom});
  }
  [[nodiscard]] bool empty() const { return left > right; }
  [[nodiscard]] double width() const { return empty() ? 0.0 : right - left; }
  [[nodiscard]] double height() const { return empty() ? 0.0 : bottom - top; }
};

// The screen box of one cube: its hexagon's extreme points.
Box cube_box(Cell c) {
  Box box;
  box.include(project(c.x, c.y + 1, c.z + 1));  // leftmost
  box.include(project(c.x + 1, c.y, c.z + 1));  // rightmost
  box.include(project(c.x, c.y, c.z + 1));      // top
  box.include(project(c.x + 1, c.y + 1, c.z));  // bottom
  return box;
}

std::string mix(const std::string& hex, double toward, double amount) {
  const auto channel = [&](int i) {
    return std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(i), 2), nullptr, 16);
  };
  std::string out = "#";
  for (int i = 0; i < 3; ++i) {
    const double value = channel(i) + (toward - channel(i)) * amount;
    out += fmt::format("{:02x}", std::clamp(static_cast<int>(std::lround(value)), 0, 255));
  }
  return out;
}

// Colour of every legend key: "plain" is grey, the other keys take palette colours in sorted order.
class Colours {
 public:
  explicit Colours(const std::vector<const Design*>& designs, bool with_highlight) {
    // Keys from every design, counts from the first (a plan's frames all hold the same modules).
    std::set<std::string> keys;
    for (const Design* design : designs)
      for (const auto& module : design->modules()) keys.insert(function_key(module));
    std::map<std::string, std::size_t> counts;
    if (!designs.empty())
      for (const auto& module : designs.front()->modules()) ++counts[function_key(module)];
    assign(keys, std::move(counts), with_highlight);
  }
  Colours(const std::set<std::string>& keys, std::map<std::string, std::size_t> counts, bool with_highlight) {
    assign(keys, std::move(counts), with_highlight);
  }
  [[nodiscard]] std::size_t index(const std::string& key) const { return index_.at(key); }
  [[nodiscard]] const std::map<std::string, std::string>& colours() const { return colour_; }
  [[nodiscard]] const std::map<std::string, std::size_t>& counts() const { return counts_; }

 private:
  void assign(const std::set<std::string>& keys, std::map<std::string, std::size_t> counts, bool with_highlight) {
    counts_ = std::move(counts);
    std::size_t next = 0;
    for (const auto& key : keys) colour_[key] = key == "plain" ? std::string(kPlainColour) : palette_colour(next++);
    if (with_highlight) colour_[kHighlightKey] = kHighlightColour;
    std::size_t index = 0;
    for (const auto& [key, colour] : colour_) {
      (void)colour;
      index_[key] = index++;
    }
  }

  std::map<std::string, std::size_t> counts_;
  std::map<std::string, std::string> colour_;
  std::map<std::string, std::size_t> index_;
};

// <defs>: per colour key i, the top (t<i>), left (l<i>) and right (r<i>) faces of a cube whose top-back corner
// (the projection of (x, y, z + 1)) is at the origin; and the dashed outline of an empty cell (ghost).
std::string cube_defs(const Colours& colours, bool outlines, bool ghost) {
  const double c = kCos30 * kEdge, h = kEdge / 2.0;
  const std::string stroke =
      outlines ? fmt::format(" stroke=\"#000\" stroke-opacity=\"0.35\" stroke-width=\"{}\" stroke-linejoin=\"round\"",
                             num(kEdge / 22.0, 2))
               : "";
  std::string out = "<defs>\n";
  for (const auto& [key, colour] : colours.colours()) {
    const std::size_t i = colours.index(key);
    out += fmt::format("<path id=\"t{}\" d=\"M0 0l{} {}-{} {}-{}-{}z\" fill=\"{}\"{}/>\n", i, num(c), num(h), num(c),
                       num(h), num(c), num(h), mix(colour, 255, 0.35), stroke);
    // Left (+y) face: from the top-left corner (x, y+1, z+1) down to (x, y+1, z), across to (x+1, y+1, z).
    out += fmt::format("<path id=\"l{}\" d=\"M-{} {}v{}l{} {}v-{}z\" fill=\"{}\"{}/>\n", i, num(c), num(h), num(kEdge),
                       num(c), num(h), num(kEdge), colour, stroke);
    // Right (+x) face: from (x+1, y+1, z+1) down, up to (x+1, y, z+1).
    out += fmt::format("<path id=\"r{}\" d=\"M0 {}v{}l{}-{}v-{}z\" fill=\"{}\"{}/>\n", i, num(kEdge), num(kEdge),
                       num(c), num(h), num(kEdge), mix(colour, 0, 0.3), stroke);
  }
  if (ghost)
    out += fmt::format(
        "<path id=\"ghost\" d=\"M0 0l{0} {1}v{2}l-{0} {1}-{0}-{1}v-{2}z\" fill=\"none\" stroke=\"{3}\" "
        "stroke-width=\"{4}\" stroke-dasharray=\"{5}\"/>\n",
        num(c), num(h), num(kEdge), kHighlightColour, num(kEdge / 10.0), num(kEdge / 5.0));
  out += "</defs>\n";
  return out;
}

// The visible faces of every cube, back to front. A face is drawn only if the cell beyond it is empty; cubes are
// sorted by x + y + z, the depth along the view direction, and cubes of equal depth never overlap on screen.
std::string cube_faces(const Design& design, const Colours& colours, const std::unordered_set<ModuleId>& highlight,
                       const std::vector<Cell>& ghosts) {
  std::vector<ModuleId> order = design.ids();
  const auto depth = [&](ModuleId id) {
    const Cell c = *design.module(id).cell;
    return std::array<int, 3>{c.x + c.y + c.z, c.z, c.x};
  };
  std::sort(order.begin(), order.end(), [&](ModuleId a, ModuleId b) {
    const auto da = depth(a), db = depth(b);
    return da != db ? da < db : a < b;
  });
  std::string out;
  out.reserve(design.module_count() * 90);
  const auto use = [&](char face, std::size_t colour, Point at) {
    out += fmt::format("<use xlink:href=\"#{}{}\" x=\"{}\" y=\"{}\"/>\n", face, colour, num(at.x, 1), num(at.y, 1));
  };
  for (const ModuleId id : order) {
    const auto& module = design.module(id);
    const Cell c = *module.cell;
    const std::size_t colour =
        colours.index(highlight.count(id) != 0 ? std::string(kHighlightKey) : function_key(module));
    const Point corner = project(c.x, c.y, c.z + 1);
    if (!design.module_at({c.x, c.y + 1, c.z})) use('l', colour, corner);
    if (!design.module_at({c.x + 1, c.y, c.z})) use('r', colour, corner);
    if (!design.module_at({c.x, c.y, c.z + 1})) use('t', colour, corner);
  }
  for (const Cell g : ghosts) {
    const Point corner = project(g.x, g.y, g.z + 1);
    out += fmt::format("<use xlink:href=\"#ghost\" x=\"{}\" y=\"{}\"/>\n", num(corner.x, 1), num(corner.y, 1));
  }
  return out;
}

Box cubes_box(const Design& design) {
  Box box;
  for (const auto& module : design.modules()) box.include(cube_box(*module.cell));
  return box;
}

std::string header(double left, double top, double width, double height, double scale) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"{}\" "
      "height=\"{}\" viewBox=\"{} {} {} {}\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n",
      static_cast<long>(std::lround(width * scale)), static_cast<long>(std::lround(height * scale)), num(left, 1),
      num(top, 1), num(width, 1), num(height, 1));
}

// Legend rows (swatch, key, count) starting at (x, y) in user units, for text `font` units high. Returns the
// legend's height.
double legend(std::string& out, const Colours& colours, double x, double y, double font, bool highlight_used,
              const std::string& highlight_text = "highlighted") {
  double row = y;
  for (const auto& [key, colour] : colours.colours()) {
    const bool is_highlight = key == kHighlightKey;
    if (is_highlight && !highlight_used) continue;
    const auto count = colours.counts().find(key);
    const std::string text = is_highlight
                                 ? highlight_text
                                 : fmt::format("{} ({})", key, count == colours.counts().end() ? 0 : count->second);
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" stroke=\"#555\" "
        "stroke-width=\"{}\"/>\n",
        num(x, 1), num(row, 1), num(font, 1), num(font, 1), colour, num(font / 14.0, 2));
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\">{}</text>\n", num(x + font * 1.5, 1),
                       num(row + font * 0.85, 1), num(font, 1), escape(text));
    row += font * 1.5;
  }
  return row - y;
}

double legend_width(const Colours& colours, double font, bool highlight_used) {
  double width = 0.0;
  for (const auto& [key, count] : colours.counts()) {
    width = std::max(width, text_width(fmt::format("{} ({})", key, count), font));
  }
  if (highlight_used) width = std::max(width, text_width("moved since the previous frame", font));
  return width + font * 1.5;
}

std::string default_title(const Design& design) {
  return fmt::format("{} — {} module{}", design.name().empty() ? std::string("design") : design.name(),
                     design.module_count(), design.module_count() == 1 ? "" : "s");
}

// ---- Abstract designs: breadth-first trees drawn tidily. ------------------------------------------------------

// Positions from a breadth-first spanning tree of each component (rooted at its first module): depth gives the
// row; leaves take consecutive columns in depth-first order and a parent sits above the middle of its children,
// so tree designs are drawn without crossings. Links outside the spanning tree are drawn too.
std::string render_abstract(const Design& design, const RenderOptions& options) {
  const std::size_t n = design.module_count();
  constexpr double kSpacing = 16.0, kLayerGap = 34.0;
  double radius = 5.0;
  std::vector<Point> position(n);
  std::vector<bool> seen(n, false);
  std::vector<std::vector<ModuleId>> children(n);
  std::vector<std::size_t> depth(n, 0);
  double column = 0.0;  // next free leaf column, across components
  for (const ModuleId root : design.ids()) {
    if (seen[root.index()]) continue;
    std::vector<ModuleId> queue{root};
    seen[root.index()] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const ModuleId u = queue[head];
      for (const ModuleId v : design.neighbours(u))
        if (!seen[v.index()]) {
          seen[v.index()] = true;
          depth[v.index()] = depth[u.index()] + 1;
          children[u.index()].push_back(v);
          queue.push_back(v);
        }
    }
    // Reverse breadth-first order visits children before parents; leaf columns need depth-first order, so an
    // explicit stack assigns them first.
    std::vector<std::pair<ModuleId, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      auto& [u, next] = stack.back();
      const auto& kids = children[u.index()];
      if (kids.empty()) {
        position[u.index()] = {column * kSpacing, static_cast<double>(depth[u.index()]) * kLayerGap};
        column += 1.0;
        stack.pop_back();
      } else if (next < kids.size()) {
        const ModuleId child = kids[next++];
        stack.emplace_back(child, 0);
      } else {
        const double mid = (position[kids.front().index()].x + position[kids.back().index()].x) / 2.0;
        position[u.index()] = {mid, static_cast<double>(depth[u.index()]) * kLayerGap};
        stack.pop_back();
      }
    }
    column += 1.0;  // a gap between components
  }
  // Large designs would make a very wide strip: bend it into a disc (column -> angle, depth -> radius), with
  // nodes small enough to stay apart on the outer ring.
  if (n > 60) {
    std::size_t deepest = 1;
    for (const std::size_t d : depth) deepest = std::max(deepest, d);
    constexpr double kTwoPi = 6.283185307179586;
    for (auto& p : position) {
      const double angle = kTwoPi * p.x / (column * kSpacing);
      const double r = p.y;
      p = {r * std::cos(angle), r * std::sin(angle)};
    }
    radius = std::clamp(0.35 * kTwoPi * static_cast<double>(deepest) * kLayerGap / column, 0.8, 5.0);
  }
  Box box;
  for (const Point p : position) {
    box.include(Point{p.x - radius, p.y - radius});
    box.include(Point{p.x + radius, p.y + radius});
  }
  if (box.empty()) box.include(Point{0, 0});
  const double scale = std::min(3.0, options.max_pixels / std::max({box.width(), box.height(), 1.0}));
  const Colours colours({&design}, false);
  const double font = kTextPixels / scale;
  const double legend_w = options.legend ? legend_width(colours, font, false) + font : 0.0;
  const std::string title = options.title.empty() ? default_title(design) : options.title;
  const double title_h = font * 2.0;
  const double left = box.left - font, top = box.top - title_h;
  const double width = std::max(box.width() + 2 * font + legend_w, text_width(title, font * 1.2) + 2 * font);
  const double height = std::max(box.height() + title_h + font,
                                 title_h + font * 1.5 * static_cast<double>(colours.colours().size()) + font);
  std::string out = header(left, top, width, height, scale);
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(left, 1),
                     num(top, 1), num(width, 1), num(height, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" font-weight=\"bold\">{}</text>\n", num(left + font, 1),
                     num(top + font * 1.4, 1), num(font * 1.2, 1), escape(title));
  if (design.link_count() > 0) {
    std::string path;
    for (const auto& link : design.links()) {
      const Point a = position[link.a.index()], b = position[link.b.index()];
      path += fmt::format("M{} {}L{} {}", num(a.x, 1), num(a.y, 1), num(b.x, 1), num(b.y, 1));
    }
    out +=
        fmt::format("<path d=\"{}\" stroke=\"#666\" stroke-width=\"{}\" fill=\"none\"/>\n", path, num(radius / 5.0, 2));
  }
  const bool labels = n <= 60;
  for (const ModuleId id : design.ids()) {
    const Point p = position[id.index()];
    const auto& colour = colours.colours().at(function_key(design.module(id)));
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" stroke=\"#333\" stroke-width=\"{}\"/>\n",
                       num(p.x, 1), num(p.y, 1), num(radius), colour, num(radius / 8.0, 2));
    if (labels) {
      out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"6\" text-anchor=\"middle\">{}</text>\n", num(p.x, 1),
                         num(p.y - radius - 1.5, 1), escape(design.module(id).label.to_string()));
    }
  }
  if (options.legend) legend(out, colours, box.right + 2 * font, box.top, font, false);
  out += "</svg>\n";
  return out;
}

}  // namespace

std::string function_key(const graph::Module& module) {
  if (module.functions.empty()) return "plain";
  std::string key;
  for (const auto& name : module.functions.names()) {
    if (!key.empty()) key += '+';
    key += name;
  }
  return key;
}

std::string render_svg(const Design& design, const RenderOptions& options) {
  if (design.empty() || !design.has_cells()) return render_abstract(design, options);
  const std::unordered_set<ModuleId> highlight(options.highlight.begin(), options.highlight.end());
  const Colours colours({&design}, !highlight.empty());
  const Box box = cubes_box(design);
  const double scale = std::min(kMaxEdgePixels / kEdge, options.max_pixels / std::max(box.width(), box.height()));
  const double font = kTextPixels / scale;
  const std::string title = options.title.empty() ? default_title(design) : options.title;
  const double title_h = font * 2.2;
  const double legend_w = options.legend ? legend_width(colours, font, !highlight.empty()) + 2 * font : 0.0;
  const double left = box.left - font, top = box.top - title_h;
  const double width = std::max(box.width() + 2 * font + legend_w, text_width(title, font * 1.2) + 2 * font);
  const double height = std::max(box.height() + title_h + font,
                                 title_h + font * 1.5 * static_cast<double>(colours.colours().size()) + font);

  std::string out = header(left, top, width, height, scale);
  out += cube_defs(colours, kEdge * scale >= options.outline_min_pixels, false);
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(left, 1),
                     num(top, 1), num(width, 1), num(height, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" font-weight=\"bold\">{}</text>\n", num(left + font, 1),
                     num(top + font * 1.5, 1), num(font * 1.2, 1), escape(title));
  out += cube_faces(design, colours, highlight, {});
  if (options.legend) legend(out, colours, box.right + 2 * font, box.top, font, !highlight.empty());
  out += "</svg>\n";
  return out;
}

std::vector<std::size_t> sampled_frames(std::size_t count, std::size_t max_frames) {
  std::vector<std::size_t> shown;
  const std::size_t limit = std::max<std::size_t>(max_frames, 2);
  if (count <= limit) {
    for (std::size_t i = 0; i < count; ++i) shown.push_back(i);
  } else {
    for (std::size_t k = 0; k < limit; ++k) {
      shown.push_back(static_cast<std::size_t>(
          std::llround(static_cast<double>(k) * static_cast<double>(count - 1) / static_cast<double>(limit - 1))));
    }
  }
  return shown;
}

// The modules of `now` whose cell differs from `before` (matched by label), and the cells they left that are
// empty now (ghosts).
void moved_since(const Design& before, const Design& now, std::unordered_set<ModuleId>& moved,
                 std::vector<Cell>& ghosts) {
  moved.clear();
  ghosts.clear();
  for (const ModuleId id : now.ids()) {
    const auto& module = now.module(id);
    const auto old = before.find(module.label);
    if (old && before.module(*old).cell == module.cell) continue;
    moved.insert(id);
    if (old) {
      const Cell left_cell = *before.module(*old).cell;
      if (!now.module_at(left_cell)) ghosts.push_back(left_cell);
    }
  }
}

void write_frames_svg(const FrameSource& source, const FramesOptions& options,
                      const std::function<void(std::string_view)>& sink) {
  // First pass: the common view, the colour keys, whether anything moved; two frames held.
  std::size_t count = 0;
  std::string first_name;
  std::set<std::string> keys;
  std::map<std::string, std::size_t> counts;
  bool any_moved = false;
  Box view;  // one view for every frame (a ghost is a cell of the frame before, so inside it too)
  std::optional<Design> previous;
  std::unordered_set<ModuleId> moved;
  std::vector<Cell> ghosts;
  source([&](const Design& frame) {
    MRS_ASSERT(frame.has_cells(), "every frame must be a lattice configuration");
    for (const auto& module : frame.modules()) keys.insert(function_key(module));
    if (count == 0) {
      first_name = frame.name();
      for (const auto& module : frame.modules()) ++counts[function_key(module)];
    } else if (!any_moved) {
      moved_since(*previous, frame, moved, ghosts);
      any_moved = !moved.empty();
    }
    view.include(cubes_box(frame));
    if (!any_moved) previous = frame;
    ++count;
  });
  MRS_ASSERT(count > 0, "write_frames_svg needs at least one frame");
  const Colours colours(keys, std::move(counts), any_moved);

  const std::size_t columns =
      options.animate ? 1 : std::min(count, options.columns == 0 ? std::size_t{6} : options.columns);
  const std::size_t rows = options.animate ? 1 : (count + columns - 1) / columns;
  const double longest =
      std::max(view.width() * static_cast<double>(columns), view.height() * static_cast<double>(rows));
  const double scale = std::min(kMaxEdgePixels / kEdge, options.frame.max_pixels / std::max(longest, 1.0));
  const double font = kTextPixels / scale;
  const double gap = font * 1.5;
  const double cell_w = view.width() + gap, cell_h = view.height() + font * 2.0;
  const double title_h = font * 2.4;
  const std::string title =
      options.frame.title.empty() ? fmt::format("{} — {} frames", first_name, count) : options.frame.title;
  const double legend_w = options.frame.legend ? legend_width(colours, font, any_moved) + 2 * font : 0.0;
  const double width =
      std::max(cell_w * static_cast<double>(columns) + legend_w + font, text_width(title, font * 1.2) + 2 * font);
  const double height = std::max(title_h + cell_h * static_cast<double>(rows) + font,
                                 title_h + font * 1.5 * static_cast<double>(colours.colours().size()) + font);

  std::string out = header(0, 0, width, height, scale);
  out += cube_defs(colours, kEdge * scale >= options.frame.outline_min_pixels, true);
  out += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(width, 1),
                     num(height, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" font-weight=\"bold\">{}</text>\n", num(font, 1),
                     num(font * 1.6, 1), num(font * 1.2, 1), escape(title));
  sink(out);
  // Second pass: each frame drawn and handed on at once.
  const double total = options.seconds_per_frame * static_cast<double>(count);
  std::size_t k = 0;
  previous.reset();
  source([&](const Design& frame) {
    MRS_ASSERT(k < count, "the frame source visited more frames the second time");
    if (previous) {
      moved_since(*previous, frame, moved, ghosts);
    } else {
      moved.clear();
      ghosts.clear();
    }
    const double ox = font + cell_w * static_cast<double>(options.animate ? 0 : k % columns);
    const double oy = title_h + cell_h * static_cast<double>(options.animate ? 0 : k / columns);
    const bool last = k + 1 == count;
    out = fmt::format("<g transform=\"translate({} {})\"{}>\n", num(ox - view.left, 1),
                      num(oy + font * 1.6 - view.top, 1), options.animate && !last ? " visibility=\"hidden\"" : "");
    if (options.animate) {
      // Shown during its own slice of the loop; the last frame stays visible in viewers without SMIL.
      const double from = static_cast<double>(k) / static_cast<double>(count);
      const double to = static_cast<double>(k + 1) / static_cast<double>(count);
      out += fmt::format(
          "<animate attributeName=\"visibility\" calcMode=\"discrete\" values=\"hidden;visible;hidden\" "
          "keyTimes=\"0;{};{}\" dur=\"{}s\" repeatCount=\"indefinite\"/>\n",
          num(from, 4), num(to, 4), num(total, 2));
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\">step {}</text>\n", num(view.left, 1),
                       num(view.top - font * 0.5, 1), num(font, 1), k < options.steps.size() ? options.steps[k] : k);
    out += cube_faces(frame, colours, moved, ghosts);
    out += "</g>\n";
    sink(out);
    previous = frame;
    ++k;
  });
  MRS_ASSERT(k == count, "the frame source visited fewer frames the second time");
  out.clear();
  if (options.frame.legend) {
    legend(out, colours, font + cell_w * static_cast<double>(columns) + font, title_h, font, any_moved,
           "moved since the previous frame");
  }
  out += "</svg>\n";
  sink(out);
}

std::string render_frames_svg(const std::vector<Design>& frames, const FramesOptions& options) {
  MRS_ASSERT(!frames.empty(), "render_frames_svg needs at least one frame");
  // Which frames to show: all, or an even sample keeping the first and the last.
  const std::vector<std::size_t> shown = sampled_frames(frames.size(), options.max_frames);
  FramesOptions sample = options;
  sample.steps.clear();
  for (const std::size_t i : shown) sample.steps.push_back(i < options.steps.size() ? options.steps[i] : i);
  if (sample.frame.title.empty())
    sample.frame.title = fmt::format("{} — {} frames", frames.front().name(), frames.size());
  std::string out;
  write_frames_svg(
      [&](const FrameVisitor& visit) {
        for (const std::size_t i : shown) visit(frames[i]);
      },
      sample, [&](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace mrs::render
