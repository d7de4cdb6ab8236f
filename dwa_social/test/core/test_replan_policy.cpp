// Replanning hysteresis and the person-on-the-goal test: the two decisions the navigator takes before
// (re)planning, ROS-free.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cost_blob.h"
#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/goal_blockage.h"
#include "dwa_social/core/replan_policy.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social::core;

TEST(ReplanPolicy, KeepsTheFollowedPlanUnlessClearlyCheaper)
{
  const ReplanPolicy policy{ 0.2 };
  EXPECT_FALSE(policy.adoptNew(10.0, 9.0));   // 10 % cheaper: keep
  EXPECT_FALSE(policy.adoptNew(10.0, 8.0));   // exactly 20 %: keep
  EXPECT_TRUE(policy.adoptNew(10.0, 7.9));
  EXPECT_FALSE(policy.adoptNew(10.0, 12.0));  // dearer: keep
}

TEST(ReplanPolicy, AdoptsWhenThereIsNoUsablePlanAndNeverAnInfiniteOne)
{
  const ReplanPolicy policy{ 0.2 };
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(policy.adoptNew(inf, 50.0));  // the followed plan is blocked
  EXPECT_TRUE(policy.adoptNew(nan, 50.0));  // there is none (new goal)
  EXPECT_TRUE(policy.adoptNew(-1.0, 50.0));
  EXPECT_FALSE(policy.adoptNew(10.0, inf));
  EXPECT_FALSE(policy.adoptNew(nan, nan));
  const ReplanPolicy always{ 0.0 };
  EXPECT_TRUE(always.adoptNew(10.0, 9.99));
}

TEST(ReplanPolicy, ValidationNamesTheParameter)
{
  for (double bad : { -0.1, 1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    try
    {
      ReplanPolicy{ bad }.validate();
      FAIL() << bad;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("replan_hysteresis"), std::string::npos);
    }
  }
  EXPECT_NO_THROW(ReplanPolicy{ 0.0 }.validate());
}

// Two routes around a block in the middle: after a small change of costs the A* alternates between
// them, the policy keeps the first one until the other is clearly better.
TEST(ReplanPolicy, NoSwingingBetweenTwoNearlyEqualRoutes)
{
  auto side = [](const Path2& p) {
    for (const auto& v : p)
      if (v.x > 2.0 && v.x < 3.0)
        return v.y > 1.5 ? +1 : -1;
    return 0;
  };
  // Replans ten times; before each, a slight cost lands on the followed side (as a person's edge
  // moving there would add) and fades on the other. Returns the number of side switches.
  auto run = [&](double hysteresis, double lower_bound) {
    social_layer::core::Costmap m(100, 60, 0.05, 0.0, 0.0);
    for (unsigned i = 40; i < 60; ++i)
      for (unsigned j = 20; j < 40; ++j)
        m.setCost(i, j, social_layer::costs::LETHAL_OBSTACLE);
    GlobalPlanner gp(GlobalPlannerParams{});
    const ReplanPolicy policy{ hysteresis };
    Path2 followed = gp.makePlan(m.view(), 0.5, 1.5, 4.5, 1.5).path;
    EXPECT_NE(side(followed), 0);
    int switches = 0;
    for (int k = 0; k < 10; ++k)
    {
      const bool upper = side(followed) > 0;
      for (unsigned i = 40; i < 60; ++i)
        for (unsigned j = 10; j < 50; ++j)
          if (j < 20 || j >= 40)
            m.setCost(i, j, (j >= 40) == upper ? 20 : 0);
      const GlobalPlan fresh = gp.makePlan(m.view(), 0.5, 1.5, 4.5, 1.5);
      EXPECT_TRUE(fresh.ok);
      if (policy.adoptNew(gp.pathCost(m.view(), followed), fresh.cost, lower_bound))
      {
        switches += side(fresh.path) != side(followed);
        followed = fresh.path;
      }
    }
    return switches;
  };
  EXPECT_GE(run(0.0, 0.0), 5);  // always taking the cheapest swings every time
  EXPECT_EQ(run(0.2, 0.0), 0);
  EXPECT_EQ(run(0.5, 4.0), 0);  // the default, with the straight line 4 m as the lower bound
}

