// The turn-rate samples of the dynamic window (velocity_samples.h): the even grid keeps "hold the command"
// and "straight" exactly, so a robot driving straight can command w = 0 (no +-0.01 rad/s chatter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dwa_social/core/velocity_samples.h"

using namespace dwa_social;
using core::Interval;

namespace
{
bool contains(const std::vector<double>& v, double x)
{
  return std::find(v.begin(), v.end(), x) != v.end();
}
}  // namespace

TEST(TurnRateSamples, AnEvenGridAroundTheCurrentTurnRateContainsItAndZero)
{
  // The window of a robot driving straight: 20 samples over [-0.2, 0.2] contain neither 0 nor the
  // held command without the anchors (the grid steps by 0.4/19).
  std::vector<double> s;
  core::turnRateSamples(Interval{ -0.2, 0.2 }, 20, 0.0, s);
  ASSERT_EQ(s.size(), 20u);
  EXPECT_TRUE(contains(s, 0.0));
  EXPECT_DOUBLE_EQ(s.front(), -0.2);  // the extremes stay
  EXPECT_DOUBLE_EQ(s.back(), 0.2);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  // Turning at 0.35 rad/s: the window [0.15, 0.55] has the held command, and no zero to add.
  core::turnRateSamples(Interval{ 0.15, 0.55 }, 20, 0.35, s);
  EXPECT_TRUE(contains(s, 0.35));
  EXPECT_FALSE(contains(s, 0.0));
  // Both anchors in one window: both present, every other value still on the grid.
  core::turnRateSamples(Interval{ -0.1, 0.3 }, 20, 0.137, s);
  EXPECT_TRUE(contains(s, 0.137));
  EXPECT_TRUE(contains(s, 0.0));
  int off_grid = 0;
  for (int k = 0; k < 20; ++k)
    if (std::fabs(s[static_cast<std::size_t>(k)] - (-0.1 + 0.4 * k / 19.0)) > 1e-12)
      ++off_grid;
  EXPECT_EQ(off_grid, 2);
}

TEST(TurnRateSamples, SmallWindowsAndBadAnchorsKeepThePlainGrid)
{
  std::vector<double> s;
  core::turnRateSamples(Interval{ -0.2, 0.2 }, 1, 0.0, s);  // one sample: the fastest, as for v
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0], 0.2);
  core::turnRateSamples(Interval{ -0.2, 0.2 }, 2, 0.05, s);  // two: both extremes
  EXPECT_DOUBLE_EQ(s[0], -0.2);
  EXPECT_DOUBLE_EQ(s[1], 0.2);
  core::turnRateSamples(Interval{ 0.1, 0.5 }, 5, 0.9, s);  // anchor outside the window: plain grid
  EXPECT_DOUBLE_EQ(s[0], 0.1);
  EXPECT_NEAR(s[2], 0.3, 1e-12);
  core::turnRateSamples(Interval{ 0.1, 0.5 }, 5, std::numeric_limits<double>::quiet_NaN(), s);
  for (double v : s)
    EXPECT_TRUE(std::isfinite(v));
  core::turnRateSamples(Interval{ 0.3, 0.3 }, 4, 0.3, s);  // a point window
  for (double v : s)
    EXPECT_DOUBLE_EQ(v, 0.3);
}
