// The passing-side critic ("keep right"): only oncoming walkers count, the cost is the shortfall of the
// offset to the person's left at the predicted position, poses behind the person cost nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "dwa_social/critics/passing_side.h"
#include "people_critic_fixture.h"
#include "test_grid.h"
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

// A corridor along x in an 8 x 8 m grid (0.05 m, origin (-4, -4)): walls (254) beyond +-half_width, the
// inflation's inscribed band (253) 0.2 m inside them, as the navigator's local costmap has them.
struct Corridor : test::TestGrid
{
  explicit Corridor(double half_width)
  {
    paint(-4.0, half_width - 0.2, 4.0, 4.0, 253);
    paint(-4.0, -4.0, 4.0, -(half_width - 0.2), 253);
    paint(-4.0, half_width, 4.0, 4.0, 254);
    paint(-4.0, -4.0, 4.0, -half_width, 254);
  }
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

TEST(PassingSide, NoRoomOnTheWalkersLeftAsksForHisRight)
{
  // The dev suite's head_on_1001: a 1.91 m corridor, an inattentive walker 0.22 m right of the centre
  // line (his left, -y, is the robot's right), the robot 0.16 m right of it. Keeping right would put the
  // robot between him and the wall: 0.535 m from his line to the inscribed band, less than
  // body_radius 0.25 + margin 0.1 + robot 0.2 = 0.55 m. His right has 0.975 m.
  Fixture f;
  Corridor corridor(0.955);
  f.view.update(corridor.view());
  f.ctx.robot = Pose2{ 0.0, -0.16, 0.0 };
  f.people = { PredictedPerson{ sl::PersonState{ 3.0, -0.22, -1.0, 0.0 }, 0.0 } };
  critics::PassingSideCritic critic(1.0, 1.0, 1.7, core::PredictionParams{});
  critic.prepare(f.ctx);
  ASSERT_EQ(critic.oncomingPeople(), 1u);
  EXPECT_EQ(critic.passingSide(0), -1);
  // Predicted at t = 0.5 s to (2.5, -0.22): a pose 0.6 m to his right (+y) costs (1 - 0.6) x 0.5, one
  // 0.3 m to his left (1 + 0.3) x 0.5: the robot is drawn to the side that exists.
  EXPECT_NEAR(critic.score(at(0.3, 0.38), core::FootprintStats{}).raw, 0.2, 1e-9);
  EXPECT_NEAR(critic.score(at(0.3, -0.52), core::FootprintStats{}).raw, 0.65, 1e-9);
}

TEST(PassingSide, RoomOnHisLeftKeepsRightAndNoRoomAnywhereToo)
{
  Fixture f;
  f.ctx.robot = Pose2{ 0.0, 0.2, 0.0 };
  f.people = { PredictedPerson{ sl::PersonState{ 3.0, -0.19, -1.5, 0.0 }, 0.0 } };
  critics::PassingSideCritic critic(1.0, 1.0, 1.7, core::PredictionParams{});
  {
    Corridor wide(1.66);  // 3.3 m: 1.27 m on his left
    f.view.update(wide.view());
    critic.prepare(f.ctx);
    ASSERT_EQ(critic.oncomingPeople(), 1u);
    EXPECT_EQ(critic.passingSide(0), 1);
  }
  {
    Corridor narrow(0.6);  // 1.2 m, the walker on the centre line: 0.4 m to the inscribed band each side
    f.people = { PredictedPerson{ sl::PersonState{ 3.0, 0.0, -1.0, 0.0 }, 0.0 } };
    f.ctx.robot = Pose2{ 0.0, 0.0, 0.0 };
    f.view.update(narrow.view());
    critic.prepare(f.ctx);
    EXPECT_EQ(critic.passingSide(0), 1);  // neither side passes: the convention stays
  }
  {
    // No grid yet (the fixture's view before any update): the convention.
    Fixture g;
    g.people = f.people;
    critic.prepare(g.ctx);
    EXPECT_EQ(critic.passingSide(0), 1);
  }
}
