// SPDX-License-Identifier: BSD-3-Clause
// The viewer page: the template (render/viewer/viewer.html) with three.js, its OrbitControls and one JSON object of
// data put in place of three markers. Cells and moves go in as base64 little-endian typed arrays, which the page
// decodes with atob into Int32Array / Uint32Array views (no parsing of long number lists). Texts (names, labels,
// function keys) are JSON strings with <, >, & and * escaped, so nothing in the data can close the <script> element
// or look like one of the template's /*@MARKER@*/s.
#include "mrs/render/viewer.hpp"

#include <fmt/format.h>

#include <map>
#include <string_view>
#include <unordered_set>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/render/chart.hpp"
#include "mrs/render/svg.hpp"

namespace mrs::render {
namespace detail {
std::string_view viewer_template();
std::string_view three_js();
std::string_view orbit_controls_js();
}  // namespace detail

namespace {

constexpr std::string_view kPlainColour = "#9e9e9e";  // as in the SVG pictures

// A JSON string literal that can sit inside an HTML <script> element.
std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"')
      out += "\\\"";
    else if (c == '\\')
      out += "\\\\";
    else if (c == '<' || c == '>' || c == '&' || c == '*' || u < 0x20)
      out += fmt::format("\\u{:04x}", u);
    else
      out += c;
  }
  return out + "\"";
}

// Base64 of 32-bit little-endian integers (the page reads them as Int32Array or Uint32Array).
std::string base64_of(const std::vector<std::uint32_t>& values) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  bytes.reserve(values.size() * 4);
  for (const std::uint32_t v : values)
    for (int shift = 0; shift < 32; shift += 8) bytes += static_cast<char>((v >> shift) & 0xffu);
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    const std::uint32_t b0 = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t b1 = left > 1 ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    const std::uint32_t b2 = left > 2 ? static_cast<unsigned char>(bytes[i + 2]) : 0u;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(triple >> 18) & 63u];
    out += kAlphabet[(triple >> 12) & 63u];
    out += left > 1 ? kAlphabet[(triple >> 6) & 63u] : '=';
    out += left > 2 ? kAlphabet[triple & 63u] : '=';
  }
  return out;
}

std::uint32_t bits_of(int v) { return static_cast<std::uint32_t>(v); }

// The first leg of a convex transition from `from` to `to` (they differ by one in two axes): the axis whose single
// step lands on the cell the module passes through, which is empty (the other one is the pivot's side). Returns
// 1, 2 or 3 for x, y, z; 0 for a slide or when neither is empty (then it is drawn straight).
int corner_axis(graph::Cell from, graph::Cell to, const std::unordered_set<graph::Cell, graph::CellHash>& occupied) {
  const int delta[3] = {to.x - from.x, to.y - from.y, to.z - from.z};
  for (int axis = 0; axis < 3; ++axis) {
    if (delta[axis] == 0) continue;
    graph::Cell via = from;
    if (axis == 0) via.x += delta[0];
    if (axis == 1) via.y += delta[1];
    if (axis == 2) via.z += delta[2];
    if (!occupied.contains(via)) return axis + 1;
  }
  return 0;
}

void replace_marker(std::string& page, std::string_view marker, std::string_view text) {
  const std::size_t at = page.find(marker);
  MRS_ASSERT(at != std::string::npos, "the viewer template lacks a marker");
  page.replace(at, marker.size(), text);
}

}  // namespace

bool viewer_available() { return !detail::three_js().empty() && !detail::orbit_controls_js().empty(); }

