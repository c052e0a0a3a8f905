// SPDX-License-Identifier: BSD-3-Clause
// Line and grouped-bar charts as SVG. The layout is fixed and simple: title on top, plot area with axes and
// 1-2-5 ticks, legend at the right; every number is printed with few decimals so that output is deterministic.
#include "mrs/render/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "svg_text.hpp"

namespace mrs::render {
namespace {

using innards::escape;
using innards::num;
using innards::text_width;

constexpr double kFont = 12.0;
constexpr double kTitleFont = 15.0;

// A linear or logarithmic axis from data to pixels.
struct Axis {
  double low = 0.0;  // data space (log10 of data when logarithmic)
  double high = 1.0;
  bool log = false;
  double pixel_low = 0.0;
  double pixel_high = 1.0;

  [[nodiscard]] double to_pixel(double value) const {
    const double v = log ? std::log10(value) : value;
    return pixel_low + (v - low) / (high - low) * (pixel_high - pixel_low);
  }
};

// The 1-2-5 step that gives about `target` intervals over `span`.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

std::string tick_label(double value, double step) {
  const double magnitude = std::abs(value);
  if (magnitude != 0.0 && (magnitude >= 1e6 || magnitude < 1e-3)) return fmt::format("{:.3g}", value);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return num(value, std::min(decimals, 6));
}

struct Tick {
  double value;  // data space (not log10)
  std::string label;
};

// Extends [low, high] to whole steps and lists the ticks; a zero span gets a unit-wide range.
std::vector<Tick> linear_ticks(double& low, double& high) {
  if (!(high > low)) {
    const double pad = low == 0.0 ? 1.0 : std::abs(low) * 0.1;
    low -= pad;
    high += pad;
  }
  const double step = nice_step(high - low, 5);
  low = std::floor(low / step + 1e-9) * step;
  high = std::ceil(high / step - 1e-9) * step;
  std::vector<Tick> ticks;
  for (double v = low; v <= high + step * 1e-6; v += step) {
    const double clean = std::abs(v) < step * 1e-9 ? 0.0 : v;
    ticks.push_back({clean, tick_label(clean, step)});
  }
  return ticks;
}

// Ticks at powers of ten (and 2, 5 times them when the range spans less than two decades); low/high become
// log10 of the rounded range.
std::vector<Tick> log_ticks(double& low, double& high) {
  double lo = std::floor(std::log10(low));
  double hi = std::ceil(std::log10(high));
  if (hi <= lo) hi = lo + 1.0;
  std::vector<Tick> ticks;
  const bool dense = hi - lo < 2.0;
  for (double e = lo; e <= hi + 1e-9; e += 1.0) {
    const double base = std::pow(10.0, e);
    ticks.push_back({base, tick_label(base, base)});
    if (dense && e < hi) {
      ticks.push_back({2.0 * base, tick_label(2.0 * base, base)});
      ticks.push_back({5.0 * base, tick_label(5.0 * base, base)});
    }
  }
  low = lo;
  high = hi;
  return ticks;
}

struct Frame {
  double left, top, right, bottom;  // plot area in pixels
};

// Title, axis labels and the legend; returns the plot area left for the data.
// `label_room`: extra pixels below the plot for x tick labels that are drawn slanted because they do not fit.
Frame begin_chart(std::string& out, int width, int height, const std::string& title, const std::string& x_label,
                  const std::string& y_label, const std::vector<std::string>& legend, double y_tick_width,
                  double label_room = 0.0) {
  double legend_width = 0.0;
  for (const auto& name : legend) legend_width = std::max(legend_width, text_width(name, kFont));
  const Frame frame{22.0 + y_tick_width + (y_label.empty() ? 0.0 : 18.0), title.empty() ? 16.0 : 40.0,
                    static_cast<double>(width) - (legend.empty() ? 20.0 : legend_width + 50.0),
                    static_cast<double>(height) - (x_label.empty() ? 34.0 : 52.0) - label_room};
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"{2}\">\n",
      width, height, num(kFont));
  out += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", width, height);
  if (!title.empty()) {
    out +=
        fmt::format("<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"{}\" font-weight=\"bold\">{}</text>\n",
                    num((frame.left + frame.right) / 2), num(kTitleFont), escape(title));
  }
  if (!x_label.empty()) {
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                       num((frame.left + frame.right) / 2), num(static_cast<double>(height) - 12.0), escape(x_label));
  }
  if (!y_label.empty()) {
    const double y = (frame.top + frame.bottom) / 2;
    out += fmt::format("<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}</text>\n",
                       num(y), escape(y_label));
  }
  return frame;
}

