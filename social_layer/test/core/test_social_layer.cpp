// Social layer core: people buffer, expiry, erasure of people who moved, NaN handling.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/social_layer.h"

using namespace social_layer;
using namespace social_layer::core;

namespace
{
struct Fixture
{
  double now = 100.0;
  std::shared_ptr<SocialLayer> layer;
  LayeredCostmap lcm{ false, false };
  Fixture()
  {
    layer = std::make_shared<SocialLayer>(SocialLayerParams(), [this] { return now; });
    lcm.resizeMap(200, 200, 0.05, -5.0, -5.0);
    lcm.addLayer(layer);
  }
  std::uint8_t at(double x, double y)
  {
    unsigned mx, my;
    EXPECT_TRUE(lcm.costmap().worldToMap(x, y, mx, my));
    return lcm.costmap().getCost(mx, my);
  }
};
}  // namespace

TEST(SocialLayer, PersonWhoMovedLeavesNoGhost)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ -2.0, 0.0, 0.0, 0.0 } }, f.now);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(-2.0, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_GT(f.at(-2.0, 0.6), 0);
  f.layer->setPeople({ PersonState{ 2.0, 0.0, 0.0, 0.0 } }, f.now);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(-2.0, 0.0), 0) << "old position erased";
  EXPECT_EQ(f.at(-2.0, 0.6), 0);
  EXPECT_EQ(f.at(2.0, 0.0), costs::LETHAL_OBSTACLE);
}

TEST(SocialLayer, EmptyPeopleClearsTheLayer)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 0.0, 0.0, 0.5, 0.0 } }, f.now);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), costs::LETHAL_OBSTACLE);
  f.layer->setPeople({}, f.now);
  f.lcm.updateMap(0, 0, 0);
  for (double x = -3; x <= 3; x += 0.1)
    EXPECT_EQ(f.at(x, 0.0), 0) << x;
}

TEST(SocialLayer, StalePeopleExpireAfterKeepTime)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 0.0, 0.0, 0.0, 0.0 } }, f.now);
  f.now += 0.9;
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), costs::LETHAL_OBSTACLE);
  f.now += 0.2;  // 1.1 s old > keep_time 1.0 s
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), 0);
  EXPECT_NE(f.layer->lastExpiryReason().find("keep_time"), std::string::npos);
}

TEST(SocialLayer, ClockJumpingBackwardsDropsPeople)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 0.0, 0.0, 0.0, 0.0 } }, f.now);
  f.now -= 30.0;  // e.g. a bag restarted
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), 0);
  EXPECT_NE(f.layer->lastExpiryReason().find("backwards"), std::string::npos);
}

TEST(SocialLayer, NonFinitePeopleAreSkippedAndCounted)
{
  Fixture f;
  const PeopleUpdate u = f.layer->setPeople(
      { PersonState{ std::nan(""), 0.0, 0.0, 0.0 }, PersonState{ 1.0, 1.0, INFINITY, 0.0 }, PersonState{ 0, 0, 0, 0 } },
      f.now);
  EXPECT_EQ(u.accepted, 1u);
  EXPECT_EQ(u.skipped_non_finite, 2u);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), costs::LETHAL_OBSTACLE);
}

TEST(SocialLayer, BoundsCoverPeopleAndLastCycle)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 1.0, 1.0, 0.0, 0.0 } }, f.now);
  double min_x = 1e30, min_y = 1e30, max_x = -1e30, max_y = -1e30;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_LT(min_x, 0.0);
  EXPECT_GT(max_x, 2.0);
  f.layer->setPeople({}, f.now);
  min_x = min_y = 1e30;
  max_x = max_y = -1e30;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_LT(min_x, 0.0) << "last cycle's box is merged so the person is erased";
  min_x = min_y = 1e30;
  max_x = max_y = -1e30;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_GT(min_x, max_x) << "nothing left to repaint";
}

TEST(SocialLayer, ParameterChangeTakesEffect)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 0.0, 0.0, 0.0, 0.0 } }, f.now);
  f.lcm.updateMap(0, 0, 0);
  const auto before = f.at(0.8, 0.0);
  SocialLayerParams p;
  p.personal_space.sigma_static = 1.0;
  f.layer->setParams(p);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_GT(f.at(0.8, 0.0), before);
  SocialLayerParams bad;
  bad.keep_time = 0.0;
  EXPECT_THROW(f.layer->setParams(bad), std::invalid_argument);
}

