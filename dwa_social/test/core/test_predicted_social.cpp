// The predictive social critic against hand computation of Kirby's personal space at the extrapolated
// person position, its horizon cap, the early exit by distance, its rejection (named through the
// scorer), weight 0 switching it off, and the planner's people input refusing non-finite people.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "dwa_social/core/planner.h"
#include "dwa_social/core/scorer.h"
#include "dwa_social/critics/predicted_social.h"
#include "people_critic_fixture.h"
#include "social_layer/core/footprint.h"

using namespace dwa_social;
using core::Pose2;
using core::PredictedPerson;
using core::Trajectory;
namespace sl = social_layer::core;

namespace
{
constexpr double kRobotRadius = 0.2;

// The robot standing at the origin for one step of dt (v = 0): pose 1 is scored at t = dt.
Trajectory standing(double dt)
{
  Trajectory t;
  t.dt = dt;
  t.poses = { Pose2{ 0, 0, 0 }, Pose2{ 0, 0, 0 } };
  return t;
}

// The prediction scoring the social layer's own egg (predicted_social/velocity_scale 0): the formula
// tests below compute Kirby's egg with the layer's 2 s velocity_scale.
core::PredictionParams paperEgg()
{
  core::PredictionParams p;
  p.velocity_scale = 0.0;
  return p;
}

struct Fixture : test::PeopleCriticFixture
{
  Fixture() : PeopleCriticFixture(kRobotRadius) {}
};
}  // namespace

TEST(PredictedSocial, PersonWalkingTowardThePoseCostsTheFormulaAtItsExtrapolatedPosition)
{
  // Person at x = 2 walking -x at 1 m/s, measured 0.5 s ago; the pose is scored at t = 0.5 s, so the
  // person is predicted at x = 2 - 1 * (0.5 + 0.5) = 1.0, facing the robot. Moving: sigma_h =
  // max(velocity_scale 2 s * 1 m/s, 0.5) = 2 m in front. Nearest point of the robot's circle: x = 0.2, so
  // d_front = 0.8 m, d_side = 0: cost = round(252 exp(-0.8^2 / (2 * 2^2))) = round(232.63) = 233;
  // raw = 233 * dt = 116.5 cost*s. (Unpredicted, the person would be 1.8 m away: round(252 exp(-1.8^2/8)) = 168.)
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 2.0, 0.0, -1.0, 0.0 }, 0.5 } };
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  critic.prepare(f.ctx);
  const core::CriticScore s = critic.score(standing(0.5), core::FootprintStats{});
  ASSERT_TRUE(s.ok);
  EXPECT_DOUBLE_EQ(std::round(252.0 * std::exp(-0.8 * 0.8 / 8.0)), 233.0);
  EXPECT_DOUBLE_EQ(s.raw, 233.0 * 0.5);
}

