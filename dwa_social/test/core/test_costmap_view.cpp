// Footprint checks on a raw grid: coverage of round and polygon footprints, collisions with 253/254
// and unknown space, swept social cost by duration, obstacle clearance from the distance transform.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/distance_transform.h"
#include "dwa_social/core/rollout.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social::core;
namespace costs = social_layer::costs;

namespace
{
// 4 x 4 m at 0.05 m, origin (0, 0)
social_layer::core::Costmap grid()
{
  return social_layer::core::Costmap(80, 80, 0.05, 0.0, 0.0, costs::FREE_SPACE);
}

void setWorld(social_layer::core::Costmap& m, double x, double y, std::uint8_t c)
{
  unsigned i, j;
  ASSERT_TRUE(m.worldToMap(x, y, i, j));
  m.setCost(i, j, c);
}
}  // namespace

TEST(CostmapView, RoundFootprintCoversItsDiscAndOneYawBin)
{
  auto m = grid();
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  view.update(m.view());
  EXPECT_EQ(view.yawBins(), 1u);
  // pi r^2 / res^2 = 50 cells, plus the outline ring
  EXPECT_GT(view.footprintCellCount(), 45u);
  EXPECT_LT(view.footprintCellCount(), 90u);
  setWorld(m, 1.18, 1.0, 100);  // 0.18 m from the centre: inside
  setWorld(m, 1.0, 1.32, 200);  // 0.32 m: outside
  EXPECT_EQ(view.footprintCost(Pose2{ 1.0, 1.0, 0.3 }), 100);
  EXPECT_EQ(view.footprintCost(Pose2{ 1.0, 1.12, 0.0 }), 200);
}

TEST(CostmapView, PolygonFootprintDependsOnYaw)
{
  auto m = grid();
  CostmapView view;
  // 0.6 m long, 0.2 m wide rectangle
  view.setFootprint(social_layer::core::makeFootprint({ { 0.3, 0.1 }, { -0.3, 0.1 }, { -0.3, -0.1 }, { 0.3, -0.1 } }));
  view.update(m.view());
  EXPECT_GT(view.yawBins(), 1u);
  setWorld(m, 2.0, 2.25, costs::LETHAL_OBSTACLE);  // 0.25 m to the left of the centre
  EXPECT_EQ(view.footprintCost(Pose2{ 2.0, 2.0, 0.0 }), costs::FREE_SPACE);  // long axis along x: clear
  EXPECT_EQ(view.footprintCost(Pose2{ 2.0, 2.0, M_PI / 2 }), costs::LETHAL_OBSTACLE);  // turned: touches
  EXPECT_TRUE(view.isColliding(view.footprintCost(Pose2{ 2.0, 2.0, M_PI / 2 })));
}

TEST(CostmapView, TrajectoryStopsAtFirstInscribedCellWithArcLength)
{
  auto m = grid();
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.1));
  for (unsigned j = 0; j < m.sizeY(); ++j)
    m.setCost(50, j, costs::INSCRIBED_INFLATED_OBSTACLE);  // x in [2.5, 2.55)
  view.update(m.view());
  RolloutParams p;
  p.sim_time = 4.0;
  p.sim_granularity = 0.01;
  Trajectory t;
  rollout(Pose2{ 1.0, 2.0, 0.0 }, 0.5, 0.0, p, t);  // to x = 3
  FootprintStats s;
  view.evaluate(t, s);
  ASSERT_TRUE(s.collision);
  EXPECT_EQ(s.collision_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  // the footprint edge (0.1 m + up to half a cell) meets the wall cell at x in [2.5, 2.55)
  EXPECT_NEAR(s.collision_distance, 2.5 - 0.1 - 1.0, 0.06);
}

TEST(CostmapView, UnknownSpaceCollidesOnlyWhenUnknownIsLethal)
{
  auto m = grid();
  setWorld(m, 2.0, 2.0, costs::NO_INFORMATION);
  CostmapView lethal(true, 1.0), lenient(false, 1.0);
  lethal.setFootprint(social_layer::core::makeCircularFootprint(0.1));
  lenient.setFootprint(social_layer::core::makeCircularFootprint(0.1));
  lethal.update(m.view());
  lenient.update(m.view());
  EXPECT_TRUE(lethal.isColliding(lethal.footprintCost(Pose2{ 2.0, 2.0, 0.0 })));
  EXPECT_FALSE(lenient.isColliding(lenient.footprintCost(Pose2{ 2.0, 2.0, 0.0 })));
  // off the grid is unknown
  EXPECT_TRUE(lethal.isColliding(lethal.footprintCost(Pose2{ -1.0, 2.0, 0.0 })));
  EXPECT_TRUE(lethal.isColliding(lethal.footprintCost(Pose2{ std::nan(""), 2.0, 0.0 })));
}

