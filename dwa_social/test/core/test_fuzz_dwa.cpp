// Randomized property tests of the DWA cores (issue 12, item 8), from fixed seeds (reproducible; the
// failing case is printed): the rollout is finite and respects its granularities; admissibility means
// the robot can brake within the free distance; the trajectory the planner chooses on random inflated
// worlds stops before obstacles (its poses and the braking arc after one control period are free, by a
// check on the grid independent of the planner's); finite input never gives a NaN command.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>

#include "dwa_social/core/admissible_velocities.h"
#include "dwa_social/core/planner.h"
#include "dwa_social/core/rollout.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/footprint.h"
#include "social_layer/core/inflation_layer.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/static_layer.h"

using namespace dwa_social::core;
namespace sl = social_layer::core;
namespace costs = social_layer::costs;

namespace
{
double uniform(std::mt19937& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

bool finitePose(const Pose2& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// A 6 x 6 m world at 0.05 m: walls around, random boxes, inflated for a round robot of radius 0.2 m.
struct RandomWorld
{
  sl::LayeredCostmap lcm{ false, false };
  explicit RandomWorld(std::mt19937& rng)
  {
    sl::OccupancyMap map;
    map.width = map.height = 120;
    map.resolution = 0.05;
    map.data.assign(120 * 120, 0);
    for (unsigned j = 0; j < 120; ++j)
      for (unsigned i = 0; i < 120; ++i)
        if (i < 2 || j < 2 || i >= 118 || j >= 118)
          map.data[j * 120 + i] = 100;
    const int boxes = std::uniform_int_distribution<int>(0, 12)(rng);
    for (int b = 0; b < boxes; ++b)
    {
      const int i0 = std::uniform_int_distribution<int>(0, 115)(rng), j0 = std::uniform_int_distribution<int>(0, 115)(rng);
      const int w = std::uniform_int_distribution<int>(1, 20)(rng), h = std::uniform_int_distribution<int>(1, 20)(rng);
      for (int j = j0; j < std::min(120, j0 + h); ++j)
        for (int i = i0; i < std::min(120, i0 + w); ++i)
          map.data[static_cast<std::size_t>(j) * 120 + static_cast<std::size_t>(i)] = 100;
    }
    auto static_layer = std::make_shared<sl::StaticLayer>(sl::StaticLayerParams{});
    static_layer->setMap(map);
    lcm.resizeMap(120, 120, 0.05, 0.0, 0.0);
    lcm.addLayer(static_layer);
    lcm.addLayer(std::make_shared<sl::InflationLayer>(sl::InflationLayerParams{}));
    lcm.setFootprint(sl::makeCircularFootprint(0.2));
    lcm.updateMap(3.0, 3.0, 0.0);
  }
  //! The centre cell's cost (costmap_2d's round-robot convention: >= 253 collides); off the grid = unknown.
  std::uint8_t centreCost(const Pose2& p) const
  {
    unsigned mx, my;
    if (!lcm.costmap().worldToMap(p.x, p.y, mx, my))
      return costs::NO_INFORMATION;
    return lcm.costmap().getCost(mx, my);
  }
  bool free(const Pose2& p) const { return centreCost(p) < costs::INSCRIBED_INFLATED_OBSTACLE; }
};
}  // namespace

TEST(FuzzDwa, RolloutIsFiniteAndRespectsItsGranularity)
{
  std::mt19937 rng(12101);
  Trajectory t;
  for (int iter = 0; iter < 3000; ++iter)
  {
    RolloutParams rp;
    rp.sim_time = uniform(rng, 0.1, 5.0);
    rp.sim_granularity = uniform(rng, 0.005, 0.2);
    rp.angular_sim_granularity = uniform(rng, 0.02, 0.5);
    const Pose2 start{ uniform(rng, -1e4, 1e4), uniform(rng, -1e4, 1e4), uniform(rng, -10, 10) };
    const double v = uniform(rng, -1.5, 1.5), w = uniform(rng, -4.0, 4.0);
    SCOPED_TRACE("iteration " + std::to_string(iter));
    rollout(start, v, w, rp, t);
    ASSERT_EQ(t.poses.size(), static_cast<std::size_t>(rolloutSteps(v, w, rp)) + 1);
    ASSERT_DOUBLE_EQ(t.poses[0].x, start.x);
    ASSERT_NEAR(t.dt * static_cast<double>(t.poses.size() - 1), rp.sim_time, 1e-9);
    for (std::size_t k = 1; k < t.poses.size(); ++k)
    {
      ASSERT_TRUE(finitePose(t.poses[k]));
      const double step = std::hypot(t.poses[k].x - t.poses[k - 1].x, t.poses[k].y - t.poses[k - 1].y);
      ASSERT_LE(step, rp.sim_granularity * (1 + 1e-9) + 1e-9);
      ASSERT_LE(std::fabs(t.poses[k].theta - t.poses[k - 1].theta), rp.angular_sim_granularity * (1 + 1e-9) + 1e-12);
    }
  }
}

TEST(FuzzDwa, AdmissibleMeansTheRobotCanBrakeInTheFreeDistance)
{
  std::mt19937 rng(12102);
  for (int iter = 0; iter < 100000; ++iter)
  {
    KinematicLimits lim;
    lim.decel_lim_x = uniform(rng, 0.1, 5.0);
    lim.decel_lim_theta = uniform(rng, 0.1, 8.0);
    const double v = uniform(rng, -2, 2), w = uniform(rng, -4, 4);
    const double r = uniform(rng, 0, 1);
    const double dist = r < 0.1 ? std::numeric_limits<double>::infinity() : r < 0.15 ? -uniform(rng, 0, 1) : uniform(rng, 0, 3);
    const Admissibility a = checkAdmissible(v, w, dist, lim);
    ASSERT_FALSE(std::isnan(a.max_v) || std::isnan(a.max_w));
    const double d = std::max(dist, 0.0);
    const bool can_brake = stoppingDistance(std::fabs(v), lim.decel_lim_x) <= d * (1 + 1e-12) &&
                           w * w / (2.0 * lim.decel_lim_theta) <= d * (1 + 1e-12);
    ASSERT_EQ(a.admissible, can_brake) << "v " << v << " w " << w << " dist " << dist;
    ASSERT_EQ(a.admissible, std::string(a.reason).empty());
  }
}

// Random worlds and planner parameters with sim_time in [sim_time_lo, sim_time_hi] s; returns how many
// cases ended in a followed trajectory (the others are zero commands or rotations).
int checkChosenTrajectories(unsigned seed, int iterations, double sim_time_lo, double sim_time_hi)
{
  std::mt19937 rng(seed);
  int following = 0;
  for (int iter = 0; iter < iterations; ++iter)
  {
    RandomWorld world(rng);
    PlannerParams p;
    p.limits.max_vel_x = uniform(rng, 0.2, 1.0);
    p.limits.max_vel_theta = uniform(rng, 0.5, 2.0);
    p.limits.decel_lim_x = uniform(rng, 0.5, 2.0);
    p.limits.acc_lim_x = uniform(rng, 0.5, 2.5);
    p.rollout.sim_time = uniform(rng, sim_time_lo, sim_time_hi);
    p.vx_samples = std::uniform_int_distribution<int>(3, 10)(rng);
    p.vth_samples = std::uniform_int_distribution<int>(5, 25)(rng);
    Planner planner(p);
    planner.setFootprint(sl::makeCircularFootprint(0.2));
    Pose2 robot;
    do
      robot = Pose2{ uniform(rng, 0.3, 5.7), uniform(rng, 0.3, 5.7), uniform(rng, -M_PI, M_PI) };
    while (!world.free(robot));
    planner.setGoal(Pose2{ uniform(rng, 0.3, 5.7), uniform(rng, 0.3, 5.7), uniform(rng, -M_PI, M_PI) });
    const double v0 = uniform(rng, 0.0, p.limits.max_vel_x), w0 = uniform(rng, -p.limits.max_vel_theta, p.limits.max_vel_theta);
    std::ostringstream what;
    what << "iteration " << iter << ": robot (" << robot.x << ", " << robot.y << ", " << robot.theta << ") v " << v0
         << " w " << w0 << " sim_time " << p.rollout.sim_time << " decel " << p.limits.decel_lim_x;
    SCOPED_TRACE(what.str());
    const PlanResult r = planner.computeVelocityCommands(robot, v0, w0, world.lcm.costmap().view());
    EXPECT_TRUE(std::isfinite(r.v) && std::isfinite(r.w));
    if (r.status != PlanStatus::kFollowing)
    {
      EXPECT_TRUE(r.zero() || r.status == PlanStatus::kRotatingToGoal) << toString(r.status);
      continue;
    }
    ++following;
    if (r.best < 0)
    {
      ADD_FAILURE() << "following without a chosen trajectory";
      continue;
    }
    const Trajectory& t = planner.candidates()[static_cast<std::size_t>(r.best)];
    EXPECT_EQ(t.v, r.v);
    for (std::size_t k = 1; k < t.poses.size(); ++k)
      EXPECT_TRUE(finitePose(t.poses[k]) && world.free(t.poses[k]))
          << "pose " << k << " (" << t.poses[k].x << ", " << t.poses[k].y << ") cost " << int(world.centreCost(t.poses[k]));
    // Drive (v, w) for one control period, then brake along the same arc: that stretch must be free.
    const double speed = std::fabs(t.v);
    const double needed = speed * p.control_period + stoppingDistance(speed, p.limits.decel_lim_x);
    Pose2 q = t.poses.back();
    for (double s = t.arcLength(t.poses.size() - 1) + speed * t.dt; speed > 0 && s <= needed; s += speed * t.dt)
    {
      q = extendPose(q, t.v, t.w, t.dt, 1);
      if (!world.free(q))
      {
        ADD_FAILURE() << "the braking arc meets cost " << int(world.centreCost(q)) << " at " << s << " m (needed "
                      << needed << " m)";
        break;
      }
    }
  }
  return following;
}

TEST(FuzzDwa, ChosenTrajectoryStopsBeforeObstacles)
{
  EXPECT_GT(checkChosenTrajectories(12103, 150, 1.0, 3.0), 50) << "too few cases reached the property";
}

// Was a defect (found by this test): with a horizon shorter than the distance the robot needs
// (sim_time < control_period + v / (2 decel_lim_x), e.g. sim_time 0.2 s at 0.8 m/s),
// Planner::distanceToCollision finds the collision past the horizon at s, but the admissibility
// compared s with the braking distance v^2 / (2 decel) only, without the v * control_period travelled
// before braking starts, so a trajectory whose braking arc enters the inscribed band was admissible
// (seed 12103, iteration 149 with the range below: cost 253 at 0.51 m, 0.57 m needed). The planner now
// hands checkAdmissible dist - |v| control_period.
TEST(FuzzDwa, ChosenTrajectoryStopsBeforeObstaclesWithAShortHorizon)
{
  EXPECT_GT(checkChosenTrajectories(12103, 1500, 0.15, 0.6), 300);
}

TEST(FuzzDwa, FiniteInputNeverGivesANaNCommand)
{
  std::mt19937 rng(12104);
  RandomWorld world(rng);
  Planner planner{ PlannerParams{} };
  planner.setFootprint(sl::makeCircularFootprint(0.2));
  for (int iter = 0; iter < 300; ++iter)
  {
    const double scale = std::pow(10.0, uniform(rng, -3.0, 6.0));
    const Pose2 robot{ uniform(rng, -1, 1) * scale, uniform(rng, -1, 1) * scale, uniform(rng, -1e3, 1e3) };
    planner.setGoal(Pose2{ uniform(rng, -1, 1) * scale, uniform(rng, -1, 1) * scale, uniform(rng, -1e3, 1e3) });
    std::vector<PredictedPerson> people;
    for (int k = 0; k < 3; ++k)
      people.push_back(PredictedPerson{ sl::PersonState{ uniform(rng, 0, 6), uniform(rng, 0, 6), uniform(rng, -3, 3),
                                                         uniform(rng, -3, 3) },
                                        uniform(rng, 0.0, 2.0) });
    planner.setPeople(people);
    const double v = uniform(rng, -1, 1) * std::pow(10.0, uniform(rng, -3.0, 3.0));
    const double w = uniform(rng, -1, 1) * std::pow(10.0, uniform(rng, -3.0, 3.0));
    const PlanResult r = planner.computeVelocityCommands(robot, v, w, world.lcm.costmap().view());
    ASSERT_TRUE(std::isfinite(r.v) && std::isfinite(r.w))
        << "iteration " << iter << ": " << toString(r.status) << " " << r.reason;
    ASSERT_LE(std::fabs(r.v), planner.params().limits.max_vel_x + 1e-9);
    ASSERT_LE(std::fabs(r.w), planner.params().limits.max_vel_theta + 1e-9);
  }
}
