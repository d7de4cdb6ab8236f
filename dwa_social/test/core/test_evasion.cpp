// Predicted distances used by the evasion (core/evasion.h), ROS-free.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dwa_social/core/evasion.h"
#include "dwa_social/core/rollout.h"

using namespace dwa_social::core;
namespace sl = social_layer::core;

namespace
{
Trajectory straight(double v, double dt, int n)
{
  Trajectory t;
  t.v = v;
  t.dt = dt;
  for (int k = 0; k <= n; ++k)
    t.poses.push_back(Pose2{ v * dt * k, 0.0, 0.0 });
  return t;
}
}  // namespace

TEST(Evasion, StandingStillInTheLineOfAWalkerFromBehindIsReached)
{
  // walker 2 m behind at 1.5 m/s: reaches the standing robot after 1.33 s
  const std::vector<PredictedPerson> people{ PredictedPerson{ sl::PersonState{ -2.0, 0.0, 1.5, 0.0 }, 0.0 } };
  EXPECT_NEAR(minPredictedDistanceStanding(Pose2{}, 1.7, 0.1, people, 3.0), 0.0, 0.16);
  // driving away at 0.5 m/s for 1.7 s keeps more distance (2 - 1.0 * 1.7 = 0.3 m)
  EXPECT_NEAR(minPredictedDistance(straight(0.5, 0.1, 17), people, 3.0), 0.3, 1e-9);
  // a horizon shorter than the meeting hides it
  EXPECT_NEAR(minPredictedDistanceStanding(Pose2{}, 1.7, 0.1, people, 0.5), 1.25, 1e-9);
}

TEST(Evasion, AgeAdvancesThePredictionAndNonFiniteOrNobodyIsFarAway)
{
  std::vector<PredictedPerson> people{ PredictedPerson{ sl::PersonState{ -2.0, 1.0, 1.0, 0.0 }, 1.0 } };
  // measured 1 s ago: now at x = -1, 1 m beside the line; nearest at t = 1 s (x = 0): 1 m
  EXPECT_NEAR(minPredictedDistanceStanding(Pose2{}, 2.0, 0.1, people, 3.0), 1.0, 1e-9);
  people.push_back(PredictedPerson{ sl::PersonState{ std::nan(""), 0.0, 0.0, 0.0 }, 0.0 });
  EXPECT_NEAR(minPredictedDistanceStanding(Pose2{}, 2.0, 0.1, people, 3.0), 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(minPredictedDistance(straight(0.3, 0.1, 10), {}, 3.0)));
}

TEST(Evasion, LookAheadContinuesTheTrajectoryStraightPastItsRollout)
{
  // walker 4 m behind at 1.56 m/s, robot ahead at 0.5 m/s: they meet after 4 / 1.06 = 3.8 s
  const std::vector<PredictedPerson> people{ PredictedPerson{ sl::PersonState{ -4.0, 0.0, 1.56, 0.0 }, 0.0 } };
  const Trajectory t = straight(0.5, 0.1, 17);  // the 1.7 s rollout: 4 - 1.06 * 1.7 = 2.2 m left
  EXPECT_NEAR(minPredictedDistance(t, people, 5.0), 4.0 - 1.06 * 1.7, 1e-9);
  // looking 3 s ahead, the robot going on at 0.5 m/s: 4 - 1.06 * 3 = 0.82 m
  EXPECT_NEAR(minPredictedDistance(t, people, 5.0, 3.0), 4.0 - 1.06 * 3.0, 1e-9);
  // 4 s ahead: they meet (0.04 m at 3.8 s on the 0.1 s grid)
  EXPECT_LT(minPredictedDistance(t, people, 5.0, 4.0), 0.1);
  // the prediction horizon still bounds it
  EXPECT_NEAR(minPredictedDistance(t, people, 3.0, 4.0), 4.0 - 1.06 * 3.0, 1e-9);
  // a look-ahead shorter than the rollout changes nothing
  EXPECT_NEAR(minPredictedDistance(t, people, 5.0, 1.0), 4.0 - 1.06 * 1.7, 1e-9);
}

TEST(Evasion, AStandingRolloutSeesAWalkerCrossingThroughTheRobotBetweenItsPoses)
{
  // crowd tuning set: a walker crosses 0.4 m in front of a standing robot 1 s from now. With distance and
  // angle granularity alone the standing rollout is one pose at 1.7 s, when the walker is 0.8 m away
  // again; evasion_time_step 0.1 s samples between the poses (and time_granularity gives the rollout
  // those poses itself).
  const std::vector<PredictedPerson> people{ PredictedPerson{ sl::PersonState{ 0.4, 1.0, 0.0, -1.0 }, 0.0 } };
  RolloutParams coarse;  // distance and angle only (the default)
  Trajectory standing;
  rollout(Pose2{}, 0.0, 0.0, coarse, standing);
  ASSERT_EQ(standing.poses.size(), 2u);
  EXPECT_GT(minPredictedDistance(standing, people, 3.0), 0.8);  // the poses only
  EXPECT_NEAR(minPredictedDistance(standing, people, 3.0, 0.0, 0.1), 0.4, 1e-9);
  RolloutParams fine;
  fine.time_granularity = 0.1;
  rollout(Pose2{}, 0.0, 0.0, fine, standing);
  ASSERT_EQ(standing.poses.size(), 18u);
  EXPECT_NEAR(minPredictedDistance(standing, people, 3.0), 0.4, 1e-9);
  // creeping at 0.05 m/s (4 poses by distance): the pass 1 s ahead is sampled too
  rollout(Pose2{}, 0.05, 0.0, coarse, standing);
  ASSERT_EQ(standing.poses.size(), 5u);
  EXPECT_LT(minPredictedDistance(standing, people, 3.0, 0.0, 0.1), 0.36 + 1e-9);
}
