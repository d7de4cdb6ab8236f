// Static, obstacle and inflation layers, and the layered costmap's two-pass contract.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "social_layer/core/inflation_layer.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/obstacle_layer.h"
#include "social_layer/core/static_layer.h"

using namespace social_layer;
using namespace social_layer::core;

namespace
{
std::uint8_t costAt(const Costmap& c, double x, double y)
{
  unsigned mx, my;
  EXPECT_TRUE(c.worldToMap(x, y, mx, my)) << x << "," << y;
  return c.getCost(mx, my);
}

// A layer that writes one value into one cell and reports a fixed box.
class StampLayer : public Layer
{
public:
  StampLayer(double x, double y, std::uint8_t v) : x_(x), y_(y), v_(v) {}
  void updateBounds(double, double, double, double* a, double* b, double* c, double* d) override
  {
    Bounds box;
    box.expand(x_, y_);
    box.growInto(a, b, c, d);
  }
  void updateCosts(Costmap& m, int, int, int, int) override
  {
    unsigned mx, my;
    if (m.worldToMap(x_, y_, mx, my))
      m.setCost(mx, my, v_);
  }
  double x_, y_;
  std::uint8_t v_;
};

class ShrinkingLayer : public Layer
{
public:
  void updateBounds(double, double, double, double* a, double* b, double* c, double* d) override
  {
    *a = *b = 0.0;
    *c = *d = 0.0;
  }
  void updateCosts(Costmap&, int, int, int, int) override {}
};
}  // namespace

TEST(LayeredCostmap, ResetsMasterOnlyInsideTheUnionOfBounds)
{
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(10, 10, 1.0, 0.0, 0.0);
  auto a = std::make_shared<StampLayer>(2.5, 2.5, 100);
  lcm.addLayer(a);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 2.5, 2.5), 100);
  lcm.costmap().setCost(8, 8, 77);  // outside every box: must survive
  a->x_ = 5.5;
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 5.5, 2.5), 100);
  EXPECT_EQ(lcm.costmap().getCost(8, 8), 77);
}

TEST(LayeredCostmap, LayersRunInOrderAndMayOnlyGrowTheBox)
{
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(10, 10, 1.0, 0.0, 0.0);
  lcm.addLayer(std::make_shared<StampLayer>(7.5, 7.5, 50));
  lcm.addLayer(std::make_shared<ShrinkingLayer>());
  lcm.addLayer(std::make_shared<StampLayer>(7.5, 7.5, 60));  // later layer overwrites
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 7.5, 7.5), 60);
  EXPECT_EQ(lcm.boundsViolations(), 1u);
}

TEST(LayeredCostmap, ResetForgetsObstaclesKeepsTheStaticMap)
{
  OccupancyMap map;
  map.width = map.height = 40;
  map.resolution = 0.05;
  map.data.assign(40 * 40, 0);
  map.data[20 * 40 + 5] = 100;  // world (0.275, 1.025)
  auto stat = std::make_shared<StaticLayer>(StaticLayerParams());
  stat->setMap(map);
  ObstacleLayerParams op;
  op.footprint_clearing_enabled = false;
  auto obstacles = std::make_shared<ObstacleLayer>(op);
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(40, 40, 0.05, 0.0, 0.0);
  lcm.addLayer(stat);
  lcm.addLayer(obstacles);
  obstacles->addObservation(scanToObservation({ 0.51f }, 0.0, 0.1, 0.05, 10.0, false, 1.01, 1.01, 0, 2.5, 3.0), 1.0);
  lcm.updateMap(1.0, 1.0, 0.0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.52, 1.01), costs::LETHAL_OBSTACLE);
  lcm.reset();  // e.g. the clock jumped backwards
  lcm.updateMap(1.0, 1.0, 0.0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.52, 1.01), costs::FREE_SPACE) << "observation forgotten";
  EXPECT_EQ(costAt(lcm.costmap(), 0.275, 1.025), costs::LETHAL_OBSTACLE) << "static map repainted";
}

TEST(LayeredCostmap, RollingWindowCentresOnTheRobot)
{
  LayeredCostmap lcm(true, false);
  lcm.resizeMap(60, 60, 0.1, 0.0, 0.0);
  lcm.updateMap(10.0, -4.0, 0.0);
  EXPECT_NEAR(lcm.costmap().originX(), 7.0, 0.1 + 1e-9);
  EXPECT_NEAR(lcm.costmap().originY(), -7.0, 0.1 + 1e-9);
}

