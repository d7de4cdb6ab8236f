// makeRoomTarget (make_room.h): where the robot steps to when a person waits for it - away from the
// nearest person, around walls, never into unknown or inscribed cells, nothing when nobody is near.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dwa_social/core/make_room.h"
#include "test_grid.h"

using namespace dwa_social::core;
namespace sl = social_layer::core;

namespace
{
// 8 x 8 m at 0.05 m, origin (-4, -4), free unless painted.
using Grid = dwa_social::test::TestGrid;

PredictedPerson person(double x, double y, double vx = 0.0, double vy = 0.0, double age = 0.0)
{
  PredictedPerson p;
  p.state.x = x;
  p.state.y = y;
  p.state.vx = vx;
  p.state.vy = vy;
  p.age = age;
  return p;
}

double dist(const Pose2& a, const PredictedPerson& p)
{
  return std::hypot(a.x - p.state.x, a.y - p.state.y);
}
}  // namespace

TEST(MakeRoom, StepsStraightAwayFromTheNearestPersonInTheOpen)
{
  Grid grid;
  const Pose2 robot{ 0.0, 0.0, 0.0 };
  const MakeRoomParams params{ 3.0, 2.5 };
  const auto target = makeRoomTarget(robot, { person(1.0, 0.0) }, grid.view(), params);
  ASSERT_TRUE(target);
  // 1.5 m more (to make_room_distance 2.5 m from the person), straight back, facing the step.
  EXPECT_NEAR(target->x, -1.5, 1e-9);
  EXPECT_NEAR(target->y, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(target->theta), M_PI, 1e-9);
  EXPECT_NEAR(dist(*target, person(1.0, 0.0)), 2.5, 1e-9);
}

TEST(MakeRoom, UsesWherePeopleAreNowNotWhereTheyWereMeasured)
{
  Grid grid;
  // Measured 1 s ago at (1, -1), walking +y at 1 m/s: now at (1, 0), straight ahead of the robot.
  const auto target = makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(1.0, -1.0, 0.0, 1.0, 1.0) }, grid.view(), { 3.0, 2.5 });
  ASSERT_TRUE(target);
  EXPECT_NEAR(target->x, -1.5, 1e-9);
  EXPECT_NEAR(target->y, 0.0, 1e-9);
}

TEST(MakeRoom, TurnsAlongAWallBehindTheRobot)
{
  // A wall close behind the robot (a lethal band at y = 0.45 .. 0.6), the person in front of it:
  // straight away is into the wall, so a direction along it wins.
  Grid grid;
  grid.paint(-1.0, 0.45, 1.0, 0.6, 254);
  const Pose2 robot{ 0.0, 0.0, 0.0 };
  const PredictedPerson waiting = person(0.0, -1.2);
  std::string why;
  const auto target = makeRoomTarget(robot, { waiting }, grid.view(), { 3.0, 2.5 }, &why);
  ASSERT_TRUE(target) << why;
  EXPECT_LT(target->y, 0.45 - 0.025);  // on the robot's side of the wall
  EXPECT_GE(dist(*target, waiting), 1.2 + 0.25 - 1e-9);  // at least 0.25 m gained
  EXPECT_GT(std::abs(target->x), 0.5);  // along the wall
}

TEST(MakeRoom, TheSmokeSuitesDoorway)
{
  // doorway_7000 at 27 s (session 7): the robot stood just past the 1.05 m door (wall x = 0, inflated to
  // +-0.2 m, gap y -2.03 .. -0.98) at (-0.43, -0.67), the walker waited at (0.41, -1.79) on the other
  // side for it to leave his way; both stood until the time limit.
  Grid grid;
  grid.paint(-0.2, 0.0 - 4.0, 0.2, -2.03 - 0.2, 254);
  grid.paint(-0.2, -0.98 + 0.2, 0.2, 4.0, 254);
  const PredictedPerson waiting = person(0.41, -1.79);
  const Pose2 robot{ -0.43, -0.67, 0.68 };
  const auto target = makeRoomTarget(robot, { waiting }, grid.view(), { 3.0, 2.5 });
  ASSERT_TRUE(target);
  EXPECT_LT(target->x, -0.2);  // stays in its room, away from the door
  EXPECT_GT(target->y, robot.y);
  EXPECT_NEAR(dist(*target, waiting), 2.5, 0.05);  // straight away: the full 1.1 m
}