void draw_legend(std::string& out, const Frame& frame, const std::vector<std::string>& names, bool lines) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double y = frame.top + 8.0 + 18.0 * static_cast<double>(i);
    const double x = frame.right + 14.0;
    if (lines) {
      out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"/>\n", num(x),
                         num(y), num(x + 20), num(y), palette_colour(i));
    } else {
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"10\" fill=\"{}\"/>\n", num(x + 3), num(y - 5),
                         palette_colour(i));
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x + 26), num(y + 4), escape(names[i]));
  }
}

void draw_y_axis(std::string& out, const Frame& frame, const Axis& y, const std::vector<Tick>& ticks) {
  for (const auto& tick : ticks) {
    const double py = y.to_pixel(tick.value);
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#e0e0e0\"/>\n", num(frame.left),
                       num(py), num(frame.right));
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", num(frame.left - 6), num(py + 4),
                       escape(tick.label));
  }
}

void draw_box(std::string& out, const Frame& frame) {
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333333\"/>\n",
                     num(frame.left), num(frame.top), num(frame.right - frame.left), num(frame.bottom - frame.top));
}

double widest(const std::vector<Tick>& ticks) {
  double w = 0.0;
  for (const auto& t : ticks) w = std::max(w, text_width(t.label, kFont));
  return w;
}

}  // namespace

std::string palette_colour(std::size_t index) {
  // Tableau 10: distinct, colour-blind-friendly enough, prints well.
  static constexpr std::array<const char*, 10> kPalette{"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                        "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
  return kPalette[index % kPalette.size()];
}

std::string line_chart_svg(const LineChart& chart) {
  // Keep only drawable points, then find the data range.
  std::vector<std::vector<std::pair<double, double>>> kept(chart.series.size());
  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low;
  double y_low = x_low, y_high = -x_low;
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    for (const auto& [x, y] : chart.series[s].points) {
      if (!std::isfinite(x) || !std::isfinite(y) || (chart.log_x && x <= 0) || (chart.log_y && y <= 0)) continue;
      kept[s].emplace_back(x, y);
      x_low = std::min(x_low, x);
      x_high = std::max(x_high, x);
      y_low = std::min(y_low, y);
      y_high = std::max(y_high, y);
    }
  }
  if (!std::isfinite(x_low)) {  // no data at all: an empty unit frame
    x_low = chart.log_x ? 1.0 : 0.0;
    x_high = chart.log_x ? 10.0 : 1.0;
    y_low = chart.log_y ? 1.0 : 0.0;
    y_high = chart.log_y ? 10.0 : 1.0;
  }
  if (!chart.log_y) {
    y_low = std::min(y_low, 0.0);
    y_high = std::max(y_high, 0.0);
  }
  const auto x_ticks = chart.log_x ? log_ticks(x_low, x_high) : linear_ticks(x_low, x_high);
  const auto y_ticks = chart.log_y ? log_ticks(y_low, y_high) : linear_ticks(y_low, y_high);

  std::vector<std::string> names;
  for (const auto& s : chart.series) names.push_back(s.name);
  std::string out;
  const Frame frame =
      begin_chart(out, chart.width, chart.height, chart.title, chart.x_label, chart.y_label, names, widest(y_ticks));
  const Axis x{x_low, x_high, chart.log_x, frame.left, frame.right};
  const Axis y{y_low, y_high, chart.log_y, frame.bottom, frame.top};

  draw_y_axis(out, frame, y, y_ticks);
  for (const auto& tick : x_ticks) {
    const double px = x.to_pixel(tick.value);
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333333\"/>\n", num(px),
                       num(frame.bottom), num(frame.bottom + 5));
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(px), num(frame.bottom + 18),
                       escape(tick.label));
  }
  draw_box(out, frame);
  for (std::size_t s = 0; s < kept.size(); ++s) {
    if (kept[s].empty()) continue;
    const std::string colour = palette_colour(s);
    std::string points;
    for (const auto& [px, py] : kept[s]) {
      if (!points.empty()) points += ' ';
      points += num(x.to_pixel(px), 1) + ',' + num(y.to_pixel(py), 1);
    }
    out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", points, colour);
    if (chart.markers) {
      for (const auto& [px, py] : kept[s]) {
        out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"{}\"/>\n", num(x.to_pixel(px), 1),
                           num(y.to_pixel(py), 1), colour);
      }
    }
  }
  draw_legend(out, frame, names, true);
  out += "</svg>\n";
  return out;
}

