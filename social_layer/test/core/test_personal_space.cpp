// Personal-space model: values against the formula, shape ordering, bounds, renderer exactness.
#include <gtest/gtest.h>

#include <cmath>

#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "social_layer/core/personal_space.h"

using namespace social_layer;
using namespace social_layer::core;

namespace
{
double formulaCost(double amplitude, double f)
{
  return std::floor(amplitude * f + 0.5);
}
}  // namespace

TEST(PersonalSpace, StandingPersonIsRoundGaussianAtSamplePoints)
{
  PersonalSpaceParams p;
  PersonState person{ 1.0, 2.0, 0.0, 0.0 };
  for (double d : { 0.3, 0.5, 0.8, 1.0, 1.2 })
    for (double a : { 0.0, 1.0, 2.5, 4.0 })
    {
      const double qx = 1.0 + d * std::cos(a), qy = 2.0 + d * std::sin(a);
      const double f = std::exp(-d * d / (2.0 * 0.5 * 0.5));
      const double expected = formulaCost(252.0, f);
      EXPECT_EQ(personalSpaceCost(person, p, qx, qy), expected >= 10.0 ? expected : 0.0) << d << " " << a;
    }
}

TEST(PersonalSpace, BodyRadiusIsLethal)
{
  PersonalSpaceParams p;
  PersonState person{ 0.0, 0.0, 1.0, 0.0 };
  EXPECT_EQ(personalSpaceCost(person, p, 0.0, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(personalSpaceCost(person, p, 0.24, 0.0), costs::LETHAL_OBSTACLE);
  EXPECT_EQ(personalSpaceCost(person, p, 0.0, -0.25), costs::LETHAL_OBSTACLE);
  EXPECT_LT(personalSpaceCost(person, p, 0.26, 0.0), costs::LETHAL_OBSTACLE);
}

TEST(PersonalSpace, WalkingPersonEggMatchesFormulaFrontSideRear)
{
  PersonalSpaceParams p;
  // Walking along +y at 0.8 m/s: sigma_h = max(1.6, 0.5) = 1.6, sigma_s = 1.0667, sigma_r = 0.8.
  PersonState person{ 0.0, 0.0, 0.0, 0.8 };
  const double sh = 1.6, ss = 2.0 / 3.0 * 1.6, sr = 0.8;
  struct Sample
  {
    double qx, qy, d_f, d_s;
  };
  const Sample samples[] = { { 0.0, 1.5, 1.5, 0.0 },   { 0.0, -1.0, -1.0, 0.0 }, { -1.0, 0.0, 0.0, 1.0 },
                             { 0.7, 0.9, 0.9, -0.7 }, { 0.4, -0.6, -0.6, -0.4 } };
  for (const auto& s : samples)
  {
    const double sf = s.d_f >= 0 ? sh : sr;
    const double f = std::exp(-(s.d_f * s.d_f / (2 * sf * sf) + s.d_s * s.d_s / (2 * ss * ss)));
    const double expected = formulaCost(252.0, f);
    EXPECT_EQ(personalSpaceCost(person, p, s.qx, s.qy), expected >= 10.0 ? expected : 0.0) << s.qx << "," << s.qy;
  }
}

TEST(PersonalSpace, SigmaHasLowerBoundForSlowWalkers)
{
  PersonalSpaceParams p;
  PersonState slow{ 0.0, 0.0, 0.15, 0.0 };  // 2 * 0.15 = 0.3 < sigma_min 0.5
  const PersonalSpaceShape s = personalSpaceShape(slow, p);
  EXPECT_TRUE(s.moving);
  EXPECT_DOUBLE_EQ(s.sigma_front, 0.5);
  EXPECT_DOUBLE_EQ(s.sigma_side, 0.5 * 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.sigma_rear, 0.25);
  PersonState standing{ 0.0, 0.0, 0.09, 0.0 };
  EXPECT_FALSE(personalSpaceShape(standing, p).moving);
}

// Reach = farthest distance along a direction where the cost is still non-zero.
static double reach(const PersonState& person, const PersonalSpaceParams& p, double dir)
{
  double r = 0.0;
  for (double d = 0.0; d < 10.0; d += 0.01)
    if (personalSpaceCost(person, p, person.x + d * std::cos(dir), person.y + d * std::sin(dir)) > 0)
      r = d;
  return r;
}

TEST(PersonalSpace, WalkingPersonFrontReachesFartherThanSideThanRear)
{
  PersonalSpaceParams p;
  PersonState person{ 0.0, 0.0, 1.0, 0.0 };  // 1 m/s along +x
  const double front = reach(person, p, 0.0);
  const double side = reach(person, p, M_PI / 2);
  const double rear = reach(person, p, M_PI);
  EXPECT_GT(front, side);
  EXPECT_GT(side, rear);
  // Analytic cutoff distances: sigma * sqrt(2 ln(252 / 9.5)).
  const double k = std::sqrt(2.0 * std::log(252.0 / 9.5));
  EXPECT_NEAR(front, 2.0 * k, 0.02);
  EXPECT_NEAR(side, 4.0 / 3.0 * k, 0.02);
  EXPECT_NEAR(rear, 1.0 * k, 0.02);
  EXPECT_NEAR(cutoffDistance(2.0, p), 2.0 * k, 1e-12);
}

TEST(PersonalSpace, FrontIsAlignedWithHeading)
{
  PersonalSpaceParams p;
  const double heading = 2.2;
  PersonState person{ 3.0, -1.0, 0.9 * std::cos(heading), 0.9 * std::sin(heading) };
  EXPECT_GT(reach(person, p, heading), reach(person, p, heading + M_PI) + 0.5);
  EXPECT_NEAR(reach(person, p, heading + M_PI / 2), reach(person, p, heading - M_PI / 2), 0.02);
}

TEST(PersonalSpace, BoundsContainEveryNonZeroCell)
{
  PersonalSpaceParams p;
  for (double heading : { 0.0, 0.4, 1.3, 2.9, -2.0 })
    for (double speed : { 0.0, 0.3, 1.0, 1.6 })
    {
      PersonState person{ 0.13, -0.21, speed * std::cos(heading), speed * std::sin(heading) };
      Costmap grid(400, 400, 0.05, -10.0, -10.0, costs::FREE_SPACE);
      GridView v = grid.view();
      renderPersonalSpace(v, person, p, CellWindow{ 0, 0, 400, 400 });
      const Bounds b = personalSpaceBounds(person, p);
      int nonzero = 0;
      for (unsigned j = 0; j < 400; ++j)
        for (unsigned i = 0; i < 400; ++i)
        {
          if (grid.getCost(i, j) == 0)
            continue;
          ++nonzero;
          double wx, wy;
          grid.mapToWorld(i, j, wx, wy);
          ASSERT_GE(wx, b.min_x - 1e-9);
          ASSERT_LE(wx, b.max_x + 1e-9);
          ASSERT_GE(wy, b.min_y - 1e-9);
          ASSERT_LE(wy, b.max_y + 1e-9);
        }
      EXPECT_GT(nonzero, 100);
      // And the box is tight: a non-zero cell lies within 2 cells of each side.
      int near_min_x = 0;
      for (unsigned j = 0; j < 400; ++j)
        for (unsigned i = 0; i < 400; ++i)
        {
          double wx, wy;
          grid.mapToWorld(i, j, wx, wy);
          if (grid.getCost(i, j) > 0 && wx < b.min_x + 0.1)
            ++near_min_x;
        }
      EXPECT_GT(near_min_x, 0) << "box too loose at heading " << heading << " speed " << speed;
    }
}

TEST(PersonalSpace, RendererEqualsFormulaOnEveryCell)
{
  PersonalSpaceParams p;
  PersonState person{ 0.31, 0.07, -0.6, 0.7 };
  Costmap grid(200, 200, 0.05, -5.0, -5.0, costs::FREE_SPACE);
  GridView v = grid.view();
  renderPersonalSpace(v, person, p, CellWindow{ 0, 0, 200, 200 });
  for (unsigned j = 0; j < 200; ++j)
    for (unsigned i = 0; i < 200; ++i)
    {
      double wx, wy;
      grid.mapToWorld(i, j, wx, wy);
      ASSERT_EQ(grid.getCost(i, j), personalSpaceCost(person, p, wx, wy)) << i << "," << j;
    }
}

TEST(PersonalSpace, RenderCombinesWithMaxAndOverwritesUnknown)
{
  PersonalSpaceParams p;
  Costmap grid(40, 40, 0.05, -1.0, -1.0, costs::NO_INFORMATION);
  grid.setCost(25, 20, 250);  // higher than the personal space there
  GridView v = grid.view();
  renderPersonalSpace(v, PersonState{ 0.0, 0.0, 0.0, 0.0 }, p, CellWindow{ 0, 0, 40, 40 });
  EXPECT_EQ(grid.getCost(20, 20), costs::LETHAL_OBSTACLE);  // centre cell
  EXPECT_EQ(grid.getCost(25, 20), 250);  // kept: max
  EXPECT_NE(grid.getCost(30, 20), costs::NO_INFORMATION);  // unknown overwritten
  EXPECT_EQ(grid.getCost(0, 0), costs::NO_INFORMATION);  // below cutoff: untouched
}

TEST(PersonalSpace, RenderStaysInsideWindow)
{
  PersonalSpaceParams p;
  Costmap grid(40, 40, 0.05, -1.0, -1.0, costs::FREE_SPACE);
  GridView v = grid.view();
  renderPersonalSpace(v, PersonState{ 0.0, 0.0, 0.0, 0.0 }, p, CellWindow{ 0, 0, 20, 40 });
  EXPECT_GT(grid.getCost(19, 20), 0);
  EXPECT_EQ(grid.getCost(20, 20), 0);
  EXPECT_EQ(grid.getCost(25, 20), 0);
}

TEST(PersonalSpaceParams, BadValuesAreRefusedNamingTheParameter)
{
  auto expectRefused = [](PersonalSpaceParams p, const std::string& name) {
    try
    {
      p.validate();
      FAIL() << name << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  PersonalSpaceParams p;
  EXPECT_NO_THROW(p.validate());
  p.amplitude = 253.0;
  expectRefused(p, "amplitude");
  p = PersonalSpaceParams();
  p.amplitude = 0.0;
  expectRefused(p, "amplitude");
  p = PersonalSpaceParams();
  p.sigma_static = -0.5;
  expectRefused(p, "sigma_static");
  p = PersonalSpaceParams();
  p.sigma_min = 0.0;
  expectRefused(p, "sigma_min");
  p = PersonalSpaceParams();
  p.cutoff = 0.0;
  expectRefused(p, "cutoff");
  p = PersonalSpaceParams();
  p.body_radius = std::nan("");
  expectRefused(p, "body_radius");
  p = PersonalSpaceParams();
  p.velocity_scale = -1;
  expectRefused(p, "velocity_scale");
}
