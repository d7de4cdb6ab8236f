// Footprint checks on a raw grid: coverage of round and polygon footprints, the costmap_2d collision
// convention (round: the centre cell on 253/254; polygon: 254 under the footprint; unknown per policy),
// swept social cost by duration, obstacle clearance from the distance transform.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/distance_transform.h"
#include "dwa_social/core/rollout.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "social_layer/core/footprint.h"
#include "social_layer/core/inflation_layer.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/static_layer.h"

using namespace dwa_social::core;
namespace costs = social_layer::costs;

namespace
{
// 4 x 4 m at 0.05 m, origin (0, 0)
social_layer::core::Costmap grid()
{
  return social_layer::core::Costmap(80, 80, 0.05, 0.0, 0.0, costs::FREE_SPACE);
}

//! Point the view at `m` with `footprint` (the set-up of most tests below).
void prepare(CostmapView& view, const social_layer::core::Costmap& m, const social_layer::core::Footprint& footprint)
{
  view.setFootprint(footprint);
  view.update(m.view());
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
  prepare(view, m, social_layer::core::makeCircularFootprint(0.2));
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
  EXPECT_TRUE(view.isColliding(Pose2{ 2.0, 2.0, M_PI / 2 }));
  EXPECT_FALSE(view.isColliding(Pose2{ 2.0, 2.0, 0.0 }));
}

// The round robot collides when its centre reaches the 253 band (costmap_2d's point check). Under the
// old convention (any 253 under the footprint) it stopped one radius earlier, at 2.5 - 0.1.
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
  // the centre enters the band's cells x in [2.5, 2.55)
  EXPECT_NEAR(s.collision_distance, 2.5 - 1.0, 0.03);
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
  EXPECT_TRUE(lethal.isColliding(Pose2{ 2.0, 2.0, 0.0 }));
  EXPECT_FALSE(lenient.isColliding(Pose2{ 2.0, 2.0, 0.0 }));
  // off the grid is unknown
  EXPECT_TRUE(lethal.isColliding(Pose2{ -1.0, 2.0, 0.0 }));
  EXPECT_FALSE(lenient.isColliding(Pose2{ -1.0, 2.0, 0.0 }));
  // a pose that cannot be placed always collides
  EXPECT_TRUE(lethal.isColliding(Pose2{ std::nan(""), 2.0, 0.0 }));
  EXPECT_TRUE(lenient.isColliding(Pose2{ std::nan(""), 2.0, 0.0 }));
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
  prepare(view, m, social_layer::core::makeCircularFootprint(0.2));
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

namespace
{
// 0.6 m x 0.4 m rectangle (inscribed 0.2 m, circumscribed 0.36 m): a polygon footprint.
social_layer::core::Footprint rectangle()
{
  return social_layer::core::makeFootprint({ { 0.3, 0.2 }, { -0.3, 0.2 }, { -0.3, -0.2 }, { 0.3, -0.2 } });
}
}  // namespace

TEST(CostmapViewConvention, RoundFootprintCollidesOnlyWithItsCentreOnInscribedOrLethal)
{
  auto m = grid();
  CostmapView view;
  prepare(view, m, social_layer::core::makeCircularFootprint(0.2));
  ASSERT_TRUE(view.isRound());
  setWorld(m, 2.0, 2.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  // centre on 253: collides, reported as 253
  PoseCost pc = view.poseCost(Pose2{ 2.0, 2.0, 0.0 });
  EXPECT_TRUE(pc.colliding());
  EXPECT_EQ(pc.collision, costs::INSCRIBED_INFLATED_OBSTACLE);
  // 253 under the rim (0.15 m from the centre): free; max_cost sees it, the social cost does not
  pc = view.poseCost(Pose2{ 2.15, 2.0, 0.0 });
  EXPECT_FALSE(pc.colliding());
  EXPECT_EQ(pc.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(pc.social, costs::FREE_SPACE);
  EXPECT_EQ(view.footprintCost(Pose2{ 2.15, 2.0, 0.0 }), costs::INSCRIBED_INFLATED_OBSTACLE);  // raw highest
  // centre on 254: collides; 254 under the footprint but not at its centre (a grid without inflation):
  // the centre check alone decides
  setWorld(m, 1.0, 1.0, costs::LETHAL_OBSTACLE);
  EXPECT_EQ(view.poseCost(Pose2{ 1.0, 1.0, 0.0 }).collision, costs::LETHAL_OBSTACLE);
  EXPECT_FALSE(view.isColliding(Pose2{ 1.18, 1.0, 0.0 }));
  // a social cost under the rim next to the 253 cell: social is the highest cost below 253
  setWorld(m, 2.0, 2.15, 120);
  view.update(m.view());  // the costs under the footprint for the social cost are taken at update()
  pc = view.poseCost(Pose2{ 2.1, 2.1, 0.0 });
  EXPECT_FALSE(pc.colliding());
  EXPECT_EQ(pc.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(pc.social, 120);
}

TEST(CostmapViewConvention, PolygonFootprintCollidesWithLethalNotWithInscribed)
{
  auto m = grid();
  CostmapView view;
  prepare(view, m, rectangle());
  ASSERT_FALSE(view.isRound());
  // 253 under the centre and under the edge: no collision (inflation is not counted twice)
  setWorld(m, 2.0, 2.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  setWorld(m, 2.25, 2.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  PoseCost pc = view.poseCost(Pose2{ 2.0, 2.0, 0.0 });
  EXPECT_FALSE(pc.colliding());
  EXPECT_EQ(pc.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(pc.social, costs::FREE_SPACE);
  // 254 anywhere under it (interior, not only the outline): collides
  setWorld(m, 2.1, 2.05, costs::LETHAL_OBSTACLE);
  pc = view.poseCost(Pose2{ 2.0, 2.0, 0.0 });
  EXPECT_TRUE(pc.colliding());
  EXPECT_EQ(pc.collision, costs::LETHAL_OBSTACLE);
  // ... and only where the rotated footprint covers it: turned by 90 deg the rectangle spans x in
  // [1.8, 2.2], y in [1.7, 2.3]; a lethal cell at x = 2.27 is then outside
  auto m2 = grid();
  setWorld(m2, 2.27, 2.0, costs::LETHAL_OBSTACLE);
  view.update(m2.view());
  EXPECT_TRUE(view.isColliding(Pose2{ 2.0, 2.0, 0.0 }));
  EXPECT_FALSE(view.isColliding(Pose2{ 2.0, 2.0, M_PI / 2 }));
}

TEST(CostmapViewConvention, UnknownPolicyForRoundAndPolygonFootprints)
{
  auto m = grid();
  setWorld(m, 2.0, 2.0, costs::NO_INFORMATION);
  for (const bool round : { true, false })
  {
    const auto fp = round ? social_layer::core::makeCircularFootprint(0.2) : rectangle();
    CostmapView lethal(true, 1.0), lenient(false, 1.0);
    lethal.setFootprint(fp);
    lenient.setFootprint(fp);
    lethal.update(m.view());
    lenient.update(m.view());
    // unknown at the centre
    EXPECT_EQ(lethal.poseCost(Pose2{ 2.0, 2.0, 0.0 }).collision, costs::NO_INFORMATION) << round;
    EXPECT_FALSE(lenient.isColliding(Pose2{ 2.0, 2.0, 0.0 })) << round;
    // unknown under the edge only (0.15 m off the centre): a polygon collides when unknown is lethal,
    // a round robot checks its centre alone
    EXPECT_EQ(lethal.isColliding(Pose2{ 1.85, 2.0, 0.0 }), !round) << round;
    EXPECT_FALSE(lenient.isColliding(Pose2{ 1.85, 2.0, 0.0 })) << round;
    // unknown is never a cost
    EXPECT_EQ(lenient.poseCost(Pose2{ 1.85, 2.0, 0.0 }).max_cost, costs::FREE_SPACE) << round;
    EXPECT_EQ(lenient.poseCost(Pose2{ 1.85, 2.0, 0.0 }).social, costs::FREE_SPACE) << round;
    // centre off the grid: collides when unknown is lethal
    EXPECT_TRUE(lethal.isColliding(Pose2{ -0.5, 2.0, 0.0 })) << round;
    EXPECT_FALSE(lenient.isColliding(Pose2{ -0.5, 2.0, 0.0 })) << round;
    // centre on the grid, part of the footprint off it (0.1 m from the edge)
    EXPECT_EQ(lethal.isColliding(Pose2{ 0.1, 2.0, 0.0 }), !round) << round;
    EXPECT_FALSE(lenient.isColliding(Pose2{ 0.1, 2.0, 0.0 })) << round;
  }
}

namespace
{
constexpr double kScaling = 10.0, kInflationRadius = 0.35, kInscribed = 0.2;

// A wall (x < 1.0 lethal) inflated as the inflation layer does it: 253 within the inscribed radius,
// then 252 exp(-10 (d - 0.2)) out to the inflation radius (d between cell centres).
social_layer::core::Costmap inflatedWall()
{
  auto m = grid();
  for (unsigned j = 0; j < m.sizeY(); ++j)
    for (unsigned i = 0; i < m.sizeX(); ++i)
    {
      const double d = (static_cast<double>(i) - 19.0) * 0.05;  // column 19 is the last lethal one
      if (d <= 0.0)
        m.setCost(i, j, costs::LETHAL_OBSTACLE);
      else if (d <= kInscribed)
        m.setCost(i, j, costs::INSCRIBED_INFLATED_OBSTACLE);
      else if (d <= kInflationRadius + 1e-9)
        m.setCost(i, j, static_cast<std::uint8_t>(252.0 * std::exp(-kScaling * (d - kInscribed))));
    }
  return m;
}

InflationModel inflationModel()
{
  InflationModel im;
  im.inscribed_radius = kInscribed;
  im.inflation_radius = kInflationRadius;
  im.cost_scaling_factor = kScaling;
  return im;
}
}  // namespace

// Near a wall the round robot's footprint covers the 253 band and the decay; with the inflation model
// those are recognised as the wall's halo, already accounted for by the centre cell's value: the
// social cost is the centre cell's. Without a model every cost below 253 under the footprint counts.
TEST(CostmapViewConvention, RoundRobotNearAWallIsChargedTheCentreCostNotTheHaloUnderItsFootprint)
{
  auto m = inflatedWall();
  CostmapView with, without;
  with.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  without.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  with.setInflation(inflationModel());
  with.update(m.view());
  without.update(m.view());
  // centre in column 25, 0.3 m from the last lethal column: cost 252 exp(-1) = 92; the footprint reaches
  // column 21 (253) and column 24 (0.25 m: 152)
  const Pose2 near_wall{ 1.275, 2.025, 0.0 };
  ASSERT_EQ(m.getCost(25, 40), 92);
  ASSERT_EQ(m.getCost(24, 40), 152);
  const PoseCost a = with.poseCost(near_wall), b = without.poseCost(near_wall);
  EXPECT_FALSE(a.colliding());
  EXPECT_EQ(a.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(a.social, 92);  // the centre cell's
  EXPECT_FALSE(b.colliding());
  EXPECT_EQ(b.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(b.social, 152);  // without the model: the highest cost below 253 under the footprint
  EXPECT_TRUE(with.isColliding(Pose2{ 1.175, 2.025, 0.0 }));  // centre inside the band
  // a personal space under the footprint (cell (28, 42), 0.45 m from the wall, beyond the inflation)
  m.setCost(28, 42, 200);
  with.update(m.view());
  EXPECT_EQ(with.poseCost(near_wall).social, 200);
  // a cost that is not the decay's value at its distance (230 at 0.35 m, where the halo is 56)
  auto m2 = inflatedWall();
  ASSERT_EQ(m2.getCost(26, 41), 56);
  m2.setCost(26, 41, 230);
  with.update(m2.view());
  EXPECT_EQ(with.poseCost(near_wall).social, 230);
}

// social/count_wall_halo false: the centre cell is read like the rest of the footprint, so a round robot
// beside a wall carries no social cost for the wall's halo (the clearance critic scores walls), while a
// personal space (a cost the inflation does not explain) still counts, at the centre too.
TEST(CostmapViewConvention, WithoutTheWallHaloTheCentreCellCountsOnlyWhatTheInflationDoesNotExplain)
{
  auto m = inflatedWall();
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  view.setInflation(inflationModel());
  EXPECT_TRUE(view.countWallHalo()) << "the default counts it";
  view.setCountWallHalo(false);
  view.update(m.view());
  const Pose2 near_wall{ 1.275, 2.025, 0.0 };  // centre cell 92: the wall's halo
  PoseCost pc = view.poseCost(near_wall);
  EXPECT_FALSE(pc.colliding());
  EXPECT_EQ(pc.max_cost, costs::INSCRIBED_INFLATED_OBSTACLE);
  EXPECT_EQ(pc.social, 0);
  EXPECT_TRUE(view.isColliding(Pose2{ 1.175, 2.025, 0.0 })) << "collisions do not change";
  // a personal space on the centre cell (beyond the inflation: 0.45 m from the wall)
  m.setCost(28, 40, 120);
  view.update(m.view());
  EXPECT_EQ(view.poseCost(Pose2{ 1.425, 2.025, 0.0 }).social, 120);
  // a personal space over the halo (130 where the halo is 92) counts at the centre as well
  m.setCost(25, 40, 130);
  view.update(m.view());
  EXPECT_EQ(view.poseCost(near_wall).social, 130);
  // without an inflation model nothing is known to be a halo: every cost counts, as before
  CostmapView plain;
  plain.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  plain.setCountWallHalo(false);
  auto m2 = inflatedWall();
  plain.update(m2.view());
  EXPECT_EQ(plain.poseCost(near_wall).social, 152);
}

namespace
{
// Smallest true distance (m) from the robot centre to a door jamb whose faces lie inside cells (as a
// real wall does), over every pose within 0.6 m of its corner that the view does not reject. The jamb
// is rasterised as a scan marks it: every cell the solid touches is lethal. The costmap's footprint and
// the inflation's inscribed radius are the padded ones, as costmap_2d hands them to its layers.
double closestAcceptedApproachToAJamb(double robot_radius, double padding)
{
  namespace sl = social_layer::core;
  const double x0 = 2.013, y0 = 2.037;  // the jamb: x >= x0, y <= y0 (corner at (x0, y0))
  sl::OccupancyMap map;
  map.width = map.height = 80;
  map.resolution = 0.05;
  map.data.assign(80 * 80, 0);
  for (unsigned j = 0; j < 80; ++j)
    for (unsigned i = 0; i < 80; ++i)
      if ((i + 1) * 0.05 > x0 && j * 0.05 < y0)
        map.data[j * 80 + i] = 100;
  const sl::Footprint footprint = sl::makeRobotFootprint("", robot_radius, padding);
  sl::LayeredCostmap costmap(false, false);
  costmap.resizeMap(80, 80, 0.05, 0.0, 0.0);
  auto static_layer = std::make_shared<sl::StaticLayer>(sl::StaticLayerParams{});
  static_layer->setMap(map);
  costmap.addLayer(static_layer);
  sl::InflationLayerParams inflation;
  inflation.inflation_radius = 0.55;
  inflation.cost_scaling_factor = 10.0;
  costmap.addLayer(std::make_shared<sl::InflationLayer>(inflation));
  costmap.setFootprint(footprint);
  costmap.updateMap(1.0, 1.0, 0.0);
  CostmapView view;
  view.setFootprint(footprint);
  view.update(costmap.costmap().view());
  double closest = std::numeric_limits<double>::infinity();
  for (double y = y0 - 0.6; y <= y0 + 0.6; y += 0.0041)
    for (double x = x0 - 0.6; x <= x0 + 0.6; x += 0.0041)
    {
      const double d = std::hypot(std::max(x0 - x, 0.0), std::max(y - y0, 0.0));
      if (!view.isColliding(Pose2{ x, y, 0.0 }))
        closest = std::min(closest, d);
    }
  return closest;
}
}  // namespace

// Held-out suite, doorway_9001009: the round robot crept into the end of a door jamb, its body ~3 cm over
// the corner. The centre-cell test is exact only to the grid: the robot's centre and the wall's face can
// each lie anywhere in their 0.05 m cells. footprint_padding (applied to the radius footprint too, as
// costmap_2d does) of one cell keeps the true body off the jamb; without it the accepted poses overlap.
TEST(CostmapViewConvention, PaddingTheRoundFootprintByACellKeepsTheTrueBodyOffAWallInsideACell)
{
  const double unpadded = closestAcceptedApproachToAJamb(0.2, 0.0);
  const double padded = closestAcceptedApproachToAJamb(0.2, 0.05);
  std::printf("closest accepted centre-to-jamb distance: unpadded %.3f m, padded 0.05 m %.3f m (radius 0.2)\n",
              unpadded, padded);
  EXPECT_LT(unpadded, 0.2 - 0.02) << "the grid let the body overlap the jamb by more than 2 cm";
  EXPECT_GE(padded, 0.2) << "the padded footprint still overlaps the jamb";
  EXPECT_LT(padded, 0.2 + 0.06) << "the padding should not cost more than a cell of clearance";
}

TEST(CostmapView, SocialCostsUpToTheFloorAreNotSummed)
{
  auto m = grid();
  for (unsigned i = 0; i < 80; ++i)
    m.setCost(i, 40, 60);  // a band of personal-space cost 60 along y = 2.025
  CostmapView view;
  prepare(view, m, social_layer::core::makeCircularFootprint(0.2));
  Trajectory traj;
  rollout(Pose2{ 0.5, 2.025, 0.0 }, 0.5, 0.0, RolloutParams{}, traj);
  FootprintStats st;
  view.evaluate(traj, st);
  const double full = st.social_cost;
  ASSERT_GT(full, 0.0);
  view.setSocialFloor(20);
  view.evaluate(traj, st);
  EXPECT_NEAR(st.social_cost, full * (60.0 - 20.0) / 60.0, 1e-9);
  view.setSocialFloor(60);
  view.evaluate(traj, st);
  EXPECT_EQ(st.social_cost, 0.0);
}
