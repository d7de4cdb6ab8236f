// Any-angle shortcut of the global planner's grid path (core::shortcutPath), ROS-free.
#include <gtest/gtest.h>

#include <cmath>

#include "cost_blob.h"
#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/path_shortcut.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social::core;
namespace sl = social_layer::core;

namespace
{
GlobalPlannerParams params(bool shortcut)
{
  GlobalPlannerParams p;
  p.shortcut_path = shortcut;
  return p;
}

// Sign changes of the turn direction along a polyline (ignoring turns below 1 deg).
int turnReversals(const Path2& p)
{
  int flips = 0, last = 0;
  for (std::size_t k = 2; k < p.size(); ++k)
  {
    const double a = std::atan2(p[k - 1].y - p[k - 2].y, p[k - 1].x - p[k - 2].x);
    const double b = std::atan2(p[k].y - p[k - 1].y, p[k].x - p[k - 1].x);
    const double turn = std::remainder(b - a, 2.0 * M_PI);
    if (std::fabs(turn) < M_PI / 180.0)
      continue;
    const int s = turn > 0.0 ? 1 : -1;
    flips += last != 0 && s != last;
    last = s;
  }
  return flips;
}

double maxSpacing(const Path2& p)
{
  double m = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k)
    m = std::max(m, std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y));
  return m;
}
}  // namespace

TEST(PathShortcut, FreeSpaceDiagonalBecomesOneStraightSegment)
{
  sl::Costmap m(120, 120, 0.05, 0.0, 0.0);
  GlobalPlanner grid_only(params(false)), shortcut(params(true));
  const GlobalPlan a = grid_only.makePlan(m.view(), 0.5, 0.5, 5.5, 2.3);
  const GlobalPlan b = shortcut.makePlan(m.view(), 0.5, 0.5, 5.5, 2.3);
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  double off_line = 0.0;  // the octile path: 45 deg, then straight - up to ~0.5 m off the line (sanity)
  for (const auto& p : a.path)
    off_line = std::max(off_line, std::fabs((p.y - 0.5) - (p.x - 0.5) * (1.8 / 5.0)));
  EXPECT_GT(off_line, 0.3);
  EXPECT_EQ(turnReversals(b.path), 0);
  for (const auto& p : b.path)  // on the straight line start -> goal
    EXPECT_NEAR((p.y - 0.5) - (p.x - 0.5) * (1.8 / 5.0), 0.0, 1e-6);
  EXPECT_NEAR(b.cost, std::hypot(5.0, 1.8), 0.05);
  EXPECT_LT(b.cost, a.cost);
  EXPECT_DOUBLE_EQ(b.path.front().x, 0.5);
  EXPECT_DOUBLE_EQ(b.path.back().x, 5.5);
  EXPECT_LE(maxSpacing(b.path), 0.05 * 1.01);
}

TEST(PathShortcut, NeverCutsThroughALethalCornerNorPaysMoreThanTheGridPath)
{
  // an L-shaped wall: the straight line start -> goal crosses it
  sl::Costmap m(100, 100, 0.05, 0.0, 0.0);
  for (unsigned i = 40; i < 45; ++i)
    for (unsigned j = 0; j < 70; ++j)
      m.setCost(i, j, social_layer::costs::LETHAL_OBSTACLE);
  // a personal space-like cost blob above the wall's end
  test::paintGaussian(m, 2.1, 4.0, 200.0, 0.4);
  GlobalPlanner grid_only(params(false)), shortcut(params(true));
  const GlobalPlan a = grid_only.makePlan(m.view(), 0.5, 0.5, 4.5, 0.5);
  const GlobalPlan b = shortcut.makePlan(m.view(), 0.5, 0.5, 4.5, 0.5);
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  EXPECT_LE(b.cost, a.cost + 1e-6);
  EXPECT_FALSE(shortcut.isBlocked(m.view(), b.path));
  PathCostModel model;
  model.traversable = [](std::uint8_t c) { return c < social_layer::costs::INSCRIBED_INFLATED_OBSTACLE; };
  for (std::size_t k = 1; k < b.path.size(); ++k)
    EXPECT_TRUE(std::isfinite(segmentCost(m.view(), model, b.path[k - 1], b.path[k]))) << "segment " << k;
  EXPECT_LE(turnReversals(b.path), turnReversals(a.path));
  EXPECT_LE(maxSpacing(b.path), 0.05 * 1.01);
}

// A standing person 0.6 m beside a long straight line in a hall: the grid path changes lane, runs
// past the person and comes back near the goal; the shortcut keeps the distance where the personal
// space is and leaves it in straight lines (one turn each way, no staircase).
TEST(PathShortcut, PassesAPersonalSpaceAsFarAsTheGridPathWithFewerTurns)
{
  sl::Costmap m(300, 120, 0.05, 0.0, 0.0);
  test::paintGaussian(m, 4.3, 2.4, 252.0, 0.5);
  GlobalPlanner grid_only(params(false)), shortcut(params(true));
  const GlobalPlan a = grid_only.makePlan(m.view(), 0.5, 3.0, 14.0, 3.0);
  const GlobalPlan b = shortcut.makePlan(m.view(), 0.5, 3.0, 14.0, 3.0);
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  EXPECT_LE(b.cost, a.cost + 1e-6);
  auto nearest = [](const Path2& p) {
    double d = 1e9;
    for (const auto& v : p)
      d = std::min(d, std::hypot(v.x - 4.3, v.y - 2.4));
    return d;
  };
  EXPECT_GT(nearest(b.path), 1.0);  // keeps out of the steep part of the space
  EXPECT_LE(turnReversals(b.path), 2);
  EXPECT_LE(turnReversals(b.path), turnReversals(a.path));
}

TEST(PathShortcut, ShortPathsAreReturnedUnchanged)
{
  sl::Costmap m(10, 10, 0.05, 0.0, 0.0);
  PathCostModel model;
  model.traversable = [](std::uint8_t c) { return c < social_layer::costs::INSCRIBED_INFLATED_OBSTACLE; };
  const Path2 two{ { 0.1, 0.1 }, { 0.3, 0.2 } };
  const Path2 out = shortcutPath(m.view(), model, two);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[1].x, 0.3);
}