TEST(MakeRoom, PicksTheSideFarthestFromEverybody)
{
  Grid grid;
  grid.paint(-3.0, 0.45, 3.0, 0.6, 254);  // wall behind (straight away is blocked)
  // The nearest person below the robot, another one to its left: making room goes right (+x).
  const auto target = makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(0.0, -1.0), person(-1.8, -0.5) }, grid.view(),
                                     { 3.0, 2.5 });
  ASSERT_TRUE(target);
  EXPECT_GT(target->x, 0.5);
}

TEST(MakeRoom, NothingWhenNobodyIsNearOrEveryWayIsClosed)
{
  Grid grid;
  std::string why;
  EXPECT_FALSE(makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(2.6, 0.0) }, grid.view(), { 3.0, 2.5 }, &why));
  EXPECT_EQ(why, "nobody within make_room_distance");
  EXPECT_FALSE(makeRoomTarget({ 0.0, 0.0, 0.0 }, {}, grid.view(), { 3.0, 2.5 }, &why));
  // Boxed in on three sides (inscribed cost 253 counts as closed), the open side is the person's.
  grid.paint(-0.6, -0.6, 0.6, 0.6, 253);
  grid.paint(-0.3, -0.3, 0.3, 0.3, 0);
  grid.paint(0.0, -0.15, 0.6, 0.15, 0);
  EXPECT_FALSE(makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(1.0, 0.0) }, grid.view(), { 3.0, 2.5 }, &why));
  EXPECT_EQ(why, "no free direction away from the nearest person");
}

TEST(MakeRoom, UnknownCellsAndTheGridsEdgeRefuse)
{
  Grid grid;
  grid.paint(-4.0, -4.0, -0.5, 4.0, 255);  // unknown behind the robot
  const auto target = makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(1.0, 0.0) }, grid.view(), { 3.0, 2.5 });
  ASSERT_TRUE(target);  // a rotated direction: +-90 deg along x = 0 stays known
  EXPECT_GT(target->x, -0.5);
  Grid edge;
  // At the grid's left edge with the person to the right: +-90 deg (1.5 m up or down) still fit.
  const auto at_edge = makeRoomTarget({ -3.9, 0.0, 0.0 }, { person(-2.9, 0.0) }, edge.view(), { 3.0, 2.5 });
  ASSERT_TRUE(at_edge);
  EXPECT_GE(at_edge->x, -4.0);
}

TEST(MakeRoom, BadInputGivesNothingAndNonFinitePeopleAreSkipped)
{
  Grid grid;
  std::string why;
  EXPECT_FALSE(makeRoomTarget({ NAN, 0.0, 0.0 }, { person(1.0, 0.0) }, grid.view(), { 3.0, 2.5 }, &why));
  EXPECT_EQ(why, "no robot pose or grid");
  EXPECT_FALSE(makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(1.0, 0.0) }, sl::GridView{}, { 3.0, 2.5 }, &why));
  const auto target =
      makeRoomTarget({ 0.0, 0.0, 0.0 }, { person(NAN, 0.0), person(1.0, 0.0) }, grid.view(), { 3.0, 2.5 });
  ASSERT_TRUE(target);
  EXPECT_NEAR(target->x, -1.5, 1e-9);
}

TEST(MakeRoom, ParametersAreValidatedByName)
{
  EXPECT_NO_THROW((MakeRoomParams{ 0.0, 2.5 }.validate()));  // 0 = never
  EXPECT_FALSE((MakeRoomParams{ 0.0, 2.5 }.enabled()));
  try
  {
    MakeRoomParams{ -1.0, 2.5 }.validate();
    FAIL() << "accepted make_room_after -1";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("make_room_after"), std::string::npos);
  }
  try
  {
    MakeRoomParams{ 3.0, 0.0 }.validate();
    FAIL() << "accepted make_room_distance 0";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("make_room_distance"), std::string::npos);
  }
  EXPECT_THROW((MakeRoomParams{ NAN, 2.5 }.validate()), std::invalid_argument);
}
