// Costmap grid: geometry, reset windows, rolling origin shifts, occupancy translation.
#include <gtest/gtest.h>

#include "social_layer/core/costmap.h"
#include "social_layer/core/occupancy_translation.h"

using namespace social_layer;
using namespace social_layer::core;

TEST(Costmap, WorldMapRoundTripAndOutside)
{
  Costmap c(100, 50, 0.1, -5.0, 2.0);
  unsigned mx, my;
  ASSERT_TRUE(c.worldToMap(-4.95, 2.05, mx, my));
  EXPECT_EQ(mx, 0u);
  EXPECT_EQ(my, 0u);
  ASSERT_TRUE(c.worldToMap(0.04, 3.0, mx, my));
  EXPECT_EQ(mx, 50u);
  EXPECT_EQ(my, 10u);
  double wx, wy;
  c.mapToWorld(50, 10, wx, wy);
  EXPECT_NEAR(wx, 0.05, 1e-9);
  EXPECT_NEAR(wy, 3.05, 1e-9);
  EXPECT_FALSE(c.worldToMap(-5.01, 3.0, mx, my));
  EXPECT_FALSE(c.worldToMap(5.0, 3.0, mx, my));
  EXPECT_FALSE(c.worldToMap(0.0, 7.0, mx, my));
  EXPECT_FALSE(c.worldToMap(std::nan(""), 3.0, mx, my));
}

TEST(Costmap, ZeroResolutionIsRefusedNamingIt)
{
  try
  {
    Costmap c(10, 10, 0.0, 0.0, 0.0);
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos);
  }
}

TEST(Costmap, ResetMapOnlyTouchesTheWindow)
{
  Costmap c(10, 10, 1.0, 0.0, 0.0, 0);
  for (unsigned j = 0; j < 10; ++j)
    for (unsigned i = 0; i < 10; ++i)
      c.setCost(i, j, 7);
  c.resetMap(2, 3, 5, 6);
  EXPECT_EQ(c.getCost(2, 3), 0);
  EXPECT_EQ(c.getCost(4, 5), 0);
  EXPECT_EQ(c.getCost(5, 5), 7);
  EXPECT_EQ(c.getCost(4, 6), 7);
  EXPECT_EQ(c.getCost(1, 3), 7);
  c.resetMap(-5, -5, 100, 100);  // clamped
  EXPECT_EQ(c.getCost(9, 9), 0);
}

TEST(Costmap, RollingShiftKeepsTheOverlap)
{
  Costmap c(20, 20, 0.5, 0.0, 0.0, costs::NO_INFORMATION);
  c.setCost(10, 10, 254);  // world (5.25, 5.25)
  c.setCost(1, 1, 100);  // world (0.75, 0.75): leaves the window
  c.updateOrigin(2.1, -1.0);  // snapped to whole cells: (2.0, -1.0)
  EXPECT_DOUBLE_EQ(c.originX(), 2.0);
  EXPECT_DOUBLE_EQ(c.originY(), -1.0);
  unsigned mx, my;
  ASSERT_TRUE(c.worldToMap(5.25, 5.25, mx, my));
  EXPECT_EQ(mx, 6u);
  EXPECT_EQ(my, 12u);
  EXPECT_EQ(c.getCost(mx, my), 254);
  // Newly exposed cells take the default value; nothing else survived.
  int non_default = 0;
  for (unsigned j = 0; j < 20; ++j)
    for (unsigned i = 0; i < 20; ++i)
      non_default += c.getCost(i, j) != costs::NO_INFORMATION;
  EXPECT_EQ(non_default, 1);
  // A shift larger than the map clears everything.
  c.updateOrigin(100.0, 100.0);
  EXPECT_EQ(c.getCost(6, 12), costs::NO_INFORMATION);
}

TEST(Costmap, WindowOfBoxIsClampedAndHalfOpen)
{
  Costmap c(10, 10, 1.0, 0.0, 0.0);
  Bounds b;
  b.expand(2.5, 3.5);
  b.expand(4.2, 20.0);
  const CellWindow w = c.windowOf(b);
  EXPECT_EQ(w.min_i, 2);
  EXPECT_EQ(w.min_j, 3);
  EXPECT_EQ(w.max_i, 5);
  EXPECT_EQ(w.max_j, 10);
  Bounds everything;
  everything.expand(-1e300, -1e300);
  everything.expand(1e300, 1e300);
  const CellWindow all = c.windowOf(everything);
  EXPECT_EQ(all.min_i, 0);
  EXPECT_EQ(all.max_i, 10);
  EXPECT_TRUE(c.windowOf(Bounds()).empty());
}

TEST(OccupancyTranslation, MatchesCostmap2dPublisherTable)
{
  EXPECT_EQ(costToOccupancy(0), 0);
  EXPECT_EQ(costToOccupancy(253), 99);
  EXPECT_EQ(costToOccupancy(254), 100);
  EXPECT_EQ(costToOccupancy(255), -1);
  EXPECT_EQ(costToOccupancy(1), 1);
  EXPECT_EQ(costToOccupancy(252), 98);
  EXPECT_EQ(costToOccupancy(128), 1 + (97 * 127) / 251);
}