TEST(ReplanPolicy, SavingIsMeasuredAgainstTheExcessOverTheLowerBound)
{
  const ReplanPolicy policy{ 0.5 };
  // 30 m to go: the followed plan costs 33 (3 above the straight line), the new one 30.5: saves 2.5 of 3
  EXPECT_TRUE(policy.adoptNew(33.0, 30.5, 30.0));
  EXPECT_FALSE(policy.adoptNew(33.0, 30.5));       // against the whole cost it saves only 8 %
  EXPECT_FALSE(policy.adoptNew(33.0, 32.0, 30.0));  // saves 1 of 3: keep
  EXPECT_FALSE(policy.adoptNew(30.0, 30.0, 30.0));  // a straight free plan is never replaced by an equal one
  // a bound above the current cost (rounding, a stale goal) cannot make a dearer plan look cheaper
  EXPECT_FALSE(policy.adoptNew(10.0, 10.5, 12.0));
  EXPECT_TRUE(policy.adoptNew(10.0, 4.0, std::numeric_limits<double>::quiet_NaN()));  // bound ignored
}

// A long straight corridor plan; a person's personal space lands on it a few metres ahead (as when the
// first plan was made before the person was tracked). The detour around the space is taken whether the
// goal is 5 or 25 m away; a fraction of the whole cost (the old rule) keeps the long plan through it.
TEST(ReplanPolicy, TakesTheDetourWhenAPersonStepsOntoALongStraightPlan)
{
  for (const double length : { 5.0, 25.0 })
  {
    const unsigned nx = static_cast<unsigned>((length + 1.0) / 0.05);
    social_layer::core::Costmap m(nx, 80, 0.05, 0.0, 0.0);  // 4 m wide hall, start (0.5, 2), goal (length + 0.5, 2)
    GlobalPlanner gp(GlobalPlannerParams{});
    const Path2 followed = gp.makePlan(m.view(), 0.5, 2.0, length + 0.5, 2.0).path;
    // a standing person 0.3 m beside the line, 3 m ahead: a round Gaussian of 252 with sigma 0.5 m
    test::paintGaussian(m, 3.5, 2.3, 252.0, 0.5);
    const GlobalPlan fresh = gp.makePlan(m.view(), 0.5, 2.0, length + 0.5, 2.0);
    ASSERT_TRUE(fresh.ok);
    const double current = gp.pathCost(m.view(), followed);
    EXPECT_TRUE(ReplanPolicy{ 0.5 }.adoptNew(current, fresh.cost, length)) << "length " << length;
    if (length > 20.0)
      EXPECT_FALSE(ReplanPolicy{ 0.2 }.adoptNew(current, fresh.cost)) << "the old rule keeps it at " << length;
  }
}

TEST(GoalBlockage, PersonOnTheGoalIsFoundAtItsPredictedPosition)
{
  const Pose2 goal{ 5.0, 0.0, 0.0 };
  std::vector<PredictedPerson> people(2);
  people[0].state = { 1.0, 1.0, 0.0, 0.0 };
  people[1].state = { 5.3, 0.2, 0.0, 0.0 };
  EXPECT_EQ(personOnGoal(goal, people, 0.8), 1);
  EXPECT_EQ(personOnGoal(goal, people, 0.3), -1);
  // a person who was on the goal 2 s ago and walks away at 1 m/s is no longer on it
  people[1].state = { 5.0, 0.0, 0.0, 1.0 };
  people[1].age = 2.0;
  EXPECT_EQ(personOnGoal(goal, people, 0.8), -1);
  people[1].age = -1.0;  // a stamp from the future counts as now
  EXPECT_EQ(personOnGoal(goal, people, 0.8), 1);
  people[1].state.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(personOnGoal(goal, people, 0.8), -1);
  EXPECT_EQ(personOnGoal(goal, {}, 0.8), -1);
}