TEST(PredictedSocial, ItsOwnVelocityScaleShortensTheEggAtThePredictedPosition)
{
  // As above (person predicted at x = 1.0 facing the robot, d_front = 0.8 m), with
  // predicted_social/velocity_scale 1 s: sigma_h = max(1 s * 1 m/s, 0.5) = 1 m, cost =
  // round(252 exp(-0.8^2 / 2)) = round(182.98) = 183 (the paper's 2 s egg: 233). The reach shrinks
  // with it: a pose at x = -1.9 (2.9 m from the predicted centre, 2.7 m from the robot circle's nearest
  // point) costs round(252 exp(-2.7^2 / 8)) = 101 under the 2 s egg and nothing under the 1 s egg
  // (cost 9.5 is reached 2.56 sigma = 2.56 m out, + 0.2 m robot radius < 2.9 m).
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 2.0, 0.0, -1.0, 0.0 }, 0.5 } };
  core::PredictionParams p;
  p.velocity_scale = 1.0;
  EXPECT_DOUBLE_EQ(p.predictedPersonalSpace().velocity_scale, 1.0);
  EXPECT_DOUBLE_EQ(p.predictedPersonalSpace().side_ratio, p.personal_space.side_ratio);
  critics::PredictedSocialCritic critic(1.0, p);
  critic.prepare(f.ctx);
  EXPECT_DOUBLE_EQ(std::round(252.0 * std::exp(-0.8 * 0.8 / 2.0)), 183.0);
  EXPECT_DOUBLE_EQ(critic.score(standing(0.5), core::FootprintStats{}).raw, 183.0 * 0.5);
  Trajectory far = standing(0.5);
  for (Pose2& q : far.poses)
    q.x = -1.9;
  EXPECT_EQ(critic.score(far, core::FootprintStats{}).raw, 0.0);
  critics::PredictedSocialCritic paper(1.0, paperEgg());
  paper.prepare(f.ctx);
  EXPECT_GT(paper.score(far, core::FootprintStats{}).raw, 0.0);
  // 0 is the layer's own velocity_scale, the default 1 s; negative is refused naming the key.
  EXPECT_DOUBLE_EQ(paperEgg().predictedPersonalSpace().velocity_scale, paperEgg().personal_space.velocity_scale);
  EXPECT_DOUBLE_EQ(core::PredictionParams{}.predictedPersonalSpace().velocity_scale, 1.0);
  p.velocity_scale = -1.0;
  try
  {
    p.validate();
    FAIL() << "negative velocity_scale accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("predicted_social/velocity_scale"), std::string::npos) << e.what();
  }
}

TEST(PredictedSocial, PersonWalkingAwayBehindIsCostedWithTheRearSigma)
{
  // Person at x = 1 walking +x (away from the robot) at 1 m/s, age 0, t = 0.25 s: predicted at x = 1.25,
  // robot behind it: sigma_r = rear_ratio 0.5 * 2 m = 1 m, d = 1.25 - 0.2 = 1.05 m:
  // cost = round(252 exp(-1.05^2 / 2)) = round(145.21) = 145; raw = 145 * 0.25.
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 1.0, 0.0, 1.0, 0.0 }, 0.0 } };
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  critic.prepare(f.ctx);
  EXPECT_DOUBLE_EQ(std::round(252.0 * std::exp(-1.05 * 1.05 / 2.0)), 145.0);
  EXPECT_DOUBLE_EQ(critic.score(standing(0.25), core::FootprintStats{}).raw, 145.0 * 0.25);
}

TEST(PredictedSocial, TheHighestPersonPerPoseCountsAndPosesAccumulateByDt)
{
  // Two standing people (round Gaussian, sigma_static 0.5 m) at 0.6 m and 1.0 m; per pose the nearer
  // one's cost counts: round(252 exp(-0.4^2 / 0.5)) = 183, over 3 poses of 0.1 s: 3 * 18.3.
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 1.0, 0.0, 0.0, 0.0 }, 0.0 },
               PredictedPerson{ sl::PersonState{ 0.0, 0.6, 0.0, 0.0 }, 0.0 } };
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  critic.prepare(f.ctx);
  Trajectory t = standing(0.1);
  t.poses.resize(4, Pose2{ 0, 0, 0 });
  EXPECT_DOUBLE_EQ(std::round(252.0 * std::exp(-0.16 / 0.5)), 183.0);
  EXPECT_NEAR(critic.score(t, core::FootprintStats{}).raw, 3 * 183.0 * 0.1, 1e-9);
}

TEST(PredictedSocial, PosesPastThePredictionHorizonAreNotScored)
{
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 2.0, 0.0, -1.0, 0.0 }, 0.5 } };
  core::PredictionParams p = paperEgg();
  p.horizon = 0.9;  // age 0.5 + t 0.5 = 1.0 s > 0.9 s
  critics::PredictedSocialCritic critic(1.0, p);
  critic.prepare(f.ctx);
  EXPECT_EQ(critic.score(standing(0.5), core::FootprintStats{}).raw, 0.0);
  p.horizon = 1.0;
  critic.setParams(p);
  critic.prepare(f.ctx);
  EXPECT_DOUBLE_EQ(critic.score(standing(0.5), core::FootprintStats{}).raw, 233.0 * 0.5);
}

