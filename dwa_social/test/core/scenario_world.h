// A tiny ROS-free closed loop for scenario tests: a square layered costmap (6 x 6 m unless told; static
// map with boxes, optional social layer, inflation; optionally a second one with the local costmap's
// narrower inflation for the DWA), the global planner and the DWA, and a unicycle
// integrated from the commanded (v, w). People are moved by the test and pushed into the social layer
// every step (true position and velocity); with predictPeople(true) the planner is also given them as
// its people prediction (age 0, as a tracker publishing every cycle would).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/planner.h"
#include "social_layer/core/inflation_layer.h"
#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/social_layer.h"
#include "social_layer/core/static_layer.h"

namespace scenario
{
namespace sl = social_layer::core;
using dwa_social::core::Pose2;

struct Box
{
  double x0, y0, x1, y1;  // m
  double distance(double x, double y) const
  {
    const double dx = std::max({ x0 - x, 0.0, x - x1 });
    const double dy = std::max({ y0 - y, 0.0, y - y1 });
    return std::hypot(dx, dy);
  }
};

struct Outcome
{
  bool reached = false;
  double time = 0.0;  // s until the goal was reached (or the time limit)
  double min_box_distance = std::numeric_limits<double>::infinity();  // m, robot centre to nearest box
  double min_person_distance = std::numeric_limits<double>::infinity();  // m, robot centre to a person
  std::vector<Pose2> poses;  // one per control step
  std::vector<std::vector<sl::PersonState>> people;  // people at each step

  //! m, length of the driven path (sum of the steps between poses).
  double pathLength() const
  {
    double length = 0.0;
    for (std::size_t i = 1; i < poses.size(); ++i)
      length += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
    return length;
  }
};

class World
{
public:
  static constexpr double kRobotRadius = 0.2;

  //! @param size_m side of the square map (m), a multiple of the 0.05 m resolution.
  //! @param local_inflation_radius m; > 0: the DWA gets its own costmap (same layers) inflated this far,
  //! as the navigator's local costmap (config/navigator.yaml: 0.35 m locally, 0.55 m globally); 0: the
  //! global planner and the DWA share the one costmap inflated by 0.55 m.
  World(const std::vector<Box>& boxes, bool with_social_layer, double size_m = 6.0, double local_inflation_radius = 0.0)
    : boxes_(boxes), with_social_(with_social_layer)
  {
    const unsigned n = static_cast<unsigned>(std::lround(size_m / 0.05));
    map_.width = map_.height = n;
    map_.resolution = 0.05;
    map_.data.assign(static_cast<std::size_t>(n) * n, 0);
    for (unsigned j = 0; j < n; ++j)
      for (unsigned i = 0; i < n; ++i)
      {
        const double x = (i + 0.5) * 0.05, y = (j + 0.5) * 0.05;
        for (const Box& b : boxes)
          if (b.distance(x, y) == 0.0)
            map_.data[j * n + i] = 100;
      }
    costmap_ = makeCostmap(0.55);
    local_inflation_radius_ = local_inflation_radius;
    if (local_inflation_radius > 0.0)
      local_ = makeCostmap(local_inflation_radius);
  }

  static dwa_social::core::PlannerParams plannerParams()
  {
    dwa_social::core::PlannerParams p;
    p.limits.max_vel_x = 0.5;
    p.limits.acc_lim_x = 2.5;
    p.limits.acc_lim_theta = 3.2;
    p.limits.decel_lim_x = 2.5;
    p.limits.decel_lim_theta = 3.2;
    return p;
  }

  //! The global planner's costmap after an update at `at` (valid until the next update or run()).
  sl::GridView globalGrid(const Pose2& at)
  {
    costmap_->updateMap(at.x, at.y, at.theta);
    return costmap_->costmap().view();
  }
  //! The DWA's costmap after an update at `at` (the global one without a local inflation radius).
  sl::GridView localGrid(const Pose2& at)
  {
    if (!local_)
      return globalGrid(at);
    local_->updateMap(at.x, at.y, at.theta);
    return local_->costmap().view();
  }

  //! Also hand the people to the planner's prediction every step.
  void predictPeople(bool on) { predict_ = on; }
  //! The social layers' draw_moving_people (false: standing people only, as the navigator's costmaps).
  void drawMovingPeople(bool on)
  {
    for (const auto& social : social_)
    {
      sl::SocialLayerParams p = social->params();
      p.draw_moving_people = on;
      social->setParams(p);
    }
  }
  //! The global planner's parameters (default: GlobalPlannerParams{}, the shortcut path on).
  void setGlobalPlannerParams(const dwa_social::core::GlobalPlannerParams& p) { global_params_ = p; }

