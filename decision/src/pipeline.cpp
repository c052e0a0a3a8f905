#include "mrs/decision/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"

namespace mrs::decision {
namespace {

// Algorithm 2's answers are tabulated per magnitude code Σ |s_k|·4^k when the table stays small.
constexpr std::size_t kMaxTabulatedDetectors = 8;

std::string detector_list(const DecisionConfig& config) {
  std::string out;
  for (const auto& d : config.detectors) out += (out.empty() ? "" : ", ") + d.name;
  return out;
}

}  // namespace

std::optional<std::string> check_config(const DecisionConfig& config) {
  if (config.detectors.empty()) return "expected at least one detector";
  if (config.period < 1) return "expected a period of at least one slot";
  std::set<std::string> names;
  for (std::size_t k = 0; k < config.detectors.size(); ++k) {
    const auto& d = config.detectors[k];
    if (d.name.empty()) return fmt::format("detector {} has an empty name", k);
    if (!names.insert(d.name).second) return fmt::format("detector name '{}' appears twice", d.name);
    if (!std::isfinite(d.epsilon) || d.epsilon < 0)
      return fmt::format("detector '{}': expected epsilon >= 0, found {}", d.name, d.epsilon);
    if (!std::isfinite(d.resolution) || d.resolution <= 0)
      return fmt::format("detector '{}': expected a resolution > 0, found {}", d.name, d.resolution);
    if (auto bad = check_band_edges(d.bands)) return fmt::format("detector '{}': {}", d.name, *bad);
  }
  return check_events(config.events, config.detectors.size());
}

ScoreTable score_table(const DecisionConfig& config) {
  std::vector<BandEdges> edges;
  for (const auto& d : config.detectors) edges.push_back(d.bands);
  return ScoreTable(std::move(edges));
}

namespace {
DecisionConfig validated(DecisionConfig config) {
  MRS_ASSERT(!check_config(config), "SensingPipeline needs a valid config");
  return config;
}

std::vector<double> epsilons(const DecisionConfig& config) {
  std::vector<double> out;
  for (const auto& d : config.detectors) out.push_back(d.epsilon);
  return out;
}
}  // namespace

SensingPipeline::SensingPipeline(DecisionConfig config)
    : config_(validated(std::move(config))),
      table_(score_table(config_)),
      reducer_(epsilons(config_)) {
  const std::size_t beta = config_.detectors.size();
  for (const auto& d : config_.detectors) {
    epsilon_.push_back(widened_epsilon(d.epsilon));
    resolution_.push_back(d.resolution);
  }
  lec_previous_.assign(beta, 0);
  deadband_last_.assign(beta, 0);
  deadband_kept_.assign(beta, 0);
  pmc_min_.assign(beta, 0);
  pmc_max_.assign(beta, 0);
  pmc_segments_.assign(beta, 0);
  event_votes_.assign(config_.events.size(), 0);
  signed_scores_.assign(beta, {});
  scratch_.resize(beta);
  if (beta <= kMaxTabulatedDetectors && config_.events.size() <= 255) {
    nearest_.resize(std::size_t{1} << (2 * beta));
    std::vector<Score> scores(beta);
    for (std::size_t code = 0; code < nearest_.size(); ++code) {
      for (std::size_t k = 0; k < beta; ++k) scores[k] = Score{static_cast<std::int8_t>((code >> (2 * k)) & 3U)};
      nearest_[code] = static_cast<std::uint8_t>(decide_event(scores, config_.events).event);
    }
  }
  // One period never stores more than τ vectors: reserve that once, so a stream allocates nothing later.
  reducer_.reserve(config_.period);
}

std::optional<PeriodReport> SensingPipeline::push(std::span<const double> reading) {
  const std::size_t beta = config_.detectors.size();
  MRS_ASSERT(reading.size() == beta, "one reading per detector");
  reducer_.push(reading);
  const bool first = in_period_ == 0;
  std::size_t code = 0;
  for (std::size_t k = 0; k < beta; ++k) {
    const double x = reading[k];
    const Score s = table_.score(k, x);
    ++signed_scores_[k][static_cast<std::size_t>(s.value + 3)];
    if (nearest_.empty()) scratch_[k] = s;
    else code |= static_cast<std::size_t>(s.magnitude()) << (2 * k);
    // LEC: residual against the previous sample of this detector (0 at the start of a period).
    const std::int64_t q = lec_quantise(x, resolution_[k]);
    lec_bits_ += lec_residual_bits(q - (first ? 0 : lec_previous_[k]));
    lec_previous_[k] = q;
    // Deadband: keep when the change since the last kept value exceeds ε.
    if (first || !(std::abs(x - deadband_last_[k]) <= epsilon_[k])) {
      ++deadband_kept_[k];
      deadband_last_[k] = x;
    }
    // PMC-MR: extend the segment while max − min stays within 2ε.
    const double lo = std::min(pmc_min_[k], x);
    const double hi = std::max(pmc_max_[k], x);
    if (!first && hi - lo <= 2 * epsilon_[k]) {
      pmc_min_[k] = lo;
      pmc_max_[k] = hi;
    } else {
      ++pmc_segments_[k];
      pmc_min_[k] = pmc_max_[k] = x;
    }
  }
  ++event_votes_[nearest_.empty() ? decide_event(scratch_, config_.events).event : nearest_[code]];
  ++in_period_;
  ++slot_;
  peak_stored_ = std::max(peak_stored_, reducer_.stored());
  if (in_period_ == config_.period) return close_period();
  return std::nullopt;
}

std::optional<PeriodReport> SensingPipeline::finish() {
  if (in_period_ == 0) return std::nullopt;
  return close_period();
}

PeriodReport SensingPipeline::close_period() {
  const std::size_t beta = config_.detectors.size();
  PeriodReport r;
  r.index = period_index_++;
  r.first_slot = slot_ - in_period_;
  r.readings = in_period_;
  r.stored = reducer_.stored();
  r.deadband_kept = deadband_kept_;
  r.pmc_segments = pmc_segments_;
  const std::uint64_t value_bits = kValueBits + index_bits(config_.period);
  r.bits.raw = std::uint64_t{in_period_} * beta * kValueBits;
  r.bits.thesis = std::uint64_t{r.stored} * (beta * kValueBits + weight_bits(config_.period));
  r.bits.lec = lec_bits_;
  for (std::size_t k = 0; k < beta; ++k) {
    r.bits.deadband += deadband_kept_[k] * value_bits;
    r.bits.pmc_mr += pmc_segments_[k] * value_bits;
  }
  std::vector<ScoreCounts> counts(beta);
  count_scores(reducer_, table_, counts);
  r.memberships = memberships(counts);
  r.decision = decide_periodic(r.memberships, config_.events);
  r.event_votes = event_votes_;
  r.signed_scores = signed_scores_;

  reducer_.clear();
  in_period_ = 0;
  lec_bits_ = 0;
  std::fill(deadband_kept_.begin(), deadband_kept_.end(), 0);
  std::fill(pmc_segments_.begin(), pmc_segments_.end(), 0);
  std::fill(event_votes_.begin(), event_votes_.end(), 0);
  std::fill(signed_scores_.begin(), signed_scores_.end(), std::array<std::uint64_t, 7>{});
  return r;
}

Readings align_to_config(const Readings& readings, const DecisionConfig& config) {
  const std::size_t beta = config.detectors.size();
  std::vector<std::size_t> column(beta);
  for (const auto& name : readings.detectors) {
    const bool known = std::any_of(config.detectors.begin(), config.detectors.end(),
                                   [&](const DetectorConfig& d) { return d.name == name; });
    if (!known)
      throw InputError(readings.source, "line 1",
                       fmt::format("column '{}' names no detector of the config (expected {})", name,
                                   detector_list(config)));
  }
  for (std::size_t k = 0; k < beta; ++k) {
    const auto it = std::find(readings.detectors.begin(), readings.detectors.end(), config.detectors[k].name);
    if (it == readings.detectors.end())
      throw InputError(readings.source, "line 1",
                       fmt::format("missing column '{}' (the config's detectors are {})", config.detectors[k].name,
                                   detector_list(config)));
    column[k] = static_cast<std::size_t>(it - readings.detectors.begin());
  }
  Readings out;
  out.source = readings.source;
  out.lines = readings.lines;
  for (const auto& d : config.detectors) out.detectors.push_back(d.name);
  out.values.reserve(readings.values.size());
  for (std::size_t t = 0; t < readings.slots(); ++t) {
    const auto row = readings.slot(t);
    for (std::size_t k = 0; k < beta; ++k) out.values.push_back(row[column[k]]);
  }
  return out;
}

std::vector<PeriodReport> run_pipeline(const Readings& readings, const DecisionConfig& config) {
  if (auto bad = check_config(config)) throw InputError(readings.source, "config", *bad);
  const std::size_t beta = config.detectors.size();
  if (readings.detectors.size() != beta)
    throw InputError(readings.source, "line 1",
                     fmt::format("expected {} columns ({}), found {}", beta, detector_list(config),
                                 readings.detectors.size()));
  for (std::size_t t = 0; t < readings.slots(); ++t) {
    const auto row = readings.slot(t);
    for (std::size_t k = 0; k < beta; ++k) {
      if (lec_fits(row[k], config.detectors[k].resolution)) continue;
      const std::string where = t < readings.lines.size() ? fmt::format("line {}", readings.lines[t])
                                                         : fmt::format("slot {}", t);
      throw InputError(readings.source, where,
                       fmt::format("reading {} of detector '{}' is not a finite number within ±2^52 steps of its "
                                   "resolution {}",
                                   row[k], config.detectors[k].name, config.detectors[k].resolution));
    }
  }
  SensingPipeline pipeline(config);
  std::vector<PeriodReport> out;
  for (std::size_t t = 0; t < readings.slots(); ++t)
    if (auto report = pipeline.push(readings.slot(t))) out.push_back(std::move(*report));
  if (auto report = pipeline.finish()) out.push_back(std::move(*report));
  return out;
}

}  // namespace mrs::decision
