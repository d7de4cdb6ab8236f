// Rollout kinematics: the paper's Euler integration, step counts from the granularities.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dwa_social/core/rollout.h"

using namespace dwa_social::core;

TEST(Rollout, StraightLineAdvancesVTimesSimTime)
{
  RolloutParams p;
  p.sim_time = 2.0;
  p.sim_granularity = 0.1;
  p.time_granularity = 0.0;  // distance only
  Trajectory t;
  rollout(Pose2{ 1.0, 2.0, M_PI / 2 }, 0.5, 0.0, p, t);
  ASSERT_EQ(t.poses.size(), 11u);  // 0.5 * 2 / 0.1 = 10 steps
  EXPECT_NEAR(t.dt, 0.2, 1e-12);
  EXPECT_NEAR(t.poses.back().x, 1.0, 1e-9);
  EXPECT_NEAR(t.poses.back().y, 3.0, 1e-9);
  EXPECT_NEAR(t.arcLength(10), 1.0, 1e-12);
  EXPECT_NEAR(t.duration(), 2.0, 1e-12);
}

TEST(Rollout, FollowsThePapersEulerStepExactly)
{
  RolloutParams p;
  p.sim_time = 0.3;
  p.sim_granularity = 0.1;
  p.angular_sim_granularity = 10.0;
  p.time_granularity = 0.0;
  Trajectory t;
  rollout(Pose2{ 0.0, 0.0, 0.0 }, 1.0, 1.0, p, t);
  ASSERT_EQ(t.poses.size(), 4u);  // 0.3 m / 0.1 m = 3 steps of dt = 0.1
  // x_{k+1} = x_k + v dt cos th_k, th_{k+1} = th_k + w dt
  double x = 0, y = 0, th = 0;
  for (int k = 0; k < 3; ++k)
  {
    x += 0.1 * std::cos(th);
    y += 0.1 * std::sin(th);
    th += 0.1;
  }
  EXPECT_DOUBLE_EQ(t.poses[3].x, x);
  EXPECT_DOUBLE_EQ(t.poses[3].y, y);
  EXPECT_DOUBLE_EQ(t.poses[3].theta, th);
  EXPECT_NEAR(t.poses[1].x, 0.1, 1e-12);
  EXPECT_NEAR(t.poses[1].y, 0.0, 1e-12);
}

TEST(Rollout, ArcEndsNearTheCircleForFineSteps)
{
  RolloutParams p;
  p.sim_time = M_PI;  // half a circle at w = 1
  p.sim_granularity = 0.001;
  Trajectory t;
  rollout(Pose2{ 0.0, 0.0, 0.0 }, 0.5, 1.0, p, t);
  // radius v / w = 0.5: the half circle ends at (0, 1) facing -x
  EXPECT_NEAR(t.poses.back().x, 0.0, 2e-3);
  EXPECT_NEAR(t.poses.back().y, 1.0, 2e-3);
  EXPECT_NEAR(std::remainder(t.poses.back().theta - M_PI, 2 * M_PI), 0.0, 1e-9);
}

TEST(Rollout, RotationInPlaceIsLimitedByAngularGranularity)
{
  RolloutParams p;
  p.sim_time = 1.0;
  p.angular_sim_granularity = 0.1;
  p.time_granularity = 0.0;
  EXPECT_EQ(rolloutSteps(0.0, 1.0, p), 10);
  EXPECT_EQ(rolloutSteps(0.0, 0.0, p), 1);
  Trajectory t;
  rollout(Pose2{ 2.0, 2.0, 0.0 }, 0.0, -1.0, p, t);
  EXPECT_NEAR(t.poses.back().x, 2.0, 1e-12);
  EXPECT_NEAR(t.poses.back().theta, -1.0, 1e-12);
}

TEST(Rollout, TimeGranularityGivesStandingAndSlowTrajectoriesAPoseEveryStep)
{
  RolloutParams p;  // sim_time 1.7 s, 0.025 m, 0.1 rad
  p.time_granularity = 0.1;
  EXPECT_EQ(rolloutSteps(0.0, 0.0, p), 17);  // standing still: one pose at 1.7 s without it
  EXPECT_EQ(rolloutSteps(0.05, 0.0, p), 17);  // 0.085 m: 4 poses by distance
  EXPECT_EQ(rolloutSteps(0.5, 0.0, p), 34);  // by distance (0.85 m / 0.025 m) when that is finer
  Trajectory t;
  rollout(Pose2{ 1.0, 1.0, 0.0 }, 0.0, 0.0, p, t);
  ASSERT_EQ(t.poses.size(), 18u);
  EXPECT_NEAR(t.dt, 0.1, 1e-12);
  EXPECT_NEAR(t.poses.back().x, 1.0, 1e-12);
  EXPECT_NEAR(t.duration(), 1.7, 1e-12);
  p.time_granularity = 0.0;
  EXPECT_EQ(rolloutSteps(0.0, 0.0, p), 1);
  p.time_granularity = -0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(Rollout, BufferIsReusedAcrossCalls)
{
  RolloutParams p;
  Trajectory t;
  rollout(Pose2{}, 0.5, 0.0, p, t);
  const Pose2* data = t.poses.data();
  rollout(Pose2{}, 0.3, 0.2, p, t);  // fewer poses: no reallocation
  EXPECT_EQ(t.poses.data(), data);
}

TEST(Rollout, ValidateNamesTheParameter)
{
  RolloutParams p;
  p.sim_granularity = 0.0;
  try
  {
    p.validate();
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("sim_granularity"), std::string::npos);
  }
}
