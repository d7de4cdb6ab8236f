// Every critic on hand-made trajectories, the Fox normalisation over the candidate set, and rejections
// that carry the critic's name.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dwa_social/core/scorer.h"
#include "dwa_social/critics/clearance.h"
#include "dwa_social/critics/heading.h"
#include "dwa_social/critics/oscillation.h"
#include "dwa_social/critics/path_alignment.h"
#include "dwa_social/critics/progress.h"
#include "dwa_social/critics/social_cost.h"
#include "dwa_social/critics/velocity.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social;
using core::Pose2;
using core::Trajectory;

namespace
{
Trajectory endingAt(Pose2 end, double v = 0.3, double w = 0.0)
{
  Trajectory t;
  t.v = v;
  t.w = w;
  t.dt = 0.1;
  t.poses = { Pose2{ 0, 0, 0 }, end };
  return t;
}

// A critic with fixed raw values per v, to test the scorer alone.
class TableCritic : public core::Critic
{
public:
  TableCritic(const std::string& name, double weight, bool cost, double floor = 0.0)
    : Critic(name, weight), cost_(cost), floor_(floor)
  {
  }
  bool isCost() const override { return cost_; }
  double normalisationFloor() const override { return floor_; }
  core::CriticScore score(const Trajectory& t, const core::FootprintStats&) const override
  {
    if (t.v < 0)
      return core::CriticScore::reject("negative v is refused by this test critic");
    return core::CriticScore::value(t.v * 10.0);
  }

private:
  bool cost_;
  double floor_;
};
}  // namespace

TEST(HeadingCritic, IsPiMinusAngleToTheGoalAtThePredictedPose)
{
  critics::HeadingCritic h(1.0, 1.0);
  core::CriticContext ctx;
  ctx.goal = Pose2{ 5.0, 0.0, 0.0 };
  h.prepare(ctx);
  core::FootprintStats s;
  EXPECT_NEAR(h.score(endingAt(Pose2{ 1, 0, 0 }), s).raw, M_PI, 1e-12);  // facing the goal
  EXPECT_NEAR(h.score(endingAt(Pose2{ 1, 0, M_PI / 2 }), s).raw, M_PI / 2, 1e-12);
  EXPECT_NEAR(h.score(endingAt(Pose2{ 1, 0, -M_PI }), s).raw, 0.0, 1e-12);  // facing away
  // from (1, 4) the goal (5, 0) is at -45 deg
  EXPECT_NEAR(h.score(endingAt(Pose2{ 1, 4, 0 }), s).raw, M_PI - M_PI / 4, 1e-12);
}

TEST(HeadingCritic, AimsAtACarrotOnThePlanWhenTheGoalIsFar)
{
  critics::HeadingCritic h(1.0, 1.0);
  core::Path2 plan = { { 0, 0 }, { 0, 2 }, { 4, 2 } };  // goes up first, then right
  core::CriticContext ctx;
  ctx.robot = Pose2{ 0, 0, 0 };
  ctx.goal = Pose2{ 4, 2, 0 };
  ctx.plan = &plan;
  ctx.plan_nearest = 0;
  h.prepare(ctx);
  EXPECT_NEAR(h.target().x, 0.0, 1e-12);
  EXPECT_NEAR(h.target().y, 1.0, 1e-12);
  core::FootprintStats s;
  EXPECT_GT(h.score(endingAt(Pose2{ 0, 0.1, M_PI / 2 }), s).raw, h.score(endingAt(Pose2{ 0.1, 0, 0 }), s).raw);
  // near the goal the goal itself is the target
  ctx.robot = Pose2{ 3.5, 2, 0 };
  ctx.plan_nearest = 2;
  h.prepare(ctx);
  EXPECT_NEAR(h.target().x, 4.0, 1e-12);
}

