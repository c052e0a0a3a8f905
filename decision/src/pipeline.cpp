// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/pipeline.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <type_traits>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"

namespace mrs::decision {
namespace {

// c ? a : b without a branch: the deadband and PMC-MR decisions follow noisy data, where a branch would be
// mispredicted often, and baseline x86-64 has no blend instruction the compiler could use on its own.
double select(bool c, double a, double b) {
  const std::uint64_t mask = std::uint64_t{0} - std::uint64_t{c};
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) | (std::bit_cast<std::uint64_t>(b) & ~mask));
}

// LEC bits (prefix + index) by group, and the group of a residual without a branch on zero.
constexpr std::array<std::uint8_t, 65> kLecBitsByGroup = [] {
  std::array<std::uint8_t, 65> bits{};
  for (unsigned n = 0; n <= 64; ++n) bits[n] = static_cast<std::uint8_t>(lec_prefix_length(n) + n);
  return bits;
}();

unsigned group_of(std::int64_t residual) {
  const auto m = static_cast<std::uint64_t>(residual < 0 ? -residual : residual);
  return static_cast<unsigned>(63 - std::countl_zero(m | 1U)) + (m != 0 ? 1U : 0U);
}

// Algorithm 2's answers are tabulated per magnitude code Σ |s_k|·4^k when the table stays small.
constexpr std::size_t kMaxTabulatedDetectors = 8;

// What is sized by the period τ is sized by it only up to these bounds, so that a period far longer than the
// stream (τ up to 10^9 is accepted) costs memory by the readings, not by τ: the slots of one pass of process()
// (their magnitude codes are scratch), and the stored vectors reserved up front (beyond them the reducer grows
// with the readings, at most doubling).
constexpr std::size_t kChunkSlots = 4096;
constexpr std::size_t kReservedVectors = std::size_t{1} << 16;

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

SensingPipeline::SensingPipeline(DecisionConfig config, bool baselines)
    : config_(validated(std::move(config))),
      baselines_(baselines),
      table_(score_table(config_)),
      reducer_(epsilons(config_)) {
  const std::size_t beta = config_.detectors.size();
  for (const auto& d : config_.detectors) {
    epsilon_.push_back(widened_epsilon(d.epsilon));
    resolution_.push_back(d.resolution);
  }
  lec_previous_.assign(beta, 0);
  deadband_last_.assign(beta, NAN);
  deadband_kept_.assign(beta, 0);
  pmc_min_.assign(beta, NAN);
  pmc_max_.assign(beta, NAN);
  pmc_segments_.assign(beta, 0);
  event_votes_.assign(config_.events.size(), 0);
  reached_.assign(beta, {});
  scratch_.resize(beta);
  if (beta <= kMaxTabulatedDetectors && config_.events.size() <= 255) {
    nearest_.resize(std::size_t{1} << (2 * beta));
    std::vector<Score> scores(beta);
    for (std::size_t code = 0; code < nearest_.size(); ++code) {
      for (std::size_t k = 0; k < beta; ++k) scores[k] = Score{static_cast<std::int8_t>((code >> (2 * k)) & 3U)};
      nearest_[code] = static_cast<std::uint8_t>(decide_event(scores, config_.events).event);
    }
  }
  // One period never stores more than τ vectors: reserve that once (up to kReservedVectors), so a stream with
  // periods of normal length allocates nothing later.
  reducer_.reserve(std::min(config_.period, kReservedVectors));
  if (!nearest_.empty()) codes_.resize(std::min(config_.period, kChunkSlots));
}

std::optional<PeriodReport> SensingPipeline::push(std::span<const double> reading) {
  MRS_ASSERT(reading.size() == config_.detectors.size(), "one reading per detector");
  process(reading.data(), 1);
  if (in_period_ == config_.period) return close_period();
  return std::nullopt;
}

std::vector<PeriodReport> SensingPipeline::push_rows(std::span<const double> rows) {
  const std::size_t beta = config_.detectors.size();
  MRS_ASSERT(rows.size() % beta == 0, "whole reading vectors only");
  std::vector<PeriodReport> out;
  std::size_t t = 0;
  const std::size_t slots = rows.size() / beta;
  while (t < slots) {
    const std::size_t block = std::min(slots - t, config_.period - in_period_);
    process(rows.data() + t * beta, block);
    t += block;
    if (in_period_ == config_.period) out.push_back(close_period());
  }
  return out;
}

