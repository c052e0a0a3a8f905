// SPDX-License-Identifier: BSD-3-Clause
// Tables and figures from a results file. Seeds are pooled (means); one figure per metric (and per panel value,
// e.g. per |M1| for embedding grids), one line per combination of the other varying parameters.
#include "mrs/campaign/report.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/folder_output.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/render/chart.hpp"

namespace mrs::campaign {
namespace {

using nlohmann::json;

struct Metric {
  std::string key;    // counters.<key>, or "seconds" for measured.seconds
  std::string label;  // y axis
};

struct Layout {
  std::string x;      // the size parameter on the x axis (empty: table only)
  std::string panel;  // one figure per value (may be empty)
  std::vector<Metric> metrics;
};

Layout layout_of(const std::string& kind) {
  if (kind == "embed")
    return {"super_modules",
            "sub_modules",
            {{"seconds", "seconds"},
             {"iterations", "iterations (rootings of S2)"},
             {"energy", "energy (units)"},
             {"messages", "messages"}}};
  if (kind == "cluster")
    return {"modules",
            "",
            {{"clique_share", "cliques / modules (mean per transition)"},
             {"run_packets_per_module", "RUN packets per module per transition"},
             {"run_actions_per_transition", "actions per transition"},
             {"run_energy", "RUN energy consumed (units)"},
             {"vp_packets_per_module", "VP packets per module per transition"}}};
  if (kind == "plan") return {"modules", "", {{"seconds", "seconds"}, {"moves", "moves"}}};
  if (kind == "mission")
    return {"modules", "", {{"energy", "energy consumed"}, {"packets", "packets"}, {"actions", "actions"}}};
  if (kind == "decide") return {"epsilon", "", {{"stored", "stored vectors"}, {"bits_thesis", "bits kept"}}};
  return {"", "", {}};
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object() && v.contains("file") && v["file"].is_string()) return v["file"].get<std::string>();
  return v.dump();
}

// Text from a results file inside a markdown table or heading: characters markdown would read as markup (a `|`
// ends a cell, a backtick opens code, `<` opens HTML) are escaped, control characters shown as spaces.
std::string markdown_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (std::string_view("\\`*[]<>|").find(c) != std::string_view::npos) out += '\\';
    out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  }
  return out;
}

// Checks the members of a result line that the report reads, with the line and the JSON path in the message
// (a number where `status` should be a string ended the tool with a JSON type_error).
void check_result_line(const json& j, const std::string& source, std::size_t line_no) {
  const JsonCursor root(j, source + ": line " + std::to_string(line_no));
  if (!j.is_object()) root.fail("expected a result line of mrs sweep (a JSON object with \"kind\" and \"params\")");
  (void)root.at("kind").as_string();
  if (!root.at("params").value().is_object()) root.at("params").fail("expected an object of parameter values");
  for (const auto& [k, v] : j["params"].items())
    if (v.is_object() && !(v.size() == 1 && v.contains("file") && v["file"].is_string()))
      root.at("params").at(k).fail("expected a value or {\"file\": \"path\"}");
  if (auto status = root.find("status")) (void)status->as_string();
  if (auto counters = root.find("counters"))
    if (!counters->value().is_object()) counters->fail("expected an object of counters");
  if (auto measured = root.find("measured")) {
    if (!measured->value().is_object()) measured->fail("expected an object {\"seconds\": s, ...}");
    if (auto seconds = measured->find("seconds")) (void)seconds->as_number();
  }
}

// What the report keeps of one result line (the lines held as JSON took 2.4 GB for the 10^6 lines of the largest
// campaign): parameter values as JSON scalars (no heap for numbers) under interned names, the numeric counters and the
// seconds.
struct Line {
  std::vector<std::pair<std::uint32_t, json>> params;      // (name id, value), in name order as in the file's object
  std::vector<std::pair<std::uint32_t, double>> counters;  // numeric counters only: (name id, value)
  std::optional<double> seconds;
  std::uint32_t outcome = 0;  // interned: the answer (a string answer of an ok line) or the status
};

class Names {
 public:
  std::uint32_t id(const std::string& name) {
    const auto [it, added] = ids_.try_emplace(name, static_cast<std::uint32_t>(names_.size()));
    if (added) names_.push_back(name);
    return it->second;
  }
  [[nodiscard]] const std::string& name(std::uint32_t id) const { return names_[id]; }

 private:
  std::map<std::string, std::uint32_t> ids_;
  std::vector<std::string> names_;
};

std::optional<double> metric(const Line& line, const Names& names, const std::string& key) {
  if (key == "seconds") return line.seconds;
  for (const auto& [id, value] : line.counters)
    if (names.name(id) == key) return value;
  return std::nullopt;
}

const json* param_of(const Line& line, const Names& names, const std::string& key) {
  for (const auto& [id, value] : line.params)
    if (names.name(id) == key) return &value;
  return nullptr;
}

