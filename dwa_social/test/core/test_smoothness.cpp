// The smoothness critic: the cost of reversing the turn direction of the previous command (the measured w
// before the first command), nothing for easing off or turning on, forgetting on a new goal, and its
// normalisation through the scorer.
#include <gtest/gtest.h>

#include <memory>

#include "dwa_social/core/scorer.h"
#include "dwa_social/critics/smoothness.h"

using namespace dwa_social;
using core::Trajectory;

namespace
{
Trajectory turning(double w)
{
  Trajectory t;
  t.v = 0.3;
  t.w = w;
  t.dt = 0.1;
  t.poses = { core::Pose2{ 0, 0, 0 }, core::Pose2{ 0.03, 0, 0.1 * w } };
  return t;
}
}  // namespace

TEST(SmoothnessCritic, CostsOnlyHowFarATrajectoryReversesThePreviousTurn)
{
  critics::SmoothnessCritic critic(1.0, 1.0);
  core::CriticContext ctx;
  ctx.w = 0.4;  // measured, used until a command was given
  critic.prepare(ctx);
  EXPECT_DOUBLE_EQ(critic.reference(), 0.4);
  EXPECT_DOUBLE_EQ(critic.score(turning(-0.3), core::FootprintStats{}).raw, 0.3);
  EXPECT_DOUBLE_EQ(critic.score(turning(0.1), core::FootprintStats{}).raw, 0.0);  // easing off: free
  EXPECT_DOUBLE_EQ(critic.score(turning(0.8), core::FootprintStats{}).raw, 0.0);  // turning on: free
  critic.onCommand(core::Pose2{}, 0.3, -0.2);
  critic.prepare(ctx);  // the commanded w wins over the (noisy) measured one
  EXPECT_DOUBLE_EQ(critic.reference(), -0.2);
  EXPECT_DOUBLE_EQ(critic.score(turning(0.3), core::FootprintStats{}).raw, 0.3);
  EXPECT_DOUBLE_EQ(critic.score(turning(-0.5), core::FootprintStats{}).raw, 0.0);
  critic.onCommand(core::Pose2{}, 0.3, 0.03);  // inside the deadband: the last direction (-0.2) is kept
  critic.prepare(ctx);
  EXPECT_DOUBLE_EQ(critic.reference(), -0.2);
  EXPECT_DOUBLE_EQ(critic.score(turning(0.1), core::FootprintStats{}).raw, 0.1);
  for (int k = 1; k < critics::SmoothnessCritic::kHoldCommands; ++k)
    critic.onCommand(core::Pose2{}, 0.3, 0.0);
  critic.prepare(ctx);
  EXPECT_DOUBLE_EQ(critic.reference(), -0.2);  // still held after kHoldCommands commands near zero
  critic.onCommand(core::Pose2{}, 0.3, 0.0);
  critic.prepare(ctx);
  EXPECT_DOUBLE_EQ(critic.reference(), 0.0);  // then released: either way is free again
  EXPECT_DOUBLE_EQ(critic.score(turning(0.3), core::FootprintStats{}).raw, 0.0);
  critics::SmoothnessCritic fresh(1.0, 1.0);  // a reference inside the deadband has no direction
  ctx.w = 0.02;
  fresh.prepare(ctx);
  EXPECT_DOUBLE_EQ(fresh.score(turning(-0.6), core::FootprintStats{}).raw, 0.0);
  ctx.w = 0.4;
  critic.reset();  // new goal
  critic.prepare(ctx);
  EXPECT_DOUBLE_EQ(critic.reference(), 0.4);
}

TEST(SmoothnessCritic, IsACostNormalisedWithItsFloor)
{
  // Floor 1 rad/s: a reversal to -0.2 rad/s costs 0.2 * weight even when it is the largest of the set.
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<critics::SmoothnessCritic>(2.0, 1.0));
  core::CriticContext ctx;
  ctx.w = 0.3;
  scorer.prepare(ctx);
  core::ScoreTable table;
  table.reset(2, 1);
  scorer.scoreCandidate(0, turning(0.0), core::FootprintStats{}, table);
  scorer.scoreCandidate(1, turning(-0.2), core::FootprintStats{}, table);
  scorer.finalise(table);
  EXPECT_DOUBLE_EQ(table.contribution(0, 0), 0.0);
  EXPECT_NEAR(table.contribution(1, 0), -0.4, 1e-12);
  EXPECT_EQ(table.best(), 0);
}
