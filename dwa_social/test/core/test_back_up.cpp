// Back-up recovery (core::BackUp and the planner's use of it), ROS-free: the timing's transitions, and
// on hand-made grids a cornered robot that backs up - not into a wall behind it, not away from a
// person in its way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "dwa_social/core/back_up.h"
#include "dwa_social/core/planner.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "paint_rect.h"

using namespace dwa_social::core;
namespace costs = social_layer::costs;
using social_layer::core::Costmap;
using test::fillRect;

namespace
{
constexpr double kDt = 0.1;  // s, 10 Hz

// Cycles of `seconds` with the same verdict and pose; returns how many of them said "back up".
int cycles(BackUp& b, double seconds, bool cornered, const Pose2& at = Pose2{})
{
  int backing = 0;
  for (int k = 0; k < static_cast<int>(seconds / kDt + 0.5); ++k)
    backing += b.update(kDt, cornered, at) ? 1 : 0;
  return backing;
}

void expectNamed(const BackUpParams& p, const std::string& name)
{
  try
  {
    p.validate();
    ADD_FAILURE() << "no error for a bad " << name;
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}
}  // namespace

namespace
{
BackUpParams after2()
{
  BackUpParams p;
  p.after = 2.0;
  return p;
}
}  // namespace

TEST(BackUp, IsOffByDefault)
{
  BackUp b;
  EXPECT_DOUBLE_EQ(b.params().after, 0.0);
  EXPECT_EQ(cycles(b, 30.0, true), 0);
}

TEST(BackUp, BeginsAfterBeingCorneredForTheConfiguredTimeAndNotBefore)
{
  BackUp b(after2());  // after 2 s
  EXPECT_EQ(cycles(b, 1.9, true), 0);
  EXPECT_NEAR(b.corneredFor(), 1.9, 1e-9);
  EXPECT_TRUE(b.update(kDt, true, Pose2{}));
  EXPECT_TRUE(b.active());
  EXPECT_EQ(b.count(), 1);
}

TEST(BackUp, ACycleThatIsNotCorneredStartsTheCountAgain)
{
  BackUp b(after2());
  EXPECT_EQ(cycles(b, 1.5, true), 0);
  EXPECT_FALSE(b.update(kDt, false, Pose2{}));
  EXPECT_DOUBLE_EQ(b.corneredFor(), 0.0);
  EXPECT_EQ(cycles(b, 1.9, true), 0);
  EXPECT_FALSE(b.active());
}

TEST(BackUp, EndsAfterTheDistanceAndThenNeedsAnotherSpellOfBeingCornered)
{
  BackUp b(after2());  // 0.3 m
  cycles(b, 2.0, true, Pose2{ 1.0, 1.0, 0.0 });
  ASSERT_TRUE(b.active());
  // the robot backs up 0.1 m per cycle: still backing at 0.1 and 0.2 m, done at 0.3 m
  EXPECT_TRUE(b.update(kDt, true, Pose2{ 0.9, 1.0, 0.0 }));
  EXPECT_TRUE(b.update(kDt, true, Pose2{ 0.8, 1.0, 0.0 }));
  EXPECT_FALSE(b.update(kDt, true, Pose2{ 0.7, 1.0, 0.0 }));
  EXPECT_FALSE(b.active());
  EXPECT_NEAR(b.travelled(), 0.3, 1e-9);
  EXPECT_EQ(cycles(b, 1.9, true), 0) << "a new back-up needs another `after` s of being cornered";
  EXPECT_TRUE(b.update(kDt, true, Pose2{}));
  EXPECT_EQ(b.count(), 2);
}

TEST(BackUp, EndsAtItsTimeoutWhenTheRobotDoesNotMove)
{
  BackUp b(after2());
  cycles(b, 2.0, true);
  ASSERT_TRUE(b.active());
  const double timeout = b.timeout();
  EXPECT_NEAR(timeout, 2.0 * 0.3 / 0.1 + 1.0, 1e-9);
  const int backing = cycles(b, timeout + 1.0, false);
  EXPECT_FALSE(b.active());
  EXPECT_NEAR(backing * kDt, timeout, kDt + 1e-9);
}

TEST(BackUp, AtMostMaxPerGoalUntilANewGoal)
{
  BackUpParams p = after2();
  p.max_per_goal = 2;
  BackUp b(p);
  for (int i = 0; i < 2; ++i)
  {
    cycles(b, 2.0, true);
    ASSERT_TRUE(b.active()) << "back-up " << i + 1;
    b.stop();
  }
  EXPECT_EQ(cycles(b, 10.0, true), 0) << "a third back-up for the same goal";
  EXPECT_EQ(b.count(), 2);
  b.reset();
  EXPECT_EQ(b.count(), 0);
  cycles(b, 2.0, true);
  EXPECT_TRUE(b.active());
}

TEST(BackUp, OffWhenAfterIsZero)
{
  BackUpParams p;
  p.after = 0.0;
  BackUp b(p);
  EXPECT_EQ(cycles(b, 30.0, true), 0);
  EXPECT_EQ(b.count(), 0);
}

TEST(BackUp, ValidateNamesEveryBadParameter)
{
  BackUpParams p;
  p.after = -1.0;
  expectNamed(p, "back_up_after");
  p = BackUpParams{};
  p.distance = 0.0;
  expectNamed(p, "back_up_distance");
  p = BackUpParams{};
  p.speed = 0.0;
  expectNamed(p, "back_up_speed");
  p = BackUpParams{};
  p.max_per_goal = 0;
  expectNamed(p, "back_up_max");
  EXPECT_THROW(BackUp{ p }, std::invalid_argument);
  BackUp b(after2());
  EXPECT_THROW(b.setParams(p), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------
// The planner. A box appeared on the plan just in front of the robot (the plan is not replanned here):
// the robot faces its carrot, so turning in place only loses heading, and every forward trajectory of
// the window (v >= 0.06 m/s: 0.1 m or more in sim_time) runs into the box's inscribed band 0.05 m ahead.
namespace
{
// lethal in [x0, x1] x [y0, y1], its 0.2 m inscribed band around it (a round robot of radius 0.2)
void box(Costmap& m, double x0, double y0, double x1, double y1)
{
  fillRect(m, x0 - 0.2, y0 - 0.2, x1 + 0.2, y1 + 0.2, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, x0, y0, x1, y1, costs::LETHAL_OBSTACLE);
}

struct Drive
{
  Pose2 end;
  double min_x = 1e9;  // m
  int backing_cycles = 0;
  bool collided = false;  // the centre ever on a cell >= 253
  std::string first_back_up;  // reason of the first backing cycle
  int back_ups = 0;
};

// `seconds` of 10 Hz cycles from `start`, the unicycle integrating each command.
Drive drive(Planner& planner, const Costmap& m, Pose2 start, double seconds)
{
  Drive d;
  double v = 0.0, w = 0.0;
  Pose2 pose = start;
  for (int k = 0; k < static_cast<int>(seconds / kDt + 0.5); ++k)
  {
    const PlanResult r = planner.computeVelocityCommands(pose, v, w, m.view());
    if (planner.backingUp())
    {
      ++d.backing_cycles;
      if (d.first_back_up.empty())
        d.first_back_up = r.reason;
      EXPECT_LT(r.v, 0.0) << r.reason;
    }
    v = r.v;
    w = r.w;
    for (int s = 0; s < 10; ++s)
    {
      pose.x += v * kDt / 10 * std::cos(pose.theta);
      pose.y += v * kDt / 10 * std::sin(pose.theta);
      pose.theta += w * kDt / 10;
    }
    unsigned i, j;
    if (m.worldToMap(pose.x, pose.y, i, j) && m.getCost(i, j) >= costs::INSCRIBED_INFLATED_OBSTACLE)
      d.collided = true;
    d.min_x = std::min(d.min_x, pose.x);
  }
  d.end = pose;
  d.back_ups = planner.backUp().count();
  return d;
}

Planner cornerPlanner(double back_up_after)
{
  PlannerParams p;
  p.limits.max_vel_x = 0.5;
  p.limits.acc_lim_x = 1.0;  // from standstill the window reaches 0.1 m/s (social_sim's base)
  p.limits.acc_lim_theta = 2.0;
  p.back_up.after = back_up_after;
  // The plan runs through the box (a stale plan: nothing replans here). The line-of-sight carrot (a default
  // since session 15) would aim at the last visible plan point, and the robot would wander off instead of
  // standing cornered; the back-up is about a robot that stands, so this scenario keeps the fixed carrot.
  p.carrot_line_of_sight = false;
  Planner planner(p);
  planner.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  planner.setPlan(Path2{ { 1.33, 2.5 }, { 4.0, 2.5 } });
  return planner;
}

const Pose2 kCornered{ 1.33, 2.5, 0.0 };  // the box's inscribed band begins at x = 1.4
}  // namespace

TEST(PlannerBackUp, ARobotWhoseEveryForwardTrajectoryHitsABoxBacksUpInsteadOfStandingForever)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  box(m, 1.6, 1.5, 1.7, 3.5);
  Planner off = cornerPlanner(0.0), on = cornerPlanner(2.0);
  const Drive stuck = drive(off, m, kCornered, 20.0);
  const Drive out = drive(on, m, kCornered, 20.0);
  std::printf("without back-up: ends at x %.2f (min %.2f); with: min x %.2f, %d back-ups, %d cycles backing: %s\n",
              stuck.end.x, stuck.min_x, out.min_x, out.back_ups, out.backing_cycles, out.first_back_up.c_str());
  // premise: without the recovery the robot never gets away from the box
  EXPECT_GT(stuck.min_x, kCornered.x - 0.02) << "scenario sanity: it should stand cornered without the recovery";
  EXPECT_EQ(stuck.back_ups, 0);
  EXPECT_FALSE(stuck.collided);
  // with it: it backs up by about back_up_distance, straight, and never touches the band
  EXPECT_GE(out.back_ups, 1);
  EXPECT_LE(out.back_ups, 3) << "back_up_max";
  EXPECT_LT(out.min_x, kCornered.x - 0.25);
  EXPECT_GT(out.min_x, kCornered.x - 0.45);
  EXPECT_FALSE(out.collided);
  EXPECT_NE(out.first_back_up.find("every forward trajectory ran into an obstacle"), std::string::npos)
      << out.first_back_up;
  EXPECT_NE(out.first_back_up.find("footprint"), std::string::npos) << out.first_back_up;
}

TEST(PlannerBackUp, NotIntoAWallBehindTheRobot)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  box(m, 1.6, 1.5, 1.7, 3.5);
  Costmap room = m;
  box(m, 1.0, 1.5, 1.1, 3.5);  // its band ends at x = 1.3, 0.03 m behind the robot's centre
  Planner on = cornerPlanner(2.0);
  const Drive d = drive(on, m, kCornered, 10.0);
  std::printf("wall 0.03 m behind: %d cycles backing; refusal: %s\n", d.backing_cycles, on.backUpRefusal().c_str());
  EXPECT_FALSE(d.collided);
  EXPECT_EQ(d.backing_cycles, 0);
  EXPECT_GE(d.back_ups, 1) << "it was due";
  EXPECT_NE(on.backUpRefusal().find("footprint"), std::string::npos) << on.backUpRefusal();
  // a wall whose band ends 0.23 m behind: it backs up as far as the reversing rollout stays free
  box(room, 0.8, 1.5, 0.9, 3.5);
  Planner partly = cornerPlanner(2.0);
  const Drive p = drive(partly, room, kCornered, 10.0);
  std::printf("wall 0.23 m behind: min x %.2f, %d cycles backing; refusal: %s\n", p.min_x, p.backing_cycles,
              partly.backUpRefusal().c_str());
  EXPECT_FALSE(p.collided);
  EXPECT_GT(p.backing_cycles, 0);
  EXPECT_GT(p.min_x, 1.1);
  EXPECT_NE(partly.backUpRefusal().find("footprint"), std::string::npos) << partly.backUpRefusal();
}

TEST(PlannerBackUp, NotAwayFromAPersonStandingInTheWay)
{
  // the same, but what blocks the way is a tracked person's body (lethal in the costmap, as the social
  // layer draws it): that is waited for (or evaded), not a corner
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  box(m, 1.6, 2.3, 1.8, 2.7);
  Planner on = cornerPlanner(2.0);
  on.setPeople({ PredictedPerson{ social_layer::core::PersonState{ 1.7, 2.5, 0.0, 0.0 }, 0.0 } });
  const Drive d = drive(on, m, kCornered, 10.0);
  EXPECT_EQ(d.back_ups, 0);
  EXPECT_EQ(d.backing_cycles, 0);
}

TEST(PlannerBackUp, ANewGoalEndsABackUpAndClearsTheCount)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  box(m, 1.6, 1.5, 1.7, 3.5);
  Planner on = cornerPlanner(2.0);
  double v = 0.0;
  for (int k = 0; k < 21 && !on.backingUp(); ++k)
    v = on.computeVelocityCommands(kCornered, v, 0.0, m.view()).v;
  ASSERT_TRUE(on.backingUp());
  on.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  EXPECT_FALSE(on.backingUp());
  EXPECT_EQ(on.backUp().count(), 0);
}
