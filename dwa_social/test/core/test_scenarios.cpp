// Closed-loop scenarios (ROS-free): the DWA with the global planner on the layered costmap, a unicycle
// integrated in the test, people moved by the test through a core::SocialLayer.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_world.h"

using scenario::Box;
using scenario::Outcome;
using scenario::World;
using dwa_social::core::Pose2;
namespace sl = social_layer::core;

TEST(Scenario, ReachesAGoalAroundABoxWithoutTouchingIt)
{
  World world({ Box{ 2.5, 2.3, 3.5, 3.7 } }, false);
  const Outcome out = world.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0);
  ASSERT_TRUE(out.reached) << "ended at " << out.poses.back().x << ", " << out.poses.back().y;
  EXPECT_GT(out.min_box_distance, World::kRobotRadius);
  EXPECT_NEAR(out.poses.back().x, 5.3, 0.2);
  EXPECT_NEAR(out.poses.back().y, 3.0, 0.2);
}

TEST(Scenario, StandingPersonBesideTheLineIsPassedFartherWithTheSocialLayer)
{
  const auto person = [](double) { return std::vector<sl::PersonState>{ sl::PersonState{ 3.0, 3.55, 0.0, 0.0 } }; };
  World plain({}, false), social({}, true);
  const Outcome without = plain.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person);
  const Outcome with = social.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person);
  ASSERT_TRUE(without.reached);
  ASSERT_TRUE(with.reached);
  EXPECT_LT(without.min_person_distance, 0.6);  // the costmap without people drives straight by
  EXPECT_GT(with.min_person_distance, without.min_person_distance + 0.3);
}

namespace
{
// Robot x at which it crosses the walking person's line, and where the person was then.
struct Crossing
{
  bool crossed = false;
  double robot_y = 0.0;
  double person_y = 0.0;
};

Crossing crossing(const Outcome& out, double line_x)
{
  Crossing c;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
    if (out.poses[k - 1].x < line_x && out.poses[k].x >= line_x)
    {
      c.crossed = true;
      c.robot_y = out.poses[k].y;
      c.person_y = out.people[k].at(0).y;
      return c;
    }
  return c;
}
}  // namespace

TEST(Scenario, PersonWalkingAcrossAnIntersectionIsPassedBehindNotInFront)
{
  // Two 1.6 m wide corridors cross at x = 3.5, y = 3. The person walks +y at 0.5 m/s along x = 3.5 and
  // reaches the robot's line (y = 3) at t = 7.2 s; a robot blind to people gets there first and cuts
  // in front.
  const std::vector<Box> walls = { Box{ 0.0, 0.0, 2.7, 2.2 }, Box{ 4.3, 0.0, 6.0, 2.2 }, Box{ 0.0, 3.8, 2.7, 6.0 },
                                   Box{ 4.3, 3.8, 6.0, 6.0 } };
  const auto walker = [](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 3.5, -0.6 + 0.5 * t, 0.0, 0.5 } };
  };
  World plain(walls, false), social(walls, true);
  const Outcome blind = plain.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, walker);
  const Outcome aware = social.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, walker);
  const Crossing cb = crossing(blind, 3.5), ca = crossing(aware, 3.5);
  ASSERT_TRUE(cb.crossed);
  EXPECT_LT(cb.person_y, cb.robot_y) << "the blind baseline should cross in front (scenario sanity)";
  ASSERT_TRUE(aware.reached);
  ASSERT_TRUE(ca.crossed);
  EXPECT_GT(ca.person_y, ca.robot_y) << "crossed in front of the person: robot y " << ca.robot_y << ", person y "
                                     << ca.person_y;
  EXPECT_GT(aware.min_person_distance, 0.25 + World::kRobotRadius);
  EXPECT_GT(aware.min_box_distance, World::kRobotRadius);
}