  //! Drive from `start` to `goal` for at most `time_limit` s at 10 Hz; `people(t)` gives the people at t.
  Outcome run(Pose2 start, Pose2 goal, double time_limit,
              const std::function<std::vector<sl::PersonState>(double)>& people = nullptr,
              const dwa_social::core::PlannerParams& params = plannerParams())
  {
    dwa_social::core::Planner planner(params);
    planner.setFootprint(costmap_->footprint());
    planner.setInflation(inflationModel(local_ ? local_inflation_radius_ : 0.55));  // as the navigator does
    planner.setGoal(goal);
    dwa_social::core::GlobalPlanner global(global_params_);
    Outcome out;
    Pose2 pose = start;
    double v = 0.0, w = 0.0;
    const double dt = 0.1;
    dwa_social::core::Path2 plan;
    for (int step = 0; step * dt <= time_limit; ++step)
    {
      now_ = step * dt;
      std::vector<sl::PersonState> here = people ? people(now_) : std::vector<sl::PersonState>{};
      for (const auto& social : social_)
        social->setPeople(here, now_);
      std::vector<dwa_social::core::PredictedPerson> predicted;
      if (predict_)
        for (const auto& p : here)
          predicted.push_back(dwa_social::core::PredictedPerson{ p, 0.0 });
      planner.setPeople(predicted);
      costmap_->updateMap(pose.x, pose.y, pose.theta);
      const auto grid = costmap_->costmap().view();
      if (local_)
        local_->updateMap(pose.x, pose.y, pose.theta);
      const auto local_grid = local_ ? local_->costmap().view() : grid;
      if (step % 10 == 0 || plan.empty() || global.isBlocked(grid, plan, dwa_social::core::nearestVertex(plan, pose.x, pose.y)))
      {
        const auto gp = global.makePlan(grid, pose.x, pose.y, goal.x, goal.y);
        if (gp.ok)
          plan = gp.path;
        planner.setPlan(plan);
      }
      const auto r = planner.computeVelocityCommands(pose, v, w, local_grid);
      // DWA_SCENARIO_TRACE=1 prints every cycle; =N also dumps every candidate's critic breakdown at step N.
      if (std::getenv("DWA_SCENARIO_TRACE"))
        std::printf("t=%.1f pose=(%.2f %.2f %.2f) cmd=(%.2f %.2f) %s %s plan=%zu\n", now_, pose.x, pose.y,
                    pose.theta, r.v, r.w, dwa_social::core::toString(r.status), r.reason.c_str(), plan.size());
      if (std::getenv("DWA_SCENARIO_TRACE") && std::atoi(std::getenv("DWA_SCENARIO_TRACE")) == step)
      {
        const auto& tab = planner.table();
        for (std::size_t i = 0; i < planner.candidateCount(); ++i)
        {
          std::printf("  v=%.2f w=%.2f ", planner.candidates()[i].v, planner.candidates()[i].w);
          if (tab.rejected(i)) { std::printf("REJ %s\n", tab.rejection(i).describe().c_str()); continue; }
          for (std::size_t c = 0; c < tab.critics(); ++c)
            std::printf("%s=%.3f(%.3f) ", planner.scorer().critic(c).name().c_str(), tab.contribution(i, c), tab.raw(i, c));
          std::printf("G=%.3f\n", tab.total(i));
        }
      }
      out.poses.push_back(pose);
      out.people.push_back(here);
      for (const Box& b : boxes_)
        out.min_box_distance = std::min(out.min_box_distance, b.distance(pose.x, pose.y));
      for (const auto& p : here)
        out.min_person_distance = std::min(out.min_person_distance, std::hypot(p.x - pose.x, p.y - pose.y));
      if (r.status == dwa_social::core::PlanStatus::kGoalReached)
      {
        out.reached = true;
        out.time = now_;
        return out;
      }
      v = r.v;
      w = r.w;
      for (int k = 0; k < 10; ++k)  // integrate the unicycle finer than the control period
      {
        pose.x += v * dt / 10 * std::cos(pose.theta);
        pose.y += v * dt / 10 * std::sin(pose.theta);
        pose.theta += w * dt / 10;
      }
    }
    out.time = time_limit;
    return out;
  }

private:
  // static map, social layer (optional), inflation; round footprint of kRobotRadius
  std::unique_ptr<sl::LayeredCostmap> makeCostmap(double inflation_radius)
  {
    auto costmap = std::make_unique<sl::LayeredCostmap>(false, false);
    costmap->resizeMap(map_.width, map_.height, 0.05, 0.0, 0.0);
    auto static_layer = std::make_shared<sl::StaticLayer>(sl::StaticLayerParams{});
    static_layer->setMap(map_);
    costmap->addLayer(static_layer);
    if (with_social_)
    {
      social_.push_back(std::make_shared<sl::SocialLayer>(sl::SocialLayerParams{}, [this] { return now_; }));
      costmap->addLayer(social_.back());
    }
    sl::InflationLayerParams inflation;
    inflation.inflation_radius = inflation_radius;
    inflation.cost_scaling_factor = 10.0;
    costmap->addLayer(std::make_shared<sl::InflationLayer>(inflation));
    costmap->setFootprint(sl::makeCircularFootprint(kRobotRadius));
    return costmap;
  }

  static dwa_social::core::InflationModel inflationModel(double radius)
  {
    dwa_social::core::InflationModel m;
    m.inscribed_radius = kRobotRadius;
    m.inflation_radius = radius;
    m.cost_scaling_factor = 10.0;
    return m;
  }

  sl::OccupancyMap map_;
  double local_inflation_radius_ = 0.0;
  std::unique_ptr<sl::LayeredCostmap> costmap_;  // the global planner's (and the DWA's without local_)
  std::unique_ptr<sl::LayeredCostmap> local_;  // the DWA's, when a local inflation radius was given
  std::vector<Box> boxes_;
  bool with_social_;
  std::vector<std::shared_ptr<sl::SocialLayer>> social_;
  double now_ = 0.0;
  bool predict_ = false;
  dwa_social::core::GlobalPlannerParams global_params_;
};

}  // namespace scenario
