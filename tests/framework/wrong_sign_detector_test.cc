// WrongSignDetector: the count of aligned, growing periods above the threshold, its restart and
// the latch.
#include "framework/wrong_sign_detector.h"

#include <gtest/gtest.h>

namespace mvdc {
namespace {

AxisVector axes2(double x, double z) {
  AxisVector v(2);
  v << x, z;
  return v;
}

TEST(WrongSignDetector, PeriodsFromTheDuration) {
  EXPECT_EQ(WrongSignDetector(0.001).periods(), 25);    // 0.025 s at 1 kHz
  EXPECT_EQ(WrongSignDetector(0.0001).periods(), 250);  // at 10 kHz
  EXPECT_EQ(WrongSignDetector(0.2).periods(), 1);       // never fewer than one
}

TEST(WrongSignDetector, TripsAfterTwentyFiveAlignedGrowingPeriods) {
  WrongSignDetector d(0.001);
  // z: -21, -22, ... N while the tool moves at -0.1 m/s (into the growing push)
  for (int k = 1; k <= 24; ++k) {
    EXPECT_FALSE(d.update(axes2(0.0, -20.0 - k), axes2(0.0, -0.1))) << k;
    EXPECT_EQ(d.count(1), k);
    EXPECT_EQ(d.count(0), 0);
  }
  EXPECT_TRUE(d.update(axes2(0.0, -45.0), axes2(0.0, -0.1)));
  // latched: a quiet period changes nothing until reset
  EXPECT_TRUE(d.update(axes2(0.0, 0.0), axes2(0.0, 0.0)));
  EXPECT_EQ(d.count(1), 0);
  d.reset();
  EXPECT_FALSE(d.tripped());
  EXPECT_FALSE(d.update(axes2(0.0, 0.0), axes2(0.0, 0.0)));
}

TEST(WrongSignDetector, EachBrokenConditionRestartsTheCount) {
  WrongSignDetector d(0.001);
  double f = 30.0;
  auto grow = [&](int n) {
    for (int k = 0; k < n; ++k) d.update(axes2(f += 1.0, 0.0), axes2(0.2, 0.0));
  };
  grow(20);
  EXPECT_EQ(d.count(0), 20);
  d.update(axes2(f, 0.0), axes2(0.2, 0.0));  // not growing (equal)
  EXPECT_EQ(d.count(0), 0);
  grow(20);
  d.update(axes2(f += 1.0, 0.0), axes2(-0.2, 0.0));  // opposing: the right sign pushing back
  EXPECT_EQ(d.count(0), 0);
  grow(20);
  d.update(axes2(f += 1.0, 0.0), axes2(0.0, 0.0));  // at rest
  EXPECT_EQ(d.count(0), 0);
  // at or below the threshold never counts, however it grows
  WrongSignDetector low(0.001);
  for (int k = 0; k < 200; ++k) low.update(axes2(10.0 + 0.05 * k, 0.0), axes2(0.2, 0.0));  // up to 19.95 N
  EXPECT_FALSE(low.tripped());
  EXPECT_EQ(low.count(0), 0);
  EXPECT_FALSE(d.tripped());
}

}  // namespace
}  // namespace mvdc