TEST(PredictedSocial, PersonBeyondItsPersonalSpaceReachCostsNothing)
{
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 0.0, 9.0, 0.0, 0.0 }, 0.0 } };
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  critic.prepare(f.ctx);
  EXPECT_EQ(critic.activePeople(), 1u);
  EXPECT_EQ(critic.score(standing(0.5), core::FootprintStats{}).raw, 0.0);
}

TEST(PredictedSocial, PersonPredictedIntoTheRobotRejectsWithTheCriticNameAndTime)
{
  // Person 1.0 m ahead walking at the robot at 1 m/s: at t = 0.5 s it is 0.5 m from the centre, inside
  // body_radius 0.25 + margin 0.1 + robot radius 0.2 = 0.55 m. At t = 0.4 s (0.6 m) not yet.
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 1.0, 0.0, -1.0, 0.0 }, 0.0 } };
  core::Scorer scorer;
  scorer.addCritic(std::make_unique<critics::PredictedSocialCritic>(1.0, core::PredictionParams{}));
  scorer.prepare(f.ctx);
  core::ScoreTable table;
  table.reset(2, 1);
  // A robot creeping forward (v > 0; the poses are kept at the origin so the distances stay as computed).
  Trajectory early = standing(0.4), late = standing(0.5);
  early.v = late.v = 0.05;
  scorer.scoreCandidate(0, early, core::FootprintStats{}, table);
  scorer.scoreCandidate(1, late, core::FootprintStats{}, table);
  EXPECT_FALSE(table.rejected(0));
  ASSERT_TRUE(table.rejected(1));
  EXPECT_STREQ(table.rejection(1).critic, "predicted_social");
  EXPECT_STREQ(table.rejection(1).reason, critics::PredictedSocialCritic::kRejectReason);
  EXPECT_DOUBLE_EQ(table.rejection(1).value, 0.5);
  EXPECT_NE(table.rejection(1).describe().find("predicted_social: robot comes within"), std::string::npos);
}

TEST(PredictedSocial, StandingStillIsScoredButNeverRejected)
{
  // The same person walking into the robot: a robot that stands still (v = 0) cannot avoid it by moving
  // less, so it is only costed (the person's body, 254, at the robot's circle) and stays admissible.
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 1.0, 0.0, -1.0, 0.0 }, 0.0 } };
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  critic.prepare(f.ctx);
  Trajectory still = standing(0.5);
  still.v = 0.0;
  const core::CriticScore s = critic.score(still, core::FootprintStats{});
  ASSERT_TRUE(s.ok);
  EXPECT_GT(s.raw, 0.0);
  still.v = 0.05;
  EXPECT_FALSE(critic.score(still, core::FootprintStats{}).ok);
}

TEST(PredictedSocial, WeightZeroDisablesCostAndRejection)
{
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 0.5, 0.0, 0.0, 0.0 }, 0.0 } };
  critics::PredictedSocialCritic critic(0.0, core::PredictionParams{});
  critic.prepare(f.ctx);
  const core::CriticScore s = critic.score(standing(0.5), core::FootprintStats{});
  EXPECT_TRUE(s.ok);
  EXPECT_EQ(s.raw, 0.0);
}

