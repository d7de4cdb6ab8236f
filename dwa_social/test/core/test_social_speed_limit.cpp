// The social speed limit (V_s near people ahead): the function, and the planner slowing down for a
// person beside its way instead of passing at full speed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "dwa_social/core/planner.h"
#include "dwa_social/core/social_speed_limit.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social::core;
using social_layer::core::PersonState;

namespace
{
PredictedPerson standing(double x, double y, double age = 0.0)
{
  return PredictedPerson{ PersonState{ x, y, 0.0, 0.0 }, age };
}
const SocialSpeedLimitParams kSlow{ 1.5, 0.2 };
const double kContact = 0.45;  // robot 0.2 + body 0.25
}  // namespace

TEST(SocialSpeedLimit, OffOrNobodyNearGivesTheStaticLimit)
{
  const Pose2 robot{ 0.0, 0.0, 0.0 };
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, { standing(0.8, 0.0) }, kContact, 0.5, SocialSpeedLimitParams{ 0.0, 0.2 }),
                   0.5);
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, {}, kContact, 0.5, kSlow), 0.5);
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, { standing(1.6, 0.0) }, kContact, 0.5, kSlow), 0.5);
}

TEST(SocialSpeedLimit, FallsLinearlyToTheSlowSpeedAtContact)
{
  const Pose2 robot{ 0.0, 0.0, 0.0 };
  EXPECT_NEAR(socialSpeedLimit(robot, { standing(kContact, 0.0) }, kContact, 0.5, kSlow), 0.2, 1e-12);
  EXPECT_NEAR(socialSpeedLimit(robot, { standing(0.1, 0.0) }, kContact, 0.5, kSlow), 0.2, 1e-12);  // inside
  const double mid = 0.5 * (kContact + 1.5);
  EXPECT_NEAR(socialSpeedLimit(robot, { standing(0.0, mid) }, kContact, 0.5, kSlow), 0.35, 1e-12);  // beside
  // The nearest person ahead decides.
  EXPECT_NEAR(socialSpeedLimit(robot, { standing(1.4, 0.0), standing(0.0, -mid) }, kContact, 0.5, kSlow), 0.35, 1e-12);
}

TEST(SocialSpeedLimit, APersonBehindDoesNotSlowTheRobot)
{
  const Pose2 robot{ 0.0, 0.0, M_PI / 2 };  // facing +y
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, { standing(0.0, -0.8) }, kContact, 0.5, kSlow), 0.5);
  EXPECT_LT(socialSpeedLimit(robot, { standing(0.0, 0.8) }, kContact, 0.5, kSlow), 0.5);
}

TEST(SocialSpeedLimit, PeopleAreTakenWhereTheyAreNowAndNonFiniteOnesSkipped)
{
  const Pose2 robot{ 0.0, 0.0, 0.0 };
  // Measured 0.5 s ago at 3 m walking towards the robot at 2 m/s: now at 2 m, beyond slow_distance.
  const PredictedPerson walker{ PersonState{ 3.0, 0.0, -2.0, 0.0 }, 0.5 };
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, { walker }, kContact, 0.5, kSlow), 0.5);
  const PredictedPerson closer{ PersonState{ 2.0, 0.0, -2.0, 0.0 }, 0.5 };  // now at 1 m
  EXPECT_LT(socialSpeedLimit(robot, { closer }, kContact, 0.5, kSlow), 0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(socialSpeedLimit(robot, { PredictedPerson{ PersonState{ nan, 0.0, 0.0, 0.0 }, 0.0 },
                                             standing(0.5, 0.0, nan) },
                                    kContact, 0.5, kSlow),
                   0.5);
}

TEST(SocialSpeedLimit, ValidationNamesTheParameter)
{
  for (const SocialSpeedLimitParams& bad : { SocialSpeedLimitParams{ -1.0, 0.2 }, SocialSpeedLimitParams{ 1.5, -0.1 } })
  {
    try
    {
      bad.validate();
      ADD_FAILURE() << "accepted " << bad.slow_distance << ", " << bad.slow_speed;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("people_slow_"), std::string::npos) << e.what();
    }
  }
}

TEST(SocialSpeedLimit, ThePlannerSlowsDownPassingAPersonBesideItsWay)
{
  // Free 5 x 5 m map, goal 3 m ahead, a person standing 0.7 m to the side of
  // the straight line 0.6 m ahead.
  social_layer::core::Costmap m(100, 100, 0.05, 0.0, 0.0);
  auto run = [&](double slow_distance) {
    PlannerParams p;
    p.limits.max_vel_x = 0.5;
    p.social_speed = SocialSpeedLimitParams{ slow_distance, 0.2 };
    Planner planner(p);
    planner.setFootprint(social_layer::core::makeCircularFootprint(0.2));
    planner.setGoal(Pose2{ 4.5, 1.5, 0.0 });
    planner.setPeople({ standing(2.1, 2.2) });
    const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.5, 1.5, 0.0 }, 0.5, 0.0, m.view());
    EXPECT_EQ(r.status, PlanStatus::kFollowing) << r.reason;
    return std::make_pair(r.v, planner.socialSpeedLimit());
  };
  const auto off = run(0.0), on = run(1.5);
  EXPECT_DOUBLE_EQ(off.second, 0.5);
  // 0.92 m away: limit 0.2 + 0.3 * (0.92 - 0.45) / 1.05 = 0.334 m/s, below what the planner picks without it.
  EXPECT_NEAR(on.second, 0.2 + 0.3 * (std::hypot(0.6, 0.7) - 0.45) / 1.05, 1e-9);
  EXPECT_GT(off.first, on.second + 0.03);
  EXPECT_LE(on.first, on.second + 1e-9);
  EXPECT_LT(on.first, off.first);
}
