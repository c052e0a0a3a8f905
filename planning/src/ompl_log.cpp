// SPDX-License-Identifier: BSD-3-Clause
// Reader of OMPL's benchmark log (ompl::tools::Benchmark::saveResultsToStream): a header, "N planners", then per
// planner its name, "K common properties" (key = value lines), "P properties for each run" (names), "R runs"
// (lines of "v1; v2; ...; "), optional progress data, and a "." line.
#include <algorithm>
#include <sstream>

#include "mrs/core/error.hpp"
#include "mrs/planning/ompl_benchmark.hpp"

namespace mrs::planning {
namespace {

class Lines {
 public:
  Lines(std::string_view text, std::string source) : source_(std::move(source)) {
    std::string line;
    std::istringstream in{std::string(text)};
    while (std::getline(in, line)) lines_.push_back(line);
  }
  [[nodiscard]] bool done() const { return next_ >= lines_.size(); }
  std::string take(const std::string& expected) {
    if (done()) fail("expected " + expected + ", found the end of the log");
    return lines_[next_++];
  }
  // A line "<count> <suffix>".
  std::size_t count(const std::string& suffix) {
    const std::string line = take("\"N " + suffix + "\"");
    std::size_t used = 0;
    std::size_t value = 0;
    try {
      value = std::stoul(line, &used);
    } catch (const std::exception&) {
      fail("expected \"N " + suffix + "\", found \"" + line + "\"", next_ - 1);
    }
    if (line.substr(used) != " " + suffix) fail("expected \"N " + suffix + "\", found \"" + line + "\"", next_ - 1);
    return value;
  }
  [[noreturn]] void fail(const std::string& message, std::size_t line) const {
    throw InputError(source_, "line " + std::to_string(line + 1), message);
  }
  [[noreturn]] void fail(const std::string& message) const { fail(message, next_); }
  [[nodiscard]] std::size_t position() const { return next_; }
  void skip_to(const std::string& suffix) {
    while (!done()) {
      const std::string& l = lines_[next_];
      if (l.size() >= suffix.size() && l.compare(l.size() - suffix.size(), suffix.size(), suffix) == 0 && !l.empty() &&
          std::isdigit(static_cast<unsigned char>(l.front())) != 0) {
        return;
      }
      ++next_;
    }
  }

 private:
  std::string source_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

std::vector<std::string> split_run(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const std::size_t j = line.find(';', i);
    if (j == std::string::npos) break;
    std::string v = line.substr(i, j - i);
    v.erase(0, v.find_first_not_of(' '));
    out.push_back(v);
    i = j + 1;
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

}  // namespace

double OmplPlannerRuns::success_rate() const {
  if (solved.empty()) return 0.0;
  return static_cast<double>(std::count(solved.begin(), solved.end(), true)) / static_cast<double>(solved.size());
}

double OmplPlannerRuns::checked_rate() const {
  if (solved.empty()) return 0.0;
  std::size_t ok = 0;
  for (std::size_t i = 0; i < solved.size(); ++i)
    ok += solved[i] && (checked.size() != solved.size() || checked[i]) ? 1 : 0;
  return static_cast<double>(ok) / static_cast<double>(solved.size());
}

double OmplPlannerRuns::median_time() const { return median(times); }

std::vector<OmplPlannerRuns> read_ompl_benchmark_log(std::string_view text, const std::string& source) {
  Lines lines(text, source);
  // The header holds free text (setup information between <<<| and |>>>); the planner count ends it.
  lines.skip_to(" planners");
  const std::size_t planners = lines.count("planners");
  std::vector<OmplPlannerRuns> out;
  for (std::size_t p = 0; p < planners; ++p) {
    OmplPlannerRuns r;
    r.planner = lines.take("a planner name");
    const std::size_t common = lines.count("common properties");
    for (std::size_t k = 0; k < common; ++k) (void)lines.take("a common property");
    const std::size_t props = lines.count("properties for each run");
    std::vector<std::string> names;
    for (std::size_t k = 0; k < props; ++k) names.push_back(lines.take("a property name"));
    const auto column = [&](const std::string& name) {
      const auto it = std::find(names.begin(), names.end(), name);
      return it == names.end() ? std::string::npos : static_cast<std::size_t>(it - names.begin());
    };
    const std::size_t time_col = column("time REAL");
    const std::size_t solved_col = column("solved BOOLEAN");
    std::size_t moves_col = column("moves INTEGER");
    if (moves_col == std::string::npos) moves_col = column("solution segments INTEGER");
    const std::size_t checked_col = column("checked BOOLEAN");
    const std::size_t bound_col = column("bound INTEGER");
    if (time_col == std::string::npos || solved_col == std::string::npos) {
      lines.fail("expected the run properties \"time REAL\" and \"solved BOOLEAN\"");
    }
    const std::size_t runs = lines.count("runs");
    for (std::size_t k = 0; k < runs; ++k) {
      const std::size_t at = lines.position();
      const std::vector<std::string> values = split_run(lines.take("a run"));
      if (values.size() != names.size()) {
        lines.fail("expected " + std::to_string(names.size()) + " values, found " + std::to_string(values.size()), at);
      }
      try {
        r.times.push_back(std::stod(values[time_col]));
        const bool solved = values[solved_col] == "1" || values[solved_col] == "true";
        r.solved.push_back(solved);
        if (solved && moves_col != std::string::npos && !values[moves_col].empty()) {
          r.moves.push_back(std::stod(values[moves_col]));
        }
        if (checked_col != std::string::npos)
          r.checked.push_back(values[checked_col] == "1" || values[checked_col] == "true");
        if (bound_col != std::string::npos && !values[bound_col].empty()) r.bound = std::stod(values[bound_col]);
      } catch (const std::exception&) {
        lines.fail("expected numbers in the time and moves columns", at);
      }
    }
    // Optional progress data, then the closing ".".
    for (std::string line = lines.take("\".\""); line != "."; line = lines.take("\".\"")) {
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace mrs::planning