TEST(PredictedSocial, BadParametersAreRefusedNamingTheKey)
{
  core::PredictionParams p;
  p.horizon = 0.0;
  try
  {
    critics::PredictedSocialCritic c(1.0, p);
    FAIL() << "horizon 0 accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("prediction_horizon"), std::string::npos) << e.what();
  }
  p = core::PredictionParams{};
  p.personal_space.body_radius = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(PredictedSocial, PlannerSkipsNonFinitePeopleAndClampsNegativeAges)
{
  core::Planner planner(core::PlannerParams{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const core::PeopleInput in = planner.setPeople({ PredictedPerson{ sl::PersonState{ 1, 2, 0, 0 }, -0.2 },
                                                   PredictedPerson{ sl::PersonState{ nan, 2, 0, 0 }, 0.0 },
                                                   PredictedPerson{ sl::PersonState{ 1, 2, 0, INFINITY }, 0.0 },
                                                   PredictedPerson{ sl::PersonState{ 1, 2, 0, 0 }, nan } });
  EXPECT_EQ(in.accepted, 1u);
  EXPECT_EQ(in.skipped_non_finite, 3u);
  ASSERT_EQ(planner.people().size(), 1u);
  EXPECT_EQ(planner.people()[0].age, 0.0);
  EXPECT_TRUE(planner.setPeople({}).accepted == 0 && planner.people().empty());
}

// A person the tracker reports at 1e6 m/s (issue 12's plausibility probe) would sweep a predicted personal
// space across the whole window; beyond max_person_speed (the social layer's, 5 m/s by default) the
// planner does not predict them, as the layer does not draw them.
TEST(PredictedSocial, PlannerSkipsImplausiblyFastPeople)
{
  core::PlannerParams params;
  params.prediction.max_person_speed = 3.0;
  core::Planner planner(params);
  const core::PeopleInput in = planner.setPeople({ PredictedPerson{ sl::PersonState{ 1, 2, 1e6, 0 }, 0.0 },
                                                   PredictedPerson{ sl::PersonState{ 1, 2, 2.9, 0.5 }, 0.0 },
                                                   PredictedPerson{ sl::PersonState{ 1, 2, 2.5, 2.5 }, 0.0 } });
  EXPECT_EQ(in.accepted, 1u);
  EXPECT_EQ(in.skipped_too_fast, 2u);  // 1e6 m/s and hypot(2.5, 2.5) = 3.54 m/s
  ASSERT_EQ(planner.people().size(), 1u);
  EXPECT_DOUBLE_EQ(planner.people()[0].state.vx, 2.9);
  params.prediction.max_person_speed = 0.0;
  EXPECT_THROW(params.prediction.validate(), std::invalid_argument);
}

TEST(PredictedSocial, ExtrapolationIsConstantVelocity)
{
  const sl::PersonState p = core::extrapolate(sl::PersonState{ 1.0, -2.0, 0.5, 1.2 }, 2.0);
  EXPECT_DOUBLE_EQ(p.x, 2.0);
  EXPECT_DOUBLE_EQ(p.y, 0.4);
  EXPECT_DOUBLE_EQ(p.vx, 0.5);
  EXPECT_DOUBLE_EQ(p.vy, 1.2);
}

// A goal inside a person's personal space: the person's cost at the goal is not scored (the floor the user
// chose), only what lies above it.
TEST(PredictedSocial, TheCostAtTheGoalIsTheFloorOfEachPersonsCost)
{
  test::PeopleCriticFixture f;
  f.people.push_back(core::PredictedPerson{ social_layer::core::PersonState{ 1.0, 0.0, 0.0, 0.0 }, 0.0 });
  critics::PredictedSocialCritic critic(1.0, paperEgg());
  core::Trajectory t;
  core::rollout(core::Pose2{ 0, 0, 0 }, 0.2, 0.0, core::RolloutParams{}, t);  // towards the person
  critic.prepare(f.ctx);
  const double no_floor = critic.score(t, core::FootprintStats{}).raw;
  ASSERT_GT(no_floor, 0.0);
  f.ctx.goal = core::Pose2{ 0.3, 0.0, 0.0 };  // the goal 0.7 m from the person: inside the zone
  critic.prepare(f.ctx);
  const double floored = critic.score(t, core::FootprintStats{}).raw;
  EXPECT_LT(floored, no_floor);
  EXPECT_GT(floored, 0.0) << "the poses nearer the person than the goal still cost";
  f.ctx.goal = core::Pose2{ 0.6, 0.0, 0.0 };  // deeper than every pose of the trajectory (it ends at 0.34 m)
  critic.prepare(f.ctx);
  EXPECT_EQ(critic.score(t, core::FootprintStats{}).raw, 0.0);
}
