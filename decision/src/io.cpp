// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <set>

#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"

namespace mrs::decision {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

/// A field of a CSV line: its trimmed text and the 1-based column of its first character.
struct Field {
  std::string_view text;
  std::size_t column;
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t a = start;
    std::size_t b = end;
    while (a < b && is_blank(line[a])) ++a;
    while (b > a && is_blank(line[b - 1])) --b;
    out.push_back({line.substr(a, b - a), a + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// A field as quoted in a message: at most 24 characters, control characters escaped.
std::string shown(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 24)) {
    const auto byte = static_cast<unsigned char>(c);
    out += byte < 0x20 || byte == 0x7f ? fmt::format("\\x{:02x}", static_cast<unsigned>(byte)) : std::string(1, c);
  }
  if (text.size() > 24) out += "…";
  return out;
}

std::string at(std::size_t line, std::size_t column) { return fmt::format("line {}, column {}", line, column); }

double parse_reading(const Field& field, std::size_t line, const std::string& detector, const std::string& source) {
  std::string_view text = field.text;
  if (text.empty())
    throw InputError(source, at(line, field.column), fmt::format("missing value for detector '{}'", detector));
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range)
    throw InputError(
        source, at(line, field.column),
        fmt::format("number '{}' for detector '{}' is out of the range of a double", shown(field.text), detector));
  if (error != std::errc{} || end != text.data() + text.size())
    throw InputError(source, at(line, field.column),
                     fmt::format("expected a number for detector '{}', found '{}'", detector, shown(field.text)));
  if (std::isnan(value))
    throw InputError(source, at(line, field.column),
                     fmt::format("NaN is not a reading (detector '{}'); leave no gaps in the data", detector));
  if (std::isinf(value))
    throw InputError(source, at(line, field.column),
                     fmt::format("infinity is not a reading (detector '{}')", detector));
  return value;
}

}  // namespace

Readings read_readings_csv(std::string_view text, const std::string& source) {
  Readings out;
  out.source = source;
  // A UTF-8 byte order mark (spreadsheets write one) is accepted, as in the JSON readers.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    throw InputError(source, "line 1, column 1", "expected at most one byte order mark, found a second one");
  std::size_t line_number = 0;
  std::size_t position = 0;
  bool have_header = false;
  while (position < text.size()) {
    const std::size_t newline = text.find('\n', position);
    std::string_view line =
        text.substr(position, newline == std::string_view::npos ? std::string_view::npos : newline - position);
    position = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank lines carry nothing
    const auto fields = split_fields(line);
    if (!have_header) {
      std::set<std::string, std::less<>> seen;
      for (const auto& f : fields) {
        std::string_view name = f.text;
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
          // Blanks at the edges mean nothing inside quotes either (and the writer does not quote).
          name = name.substr(1, name.size() - 2);
          while (!name.empty() && is_blank(name.front())) name.remove_prefix(1);
          while (!name.empty() && is_blank(name.back())) name.remove_suffix(1);
        }
        if (name.empty()) throw InputError(source, at(line_number, f.column), "empty detector name in the header");
        for (const char c : name)
          if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            throw InputError(source, at(line_number, f.column),
                             fmt::format("detector name '{}' holds a control character (byte 0x{:02x})", shown(name),
                                         static_cast<unsigned>(static_cast<unsigned char>(c))));
        if (name.find('"') != std::string_view::npos)
          throw InputError(source, at(line_number, f.column),
                           fmt::format("detector name '{}' has a stray double quote", shown(name)));
        if (!seen.emplace(name).second)
          throw InputError(source, at(line_number, f.column),
                           fmt::format("detector '{}' appears twice in the header", shown(name)));
        out.detectors.emplace_back(name);
      }
      // A header made of numbers is a data row without a header: say so rather than invent names.
      double ignored = 0;
      const auto& first = fields.front().text;
      const auto parsed = std::from_chars(first.data(), first.data() + first.size(), ignored);
      if (parsed.ec == std::errc{} && parsed.ptr == first.data() + first.size())
        throw InputError(source, at(line_number, fields.front().column),
                         fmt::format("expected a header of detector names, found the number '{}'", shown(first)));
      have_header = true;
      continue;
    }
    const std::size_t beta = out.detectors.size();
    if (fields.size() > beta)
      throw InputError(source, at(line_number, fields[beta].column),
                       fmt::format("extra value '{}': the header names {} detector{}", shown(fields[beta].text), beta,
                                   beta == 1 ? "" : "s"));
    if (fields.size() < beta)
      throw InputError(source, at(line_number, line.size() + 1),
                       fmt::format("missing value for detector '{}' (expected {} values, found {})",
                                   out.detectors[fields.size()], beta, fields.size()));
    for (std::size_t k = 0; k < beta; ++k)
      out.values.push_back(parse_reading(fields[k], line_number, out.detectors[k], source));
    out.lines.push_back(line_number);
  }
  if (!have_header)
    throw InputError(source, "line 1", "empty file: expected a header of detector names, then one row per slot");
  if (out.lines.empty())
    throw InputError(source, fmt::format("line {}", line_number + 1),
                     "expected at least one row of readings after the header");
  return out;
}