TEST(StaticLayer, InterpretsOccupancyLikeCostmap2d)
{
  StaticLayerParams p;
  StaticLayer s(p);
  EXPECT_EQ(s.interpretValue(-1), costs::NO_INFORMATION);
  EXPECT_EQ(s.interpretValue(0), costs::FREE_SPACE);
  EXPECT_EQ(s.interpretValue(99), costs::FREE_SPACE);  // trinary
  EXPECT_EQ(s.interpretValue(100), costs::LETHAL_OBSTACLE);
  p.trinary_costmap = false;
  p.track_unknown_space = false;
  p.lethal_cost_threshold = 65;
  StaticLayer s2(p);
  EXPECT_EQ(s2.interpretValue(-1), costs::FREE_SPACE);
  EXPECT_EQ(s2.interpretValue(65), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(s2.interpretValue(32), static_cast<std::uint8_t>(32.0 / 65.0 * 254));
  StaticLayerParams bad;
  bad.lethal_cost_threshold = 101;
  EXPECT_THROW(StaticLayer{ bad }, std::invalid_argument);
}

TEST(StaticLayer, RollingMasterCopiesTheMapByWorldPosition)
{
  OccupancyMap map;
  map.width = 100;
  map.height = 100;
  map.resolution = 0.1;
  map.origin_x = -5.0;
  map.origin_y = -5.0;
  map.data.assign(100 * 100, 0);
  map.data[50 * 100 + 70] = 100;  // world (2.05, 0.05)
  auto layer = std::make_shared<StaticLayer>(StaticLayerParams());
  layer->setMap(map);
  LayeredCostmap lcm(true, true);
  lcm.resizeMap(30, 30, 0.1, 0.0, 0.0);
  lcm.addLayer(layer);
  lcm.updateMap(1.0, 0.0, 0.0);
  EXPECT_EQ(costAt(lcm.costmap(), 2.05, 0.05), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(costAt(lcm.costmap(), 1.0, 0.0), costs::FREE_SPACE);
  OccupancyMap broken = map;
  broken.data.resize(10);
  EXPECT_THROW(layer->setMap(broken), std::invalid_argument);
}

TEST(ObstacleLayer, MarksReturnsWithinRangeAndClearsAlongRays)
{
  ObstacleLayerParams p;
  p.footprint_clearing_enabled = false;
  auto layer = std::make_shared<ObstacleLayer>(p);
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(100, 100, 0.05, -2.5, -2.5);
  lcm.addLayer(layer);
  // Beam 0 hits at 1.5 m along +x; beam 1 hits at 2.4 m (beyond obstacle_range 2.0): clears only.
  std::vector<float> ranges = { 1.5f, 2.4f };
  Observation obs = scanToObservation(ranges, 0.0, M_PI / 2, 0.05, 10.0, false, 0.0, 0.0, 0.0, 2.0, 3.0);
  layer->addObservation(obs, 1.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.5, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(costAt(lcm.costmap(), 0.0, 2.39), costs::FREE_SPACE);
  // The obstacle moves away: a later ray through the old cell clears it.
  ranges = { 2.0f, 2.4f };
  layer->addObservation(scanToObservation(ranges, 0.0, M_PI / 2, 0.05, 10.0, false, 0, 0, 0, 2.5, 3.0), 2.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.5, 0.0), costs::FREE_SPACE);
  EXPECT_EQ(costAt(lcm.costmap(), 2.0, 0.0), costs::LETHAL_OBSTACLE);
}

TEST(ObstacleLayer, NanIsDroppedAndInfClearsOnlyWhenValid)
{
  ScanConversionStats st;
  std::vector<float> ranges = { NAN, INFINITY, -INFINITY, 0.01f, 20.0f, 1.0f };
  Observation o = scanToObservation(ranges, 0.0, 0.1, 0.05, 10.0, true, 0, 0, 0, 2.5, 3.0, &st);
  EXPECT_EQ(st.nan, 1u);
  EXPECT_EQ(st.inf_clearing, 1u);
  EXPECT_EQ(st.invalid, 3u);
  EXPECT_EQ(st.valid, 1u);
  EXPECT_EQ(o.marking_points.size(), 1u);
  EXPECT_EQ(o.clearing_points.size(), 2u);
  Observation o2 = scanToObservation(ranges, 0.0, 0.1, 0.05, 10.0, false, 0, 0, 0, 2.5, 3.0, &st);
  EXPECT_EQ(st.inf_clearing, 0u);
  EXPECT_EQ(o2.clearing_points.size(), 1u);
  // An inf ray clears a previously marked cell on its way.
  ObstacleLayerParams p;
  p.footprint_clearing_enabled = false;
  auto layer = std::make_shared<ObstacleLayer>(p);
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(100, 100, 0.05, -2.5, -2.5);
  lcm.addLayer(layer);
  layer->addObservation(scanToObservation({ 1.0f }, 0.0, 0.1, 0.05, 10.0, true, 0, 0, 0, 2.5, 3.0), 1.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.0, 0.0), costs::LETHAL_OBSTACLE);
  layer->addObservation(scanToObservation({ INFINITY }, 0.0, 0.1, 0.05, 10.0, true, 0, 0, 0, 2.5, 3.0), 2.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.0, 0.0), costs::FREE_SPACE);
}

