// The passing-side critic ("keep right"): only oncoming walkers count, the cost is the shortfall of the
// offset to the person's left at the predicted position, poses behind the person cost nothing.
#include <gtest/gtest.h>

#include "dwa_social/critics/passing_side.h"
#include "people_critic_fixture.h"
#include "social_layer/core/footprint.h"

using namespace dwa_social;
using core::Pose2;
using core::PredictedPerson;
using core::Trajectory;
namespace sl = social_layer::core;

namespace
{
// One pose at (x, y), scored at t = dt.
Trajectory at(double x, double y, double dt = 0.5)
{
  Trajectory t;
  t.v = 0.3;
  t.dt = dt;
  t.poses = { Pose2{ 0, 0, 0 }, Pose2{ x, y, 0 } };
  return t;
}

struct Fixture : test::PeopleCriticFixture
{
};
}  // namespace

TEST(PassingSide, OncomingPersonCostsTheShortfallOfTheOffsetToItsLeft)
{
  // Person at x = 3 walking -x at 1 m/s (its left is -y), predicted at t = 0.5 s to x = 2.5, y = 0.
  // Offset 1 m: a pose at (0.3, 0) has d_s = 0 -> 1 m * 0.5 s; at (0.3, -0.4): 0.6 * 0.5; at
  // (0.3, -1.2): beyond the offset, 0; to the person's right (0.3, +0.5): 1.5 * 0.5.
  Fixture f;
  f.people = { PredictedPerson{ sl::PersonState{ 3.0, 0.0, -1.0, 0.0 }, 0.0 } };
  critics::PassingSideCritic critic(1.0, 1.0, 1.7, core::PredictionParams{});
  critic.prepare(f.ctx);
  ASSERT_EQ(critic.oncomingPeople(), 1u);
  EXPECT_DOUBLE_EQ(critic.score(at(0.3, 0.0), core::FootprintStats{}).raw, 0.5);
  EXPECT_NEAR(critic.score(at(0.3, -0.4), core::FootprintStats{}).raw, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(critic.score(at(0.3, -1.2), core::FootprintStats{}).raw, 0.0);
  EXPECT_NEAR(critic.score(at(0.3, 0.5), core::FootprintStats{}).raw, 0.75, 1e-12);
  // Behind the predicted person (x > 2.5): passed, no cost.
  EXPECT_DOUBLE_EQ(critic.score(at(2.8, 0.0), core::FootprintStats{}).raw, 0.0);
}

TEST(PassingSide, CrossingSameDirectionStandingAndBehindPeopleAreNotOncoming)
{
  Fixture f;
  f.people = {
    PredictedPerson{ sl::PersonState{ 3.0, -2.0, 0.0, 1.0 }, 0.0 },   // crossing (+y)
    PredictedPerson{ sl::PersonState{ 3.0, 0.0, 1.0, 0.0 }, 0.0 },    // walking the same way
    PredictedPerson{ sl::PersonState{ 3.0, 0.0, -0.05, 0.0 }, 0.0 },  // standing (below 0.1 m/s)
    PredictedPerson{ sl::PersonState{ -2.0, 0.0, -1.0, 0.0 }, 0.0 },  // behind the robot, walking away
  };
  critics::PassingSideCritic critic(1.0, 1.0, 1.7, core::PredictionParams{});
  critic.prepare(f.ctx);
  EXPECT_EQ(critic.oncomingPeople(), 0u);
  EXPECT_DOUBLE_EQ(critic.score(at(0.3, 0.0), core::FootprintStats{}).raw, 0.0);
}

TEST(PassingSide, FarAwayOrStaleOrZeroWeightCostsNothing)
{
  Fixture f;
  // 1 m/s: sigma_h = 2 m, the egg reaches about 5.2 m (+ robot radius); 9 m ahead is out of reach.
  f.people = { PredictedPerson{ sl::PersonState{ 9.0, 0.0, -1.0, 0.0 }, 0.0 } };
  critics::PassingSideCritic critic(1.0, 1.0, 1.7, core::PredictionParams{});
  critic.prepare(f.ctx);
  EXPECT_DOUBLE_EQ(critic.score(at(0.3, 0.0), core::FootprintStats{}).raw, 0.0);
  f.people = { PredictedPerson{ sl::PersonState{ 3.0, 0.0, -1.0, 0.0 }, 5.0 } };  // older than the horizon
  critic.prepare(f.ctx);
  EXPECT_EQ(critic.oncomingPeople(), 0u);
  f.people = { PredictedPerson{ sl::PersonState{ 3.0, 0.0, -1.0, 0.0 }, 0.0 } };
  critics::PassingSideCritic off(0.0, 1.0, 1.7, core::PredictionParams{});
  off.prepare(f.ctx);
  EXPECT_DOUBLE_EQ(off.score(at(0.3, 0.0), core::FootprintStats{}).raw, 0.0);
}
