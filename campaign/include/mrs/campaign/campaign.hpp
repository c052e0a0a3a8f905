// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Campaign files (format `mrs-campaign-1`, docs/design/campaigns.md) and their expansion into independent jobs with
/// stable ids.
///
///   { "format": "mrs-campaign-1", "name": "ci-small", "kind": "embed",
///     "params": {"sub": "contraction", "super": "polycube-tree"},              // fixed values (optional)
///     "grid": {"sub_modules": [10, 20], "super_modules": {"from": 40, "to": 80, "step": 40},
///              "algorithm": ["set", "fset"], "seed": {"from": 1, "to": 3}},    // an object, or a list of them
///     "require": [["sub_modules", "<=", "super_modules"]] }                    // optional filters
///
/// Every grid is a Cartesian product of its axes; a list of grids is the union of their products. A job's
/// parameters are `params` overlaid with one grid point. Every key, type and name is checked against the job
/// kind's parameter table (job_parameters()); an error throws mrs::InputError naming the file, the JSON path
/// (`grid[1].algorithm[2]`) and what was expected, so the tool exits 2.

#include <array>
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/core/name_table.hpp"

namespace mrs::campaign {

/// The job kinds a campaign can run; kJobKinds names and describes each one.
enum class JobKind { embed, plan, cluster, decide, mission, oracle_embed, oracle_plan };

/// Every job kind with its name (the campaign file's "kind", result lines, ids) and what it runs. To add a kind,
/// add its enumerator, a row here, its parameter table (job_parameters) and its runner (run_job).
inline constexpr auto kJobKinds = std::to_array<NameRow<JobKind>>({
    {JobKind::embed, "embed", "embedding::decide on a design pair, the witness checked again"},
    {JobKind::plan, "plan", "planning::plan between two configurations, the plan checked"},
    {JobKind::cluster, "cluster", "RUN, VP and centralised clustering on the planned Roombots sequence"},
    {JobKind::decide, "decide", "the decision pipeline on a generated sensing stream"},
    {JobKind::mission, "mission", "a built-in mission of the system controller"},
    {JobKind::oracle_embed, "oracle-embed", "embedding::decide against the brute-force oracle on random small pairs"},
    {JobKind::oracle_plan, "oracle-plan", "planning::plan against the checker and the breadth-first optimum"},
});

/// A kind's name in kJobKinds, and back (nullopt for a name without a row).
[[nodiscard]] std::string to_string(JobKind kind);
[[nodiscard]] std::optional<JobKind> job_kind_from_string(std::string_view name);

/// The type of one parameter's values.
enum class ParamType {
  integer,  ///< a whole number (ranges allowed)
  number,   ///< a finite number (ranges allowed)
  text,     ///< a string, optionally one of `choices`
  boolean,
  design,  ///< a catalogue or generator kind (string), "contraction" where allowed, or {"file": "path"}
};

/// One parameter a job kind accepts.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::integer;
  nlohmann::json default_value;      ///< null: required (or, for `time_limit`, none)
  std::vector<std::string> choices;  ///< text only: the allowed values (empty: any)
  double min = 0;                    ///< integer / number: smallest value
  double max = 1e18;                 ///< integer / number: largest value
  std::string help;                  ///< one line for the README and error messages
};

/// The parameter table of a job kind, in a fixed order.
[[nodiscard]] const std::vector<ParamSpec>& job_parameters(JobKind kind);

/// One job: its stable id and its parameters (given ones only; defaults are filled in when it runs).
struct Job {
  /// `KIND:k1=v1,k2=v2,...` over the given parameters sorted by name: the same job has the same id in every
  /// expansion, whatever other values the grid holds, so `--resume` survives grid edits.
  std::string id;
  nlohmann::json params;  ///< object: the given parameters (design files resolved against the campaign's folder)
  double weight = 1;      ///< a size estimate (product of the size parameters) used to start big jobs first
};

namespace innards {
struct Expansion;  // the campaign's fixed values, grid axes and kept grid points (campaign.cpp)
}  // namespace innards

/// The jobs of a campaign, built one at a time when asked for (10^6 jobs held as values took 1 GB; this list holds the
/// grid axes and 8 bytes per job). Reads like a std::vector<Job> that returns its elements by value: `jobs[i]` builds
/// job i, O(parameters). Copies share the expansion.
class JobList {
 public:
  class Iterator {
   public:
    using value_type = Job;
    using difference_type = std::ptrdiff_t;
    Iterator() = default;
    Iterator(const JobList* list, std::size_t index) : list_(list), index_(index) {}
    Job operator*() const { return (*list_)[index_]; }
    Iterator& operator++() {
      ++index_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator before = *this;
      ++index_;
      return before;
    }
    bool operator==(const Iterator& other) const { return index_ == other.index_; }

   private:
    const JobList* list_ = nullptr;
    std::size_t index_ = 0;
  };

  JobList() = default;
  explicit JobList(std::shared_ptr<const innards::Expansion> expansion);
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] bool empty() const { return size() == 0; }
  /// Job `i` in expansion order. Precondition: i < size().
  [[nodiscard]] Job operator[](std::size_t i) const;
  /// Job `i`; throws std::out_of_range when i >= size().
  [[nodiscard]] Job at(std::size_t i) const;
  [[nodiscard]] Job front() const { return (*this)[0]; }
  [[nodiscard]] Job back() const { return (*this)[size() - 1]; }
  [[nodiscard]] Iterator begin() const { return {this, 0}; }
  [[nodiscard]] Iterator end() const { return {this, size()}; }

 private:
  std::shared_ptr<const innards::Expansion> expansion_;
};

/// A parsed campaign.
struct Campaign {
  std::string source;  ///< file name as given (for messages)
  std::string name;
  JobKind kind = JobKind::embed;
  JobList jobs;  ///< in expansion order (grids in order; within a grid, axes by name, last fastest)
};

/// The current format string.
inline constexpr std::string_view kCampaignFormat = "mrs-campaign-1";

/// Parses campaign text. `base_dir` resolves relative design file paths. Throws mrs::InputError (`source`, JSON
/// path, expected) for: syntax errors, a missing or wrong format, unknown keys, an unknown kind or parameter,
/// values of the wrong type or out of range, an empty axis, an empty range or a step <= 0, a parameter both
/// fixed and on a grid axis, a required parameter missing, two jobs with the same id, a bad `require` rule, and
/// more than 10^6 jobs or values on one axis (counted before they are built). O(jobs · parameters) time; memory
/// O(axis values + jobs) words: the jobs themselves are built when asked for (JobList).
[[nodiscard]] Campaign parse_campaign(std::string_view text, const std::string& source,
                                      const std::string& base_dir = ".");
/// Reads and parses a campaign file (relative design files resolve against its folder).
[[nodiscard]] Campaign read_campaign(const std::string& path);

/// The value of parameter `name` of a job, or the kind's default. Precondition: `name` is in the table.
[[nodiscard]] nlohmann::json param(const Job& job, JobKind kind, std::string_view name);

}  // namespace mrs::campaign