std::string viewer_html(const ViewerInput& input) {
  MRS_ASSERT(input.design != nullptr && input.design->has_cells(), "the viewer shows configurations");
  if (!viewer_available()) {
    throw InputError("view", "",
                     "this mrs was built without three.js (Debian package libjs-three, "
                     "/usr/share/javascript/three); install it and rebuild to write viewer pages");
  }
  const graph::Design& design = *input.design;
  const std::size_t n = design.module_count();

  // Colours by function set, as in the SVG pictures: plain grey, the other sets from the palette in sorted order.
  std::map<std::string, std::size_t> counts;
  for (const auto& module : design.modules()) ++counts[function_key(module)];
  std::map<std::string, std::size_t> colour_index;
  std::string palette = "[";
  std::size_t next = 0;
  for (const auto& [key, count] : counts) {
    const std::string colour = key == "plain" ? std::string(kPlainColour) : palette_colour(next++);
    palette +=
        fmt::format("{}[{},{},{}]", colour_index.empty() ? "" : ",", json_string(key), json_string(colour), count);
    colour_index.emplace(key, colour_index.size());
  }
  palette += "]";

  std::vector<std::uint32_t> cells;
  std::vector<std::uint32_t> colours;
  std::string labels = "[";
  cells.reserve(3 * n);
  std::unordered_set<graph::Cell, graph::CellHash> occupied;
  std::vector<graph::Cell> where(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& module = design.modules()[i];
    const graph::Cell c = *module.cell;
    where[i] = c;
    occupied.insert(c);
    cells.insert(cells.end(), {bits_of(c.x), bits_of(c.y), bits_of(c.z)});
    colours.push_back(static_cast<std::uint32_t>(colour_index.at(function_key(module))));
    labels += (i == 0 ? "" : ",") + json_string(module.label.to_string());
  }
  labels += "]";

  // Moves: module, target and how a convex transition turns its corner (found by replaying the occupancy).
  std::vector<std::uint32_t> move_module;
  std::vector<std::uint32_t> move_to;
  std::vector<std::uint32_t> move_corner;
  move_module.reserve(input.moves.size());
  move_to.reserve(3 * input.moves.size());
  for (const ViewerMove& move : input.moves) {
    MRS_ASSERT(move.module.index() < n, "a move of a module the design does not have");
    const graph::Cell from = where[move.module.index()];
    move_module.push_back(move.module.value);
    move_to.insert(move_to.end(), {bits_of(move.to.x), bits_of(move.to.y), bits_of(move.to.z)});
    move_corner.push_back(move.convex ? static_cast<std::uint32_t>(corner_axis(from, move.to, occupied)) : 0u);
    occupied.erase(from);
    occupied.insert(move.to);
    where[move.module.index()] = move.to;
  }
  std::vector<std::uint32_t> step_ends;
  if (input.step_ends.empty()) {
    for (std::size_t i = 1; i <= input.moves.size(); ++i) step_ends.push_back(static_cast<std::uint32_t>(i));
  } else {
    MRS_ASSERT(input.step_ends.back() == input.moves.size(), "the steps must end with the moves");
    for (const std::size_t end : input.step_ends) step_ends.push_back(static_cast<std::uint32_t>(end));
  }

  std::string embedding = "null";
  if (!input.roles.empty()) {
    MRS_ASSERT(input.roles.size() == n && input.image_of.size() == n, "one role per module");
    std::vector<std::uint32_t> roles;
    std::string images = "[";
    for (std::size_t i = 0; i < n; ++i) {
      roles.push_back(static_cast<std::uint32_t>(input.roles[i]));
      images += (i == 0 ? "" : ",") + json_string(input.image_of[i]);
    }
    images += "]";
    // Path segments as pairs of module ids, for lines through the cube centres.
    std::vector<std::uint32_t> segments;
    for (const auto& path : input.paths)
      for (std::size_t k = 1; k < path.size(); ++k) segments.insert(segments.end(), {path[k - 1].value, path[k].value});
    embedding = fmt::format("{{\"roles\":\"{}\",\"image_of\":{},\"segments\":\"{}\",\"paths\":{}}}", base64_of(roles),
                            images, base64_of(segments), input.paths.size());
  }

  const std::string title =
      input.title.empty() ? fmt::format("{} — {} module{}", design.name(), n, n == 1 ? "" : "s") : input.title;
  const std::string data = fmt::format(
      "{{\"title\":{},\"modules\":{},\"cells\":\"{}\",\"colours\":\"{}\",\"palette\":{},\"labels\":{},"
      "\"moves\":{},\"move_module\":\"{}\",\"move_to\":\"{}\",\"move_corner\":\"{}\",\"steps\":{},\"step_ends\":\"{}\","
      "\"parallel\":{},\"embedding\":{}}}",
      json_string(title), n, base64_of(cells), base64_of(colours), palette, labels, input.moves.size(),
      base64_of(move_module), base64_of(move_to), base64_of(move_corner), step_ends.size(), base64_of(step_ends),
      input.step_ends.empty() ? "false" : "true", embedding);

  std::string page(detail::viewer_template());
  replace_marker(page, "/*@TITLE@*/", [&] {
    std::string escaped;
    for (const char c : title) {
      if (c == '<')
        escaped += "&lt;";
      else if (c == '>')
        escaped += "&gt;";
      else if (c == '&')
        escaped += "&amp;";
      else if (c == '*')
        escaped += "&#42;";  // so that no marker of the template can appear in the text
      else
        escaped += c;
    }
    return escaped;
  }());
  // Data first: the three.js text is long, and a marker inside it must not be found.
  replace_marker(page, "/*@DATA@*/", data);
  std::string scripts =
      "/* three.js r111 (MIT licence, Copyright 2010-2019 three.js authors), from Debian's libjs-three */\n";
  scripts += detail::three_js();
  scripts += "\n/* OrbitControls, three.js r111 examples/js/controls (MIT licence) */\n";
  scripts += detail::orbit_controls_js();
  replace_marker(page, "/*@THREE@*/", scripts);
  return page;
}

}  // namespace mrs::render