TEST(HeadingCritic, MaxAngleRejectsDrivingAwayFromTheTargetButNeverTurningInPlaceOrTurningBack)
{
  core::CriticContext ctx;
  ctx.robot = Pose2{ 0, 0, 0 };
  ctx.goal = Pose2{ 5.0, 0.0, 0.0 };
  core::FootprintStats s;
  critics::HeadingCritic off(1.0, 1.0);  // max_angle 0: scores only, as before
  off.prepare(ctx);
  EXPECT_TRUE(off.score(endingAt(Pose2{ 0.1, -0.3, -2.5 }, 0.5, -1.0), s).ok);

  critics::HeadingCritic h(1.0, 1.0, false, M_PI / 2);
  h.prepare(ctx);  // the robot faces the goal: theta_g 0
  EXPECT_TRUE(h.score(endingAt(Pose2{ 0.5, 0.0, 0.0 }, 0.5), s).ok);
  EXPECT_TRUE(h.score(endingAt(Pose2{ 0.3, -0.3, -1.2 }, 0.5, -0.7), s).ok);  // a swerve within 90 deg
  const core::CriticScore loop = h.score(endingAt(Pose2{ 0.1, -0.4, -2.5 }, 0.5, -1.0), s);  // a loop's first half
  EXPECT_FALSE(loop.ok);
  EXPECT_STREQ(loop.reason, critics::HeadingCritic::kRejectReason);
  EXPECT_NEAR(loop.detail, 2.5, 1e-9);  // the end's angle to the route's direction (robot -> goal), rad
  EXPECT_TRUE(h.score(endingAt(Pose2{ 0.0, 0.0, -2.5 }, 0.0, -1.0), s).ok);  // turning in place
  EXPECT_TRUE(h.score(endingAt(Pose2{ -0.2, 0.0, 0.0 }, -0.1), s).ok);  // reversing

  // A robot already facing away (theta_g 2.8 rad) may arc back toward the goal, not farther away.
  ctx.robot = Pose2{ 0, 0, 2.8 };
  h.prepare(ctx);
  EXPECT_TRUE(h.score(endingAt(Pose2{ -0.3, 0.2, 2.2 }, 0.4, -0.6), s).ok);
  EXPECT_FALSE(h.score(endingAt(Pose2{ -0.4, 0.0, 3.1 }, 0.4, 0.3), s).ok);
  // and the rejection follows a live retune
  h.setMaxAngle(0.0);
  EXPECT_TRUE(h.score(endingAt(Pose2{ -0.4, 0.0, 3.1 }, 0.4, 0.3), s).ok);
}

TEST(HeadingCritic, MaxAngleJudgesTheRouteDirectionSeenFromTheRobotSoANearGoalCanBeDrivenPast)
{
  core::FootprintStats s;
  critics::HeadingCritic h(1.0, 1.0, false, 2.0);
  core::CriticContext ctx;
  ctx.robot = Pose2{ 0, 0, 0 };
  ctx.goal = Pose2{ 0.3, 0.0, 0.0 };
  h.prepare(ctx);
  // the end lies 0.5 m past the goal, which it sees behind it: no turn away from the route
  const Trajectory past = endingAt(Pose2{ 0.8, 0.0, 0.0 }, 0.5);
  EXPECT_TRUE(h.score(past, s).ok);
  EXPECT_LT(h.score(past, s).raw, 0.1);  // the heading term itself still dislikes it
  // on the goal (within 0.05 m) the route has no direction: nothing is refused
  ctx.goal = Pose2{ 0.02, 0.0, 0.0 };
  h.prepare(ctx);
  EXPECT_TRUE(h.score(endingAt(Pose2{ 0.1, -0.4, -2.9 }, 0.5, -1.0), s).ok);
}

TEST(ClearanceCritic, ReturnsTheTrajectorysMinimumClearance)
{
  critics::ClearanceCritic c(1.0);
  core::FootprintStats s;
  s.min_clearance = 0.37;
  EXPECT_FALSE(c.isCost());
  EXPECT_DOUBLE_EQ(c.score(endingAt(Pose2{}), s).raw, 0.37);
}

TEST(VelocityCritic, ScoresForwardSpeedAndNothingForReversing)
{
  critics::VelocityCritic c(1.0);
  core::FootprintStats s;
  EXPECT_DOUBLE_EQ(c.score(endingAt(Pose2{}, 0.42), s).raw, 0.42);
  EXPECT_DOUBLE_EQ(c.score(endingAt(Pose2{}, -0.2), s).raw, 0.0);
}

