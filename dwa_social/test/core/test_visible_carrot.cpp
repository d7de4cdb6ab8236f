// The line-of-sight carrot (core::visibleCarrot), ROS-free: in the open it is the usual carrot; around a
// door's jamb it is the plan's last point before the corner; the heading critic aims there with
// heading/line_of_sight; a robot cornered at a jamb drives through the door with it and stands without.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dwa_social/core/planner.h"
#include "dwa_social/core/visible_carrot.h"
#include "scenario_world.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "paint_rect.h"

using namespace dwa_social::core;
namespace costs = social_layer::costs;
using social_layer::core::Costmap;
using test::fillRect;
using social_layer::core::Point2;

namespace
{
// A jamb: lethal x in [2.0, 2.1], y <= 2.0, with its 0.2 m inscribed band (a round robot of radius 0.2).
Costmap jamb()
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  fillRect(m, 1.8, 0.0, 2.3, 2.2, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, 2.0, 0.0, 2.1, 2.0, costs::LETHAL_OBSTACLE);
  return m;
}

CostmapView viewOf(const Costmap& m)
{
  CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  view.update(m.view());
  return view;
}
}  // namespace

TEST(VisibleCarrot, StraightLineFreeStopsAtTheInscribedBand)
{
  const Costmap m = jamb();
  const CostmapView view = viewOf(m);
  EXPECT_TRUE(straightLineFree(view, Point2{ 1.0, 1.0 }, Point2{ 1.7, 1.0 }, 0.025));
  EXPECT_FALSE(straightLineFree(view, Point2{ 1.0, 1.0 }, Point2{ 3.0, 1.0 }, 0.025));
  EXPECT_TRUE(straightLineFree(view, Point2{ 1.0, 1.0 }, Point2{ 1.0, 1.0 }, 0.025)) << "zero length";
}

TEST(VisibleCarrot, InTheOpenItIsTheUsualCarrot)
{
  const Costmap m = jamb();
  const CostmapView view = viewOf(m);
  const Path2 plan{ { 0.5, 3.0 }, { 4.5, 3.0 } };  // along y = 3, clear of the jamb's band (y <= 2.2)
  const Point2 c = visibleCarrot(plan, 0, 1.0, Pose2{ 0.5, 3.0, 0.0 }, view, 0.025);
  const Point2 usual = pointAlong(plan, 0, 1.0);
  EXPECT_DOUBLE_EQ(c.x, usual.x);
  EXPECT_DOUBLE_EQ(c.y, usual.y);
}

TEST(VisibleCarrot, AroundAJambItIsThePlansLastPointBeforeTheCorner)
{
  const Costmap m = jamb();
  const CostmapView view = viewOf(m);
  // the plan goes up beside the jamb, round its end at (2.05, 2.3) and down the other side
  const Path2 plan{ { 1.6, 1.6 }, { 1.7, 2.3 }, { 2.4, 2.3 }, { 2.5, 1.6 } };
  const Pose2 robot{ 1.6, 1.6, M_PI / 2 };
  const Point2 usual = pointAlong(plan, 0, 1.3);
  ASSERT_FALSE(straightLineFree(view, Point2{ robot.x, robot.y }, usual, 0.025)) << "premise: it lies behind the jamb";
  const Point2 c = visibleCarrot(plan, 0, 1.3, robot, view, 0.025);
  std::printf("usual carrot (%.2f, %.2f), visible (%.2f, %.2f)\n", usual.x, usual.y, c.x, c.y);
  EXPECT_TRUE(straightLineFree(view, Point2{ robot.x, robot.y }, c, 0.025));
  EXPECT_LE(c.x, 2.0) << "still on this side of the corner";
  EXPECT_GT(c.y, 2.0) << "as far along as it sees: up at the corner";
}

TEST(VisibleCarrot, WhenNoPointOfThePlanIsVisibleItIsTheUsualCarrot)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  const CostmapView view = [&] {
    fillRect(m, 1.2, 0.0, 1.3, 5.0, costs::INSCRIBED_INFLATED_OBSTACLE);  // a band between robot and plan
    return viewOf(m);
  }();
  const Path2 plan{ { 2.0, 1.0 }, { 4.0, 1.0 } };
  const Point2 c = visibleCarrot(plan, 0, 1.0, Pose2{ 1.0, 1.0, 0.0 }, view, 0.025);
  EXPECT_DOUBLE_EQ(c.x, 3.0);
  EXPECT_DOUBLE_EQ(c.y, 1.0);
}

// Closed loop (scenario_world.h: global planner, DWA, unicycle; no people) through a 0.9 m door, starting
// 0.35-0.45 m before the lower jamb at an angle, 30 s each. The objective up to session 14 stands before the
// door in many starts: the social term counts the jamb's halo at the centre cell (weight 8, normalised by the
// largest candidate), so every way past the jamb loses to standing until the stall relaxation has halved
// the weight a few times. Not counting the halo lets the robot through; the line-of-sight carrot then
// keeps it from aiming into the jamb. Both (session 13's candidate D, the defaults since session 15) reach the
// goal from every start.
TEST(VisibleCarrot, ClosedLoopStartsBesideAJambReachTheGoalThroughTheDoor)
{
  using scenario::Box;
  using scenario::Outcome;
  using scenario::World;
  const std::vector<Box> walls = { Box{ 2.9, 0.0, 3.1, 2.6 }, Box{ 2.9, 3.5, 3.1, 6.0 } };
  const Pose2 goal{ 5.0, 2.0, 0.0 };
  struct Config
  {
    const char* name;
    bool count_halo, line_of_sight;
    int reached = 0;
    double time = 0.0;  // s, summed (30 s for a miss)
    double min_wall = 1e9;  // m, robot centre to a wall
  };
  Config configs[] = { { "halo counted, fixed carrot (to session 14)", true, false },
                       { "line of sight only", true, true },
                       { "halo not counted only", false, false },
                       { "both", false, true } };
  int n = 0;
  for (double x : { 2.55, 2.6, 2.65 })
    for (double y : { 2.2, 2.3, 2.4, 2.5 })
      for (double th : { 0.0, 0.5, 1.0 })
      {
        ++n;
        for (Config& c : configs)
        {
          PlannerParams p = World::plannerParams();
          p.limits.acc_lim_x = 1.0;  // social_sim's base
          p.limits.decel_lim_x = 1.0;
          p.limits.acc_lim_theta = 2.0;
          p.limits.decel_lim_theta = 2.0;
          p.social_count_wall_halo = c.count_halo;
          p.carrot_line_of_sight = c.line_of_sight;
          World world(walls, false, 6.0, 0.35);
          const Outcome out = world.run(Pose2{ x, y, th }, goal, 30.0, nullptr, p);
          c.reached += out.reached;
          c.time += out.time;
          c.min_wall = std::min(c.min_wall, out.min_box_distance);
        }
      }
  for (const Config& c : configs)
    std::printf("%-36s reached %2d of %d, %.0f s in total, closest to a wall %.3f m\n", c.name, c.reached, n, c.time,
                c.min_wall);
  EXPECT_LT(configs[0].reached, n - 3) << "premise: the objective up to session 14 stands before the door in several starts";
  EXPECT_EQ(configs[3].reached, n);
  EXPECT_LT(configs[3].time, 0.7 * configs[0].time);
  // the walls are rasterised at the cells' centres, so a centre kept off the 253 band can come to within
  // the robot radius less half a cell (0.175 m) of a wall's true face; never closer
  EXPECT_GT(configs[3].min_wall, World::kRobotRadius - 0.5 * 0.05 - 0.01);
}
