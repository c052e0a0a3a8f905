// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Tiny SVG charts for figures in reports and demos: line charts (series of (x, y) points) and grouped bar
/// charts (one bar per series in each category). No dependencies beyond the standard library; output is a
/// complete, deterministic, standalone SVG document.
///
///   mrs::render::LineChart chart;
///   chart.title = "Execution time";
///   chart.x_label = "modules";
///   chart.y_label = "seconds";
///   chart.series = {{"SET", {{500, 0.8}, {950, 1.9}}}, {"FSET", {{500, 0.6}, {950, 1.3}}}};
///   mrs::write_file_atomically("time.svg", mrs::render::line_chart_svg(chart));

#include <string>
#include <utility>
#include <vector>

namespace mrs::render {

/// One named line: its points, drawn in the given order (sort them by x yourself if that is what you mean).
struct LineSeries {
  std::string name;                               ///< legend entry
  std::vector<std::pair<double, double>> points;  ///< (x, y); non-finite points are skipped
};

/// A line chart. Axes span the data (the y axis includes 0 unless `log_y`), ticks at 1-2-5 steps.
struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<LineSeries> series;
  bool log_x = false;   ///< logarithmic x axis (points with x <= 0 are skipped)
  bool log_y = false;   ///< logarithmic y axis (points with y <= 0 are skipped)
  bool markers = true;  ///< a dot on every point
  int width = 640;      ///< pixels
  int height = 400;     ///< pixels
};

/// The SVG document of a line chart. Complexity O(total points).
[[nodiscard]] std::string line_chart_svg(const LineChart& chart);

/// One named bar series: one value per category of the chart (missing values count as absent bars).
struct BarSeries {
  std::string name;            ///< legend entry
  std::vector<double> values;  ///< values[i] belongs to categories[i]; non-finite values draw no bar
};

/// A grouped bar chart: for each category, one bar per series side by side. The y axis starts at 0
/// (or spans the negative values too, if any).
struct BarChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> categories;  ///< labels under the groups
  std::vector<BarSeries> series;
  bool value_labels = false;  ///< print each bar's value above it
  int width = 640;            ///< pixels
  int height = 400;           ///< pixels
};

/// The SVG document of a grouped bar chart. Complexity O(categories × series).
[[nodiscard]] std::string bar_chart_svg(const BarChart& chart);

/// The i-th colour of the palette shared by charts and pictures (10 colour-blind-friendly colours, cycling),
/// as "#rrggbb".
[[nodiscard]] std::string palette_colour(std::size_t index);

}  // namespace mrs::render