TEST(SocialCostCritic, IsACostEqualToTheSweptSocialCost)
{
  critics::SocialCostCritic c(1.0, 20.0);
  core::FootprintStats s;
  s.social_cost = 123.0;
  EXPECT_TRUE(c.isCost());
  EXPECT_DOUBLE_EQ(c.normalisationFloor(), 20.0);
  EXPECT_DOUBLE_EQ(c.score(endingAt(Pose2{}), s).raw, 123.0);
}

TEST(PathAlignmentCritic, DistanceOfThePredictedPoseToThePlan)
{
  social_layer::core::Costmap m(100, 100, 0.05, 0.0, 0.0);
  core::CostmapView view;
  view.setFootprint(social_layer::core::makeCircularFootprint(0.1));
  view.update(m.view());
  core::Path2 plan = { { 0.5, 2.5 }, { 4.5, 2.5 } };  // horizontal line y = 2.5
  critics::PathAlignmentCritic c(1.0, 0.2);
  core::CriticContext ctx;
  ctx.plan = &plan;
  ctx.view = &view;
  c.prepare(ctx);
  core::FootprintStats s;
  EXPECT_NEAR(c.score(endingAt(Pose2{ 2.0, 2.5, 0 }), s).raw, 0.0, 0.03);
  EXPECT_NEAR(c.score(endingAt(Pose2{ 2.0, 3.0, 0 }), s).raw, 0.5, 0.03);
  EXPECT_NEAR(c.score(endingAt(Pose2{ 2.0, 1.7, 0 }), s).raw, 0.8, 0.03);
  // no plan: neutral
  core::Path2 empty;
  ctx.plan = &empty;
  c.prepare(ctx);
  EXPECT_DOUBLE_EQ(c.score(endingAt(Pose2{ 2.0, 3.0, 0 }), s).raw, 0.0);
}

TEST(OscillationCritic, RefusesFlippingBackUntilTheRobotMoved)
{
  critics::OscillationCritic c(0.1, 0.3);
  core::FootprintStats s;
  c.onCommand(Pose2{ 0, 0, 0 }, 0.0, 0.5);  // turning left
  EXPECT_TRUE(c.score(endingAt(Pose2{}, 0.0, -0.5), s).ok);  // no flip yet
  c.onCommand(Pose2{ 0, 0, 0.05 }, 0.0, -0.5);  // flipped to right
  const auto back = c.score(endingAt(Pose2{}, 0.0, 0.4), s);
  EXPECT_FALSE(back.ok);  // flipping back to left refused
  EXPECT_NE(std::string(back.reason).find("reverse w"), std::string::npos);
  EXPECT_TRUE(c.score(endingAt(Pose2{}, 0.0, -0.4), s).ok);
  EXPECT_TRUE(c.score(endingAt(Pose2{}, 0.2, 0.0), s).ok);
  c.onCommand(Pose2{ 0, 0, 0.05 - 0.35 }, 0.0, -0.5);  // turned 0.35 rad since the flip: reset
  EXPECT_TRUE(c.score(endingAt(Pose2{}, 0.0, 0.4), s).ok);
  c.onCommand(Pose2{}, 0.0, 0.5);
  c.onCommand(Pose2{}, 0.0, -0.5);
  c.reset();  // a new goal forgets
  EXPECT_TRUE(c.score(endingAt(Pose2{}, 0.0, 0.4), s).ok);
}

