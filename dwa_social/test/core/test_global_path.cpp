// The global plan as the local planner sees it (core/global_path.h), ROS-free.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dwa_social/core/global_path.h"

using namespace dwa_social::core;
using social_layer::core::Point2;

namespace
{
// An L: 4 m along x, then 3 m along y (7 m in all).
Path2 ell()
{
  Path2 p;
  for (int i = 0; i <= 40; ++i)
    p.push_back(Point2{ 0.1 * i, 0.0 });
  for (int i = 1; i <= 30; ++i)
    p.push_back(Point2{ 4.0, 0.1 * i });
  return p;
}
}  // namespace

TEST(GlobalPath, NearestVertexAndPointAlong)
{
  const Path2 p = ell();
  EXPECT_EQ(nearestVertex(p, 2.02, 0.5), 20u);
  const Point2 c = pointAlong(p, 20, 3.0);  // 2 m to the corner, 1 m up
  EXPECT_NEAR(c.x, 4.0, 1e-9);
  EXPECT_NEAR(c.y, 1.0, 1e-9);
  EXPECT_NEAR(distanceToPath(p, 3.0, 0.4), 0.4, 1e-9);
  EXPECT_EQ(distanceToPath(Path2{}, 0.0, 0.0), std::numeric_limits<double>::infinity());
}

TEST(GlobalPath, LengthLeftFollowsThePathNotTheStraightLine)
{
  const Path2 p = ell();
  const Point2 goal{ 4.0, 3.0 };
  // on the path at its start: the whole 7 m, not the straight 5 m
  EXPECT_NEAR(lengthLeft(p, 0, 0.0, 0.0, goal), 7.0, 1e-9);
  // 0.5 m beside vertex 20 (x = 2): 0.5 m to it, then 5 m of path
  EXPECT_NEAR(lengthLeft(p, nearestVertex(p, 2.0, -0.5), 2.0, -0.5, goal), 5.5, 1e-9);
  // a loop away from the path and back does not shorten it
  EXPECT_GT(lengthLeft(p, nearestVertex(p, 1.0, -1.5), 1.0, -1.5, goal), 6.0);
  // no plan: the straight distance to the goal
  EXPECT_NEAR(lengthLeft(Path2{}, 0, 0.0, 0.0, goal), 5.0, 1e-9);
}
