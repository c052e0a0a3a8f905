// SPDX-License-Identifier: BSD-3-Clause
// mrs::Deadline: the one limit every layer's Params carry (core/include/mrs/core/deadline.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <thread>

#include "mrs/core/deadline.hpp"

namespace {

using mrs::Deadline;

TEST(Deadline, ADefaultDeadlineNeverExpiresAndHasNoTime) {
  const Deadline d;
  EXPECT_FALSE(d.expired());
  EXPECT_FALSE(d.bounded());
  EXPECT_FALSE(d.timed());
  EXPECT_EQ(d.seconds_left(7.0), 7.0);
  EXPECT_FALSE(d.share(0.5).timed());
}

TEST(Deadline, ZeroOrNegativeSecondsAreExpiredAtOnce) {
  EXPECT_TRUE(Deadline::after(0.0).expired());
  EXPECT_TRUE(Deadline::after(-3.0).expired());
  EXPECT_EQ(Deadline::after(-3.0).seconds_left(9.0), 0.0);
}

TEST(Deadline, HugeAndInfiniteLimitsDoNotOverflow) {
  for (const double s : {1e9, 1e300, std::numeric_limits<double>::infinity()}) {
    const Deadline d = Deadline::after(s);
    EXPECT_TRUE(d.timed());
    EXPECT_FALSE(d.expired()) << s;
    EXPECT_GT(d.seconds_left(0.0), 1e8) << s;
  }
}

TEST(Deadline, ExpiresOnceItsTimeHasPassed) {
  const Deadline d = Deadline::after(0.02);
  EXPECT_FALSE(d.expired());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(d.expired());
}

TEST(Deadline, AShareEndsBeforeTheWholeAndAfterNow) {
  const Deadline whole = Deadline::after(100.0);
  const Deadline half = whole.share(0.5);
  EXPECT_LT(*half.when(), *whole.when());
  EXPECT_NEAR(half.seconds_left(0.0), 50.0, 1.0);
  EXPECT_TRUE(whole.share(0.0).expired());
  EXPECT_EQ(*whole.share(1.0).when(), *whole.when());
  EXPECT_EQ(*whole.share(7.0).when(), *whole.when());  // clamped to [0, 1]
  const Deadline passed = Deadline::after(-1.0);
  EXPECT_TRUE(passed.share(0.5).expired());
}

TEST(Deadline, CappedTakesTheEarlierTime) {
  const Deadline whole = Deadline::after(100.0);
  EXPECT_NEAR(whole.capped(1.0).seconds_left(0.0), 1.0, 0.1);
  EXPECT_EQ(*whole.capped(500.0).when(), *whole.when());
  EXPECT_NEAR(Deadline{}.capped(2.0).seconds_left(0.0), 2.0, 0.1);
  EXPECT_FALSE(Deadline{}.capped(std::numeric_limits<double>::infinity()).timed());
}

TEST(Deadline, ACancelFlagExpiresEveryCopyAndShare) {
  auto flag = std::make_shared<std::atomic<bool>>(false);
  const Deadline d = Deadline{}.cancelled_by(flag);
  const Deadline timed = Deadline::after(100.0).cancelled_by(flag);
  const Deadline share = timed.share(0.5);
  const Deadline capped = d.capped(100.0);
  EXPECT_TRUE(d.bounded());
  EXPECT_FALSE(d.timed());
  for (const Deadline* x : {&d, &timed, &share, &capped}) EXPECT_FALSE(x->expired());
  std::thread([flag] { flag->store(true); }).join();
  for (const Deadline* x : {&d, &timed, &share, &capped}) EXPECT_TRUE(x->expired());
}

}  // namespace
