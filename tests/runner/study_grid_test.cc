// studies::Grid: the points of a study numbered in mixed radix (the first axis slowest), their
// count, and the limit checked in double so that a grid too large for a long is refused, not wrapped.
#include "studies/grid.h"

#include <climits>
#include <vector>

#include <gtest/gtest.h>

namespace {

using mvdc::studies::Grid;
using mvdc::studies::GridTooLarge;

TEST(StudyGrid, CountsThePointsOfItsAxes) {
  EXPECT_EQ(Grid().size(), 1);
  EXPECT_EQ(Grid({7}, 100).size(), 7);
  EXPECT_EQ(Grid({2, 3, 4}, 100).size(), 24);
  EXPECT_EQ(Grid({2, 0, 4}, 100).size(), 0);
  const Grid g({2, 3, 4}, 24);  // exactly at the limit
  EXPECT_EQ(g.axes(), 3u);
  EXPECT_EQ(g.axis_size(0), 2);
  EXPECT_EQ(g.axis_size(2), 4);
}

TEST(StudyGrid, NumbersThePointsWithTheLastAxisFastest) {
  const Grid g({2, 3, 4}, 100);
  EXPECT_EQ(g.at(0), (std::vector<long>{0, 0, 0}));
  EXPECT_EQ(g.at(1), (std::vector<long>{0, 0, 1}));
  EXPECT_EQ(g.at(4), (std::vector<long>{0, 1, 0}));
  EXPECT_EQ(g.at(12), (std::vector<long>{1, 0, 0}));
  EXPECT_EQ(g.at(17), (std::vector<long>{1, 1, 1}));  // 12 + 4 + 1
  EXPECT_EQ(g.at(23), (std::vector<long>{1, 2, 3}));
  // every point once, in the order of the nested loops, and index() is its inverse
  long n = 0;
  for (long i = 0; i < 2; ++i)
    for (long j = 0; j < 3; ++j)
      for (long k = 0; k < 4; ++k, ++n) {
        EXPECT_EQ(g.at(n), (std::vector<long>{i, j, k}));
        EXPECT_EQ(g.index({i, j, k}), n);
      }
}

TEST(StudyGrid, MorePointsThanTheLimitAreRefusedWithTheProduct) {
  try {
    Grid({10, 20, 1001}, 200'000);
    FAIL() << "no error";
  } catch (const GridTooLarge& e) {
    EXPECT_STREQ(e.what(), "10 x 20 x 1001 = 2.002e+05 points; at most 200000");
    EXPECT_EQ(e.points(), 200'200.0);
  }
  // split in parts, the limit is per part: 200200 / 2 fits, / 1 does not
  EXPECT_EQ(Grid({10, 20, 1001}, 100'100, 2).size(), 200'200);
  try {
    Grid({10, 20, 1001}, 100'000, 2);
    FAIL() << "no error";
  } catch (const GridTooLarge& e) {
    EXPECT_STREQ(e.what(), "10 x 20 x 1001 = 2.002e+05 points, 1.001e+05 in each of 2 parts; at most 100000 per part");
  }
}

TEST(StudyGrid, AProductBeyondALongIsRefusedNotWrapped) {
  // 1e6^4 = 1e24 points: the product of the longs would wrap, the double does not
  try {
    Grid({1'000'000, 1'000'000, 1'000'000, 1'000'000}, LONG_MAX);
    FAIL() << "no error";
  } catch (const GridTooLarge& e) {
    EXPECT_EQ(e.points(), 1e24);
    EXPECT_STREQ(e.what(), "1000000 x 1000000 x 1000000 x 1000000 = 1e+24 points; at most 9223372036854775807");
  }
}

}  // namespace