TEST(ObstacleLayer, FootprintIsClearedAndStalenessIsReported)
{
  ObstacleLayerParams p;
  p.expected_update_rate = 0.5;
  auto layer = std::make_shared<ObstacleLayer>(p);
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(100, 100, 0.05, -2.5, -2.5);
  lcm.setFootprint(makeCircularFootprint(0.3));
  lcm.addLayer(layer);
  layer->addObservation(scanToObservation({ 0.1f }, 0.0, 0.1, 0.05, 10.0, false, 0, 0, 0, 2.5, 3.0), 1.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 0.1, 0.0), costs::FREE_SPACE) << "return inside the footprint is cleared";
  layer->checkCurrent(1.2);
  EXPECT_TRUE(layer->isCurrent());
  layer->checkCurrent(2.0);
  EXPECT_FALSE(layer->isCurrent());
  EXPECT_FALSE(lcm.isCurrent());
}

// The navigator's ~cmd_latency measures from the newest scan the costmap had incorporated: queued
// observations count only once an update applied them; out-of-order scans keep the newest stamp.
TEST(ObstacleLayer, NewestIncorporatedStampFollowsUpdatesNotArrivals)
{
  auto layer = std::make_shared<ObstacleLayer>(ObstacleLayerParams{});
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(100, 100, 0.05, -2.5, -2.5);
  lcm.addLayer(layer);
  EXPECT_EQ(layer->newestIncorporatedStamp(), -1.0);
  const Observation obs = scanToObservation({ 1.0f }, 0.0, 0.1, 0.05, 10.0, false, 0, 0, 0, 2.5, 3.0);
  layer->addObservation(obs, 10.0);
  layer->addObservation(obs, 10.1);
  EXPECT_EQ(layer->newestIncorporatedStamp(), -1.0) << "queued, not yet in the grid";
  lcm.updateMap(0, 0, 0);
  EXPECT_DOUBLE_EQ(layer->newestIncorporatedStamp(), 10.1);
  layer->addObservation(obs, 10.05);  // an older scan arriving late
  lcm.updateMap(0, 0, 0);
  EXPECT_DOUBLE_EQ(layer->newestIncorporatedStamp(), 10.1);
  layer->addObservation(obs, 10.2);
  EXPECT_DOUBLE_EQ(layer->newestIncorporatedStamp(), 10.1);
  lcm.updateMap(0, 0, 0);
  EXPECT_DOUBLE_EQ(layer->newestIncorporatedStamp(), 10.2);
  lcm.updateMap(0, 0, 0);  // no new scan: unchanged
  EXPECT_DOUBLE_EQ(layer->newestIncorporatedStamp(), 10.2);
  lcm.reset();
  EXPECT_EQ(layer->newestIncorporatedStamp(), -1.0);
}