TEST(Scorer, NormalisesEachCriticByItsLargestValueAndSubtractsCosts)
{
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<TableCritic>("benefit", 2.0, false));
  scorer.addCritic(std::make_unique<TableCritic>("cost", 1.0, true));
  core::ScoreTable table;
  table.reset(3, 2);
  core::FootprintStats s;
  const double vs[3] = { 0.1, 0.2, 0.4 };
  for (std::size_t i = 0; i < 3; ++i)
    scorer.scoreCandidate(i, endingAt(Pose2{}, vs[i]), s, table);
  scorer.finalise(table);
  // raw 1, 2, 4 -> normalised 0.25, 0.5, 1
  EXPECT_DOUBLE_EQ(table.normalised(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(table.normalised(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(table.contribution(1, 0), 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(table.contribution(1, 1), -1.0 * 0.5);
  EXPECT_DOUBLE_EQ(table.total(2), 2.0 - 1.0);
  EXPECT_EQ(table.best(), 2);
}

TEST(Scorer, NormalisationFloorKeepsTinyDifferencesSmall)
{
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<TableCritic>("cost", 1.0, true, 100.0));
  core::ScoreTable table;
  table.reset(2, 1);
  core::FootprintStats s;
  scorer.scoreCandidate(0, endingAt(Pose2{}, 0.1), s, table);
  scorer.scoreCandidate(1, endingAt(Pose2{}, 0.2), s, table);
  scorer.finalise(table);
  EXPECT_DOUBLE_EQ(table.normalised(1, 0), 0.02);  // 2 / max(2, 100)
}

TEST(Scorer, RejectionCarriesTheCriticNameAndIsExcludedFromNormalisation)
{
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<TableCritic>("picky", 1.0, false));
  core::ScoreTable table;
  table.reset(2, 1);
  core::FootprintStats s;
  scorer.scoreCandidate(0, endingAt(Pose2{}, -5.0), s, table);
  scorer.scoreCandidate(1, endingAt(Pose2{}, 0.1), s, table);
  scorer.finalise(table);
  ASSERT_TRUE(table.rejected(0));
  EXPECT_STREQ(table.rejection(0).critic, "picky");
  EXPECT_NE(table.rejection(0).describe().find("negative v"), std::string::npos);
  EXPECT_DOUBLE_EQ(table.normalised(1, 0), 1.0);
  EXPECT_EQ(table.best(), 1);
  EXPECT_EQ(table.admissibleCount(), 1u);
}

TEST(Scorer, AllRejectedHasNoBest)
{
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<TableCritic>("picky", 1.0, false));
  core::ScoreTable table;
  table.reset(1, 1);
  core::FootprintStats s;
  scorer.scoreCandidate(0, endingAt(Pose2{}, -1.0), s, table);
  scorer.finalise(table);
  EXPECT_EQ(table.best(), -1);
}


TEST(ProgressCritic, AdvanceAlongThePlanNotSpeed)
{
  // plan: along x from the robot, then up (an L), 5 cm vertices as the A* gives them
  core::Path2 plan;
  for (int k = 0; k <= 60; ++k)
    plan.push_back(social_layer::core::Point2{ 0.05 * k, 0.0 });
  for (int k = 1; k <= 40; ++k)
    plan.push_back(social_layer::core::Point2{ 3.0, 0.05 * k });
  critics::ProgressCritic c(1.0, 0.25);
  core::CriticContext ctx;
  ctx.robot = Pose2{ 0.0, 0.0, 0.0 };
  ctx.plan = &plan;
  ctx.plan_nearest = 0;
  ctx.goal = Pose2{ 3.0, 2.0, 0.0 };
  c.prepare(ctx);
  core::FootprintStats st;
  EXPECT_NEAR(c.score(endingAt(Pose2{ 0.8, 0.0, 0.0 }), st).raw, 0.8, 1e-9);
  EXPECT_NEAR(c.score(endingAt(Pose2{ 0.8, 0.4, 0.0 }), st).raw, 0.8, 1e-9);  // sideways offset: same progress
  // a loop back to (nearly) where it started at full speed makes (nearly) none ...
  EXPECT_NEAR(c.score(endingAt(Pose2{ 0.05, 0.1, 3.0 }, 0.5, 1.0), st).raw, 0.05, 1e-9);
  // ... driving away from the goal is negative, and around the corner it is the arc length
  EXPECT_LT(c.score(endingAt(Pose2{ -0.5, 0.0, 3.1 }), st).raw, 0.0);
  EXPECT_NEAR(c.arcLengthAt(3.1, 1.0), 4.0, 1e-9);
  // the robot already 1 m along: progress counts from there
  ctx.robot = Pose2{ 1.0, 0.1, 0.0 };
  ctx.plan_nearest = 20;
  c.prepare(ctx);
  EXPECT_NEAR(c.score(endingAt(Pose2{ 1.5, 0.0, 0.0 }), st).raw, 0.5, 1e-9);
  // without a plan: the decrease of the distance to the goal
  ctx.plan = nullptr;
  ctx.robot = Pose2{ 0.0, 0.0, 0.0 };
  c.prepare(ctx);
  EXPECT_NEAR(c.score(endingAt(Pose2{ 3.0, 0.0, 0.0 }), st).raw, std::hypot(3.0, 2.0) - 2.0, 1e-9);
  EXPECT_FALSE(c.isCost());
}
