// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// mrs::Deadline: when a computation must give up, the one type every layer's Params carry. Glasgow's Timeout and
/// OMPL's PlannerTerminationCondition are the models: a point in time (or none), and optionally a cancel flag that
/// someone else raises (the Python package raises it on Ctrl-C). The tool builds one from `--time-limit` as it
/// starts, so the limit covers reading and checking too; each layer polls expired() in its inner loops and hands a
/// share() of what is left to the stages it runs one after another.
///
/// A default Deadline never expires. Copies are cheap (a time point and a shared pointer) and share the flag.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>

namespace mrs {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires (unless a cancel flag is added and raised).
  Deadline() = default;

  /// Expires `seconds` from now (a negative or zero value: already expired).
  [[nodiscard]] static Deadline after(double seconds) {
    Deadline d;
    d.when_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(std::max(0.0, std::min(seconds, kLongest))));
    return d;
  }

  /// Expires at `when`.
  [[nodiscard]] static Deadline at(Clock::time_point when) {
    Deadline d;
    d.when_ = when;
    return d;
  }

  /// This deadline, also expired once `*flag` is true (a flag raised from another thread, e.g. on Ctrl-C).
  [[nodiscard]] Deadline cancelled_by(std::shared_ptr<const std::atomic<bool>> flag) const {
    Deadline d = *this;
    d.cancel_ = std::move(flag);
    return d;
  }

  /// True once the time has passed or the cancel flag is raised. Costs a clock read when timed.
  [[nodiscard]] bool expired() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
    return when_ && Clock::now() >= *when_;
  }

  /// True when expired() can ever become true (a time or a cancel flag): callers may skip polling otherwise.
  [[nodiscard]] bool bounded() const { return when_.has_value() || cancel_ != nullptr; }

  /// True when the deadline has a time (a cancel flag alone has none).
  [[nodiscard]] bool timed() const { return when_.has_value(); }

  /// The time, if any.
  [[nodiscard]] std::optional<Clock::time_point> when() const { return when_; }

  /// Seconds until the time (0 once passed), or `otherwise` when there is none.
  [[nodiscard]] double seconds_left(double otherwise) const {
    if (!when_) return otherwise;
    return std::max(0.0, std::chrono::duration<double>(*when_ - Clock::now()).count());
  }

  /// A deadline `fraction` (in [0, 1]) of the way from now to this one, with the same cancel flag: the budget of
  /// one stage among several that run in turn. No time stays no time.
  [[nodiscard]] Deadline share(double fraction) const {
    Deadline d = *this;
    if (!when_) return d;
    const Clock::time_point now = Clock::now();
    if (*when_ <= now) return d;
    d.when_ = now + std::chrono::duration_cast<Clock::duration>((*when_ - now) * std::clamp(fraction, 0.0, 1.0));
    return d;
  }

  /// The earlier of this deadline and `seconds` from now (the cancel flag kept): a stage's own cap. An infinite
  /// (or NaN) `seconds` caps nothing.
  [[nodiscard]] Deadline capped(double seconds) const {
    if (!(seconds < kLongest)) return *this;
    Deadline d = after(seconds);
    if (when_ && *when_ < *d.when_) d.when_ = when_;
    d.cancel_ = cancel_;
    return d;
  }

 private:
  /// Longer limits than about 30 years are treated as 30 years (so that the time point cannot overflow).
  static constexpr double kLongest = 1e9;

  std::optional<Clock::time_point> when_;
  std::shared_ptr<const std::atomic<bool>> cancel_;
};

}  // namespace mrs