void SensingPipeline::process(const double* all_rows, std::size_t all_slots) {
  const std::size_t beta = config_.detectors.size();
  // In chunks of at most kChunkSlots slots, which bounds the scratch of magnitude codes whatever the period;
  // all state carries over between chunks, so this is the same as one pass.
  for (std::size_t begin = 0; begin < all_slots; begin += kChunkSlots) {
    const double* rows = all_rows + begin * beta;
    const std::size_t slots = std::min(kChunkSlots, all_slots - begin);
    reducer_.push_rows({rows, slots * beta});
    const bool tabulated = !nearest_.empty();
    if (tabulated) std::fill_n(codes_.begin(), slots, std::uint16_t{0});
    // Passes per detector, so that the state of each stays in registers across the slots. First the thesis'
    // method: the score of every reading (the six threshold tests), counted for Fig. 3.8 and coded for Algorithm 2.
    for (std::size_t k = 0; k < beta; ++k) {
      const BandEdges th = table_.thresholds(k);
      std::array<std::uint64_t, 6> reached = reached_[k];
      const auto shift = static_cast<unsigned>(2 * k);
      // Two copies of the loop, so that the test for a tabulated Algorithm 2 stays out of it.
      auto score_all = [&](auto with_codes) {
        for (std::size_t t = 0; t < slots; ++t) {
          const double x = rows[t * beta + k];
          const unsigned b3 = x <= th[0], b2 = x <= th[1], b1 = x <= th[2];
          const unsigned a1 = x >= th[3], a2 = x >= th[4], a3 = x >= th[5];
          reached[0] += b3, reached[1] += b2, reached[2] += b1, reached[3] += a1, reached[4] += a2, reached[5] += a3;
          if constexpr (decltype(with_codes)::value)
            codes_[t] = static_cast<std::uint16_t>(codes_[t] | ((a1 + a2 + a3 + b1 + b2 + b3) << shift));
        }
      };
      if (tabulated)
        score_all(std::true_type{});
      else
        score_all(std::false_type{});
      reached_[k] = reached;
    }
    // Then the baselines it is compared with.
    for (std::size_t k = 0; k < beta && baselines_; ++k) {
      const double resolution = resolution_[k];
      const double eps = epsilon_[k];
      const double width = 2 * epsilon_[k];
      std::uint64_t lec_bits = 0;
      std::int64_t previous = lec_previous_[k];
      double kept_value = deadband_last_[k];
      std::uint64_t kept = 0;
      double lo = pmc_min_[k];
      double hi = pmc_max_[k];
      std::uint64_t segments = 0;
      for (std::size_t t = 0; t < slots; ++t) {
        const double x = rows[t * beta + k];
        // LEC: residual against the previous sample of this detector (0 at the start of a period).
        const std::int64_t q = lec_quantise(x, resolution);
        lec_bits += kLecBitsByGroup[group_of(q - previous)];
        previous = q;
        // Deadband: keep when the change since the last kept value exceeds ε. The last kept value starts a period
        // as NaN, so the first reading is always kept.
        const bool keep = !(std::abs(x - kept_value) <= eps);
        kept += keep ? 1 : 0;
        kept_value = select(keep, x, kept_value);
        // PMC-MR: extend the segment while max − min stays within 2ε (NaN bounds start a period with a segment).
        const double new_lo = std::min(lo, x);
        const double new_hi = std::max(hi, x);
        const bool extend = new_hi - new_lo <= width;
        segments += extend ? 0 : 1;
        lo = select(extend, new_lo, x);
        hi = select(extend, new_hi, x);
      }
      lec_bits_ += lec_bits;
      lec_previous_[k] = previous;
      deadband_last_[k] = kept_value;
      deadband_kept_[k] += kept;
      pmc_min_[k] = lo;
      pmc_max_[k] = hi;
      pmc_segments_[k] += segments;
    }
    // Algorithm 2 per slot: its vote, and in the event-driven mode a reconfiguration whenever it changes.
    const auto slot_decision = [&](std::size_t event) {
      ++event_votes_[event];
      if (current_event_ && *current_event_ != event) ++event_switches_;
      current_event_ = event;
    };
    if (tabulated) {
      for (std::size_t t = 0; t < slots; ++t) slot_decision(nearest_[codes_[t]]);
    } else {
      for (std::size_t t = 0; t < slots; ++t) {
        table_.score({rows + t * beta, beta}, scratch_);
        slot_decision(decide_event(scratch_, config_.events).event);
      }
    }
    in_period_ += slots;
    slot_ += slots;
    peak_stored_ = std::max(peak_stored_, reducer_.stored());
  }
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
  r.baselines = baselines_;
  r.bits.raw = std::uint64_t{in_period_} * beta * kValueBits;
  r.bits.thesis = std::uint64_t{r.stored} * (beta * kValueBits + weight_bits(config_.period));
  r.bits.lec = lec_bits_;
  for (std::size_t k = 0; k < beta; ++k) {
    r.bits.deadband += deadband_kept_[k] * value_bits;
    r.bits.pmc_mr += pmc_segments_[k] * value_bits;
  }
  // Memberships count raw readings: each stored vector's score, times its weight.
  std::vector<ScoreCounts> counts(beta);
  for (std::size_t k = 0; k < beta; ++k) {
    const BandEdges th = table_.thresholds(k);
    const double* v = reducer_.stored() > 0 ? reducer_.vector(0).data() + k : nullptr;
    const std::uint64_t* w = reducer_.weights().data();
    for (std::size_t i = 0; i < reducer_.stored(); ++i, v += beta) {
      const double x = *v;
      const unsigned magnitude = unsigned{x <= th[0]} + unsigned{x <= th[1]} + unsigned{x <= th[2]} +
                                 unsigned{x >= th[3]} + unsigned{x >= th[4]} + unsigned{x >= th[5]};
      counts[k][magnitude] += w[i];
    }
  }
  r.memberships = memberships(counts);
  r.decision = decide_periodic(r.memberships, config_.events);
  r.event_votes = event_votes_;
  r.event_driven_reconfigurations = event_switches_;
  r.event_driven_before_correction = current_event_.value_or(r.decision.event);
  r.event_driven_corrected = current_event_ && *current_event_ != r.decision.event;
  current_event_ = r.decision.event;  // Algorithm 3 corrects at the period's end
  event_switches_ = 0;
  r.signed_scores.resize(beta);
  for (std::size_t k = 0; k < beta; ++k) {
    const auto& n = reached_[k];  // reached edges: 0..2 below (outermost first), 3..5 above (innermost first)
    auto& s = r.signed_scores[k];
    s[0] = n[0];                      // −3
    s[1] = n[1] - n[0];               // −2
    s[2] = n[2] - n[1];               // −1
    s[4] = n[3] - n[4];               // +1
    s[5] = n[4] - n[5];               // +2
    s[6] = n[5];                      // +3
    s[3] = in_period_ - n[2] - n[3];  // 0
  }
  // Algorithm 3 from every raw reading: the magnitudes of the signed scores counted above.
  std::vector<ScoreCounts> raw(beta);
  for (std::size_t k = 0; k < beta; ++k) {
    const auto& s = r.signed_scores[k];
    raw[k] = {s[3], s[2] + s[4], s[1] + s[5], s[0] + s[6]};
  }
  r.raw_memberships = memberships(raw);
  r.raw_decision = decide_periodic(r.raw_memberships, config_.events);

  reducer_.clear();
  in_period_ = 0;
  lec_bits_ = 0;
  std::fill(lec_previous_.begin(), lec_previous_.end(), 0);
  std::fill(deadband_last_.begin(), deadband_last_.end(), NAN);
  std::fill(pmc_min_.begin(), pmc_min_.end(), NAN);
  std::fill(pmc_max_.begin(), pmc_max_.end(), NAN);
  std::fill(deadband_kept_.begin(), deadband_kept_.end(), 0);
  std::fill(pmc_segments_.begin(), pmc_segments_.end(), 0);
  std::fill(event_votes_.begin(), event_votes_.end(), 0);
  std::fill(reached_.begin(), reached_.end(), std::array<std::uint64_t, 6>{});
  return r;
}