// "k1=v1, k2=v2" over the parameters `keep` accepts, in name order; "all" when none.
template <typename Keep>
std::string key_of(const Line& line, const Names& names, const Keep& keep) {
  std::string s;
  for (const auto& [id, v] : line.params) {
    const std::string& k = names.name(id);
    if (!keep(k)) continue;
    s += (s.empty() ? "" : ", ") + k + "=" + value_text(v);
  }
  return s.empty() ? "all" : s;
}

std::string fmt_number(double v) {
  if (v == 0) return "0";
  if (std::abs(v) >= 1000 || std::abs(v - std::round(v)) < 1e-9) return fmt::format("{:.0f}", v);
  return fmt::format("{:.4g}", v);
}

std::string file_slug(const std::string& s) {
  std::string out;
  for (const char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

// One kind's result lines.
struct Kind {
  std::vector<Line> lines;
  std::vector<std::string> counters;  // numeric counters in order of first appearance
};

// The result lines of mrs sweep, by kind, their names interned; counts them in summary.lines.
std::map<std::string, Kind> read_results(const std::string& text, const std::string& results, Names& names,
                                         ReportSummary& summary) {
  std::map<std::string, Kind> by_kind;
  std::istringstream in(text);
  std::string l;
  std::size_t line_no = 0;
  while (std::getline(in, l)) {
    ++line_no;
    if (l.empty()) continue;
    json j = json::parse(l, nullptr, false);
    if (j.is_discarded())
      throw InputError(source_name(results), "line " + std::to_string(line_no),
                       "expected a result line of mrs sweep (a JSON object with \"kind\" and \"params\")");
    check_result_line(j, source_name(results), line_no);
    Kind& kind = by_kind[j["kind"].get<std::string>()];
    Line line;
    for (const auto& [k, v] : j["params"].items()) line.params.emplace_back(names.id(k), v);
    if (j.contains("counters"))
      for (const auto& [k, v] : j["counters"].items())
        if (v.is_number()) {
          line.counters.emplace_back(names.id(k), v.get<double>());
          if (std::find(kind.counters.begin(), kind.counters.end(), k) == kind.counters.end())
            kind.counters.push_back(k);
        }
    if (j.contains("measured") && j["measured"].contains("seconds"))
      line.seconds = j["measured"]["seconds"].get<double>();
    const std::string status = j.value("status", std::string("?"));
    const std::string answer =
        j.contains("answer") && j["answer"].is_string() ? j["answer"].get<std::string>() : status;
    line.outcome = names.id(status == "ok" ? answer : status);
    line.params.shrink_to_fit();
    line.counters.shrink_to_fit();
    kind.lines.push_back(std::move(line));
    ++summary.lines;
  }
  return by_kind;
}

// Which parameters vary within a kind: per name, its first value and whether another one was seen (a set of
// every value would hold 10^6 seeds).
struct Values {
  std::string first;
  bool varies = false;
};

std::map<std::string, Values> values_of(const std::vector<Line>& lines, const Names& names) {
  std::map<std::string, Values> values;
  for (const auto& line : lines)
    for (const auto& [id, v] : line.params) {
      const auto [it, added] = values.try_emplace(names.name(id), Values{value_text(v), false});
      if (!added && !it->second.varies && value_text(v) != it->second.first) it->second.varies = true;
    }
  return values;
}

// A kind's section and table: one row per parameter combination without the seed.
std::string kind_table(const std::string& kind, const Kind& parsed, const std::map<std::string, Values>& values,
                       const Names& names) {
  const std::vector<Line>& lines = parsed.lines;
  const std::vector<std::string>& counters = parsed.counters;
  std::string md;
  struct Row {
    std::size_t jobs = 0;
    std::map<std::string, std::size_t> answers;
    std::map<std::string, std::pair<double, std::size_t>> sums;
  };
  std::set<std::string> constant{"seed"};
  for (const auto& [k, vs] : values)
    if (!vs.varies) constant.insert(k);
  std::map<std::string, Row> rows;
  for (const auto& line : lines) {
    Row& r = rows[key_of(line, names, [&](const std::string& k) { return constant.count(k) == 0; })];
    ++r.jobs;
    ++r.answers[names.name(line.outcome)];
    for (const auto& c : counters)
      if (auto v = metric(line, names, c)) r.sums[c].first += *v, ++r.sums[c].second;
    if (auto v = metric(line, names, "seconds")) r.sums["seconds"].first += *v, ++r.sums["seconds"].second;
  }
  std::string fixed;
  for (const auto& [k, vs] : values)
    if (!vs.varies && k != "seed") fixed += (fixed.empty() ? "" : ", ") + markdown_text(k + "=" + vs.first);
  md += "\n## " + markdown_text(kind) + "\n\n" + std::to_string(lines.size()) + " jobs" +
        (fixed.empty() ? std::string() : "; the same in every job: " + fixed) + ".\n\n| parameters | jobs | answers |";
  for (const auto& c : counters) md += " " + markdown_text(c) + " |";
  md += " seconds |\n|---|---|---|";
  for (std::size_t i = 0; i <= counters.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& [key, r] : rows) {
    std::string answers;
    for (const auto& [a, n] : r.answers)
      answers += (answers.empty() ? "" : ", ") + markdown_text(a) + " " + std::to_string(n);
    md += "| " + markdown_text(key) + " | " + std::to_string(r.jobs) + " | " + answers + " |";
    for (const auto& c : counters) {
      const auto it = r.sums.find(c);
      md += " " +
            (it == r.sums.end() ? std::string("–")
                                : fmt_number(it->second.first / static_cast<double>(it->second.second))) +
            " |";
    }
    const auto it = r.sums.find("seconds");
    md += " " +
          (it == r.sums.end() ? std::string("–")
                              : fmt::format("{:.4g}", it->second.first / static_cast<double>(it->second.second))) +
          " |\n";
  }
  return md;
}

// A kind's figures, one per metric of its layout and panel: written into the folder, named in used_files and
// svgs, linked from md.
void draw_kind_figures(const std::string& kind, const std::vector<Line>& lines,
                       const std::map<std::string, Values>& values, const Names& names, const FolderOutput& folder,
                       std::set<std::string>& used_files, std::vector<std::string>& svgs, std::string& md) {
  std::set<std::string> varying;
  for (const auto& [k, vs] : values)
    if (vs.varies) varying.insert(k);
  const Layout layout = layout_of(kind);
  if (layout.x.empty() || values.count(layout.x) == 0) return;
  std::set<std::string> leave_out{"seed", layout.x, layout.panel};
  std::set<std::string> panels;
  for (const auto& line : lines) {
    const json* p = layout.panel.empty() ? nullptr : param_of(line, names, layout.panel);
    panels.insert(p == nullptr ? "" : value_text(*p));
  }
  for (const Metric& m : layout.metrics) {
    for (const std::string& panel : panels) {
      // series -> x -> (sum, count)
      std::map<std::string, std::map<double, std::pair<double, std::size_t>>> series;
      for (const auto& line : lines) {
        const json* p = layout.panel.empty() ? nullptr : param_of(line, names, layout.panel);
        if (p != nullptr && value_text(*p) != panel) continue;
        const json* x = param_of(line, names, layout.x);
        if (x == nullptr || !x->is_number()) continue;
        const auto v = metric(line, names, m.key);
        if (!v) continue;
        const std::string shown =
            key_of(line, names, [&](const std::string& k) { return varying.count(k) != 0 && leave_out.count(k) == 0; });
        auto& cell = series[shown][x->get<double>()];
        cell.first += *v;
        ++cell.second;
      }
      if (series.empty()) continue;
      render::LineChart chart;
      chart.title = kind + ": " + m.label + (panel.empty() ? "" : " (" + layout.panel + " = " + panel + ")");
      chart.x_label = layout.x;
      chart.y_label = m.label;
      chart.log_y = m.key == "seconds" || m.key == "iterations" || m.key == "messages";
      for (const auto& [name, xs] : series) {
        render::LineSeries s{name, {}};
        for (const auto& [x, sc] : xs) s.points.emplace_back(x, sc.first / static_cast<double>(sc.second));
        chart.series.push_back(std::move(s));
      }
      const std::string stem = file_slug(kind) + "-" + file_slug(m.key) +
                               (panel.empty() ? "" : "-" + file_slug(layout.panel) + "-" + file_slug(panel));
      std::string file = stem + ".svg";
      for (std::size_t n = 2; !used_files.insert(file).second; ++n) file = stem + "-" + std::to_string(n) + ".svg";
      write_file_atomically((folder.path() / file).string(), render::line_chart_svg(chart));
      svgs.push_back(file);
      md += "\n![" + markdown_text(chart.title) + "](" + file + ")\n";
    }
  }
}

}  // namespace

ReportSummary write_report(const std::string& results, const std::string& dir, const std::string& shown_results) {
  // The folder is checked before the results are read: a file, device or symbolic link loop as -o is refused.
  FolderOutput folder(dir);
  const std::string text = read_file(results);
  Names names;
  ReportSummary summary;
  const std::map<std::string, Kind> by_kind = read_results(text, results, names, summary);
  std::set<std::string> used_files;  // figure names made unique (values `a"b` and `a b` share a slug)
  std::string md = "# Campaign report\n\nFrom " + markdown_text(shown_results.empty() ? results : shown_results) +
                   ": " + std::to_string(summary.lines) +
                   " result lines. Seeds are pooled: every number is a mean over the seeds of its row. `seconds` is "
                   "wall time (a timing field: it depends on the machine and the load).\n";
  std::vector<std::string> svgs;
  for (const auto& [kind, parsed] : by_kind) {
    const std::map<std::string, Values> values = values_of(parsed.lines, names);
    md += kind_table(kind, parsed, values, names);
    draw_kind_figures(kind, parsed.lines, values, names, folder, used_files, svgs, md);
  }
  write_file_atomically((folder.path() / "report.md").string(), md);
  folder.publish("report.md");
  summary.files.push_back("report.md");
  for (auto& s : svgs) summary.files.push_back(std::move(s));
  return summary;
}

}  // namespace mrs::campaign
