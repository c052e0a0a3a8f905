// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Small helpers shared by the SVG writers of this layer: escaping and compact, deterministic number output.

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <string_view>

namespace mrs::render::innards {

// Text for SVG character data and attribute values.
inline std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A coordinate with at most `decimals` decimals and no trailing zeros, so that files stay small and identical
// across runs ("-0" never appears).
inline std::string num(double value, int decimals = 2) {
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// A rough width in pixels of `text` at `font_size` (sans-serif averages about 0.6 em per character).
inline double text_width(std::string_view text, double font_size) {
  return 0.6 * font_size * static_cast<double>(text.size());
}

}  // namespace mrs::render::innards