TEST(ObstacleLayer, RollingShiftMovesObstaclesWithTheWorld)
{
  ObstacleLayerParams p;
  p.footprint_clearing_enabled = false;
  auto layer = std::make_shared<ObstacleLayer>(p);
  LayeredCostmap lcm(true, false);
  lcm.resizeMap(60, 60, 0.05, 0.0, 0.0);
  lcm.addLayer(layer);
  // Points off the cell boundaries so the test does not depend on floating-point rounding there.
  layer->addObservation(scanToObservation({ 1.01f }, 0.0, 0.1, 0.05, 10.0, false, 0, 0.01, 0, 2.5, 3.0), 1.0);
  lcm.updateMap(0, 0, 0);
  EXPECT_EQ(costAt(lcm.costmap(), 1.01, 0.01), costs::LETHAL_OBSTACLE);
  lcm.updateMap(0.5, 0.3, 0);  // robot moved; obstacle stays at world (1.01, 0.01)
  EXPECT_EQ(costAt(lcm.costmap(), 1.01, 0.01), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(costAt(lcm.costmap(), 0.5, 0.3), costs::FREE_SPACE);
}

TEST(InflationLayer, DecayMatchesCostmap2dFormula)
{
  InflationLayerParams p;
  p.inflation_radius = 0.55;
  p.cost_scaling_factor = 10.0;
  auto layer = std::make_shared<InflationLayer>(p);
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(60, 60, 0.05, 0.0, 0.0);
  lcm.setFootprint(makeCircularFootprint(0.2));
  auto obstacle = std::make_shared<StampLayer>(1.525, 1.525, costs::LETHAL_OBSTACLE);  // cell (30, 30)
  lcm.addLayer(obstacle);
  lcm.addLayer(layer);
  lcm.updateMap(0, 0, 0);
  const Costmap& c = lcm.costmap();
  EXPECT_EQ(c.getCost(30, 30), costs::LETHAL_OBSTACLE);
  for (int d = 1; d <= 15; ++d)
  {
    const double dist = d * 0.05;
    std::uint8_t expected = 0;
    if (d <= 11)  // ceil(0.55 / 0.05)
      expected = dist <= 0.2 ? costs::INSCRIBED_INFLATED_OBSTACLE :
                               static_cast<std::uint8_t>(252 * std::exp(-10.0 * (dist - 0.2)));
    EXPECT_EQ(c.getCost(30 + d, 30), expected) << "d=" << d;
  }
  // Diagonal: distance between cell centres.
  const double diag = std::hypot(5, 5) * 0.05;
  EXPECT_EQ(c.getCost(35, 35), static_cast<std::uint8_t>(252 * std::exp(-10.0 * (diag - 0.2))));
  EXPECT_EQ(layer->computeCost(0), costs::LETHAL_OBSTACLE);
}

TEST(InflationLayer, ObstacleJustOutsideTheBoxStillInflatesIntoIt)
{
  auto layer = std::make_shared<InflationLayer>(InflationLayerParams());
  LayeredCostmap lcm(false, false);
  lcm.resizeMap(60, 60, 0.05, 0.0, 0.0);
  lcm.setFootprint(makeCircularFootprint(0.2));
  lcm.addLayer(std::make_shared<StampLayer>(1.525, 1.525, costs::LETHAL_OBSTACLE));
  lcm.addLayer(layer);
  lcm.updateMap(0, 0, 0);  // full reinflation on the first cycle
  const std::uint8_t ring = lcm.costmap().getCost(34, 30);
  EXPECT_EQ(ring, costs::INSCRIBED_INFLATED_OBSTACLE);
  lcm.updateMap(0, 0, 0);  // second cycle: only the stamp's box (expanded by the radius) is repainted
  EXPECT_EQ(lcm.costmap().getCost(34, 30), ring);
}

TEST(InflationLayer, BadParametersAreRefused)
{
  InflationLayerParams p;
  p.inflation_radius = 0.0;
  EXPECT_THROW(InflationLayer{ p }, std::invalid_argument);
  p = InflationLayerParams();
  p.cost_scaling_factor = -1.0;
  EXPECT_THROW(InflationLayer{ p }, std::invalid_argument);
}

TEST(Footprint, RobotFootprintPadsTheRadiusCircleAsCostmap2dDoes)
{
  // costmap_2d (Costmap2DROS::setUnpaddedRobotFootprint) pads the footprint made from robot_radius too.
  const Footprint round = makeRobotFootprint("", 0.2, 0.05);
  EXPECT_NEAR(round.inscribed_radius, 0.25, 1e-12);
  EXPECT_NEAR(round.circumscribed_radius, 0.25, 1e-12);  // still round: centre-cell collision test
  for (const auto& p : round.polygon)
    EXPECT_NEAR(std::hypot(p.x, p.y), 0.25, 1e-12);
  EXPECT_NEAR(makeRobotFootprint("", 0.2, 0.0).inscribed_radius, 0.2, 1e-12);
  const Footprint rect = makeRobotFootprint("[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]", 9.0, 0.05);
  EXPECT_NEAR(rect.inscribed_radius, 0.25, 1e-9);  // the polygon wins over robot_radius
  EXPECT_THROW(makeRobotFootprint("", 0.2, -0.01), std::invalid_argument);
  EXPECT_THROW(makeRobotFootprint("", std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(makeRobotFootprint("[[0.3, 0.2]]", 0.2, 0.0), std::invalid_argument);
}

TEST(Footprint, ParsesCostmap2dStringAndComputesRadii)
{
  const auto poly = parseFootprintString("[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3,-0.2]]");
  ASSERT_EQ(poly.size(), 4u);
  const Footprint fp = makeFootprint(poly);
  EXPECT_NEAR(fp.inscribed_radius, 0.2, 1e-12);
  EXPECT_NEAR(fp.circumscribed_radius, std::hypot(0.3, 0.2), 1e-12);
  EXPECT_THROW(parseFootprintString("[[0.3, 0.2], [0.1]]"), std::invalid_argument);
  EXPECT_THROW(parseFootprintString("[[a, 0.2], [0,1], [1,1]]"), std::invalid_argument);
  EXPECT_THROW(makeCircularFootprint(0.0), std::invalid_argument);
  const auto padded = padFootprint(poly, 0.05);
  EXPECT_NEAR(padded[0].x, 0.35, 1e-12);
  EXPECT_NEAR(padded[2].y, -0.25, 1e-12);
  EXPECT_TRUE(pointInPolygon(transformFootprint(1.0, 1.0, M_PI / 2, poly), 1.0, 1.25));
  EXPECT_FALSE(pointInPolygon(transformFootprint(1.0, 1.0, M_PI / 2, poly), 1.25, 1.0));
}