TEST(CostmapView, SocialCostGrowsWithTimeSpentInCost)
{
  auto m = grid();
  // a band of cost 100 between x = 1.5 and 2.5
  for (unsigned j = 0; j < 80; ++j)
    for (unsigned i = 30; i < 50; ++i)
      m.setCost(i, j, 100);
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.05));
  view.update(m.view());
  RolloutParams p;
  p.sim_time = 4.0;
  p.sim_granularity = 0.01;
  Trajectory fast, slow;
  rollout(Pose2{ 1.0, 2.0, 0.0 }, 0.5, 0.0, p, fast);  // crosses the band in about 2.2 s... ends at 3.0
  rollout(Pose2{ 1.0, 2.0, 0.0 }, 0.25, 0.0, p, slow);  // ends at 2.0: 0.6 m inside the band for 2.2 s
  FootprintStats sf, ss;
  view.evaluate(fast, sf);
  view.evaluate(slow, ss);
  EXPECT_FALSE(sf.collision);
  EXPECT_EQ(sf.max_cost, 100);
  // fast: band width (1.0 m + footprint 0.1 m) / 0.5 m/s = 2.2 s -> about 220 cost*s
  EXPECT_NEAR(sf.social_cost, 100 * 1.1 / 0.5, 100 * 0.15);
  // slow: inside from x = 1.45 to 2.0: 0.55 m / 0.25 m/s = 2.2 s as well
  EXPECT_NEAR(ss.social_cost, 100 * 0.55 / 0.25, 100 * 0.2);
  // the same distance at half the speed doubles the cost
  Trajectory slow_through;
  p.sim_time = 8.0;
  rollout(Pose2{ 1.0, 2.0, 0.0 }, 0.25, 0.0, p, slow_through);
  FootprintStats st;
  view.evaluate(slow_through, st);
  EXPECT_NEAR(st.social_cost, 2.0 * sf.social_cost, 0.1 * sf.social_cost);
}

TEST(CostmapView, ClearanceIsDistanceToNearestLethalMinusRadiusCapped)
{
  auto m = grid();
  setWorld(m, 3.025, 2.025, costs::LETHAL_OBSTACLE);
  CostmapView view(true, 0.8);
  view.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  view.update(m.view());
  EXPECT_NEAR(view.clearance(Pose2{ 2.525, 2.025, 0.0 }), 0.5 - 0.2, 1e-6);
  EXPECT_NEAR(view.clearance(Pose2{ 0.525, 0.025, 0.0 }), 0.8, 1e-9);  // farther than the cap
  auto empty = grid();
  view.update(empty.view());
  EXPECT_NEAR(view.clearance(Pose2{ 2.0, 2.0, 0.0 }), 0.8, 1e-9);  // no obstacle: the large constant
}

TEST(DistanceTransform, MatchesBruteForce)
{
  const unsigned nx = 23, ny = 17;
  std::vector<std::uint8_t> seeds(nx * ny, 0);
  seeds[3 * nx + 4] = seeds[12 * nx + 19] = seeds[16 * nx + 0] = 1;
  DistanceTransform dt;
  dt.compute(seeds, nx, ny, 0.1);
  for (unsigned j = 0; j < ny; ++j)
    for (unsigned i = 0; i < nx; ++i)
    {
      double best = 1e9;
      for (unsigned q = 0; q < nx * ny; ++q)
        if (seeds[q])
          best = std::min(best, std::hypot(double(q % nx) - i, double(q / nx) - j) * 0.1);
      EXPECT_NEAR(dt.at(i, j), best, 1e-5) << i << "," << j;
    }
  std::vector<std::uint8_t> none(nx * ny, 0);
  dt.compute(none, nx, ny, 0.1);
  EXPECT_FALSE(dt.hasSeeds());
  EXPECT_TRUE(std::isinf(dt.at(3, 3)));
}

TEST(CostmapView, ReadsARawGridWithoutCopying)
{
  // A raw buffer as costmap_2d's char map: the view must see later writes to it.
  std::vector<std::uint8_t> raw(40 * 40, costs::FREE_SPACE);
  social_layer::core::GridView g;
  g.data = raw.data();
  g.size_x = 40;
  g.size_y = 40;
  g.resolution = 0.1;
  g.origin_x = -2.0;
  g.origin_y = -2.0;
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.15));
  view.update(g);
  EXPECT_EQ(view.footprintCost(Pose2{ 0.0, 0.0, 0.0 }), costs::FREE_SPACE);
  raw[20 * 40 + 20] = 77;  // cell containing (0.05, 0.05)
  EXPECT_EQ(view.footprintCost(Pose2{ 0.0, 0.0, 0.0 }), 77);
}