std::string bar_chart_svg(const BarChart& chart) {
  double y_low = 0.0, y_high = 0.0;
  for (const auto& s : chart.series) {
    for (std::size_t i = 0; i < s.values.size() && i < chart.categories.size(); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      y_low = std::min(y_low, s.values[i]);
      y_high = std::max(y_high, s.values[i]);
    }
  }
  if (chart.value_labels) {  // headroom so that labels above the tallest bar stay inside the frame
    y_high *= 1.08;
    y_low *= 1.08;
  }
  const auto y_ticks = linear_ticks(y_low, y_high);
  std::vector<std::string> names;
  for (const auto& s : chart.series) names.push_back(s.name);
  // Category labels wider than their group are slanted (and the plot made shorter to keep them inside), so that
  // long labels such as "3: chair→cane" never overlap their neighbours.
  const std::size_t categories = std::max<std::size_t>(chart.categories.size(), 1);
  double widest_category = 0.0;
  for (const auto& category : chart.categories)
    widest_category = std::max(widest_category, text_width(category, kFont));
  double legend_width = 0.0;
  for (const auto& name : names) legend_width = std::max(legend_width, text_width(name, kFont));
  const double approximate_group =
      (chart.width - 120.0 - (names.empty() ? 0.0 : legend_width + 50.0)) / static_cast<double>(categories);
  const bool slanted = widest_category > 0.95 * approximate_group;
  constexpr double kSlant = 0.6;  // the sine of the 37° slant: a label of width w drops 0.6·w below the axis
  const double label_room = slanted ? std::min(widest_category * kSlant, chart.height * 0.35) : 0.0;
  std::string out;
  const Frame frame = begin_chart(out, chart.width, chart.height, chart.title, chart.x_label, chart.y_label, names,
                                  widest(y_ticks), label_room);
  const Axis y{y_low, y_high, false, frame.bottom, frame.top};
  draw_y_axis(out, frame, y, y_ticks);

  const std::size_t groups = std::max<std::size_t>(chart.categories.size(), 1);
  const double group_width = (frame.right - frame.left) / static_cast<double>(groups);
  const double bar_width = group_width * 0.8 / static_cast<double>(std::max<std::size_t>(chart.series.size(), 1));
  const double zero = y.to_pixel(0.0);
  for (std::size_t c = 0; c < chart.categories.size(); ++c) {
    const double group_left = frame.left + group_width * static_cast<double>(c) + group_width * 0.1;
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      if (c >= chart.series[s].values.size() || !std::isfinite(chart.series[s].values[c])) continue;
      const double value = chart.series[s].values[c];
      const double top = std::min(zero, y.to_pixel(value));
      const double height = std::abs(y.to_pixel(value) - zero);
      const double left = group_left + bar_width * static_cast<double>(s);
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", num(left, 1),
                         num(top, 1), num(bar_width, 1), num(height, 1), palette_colour(s));
      if (chart.value_labels) {
        out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"10\">{}</text>\n",
                           num(left + bar_width / 2, 1), num(top - 3, 1), escape(fmt::format("{:.4g}", value)));
      }
    }
    const double label_x = frame.left + group_width * (static_cast<double>(c) + 0.5);
    if (slanted) {
      out += fmt::format("<text x=\"{0}\" y=\"{1}\" text-anchor=\"end\" transform=\"rotate(-37 {0} {1})\">{2}</text>\n",
                         num(label_x + 4), num(frame.bottom + 14), escape(chart.categories[c]));
    } else {
      out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(label_x),
                         num(frame.bottom + 18), escape(chart.categories[c]));
    }
  }
  out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#333333\"/>\n", num(frame.left),
                     num(zero), num(frame.right));
  draw_box(out, frame);
  draw_legend(out, frame, names, false);
  out += "</svg>\n";
  return out;
}

}  // namespace mrs::render
