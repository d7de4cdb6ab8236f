// Randomized property tests of the personal-space core (issue 12, item 8): hypothesis cannot reach the
// C++ code, so these draw a few hundred cases from fixed seeds (reproducible; the failing case is
// printed). Properties: the analytic bounds contain every cell the renderer writes; the social layer in
// a layered costmap leaves no ghost (the master equals a fresh rendering of the current people after
// every cycle of random motion); finite input never gives NaN/inf shapes, bounds or values.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/personal_space.h"
#include "social_layer/core/social_layer.h"

using namespace social_layer;
using namespace social_layer::core;

namespace
{
double uniform(std::mt19937& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

PersonalSpaceParams randomParams(std::mt19937& rng)
{
  PersonalSpaceParams p;
  p.amplitude = uniform(rng, 20.0, 252.0);
  p.cutoff = uniform(rng, 1.0, std::min(p.amplitude, 60.0));
  p.sigma_static = uniform(rng, 0.1, 1.2);
  p.static_speed_threshold = uniform(rng, 0.0, 0.5);
  p.velocity_scale = uniform(rng, 0.2, 2.5);
  p.sigma_min = uniform(rng, 0.1, 1.2);
  p.side_ratio = uniform(rng, 0.2, 1.5);
  p.rear_ratio = uniform(rng, 0.2, 1.5);
  p.body_radius = uniform(rng, 0.0, 0.6);
  p.validate();
  return p;
}

PersonState randomPerson(std::mt19937& rng, double cx, double cy, double spread, double max_speed)
{
  PersonState s;
  s.x = cx + uniform(rng, -spread, spread);
  s.y = cy + uniform(rng, -spread, spread);
  const double speed = uniform(rng, 0.0, 1.0) < 0.2 ? 0.0 : uniform(rng, 0.0, max_speed);
  const double heading = uniform(rng, -M_PI, M_PI);
  s.vx = speed * std::cos(heading);
  s.vy = speed * std::sin(heading);
  return s;
}

std::string describe(const PersonState& s, const PersonalSpaceParams& p)
{
  std::ostringstream os;
  os.precision(17);
  os << "person (" << s.x << ", " << s.y << ", " << s.vx << ", " << s.vy << ") amplitude " << p.amplitude
     << " cutoff " << p.cutoff << " sigma_static " << p.sigma_static << " threshold " << p.static_speed_threshold
     << " velocity_scale " << p.velocity_scale << " sigma_min " << p.sigma_min << " side " << p.side_ratio
     << " rear " << p.rear_ratio << " body " << p.body_radius;
  return os.str();
}
}  // namespace

TEST(FuzzPersonalSpace, BoundsContainEveryWrittenCell)
{
  std::mt19937 rng(12001);
  for (int iter = 0; iter < 120; ++iter)
  {
    const PersonalSpaceParams p = randomParams(rng);
    const double res = uniform(rng, 0.06, 0.15);
    const unsigned n = static_cast<unsigned>(std::ceil(24.0 / res));  // 24 m square, person may sit off it
    const double ox = uniform(rng, -20.0, 4.0), oy = uniform(rng, -20.0, 4.0);
    const PersonState person = randomPerson(rng, 0.0, 0.0, 6.0, 2.0);
    SCOPED_TRACE("iteration " + std::to_string(iter) + ": " + describe(person, p) + " res " + std::to_string(res));
    Costmap grid(n, n, res, ox, oy, costs::FREE_SPACE);
    GridView view = grid.view();
    renderPersonalSpace(view, person, p, CellWindow{ 0, 0, static_cast<int>(n), static_cast<int>(n) });
    const Bounds b = personalSpaceBounds(person, p);
    ASSERT_TRUE(std::isfinite(b.min_x) && std::isfinite(b.max_x) && std::isfinite(b.min_y) && std::isfinite(b.max_y));
    for (unsigned j = 0; j < n; ++j)
      for (unsigned i = 0; i < n; ++i)
      {
        double wx, wy;
        grid.mapToWorld(i, j, wx, wy);
        // The formula's cost, independent of the renderer (which clips to the bounds itself, so its
        // output alone could not show a box that is too small).
        const std::uint8_t f = personalSpaceCost(person, p, wx, wy);
        ASSERT_EQ(int(grid.getCost(i, j)), int(f)) << "renderer != formula at (" << wx << ", " << wy << ")";
        if (f == 0)
          continue;
        ASSERT_TRUE(wx >= b.min_x - 1e-9 && wx <= b.max_x + 1e-9 && wy >= b.min_y - 1e-9 && wy <= b.max_y + 1e-9)
            << "cell (" << i << ", " << j << ") at (" << wx << ", " << wy << ") cost " << int(f)
            << " outside the bounds [" << b.min_x << ", " << b.max_x << "] x [" << b.min_y << ", " << b.max_y << "]";
        ASSERT_TRUE(f == costs::LETHAL_OBSTACLE || (f >= std::lround(p.cutoff) && f <= 252)) << int(f);
      }
  }
}

TEST(FuzzPersonalSpace, SocialLayerLeavesNoGhostsUnderRandomMotion)
{
  std::mt19937 rng(12002);
  for (int episode = 0; episode < 12; ++episode)
  {
    double now = 50.0;
    SocialLayerParams sp;
    sp.personal_space = randomParams(rng);
    auto layer = std::make_shared<SocialLayer>(sp, [&now] { return now; });
    LayeredCostmap lcm(false, false);
    const double res = uniform(rng, 0.05, 0.1);
    const unsigned n = static_cast<unsigned>(std::ceil(12.0 / res));
    lcm.resizeMap(n, n, res, -6.0, -6.0);
    lcm.addLayer(layer);
    std::vector<PersonState> people;
    for (int cycle = 0; cycle < 15; ++cycle)
    {
      SCOPED_TRACE("episode " + std::to_string(episode) + " cycle " + std::to_string(cycle));
      // People come, go, jump and walk (some across the grid's edge).
      if (people.empty() || uniform(rng, 0, 1) < 0.3)
        people.push_back(randomPerson(rng, 0.0, 0.0, 7.0, 1.8));
      if (uniform(rng, 0, 1) < 0.2)
        people.erase(people.begin());
      for (auto& q : people)
      {
        q.x += uniform(rng, -0.6, 0.6);
        q.y += uniform(rng, -0.6, 0.6);
      }
      const bool send_empty = uniform(rng, 0, 1) < 0.1;
      now += 0.2;
      layer->setPeople(send_empty ? std::vector<PersonState>{} : people, now);
      lcm.updateMap(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.0);
      Costmap expected(n, n, res, -6.0, -6.0, costs::FREE_SPACE);
      GridView ev = expected.view();
      for (const auto& q : layer->people())
        renderPersonalSpace(ev, q, sp.personal_space, CellWindow{ 0, 0, static_cast<int>(n), static_cast<int>(n) });
      const Costmap& got = lcm.costmap();
      for (unsigned j = 0; j < n; ++j)
        for (unsigned i = 0; i < n; ++i)
          ASSERT_EQ(int(got.getCost(i, j)), int(expected.getCost(i, j))) << "cell (" << i << ", " << j << ")";
    }
  }
}

TEST(FuzzPersonalSpace, FiniteInputNeverGivesNaN)
{
  std::mt19937 rng(12003);
  Costmap small(40, 40, 0.05, 0.0, 0.0, costs::FREE_SPACE);
  for (int iter = 0; iter < 20000; ++iter)
  {
    const PersonalSpaceParams p = randomParams(rng);
    const double scale = std::pow(10.0, uniform(rng, -300.0, 6.0));  // denormal-small to 1e6 m
    PersonState s{ uniform(rng, -1, 1) * scale, uniform(rng, -1, 1) * scale,
                   uniform(rng, -1, 1) * std::pow(10.0, uniform(rng, -300.0, 3.0)),
                   uniform(rng, -1, 1) * std::pow(10.0, uniform(rng, -300.0, 3.0)) };
    SCOPED_TRACE(describe(s, p));
    const PersonalSpaceShape shape = personalSpaceShape(s, p);
    ASSERT_TRUE(std::isfinite(shape.heading) && shape.sigma_front > 0 && std::isfinite(shape.sigma_front) &&
                shape.sigma_rear > 0 && std::isfinite(shape.sigma_rear) && shape.sigma_side > 0 &&
                std::isfinite(shape.sigma_side));
    const Bounds b = personalSpaceBounds(s, p);
    ASSERT_TRUE(std::isfinite(b.min_x) && std::isfinite(b.max_x) && std::isfinite(b.min_y) && std::isfinite(b.max_y));
    ASSERT_LE(b.min_x, s.x);
    ASSERT_GE(b.max_x, s.x);
    ASSERT_LE(b.min_y, s.y);
    ASSERT_GE(b.max_y, s.y);
    const double dx = uniform(rng, -5, 5), dy = uniform(rng, -5, 5);
    const double f = personalSpaceValue(shape, dx, dy);
    ASSERT_TRUE(f >= 0.0 && f <= 1.0) << f;
    if (iter % 50 == 0)  // (a renderer builds its lookup table: the expensive part)
    {
      GridView v = small.view();
      renderPersonalSpace(v, s, p, CellWindow{ 0, 0, 40, 40 });  // must not crash or write NaN-driven garbage
    }
  }
  for (unsigned j = 0; j < 40; ++j)
    for (unsigned i = 0; i < 40; ++i)
      ASSERT_LE(small.getCost(i, j), costs::LETHAL_OBSTACLE);
}