Readings align_to_config(const Readings& readings, const DecisionConfig& config) {
  const std::size_t beta = config.detectors.size();
  std::vector<std::size_t> column(beta);
  for (const auto& name : readings.detectors) {
    const bool known = std::any_of(config.detectors.begin(), config.detectors.end(),
                                   [&](const DetectorConfig& d) { return d.name == name; });
    if (!known)
      throw InputError(
          readings.source, "line 1",
          fmt::format("column '{}' names no detector of the config (expected {})", name, detector_list(config)));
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
    throw InputError(
        readings.source, "line 1",
        fmt::format("expected {} columns ({}), found {}", beta, detector_list(config), readings.detectors.size()));
  for (std::size_t t = 0; t < readings.slots(); ++t) {
    const auto row = readings.slot(t);
    for (std::size_t k = 0; k < beta; ++k) {
      if (lec_fits(row[k], config.detectors[k].resolution)) continue;
      const std::string where =
          t < readings.lines.size() ? fmt::format("line {}", readings.lines[t]) : fmt::format("slot {}", t);
      throw InputError(readings.source, where,
                       fmt::format("reading {} of detector '{}' is not a finite number within ±2^52 steps of its "
                                   "resolution {}",
                                   row[k], config.detectors[k].name, config.detectors[k].resolution));
    }
  }
  SensingPipeline pipeline(config);
  std::vector<PeriodReport> out = pipeline.push_rows(readings.values);
  if (auto report = pipeline.finish()) out.push_back(std::move(*report));
  return out;
}

}  // namespace mrs::decision