std::string write_readings_csv(const Readings& readings) {
  std::string out;
  for (std::size_t k = 0; k < readings.detectors.size(); ++k) {
    // A name that reads as a number is quoted, or the header would read back as a data row (found by fuzzing).
    const std::string& name = readings.detectors[k];
    double ignored = 0;
    const auto parsed = std::from_chars(name.data(), name.data() + name.size(), ignored);
    const bool numeric = parsed.ec != std::errc::invalid_argument && parsed.ptr == name.data() + name.size();
    // A first name that begins with a byte order mark is quoted too, or the reader would take the mark for the
    // file's own and drop it (found by fuzzing once the reader accepted a BOM).
    const bool leading_bom = k == 0 && name.rfind("\xEF\xBB\xBF", 0) == 0;
    out += (k ? "," : "") + (numeric || leading_bom ? "\"" + name + "\"" : name);
  }
  out += '\n';
  for (std::size_t t = 0; t < readings.slots(); ++t) {
    const auto row = readings.slot(t);
    for (std::size_t k = 0; k < row.size(); ++k) out += fmt::format("{}{}", k ? "," : "", row[k]);
    out += '\n';
  }
  return out;
}

DecisionConfig read_decision_config(std::string_view text, const std::string& source) {
  const nlohmann::json document = parse_json(text, source);
  const JsonCursor root(document, source);
  root.expect_object({"format", "period", "detectors", "events"});
  if (auto format = root.find("format"); format && format->as_string() != "mrs-decision-1")
    format->fail("expected \"mrs-decision-1\"");
  DecisionConfig config;
  if (auto period = root.find("period")) config.period = static_cast<std::size_t>(period->as_integer(1, 1'000'000'000));

  const JsonCursor detectors = root.at("detectors");
  const std::size_t beta = detectors.expect_array();
  if (beta == 0) detectors.fail("expected at least one detector");
  std::set<std::string> names;
  for (std::size_t k = 0; k < beta; ++k) {
    const JsonCursor d = detectors.at(k);
    d.expect_object({"name", "epsilon", "resolution", "normal", "delta", "bands"});
    DetectorConfig detector;
    const JsonCursor name = d.at("name");
    detector.name = name.as_string();
    if (detector.name.empty()) name.fail("expected a non-empty detector name");
    const bool control = std::any_of(detector.name.begin(), detector.name.end(),
                                     [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
    if (control || detector.name.find_first_of(",\"") != std::string::npos)
      name.fail("a detector name cannot hold a comma, a double quote or a control character (it names a CSV column)");
    if (detector.name.front() == ' ' || detector.name.back() == ' ')
      name.fail("a detector name cannot start or end with a blank (CSV fields are trimmed)");
    if (!names.insert(detector.name).second) name.fail("detector name '" + detector.name + "' appears twice");
    if (auto e = d.find("epsilon")) {
      detector.epsilon = e->as_number();
      if (detector.epsilon < 0) e->fail(fmt::format("expected epsilon >= 0, found {}", detector.epsilon));
    }
    if (auto r = d.find("resolution")) {
      detector.resolution = r->as_number();
      if (detector.resolution <= 0) r->fail(fmt::format("expected a resolution > 0, found {}", detector.resolution));
    }
    const auto normal = d.find("normal");
    const auto delta = d.find("delta");
    const auto bands = d.find("bands");
    if (bands && (normal || delta)) bands->fail("give either \"bands\" or \"normal\" with \"delta\", not both");
    if (bands) {
      bands->expect_array(6);
      for (std::size_t i = 0; i < 6; ++i) detector.bands[i] = bands->at(i).as_number();
      if (auto bad = check_band_edges(detector.bands)) bands->fail(*bad);
    } else {
      if (!normal) d.fail("expected \"bands\" (six increasing edges) or \"normal\": [r_l, r_u] with \"delta\"");
      if (!delta) d.fail("\"normal\" needs a step \"delta\"");
      normal->expect_array(2);
      const double r_l = normal->at(0).as_number();
      const double r_u = normal->at(1).as_number();
      const double step = delta->as_number();
      if (step <= 0) delta->fail(fmt::format("expected a step delta > 0, found {}", step));
      if (!(r_l < r_u)) normal->fail(fmt::format("expected r_l < r_u, found [{}, {}]", r_l, r_u));
      if (auto bad = check_normal_range(r_l, r_u, step)) normal->fail(*bad);
      detector.bands = edges_from_normal_range(r_l, r_u, step);
    }
    config.detectors.push_back(std::move(detector));
  }

  const JsonCursor events = root.at("events");
  const std::size_t gamma = events.expect_array();
  if (gamma == 0) events.fail("expected at least one event");
  for (std::size_t i = 0; i < gamma; ++i) {
    const JsonCursor e = events.at(i);
    e.expect_object({"morphology", "scores"});
    Event event;
    event.morphology = e.at("morphology").as_string();
    if (event.morphology.empty()) e.at("morphology").fail("expected a non-empty morphology name");
    const JsonCursor scores = e.at("scores");
    const std::size_t n = scores.expect_array();
    if (n != beta) scores.fail(fmt::format("expected {} scores (one per detector), found {}", beta, n));
    for (std::size_t k = 0; k < n; ++k)
      event.scores.push_back(static_cast<std::uint8_t>(scores.at(k).as_integer(0, 3)));
    config.events.push_back(std::move(event));
  }
  return config;
}

std::string write_decision_config(const DecisionConfig& config) {
  nlohmann::json j;
  j["format"] = "mrs-decision-1";
  j["period"] = config.period;
  j["detectors"] = nlohmann::json::array();
  for (const auto& d : config.detectors)
    j["detectors"].push_back({{"name", d.name},
                              {"epsilon", d.epsilon},
                              {"resolution", d.resolution},
                              {"bands", std::vector<double>(d.bands.begin(), d.bands.end())}});
  j["events"] = nlohmann::json::array();
  for (const auto& e : config.events) {
    std::vector<int> scores(e.scores.begin(), e.scores.end());
    j["events"].push_back({{"morphology", e.morphology}, {"scores", scores}});
  }
  return j.dump(2) + "\n";
}

}  // namespace mrs::decision
