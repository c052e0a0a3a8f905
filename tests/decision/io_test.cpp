// SPDX-License-Identifier: BSD-3-Clause
// Readings CSV and decision config JSON: every bad-input case gets one message with its position, and good input
// round-trips (docs/design/invariants.md: parse(print(x)) = x).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mrs/decision/scenario.hpp"

namespace mrs::decision {
namespace {

// "d0", "d1", ...: appended, because GCC 12 warns on "d" + std::to_string(k) (-Wrestrict, a false positive).
std::string numbered(const char* prefix, std::size_t k) {
  std::string out = prefix;
  out += std::to_string(k);
  return out;
}

// The InputError message of reading `text`, or "" if it parsed.
std::string csv_error(const std::string& text) {
  try {
    (void)read_readings_csv(text, "r.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string config_error(const std::string& text) {
  try {
    (void)read_decision_config(text, "c.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadingsCsv, ReadsAHeaderOfNamesAndOneRowPerSlot) {
  const Readings r = read_readings_csv("temperature, humidity\r\n20.5,33\n\n 21 , 34.25 \n", "r.csv");
  EXPECT_EQ(r.detectors, (std::vector<std::string>{"temperature", "humidity"}));
  EXPECT_EQ(r.values, (std::vector<double>{20.5, 33, 21, 34.25}));
  EXPECT_EQ(r.lines, (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(r.slots(), 2U);
}

TEST(ReadingsCsv, QuotedHeaderNamesAndPlusSignsAreAccepted) {
  const Readings r = read_readings_csv("\"a \",b\n+1,-2e1\n", "r.csv");
  EXPECT_EQ(r.detectors, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.values, (std::vector<double>{1, -20}));
}

TEST(ReadingsCsv, EveryBadInputNamesItsLineAndColumn) {
  EXPECT_EQ(csv_error(""), "r.csv: line 1: empty file: expected a header of detector names, then one row per slot");
  EXPECT_EQ(csv_error("\n  \n"),
            "r.csv: line 1: empty file: expected a header of detector names, then one row per slot");
  EXPECT_EQ(csv_error("a,b\n"), "r.csv: line 2: expected at least one row of readings after the header");
  EXPECT_EQ(csv_error("a,b\n1\n"),
            "r.csv: line 2, column 2: missing value for detector 'b' (expected 2 values, found 1)");
  EXPECT_EQ(csv_error("a,b\n1,2,3\n"), "r.csv: line 2, column 5: extra value '3': the header names 2 detectors");
  EXPECT_EQ(csv_error("a,b\n1,x\n"), "r.csv: line 2, column 3: expected a number for detector 'b', found 'x'");
  EXPECT_EQ(csv_error("a,b\n1,2x\n"), "r.csv: line 2, column 3: expected a number for detector 'b', found '2x'");
  EXPECT_EQ(csv_error("a,b\n1,\n"), "r.csv: line 2, column 3: missing value for detector 'b'");
  EXPECT_EQ(csv_error("a,b\n1,2\nnan,1\n"),
            "r.csv: line 3, column 1: NaN is not a reading (detector 'a'); leave no gaps in the data");
  EXPECT_EQ(csv_error("a\ninf\n"), "r.csv: line 2, column 1: infinity is not a reading (detector 'a')");
  EXPECT_EQ(csv_error("a\n1e999\n"),
            "r.csv: line 2, column 1: number '1e999' for detector 'a' is out of the range of a double");
  EXPECT_EQ(csv_error("a,,c\n1,2,3\n"), "r.csv: line 1, column 3: empty detector name in the header");
  EXPECT_EQ(csv_error("a,a\n1,2\n"), "r.csv: line 1, column 3: detector 'a' appears twice in the header");
  EXPECT_EQ(csv_error("1,2\n1,2\n"),
            "r.csv: line 1, column 1: expected a header of detector names, found the number '1'");
  EXPECT_EQ(csv_error("a\"b\n1\n"), "r.csv: line 1, column 1: detector name 'a\"b' has a stray double quote");
  EXPECT_EQ(csv_error("a\rb\n1\n"),
            "r.csv: line 1, column 1: detector name 'a\\x0db' holds a control character (byte 0x0d)");
}

RC_GTEST_PROP(ReadingsCsvProperty, WrittenReadingsReadBackEqual, ()) {
  const auto beta = *rc::gen::inRange<std::size_t>(1, 5);
  const auto slots = *rc::gen::inRange<std::size_t>(1, 40);
  Readings r;
  r.source = "x.csv";
  for (std::size_t k = 0; k < beta; ++k) r.detectors.push_back(numbered("d", k));
  r.values = *rc::gen::container<std::vector<double>>(
      beta * slots, rc::gen::suchThat(rc::gen::arbitrary<double>(), [](double x) { return std::isfinite(x); }));
  for (std::size_t t = 0; t < slots; ++t) r.lines.push_back(t + 2);
  RC_ASSERT(read_readings_csv(write_readings_csv(r), "x.csv") == r);
}

const char* const kGoodConfig = R"({
  "format": "mrs-decision-1", "period": 50,
  "detectors": [
    {"name": "temperature", "epsilon": 0.2, "resolution": 0.1, "normal": [19.6, 21.2], "delta": 1.6},
    {"name": "salinity", "bands": [34.1, 34.3, 34.5, 34.6, 34.8, 34.9]}
  ],
  "events": [{"morphology": "boat", "scores": [1, 1]}, {"morphology": "wheel", "scores": [0, 3]}]
})";

TEST(DecisionConfigJson, ReadsThresholdsTablesAndEvents) {
  const DecisionConfig c = read_decision_config(kGoodConfig, "c.json");
  EXPECT_EQ(c.period, 50U);
  ASSERT_EQ(c.detectors.size(), 2U);
  EXPECT_EQ(c.detectors[0].epsilon, 0.2);
  EXPECT_EQ(c.detectors[0].resolution, 0.1);
  EXPECT_EQ(c.detectors[0].bands, edges_from_normal_range(19.6, 21.2, 1.6));
  EXPECT_EQ(c.detectors[1].epsilon, 0.5);      // default
  EXPECT_EQ(c.detectors[1].resolution, 0.01);  // default
  EXPECT_EQ(c.detectors[1].bands, fig_3_3_score_table().edges(2));
  ASSERT_EQ(c.events.size(), 2U);
  EXPECT_EQ(c.events[1], (Event{"wheel", {0, 3}}));
  EXPECT_FALSE(check_config(c));
}

TEST(DecisionConfigJson, WrittenConfigsReadBackEqual) {
  for (double eps : kThesisEpsilons) {
    const DecisionConfig c = thesis_config(eps);
    EXPECT_EQ(read_decision_config(write_decision_config(c), "c.json"), c);
  }
  const DecisionConfig c = read_decision_config(kGoodConfig, "c.json");
  EXPECT_EQ(read_decision_config(write_decision_config(c), "c.json"), c);
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGoodConfig;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(DecisionConfigJson, EveryBadInputNamesItsJsonPath) {
  EXPECT_EQ(config_error(""),
            "c.json: line 1, column 1: malformed JSON: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(config_error(with("\"delta\": 1.6", "\"delta\": 0")),
            "c.json: detectors[0].delta: expected a step delta > 0, found 0");
  EXPECT_EQ(config_error(with("\"delta\": 1.6", "\"delta\": -2")),
            "c.json: detectors[0].delta: expected a step delta > 0, found -2");
  EXPECT_EQ(config_error(with("[19.6, 21.2]", "[21.2, 19.6]")),
            "c.json: detectors[0].normal: expected r_l < r_u, found [21.2, 19.6]");
  EXPECT_EQ(config_error(with("34.3, 34.5", "34.5, 34.3")),
            "c.json: detectors[1].bands: band edges must increase strictly: edge 2 (34.3) is not above edge 1 (34.5)");
  EXPECT_EQ(config_error(with("[34.1, 34.3, 34.5, 34.6, 34.8, 34.9]", "[34.1, 34.3]")),
            "c.json: detectors[1].bands: expected an array of 6 elements, found 2");
  EXPECT_EQ(config_error(with("\"scores\": [0, 3]", "\"scores\": [0]")),
            "c.json: events[1].scores: expected 2 scores (one per detector), found 1");
  EXPECT_EQ(config_error(with("\"scores\": [0, 3]", "\"scores\": [0, 4]")),
            "c.json: events[1].scores[1]: expected an integer from 0 to 3");
  EXPECT_EQ(config_error(with("\"epsilon\": 0.2", "\"epsilon\": -0.2")),
            "c.json: detectors[0].epsilon: expected epsilon >= 0, found -0.2");
  EXPECT_EQ(config_error(with("\"resolution\": 0.1", "\"resolution\": 0")),
            "c.json: detectors[0].resolution: expected a resolution > 0, found 0");
  EXPECT_EQ(config_error(with("\"period\": 50", "\"period\": 0")),
            "c.json: period: expected an integer from 1 to 1000000000, found 0");
  EXPECT_EQ(config_error(with("\"name\": \"salinity\"", "\"name\": \"temperature\"")),
            "c.json: detectors[1].name: detector name 'temperature' appears twice");
  EXPECT_EQ(config_error(with("\"name\": \"salinity\", ", "")), "c.json: detectors[1]: missing required key \"name\"");
  EXPECT_EQ(config_error(with("\"name\": \"salinity\", ", "\"name\": \"salinity\", \"delta\": 1, ")),
            "c.json: detectors[1].bands: give either \"bands\" or \"normal\" with \"delta\", not both");
  EXPECT_EQ(config_error(with(", \"delta\": 1.6", "")), "c.json: detectors[0]: \"normal\" needs a step \"delta\"");
  EXPECT_EQ(config_error(with("\"events\": [", "\"colour\": 1, \"events\": [")),
            "c.json: colour: unknown key \"colour\" (expected one of: format, period, detectors, events)");
  EXPECT_EQ(config_error(with("\"mrs-decision-1\"", "\"mrs-design-1\"")),
            "c.json: format: expected \"mrs-decision-1\"");
  EXPECT_EQ(
      config_error(with(
          "[{\"morphology\": \"boat\", \"scores\": [1, 1]}, {\"morphology\": \"wheel\", \"scores\": [0, 3]}]", "[]")),
      "c.json: events: expected at least one event");
  EXPECT_EQ(config_error(with("\"epsilon\": 0.2", "\"epsilon\": \"small\"")),
            "c.json: detectors[0].epsilon: expected a number, found a string");
}

TEST(AlignToConfig, ReordersColumnsAndRejectsMissingOrExtraOnes) {
  const DecisionConfig c = thesis_config(0.5);
  const Readings r = read_readings_csv("salinity,temperature,humidity\n34.5,20,33\n", "r.csv");
  const Readings a = align_to_config(r, c);
  EXPECT_EQ(a.detectors, (std::vector<std::string>{"temperature", "salinity", "humidity"}));  // §3.6's order
  EXPECT_EQ(a.values, (std::vector<double>{20, 34.5, 33}));
  try {
    (void)align_to_config(read_readings_csv("temperature,humidity\n1,2\n", "r.csv"), c);
    FAIL() << "a missing column must be an input error";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "r.csv: line 1: missing column 'salinity' (the config's detectors are temperature, salinity, humidity)");
  }
  try {
    (void)align_to_config(read_readings_csv("temperature,humidity,salinity,wind\n1,2,3,4\n", "r.csv"), c);
    FAIL() << "an extra column must be an input error";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "r.csv: line 1: column 'wind' names no detector of the config (expected temperature, salinity, humidity)");
  }
}

TEST(RunPipeline, RejectsAReadingBeyondLecRangeBeforeReportingAnything) {
  const DecisionConfig c = thesis_config(0.5);
  const Readings r = read_readings_csv("temperature,humidity,salinity\n20,33,34.5\n1e300,33,34.5\n", "r.csv");
  try {
    (void)run_pipeline(r, c);
    FAIL() << "a reading too large to quantise must be an input error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.position(), "line 3");
  }
}

}  // namespace
}  // namespace mrs::decision