// Before the plausibility limits a 1e6 m/s person (sigma_h 2e6 m) painted every cell of the grid and a
// person at 1e200 m stretched the update box over all of it.
TEST(SocialLayer, ImplausiblyFastPeopleAreSkippedAndCounted)
{
  Fixture f;
  const PeopleUpdate u = f.layer->setPeople(
      { PersonState{ 1.0, 1.0, 1e6, 0.0 }, PersonState{ -1.0, -1.0, 0.0, -5.01 }, PersonState{ 0, 0, 0, 0 } }, f.now);
  EXPECT_EQ(u.accepted, 1u);
  EXPECT_EQ(u.skipped_too_fast, 2u);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(f.at(1.0, 1.0), 0) << "the 1e6 m/s person (or its egg) was drawn";
  EXPECT_EQ(f.at(4.9, 2.0), 0);
  EXPECT_EQ(f.at(-1.0, -1.0), 0);
  // At the limit a person is still plausible (a runner).
  EXPECT_EQ(f.layer->setPeople({ PersonState{ 0, 0, 4.9, 0 } }, f.now).accepted, 1u);
}

// A global costmap draws the standing people only (draw_moving_people false): a walker's zone where he is
// when the route is planned is not where he will be when the robot gets there.
TEST(SocialLayer, WithoutMovingPeopleOnlyTheStandingOnesAreDrawn)
{
  Fixture f;
  SocialLayerParams p = f.layer->params();
  p.draw_moving_people = false;
  f.layer->setParams(p);
  const double v_stand = 0.5 * p.personal_space.static_speed_threshold;
  const PeopleUpdate u = f.layer->setPeople(
      { PersonState{ 0.0, 0.0, v_stand, 0.0 }, PersonState{ 3.0, 3.0, 1.2, 0.0 },
        PersonState{ -3.0, 3.0, 0.0, p.personal_space.static_speed_threshold } },
      f.now);
  EXPECT_EQ(u.accepted, 1u);
  EXPECT_EQ(u.skipped_moving, 2u);
  EXPECT_EQ(u.skipped_too_fast, 0u);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(0.0, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(f.at(3.0, 3.0), 0) << "the walker was drawn";
  EXPECT_EQ(f.at(3.8, 3.0), 0);
  EXPECT_EQ(f.at(-3.0, 3.0), 0);
  // the default draws every plausible person
  p.draw_moving_people = true;
  f.layer->setParams(p);
  EXPECT_EQ(f.layer->setPeople({ PersonState{ 3.0, 3.0, 1.2, 0.0 } }, f.now).accepted, 1u);
  f.lcm.updateMap(0, 0, 0);
  EXPECT_EQ(f.at(3.0, 3.0), costs::LETHAL_OBSTACLE);
}

TEST(SocialLayer, ImplausiblyFarPeopleAreDroppedAtTheUpdateAndCounted)
{
  Fixture f;
  f.layer->setPeople({ PersonState{ 1e200, 0.0, 0.0, 0.0 }, PersonState{ 0.0, -1e200, 0.0, 0.0 },
                       PersonState{ 60.0, 0.0, 0.0, 0.0 }, PersonState{ 1.0, 1.0, 0.0, 0.0 } },
                     f.now);
  double min_x = 1e30, min_y = 1e30, max_x = -1e30, max_y = -1e30;
  f.layer->updateBounds(0, 0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_EQ(f.layer->droppedTooFar(), 3u);
  EXPECT_GT(min_x, -1.0);
  EXPECT_LT(max_x, 3.0) << "the box reaches a person beyond max_person_range";
  EXPECT_GT(min_y, -1.0);
  ASSERT_EQ(f.layer->people().size(), 1u);
  EXPECT_EQ(f.layer->people()[0].x, 1.0);
  // The range is from the robot: the same person 60 m away is kept when the robot is near it.
  f.layer->setPeople({ PersonState{ 60.0, 0.0, 0.0, 0.0 } }, f.now);
  min_x = min_y = 1e30;
  max_x = max_y = -1e30;
  f.layer->updateBounds(55.0, 0.0, 0, &min_x, &min_y, &max_x, &max_y);
  EXPECT_EQ(f.layer->droppedTooFar(), 3u);
  EXPECT_EQ(f.layer->people().size(), 1u);
}

TEST(SocialLayer, PlausibilityLimitsAreValidated)
{
  for (double bad : { 0.0, -1.0, double(INFINITY), std::nan("") })
  {
    SocialLayerParams p;
    p.max_person_range = bad;
    EXPECT_THROW(p.validate(), std::invalid_argument);
    try
    {
      p.validate();
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("max_person_range"), std::string::npos);
    }
    SocialLayerParams q;
    q.max_person_speed = bad;
    EXPECT_THROW(q.validate(), std::invalid_argument);
  }
}
