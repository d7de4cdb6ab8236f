#include <cmath>
#include "dwa_social/ros/parameters.h"

#include "dwa_social/core/replan_policy.h"
#include "dwa_social/core/validation.h"
#include "social_layer/ros/parameters.h"

namespace dwa_social
{
namespace ros_glue
{
namespace sp = social_layer::params;

const std::set<std::string>& plannerKeys()
{
  static const std::set<std::string> keys = {
    "min_vel_x", "max_vel_x", "max_vel_theta", "acc_lim_x", "acc_lim_theta", "decel_lim_x", "decel_lim_theta",
    "sim_time", "sim_granularity", "angular_sim_granularity", "vx_samples", "vth_samples", "heading_weight",
    "clearance_weight", "velocity_weight", "social_weight", "path_weight", "xy_goal_tolerance", "yaw_goal_tolerance",
    "latch_xy_goal_tolerance", "rotate_gain", "clearance_max", "carrot_distance", "social_norm_floor",
    "path_norm_floor", "oscillation_reset_dist", "oscillation_reset_angle", "unknown_is_lethal",
    "predicted_social_weight", "prediction_horizon", "predicted_social_margin", "predicted_social_norm_floor",
    "smoothness_weight", "passing_weight", "passing_offset", "yield_distance", "jerk_lim_theta",
    "progress_weight", "progress_norm_floor", "stall_time", "stall_relax_factor", "stall_min_scale",
    "stall_resume_distance", "evade_people"
  };
  return keys;
}

core::PlannerParams loadPlannerParams(const ros::NodeHandle& nh, double control_period,
                                      const std::set<std::string>& host_keys)
{
  std::set<std::string> known = plannerKeys();
  known.insert(host_keys.begin(), host_keys.end());
  sp::checkKeys(nh, known, {});
  core::PlannerParams p;
  auto& l = p.limits;
  l.min_vel_x = sp::getDouble(nh, "min_vel_x", l.min_vel_x);
  l.max_vel_x = sp::getDouble(nh, "max_vel_x", l.max_vel_x);
  l.max_vel_theta = sp::getDouble(nh, "max_vel_theta", l.max_vel_theta);
  l.acc_lim_x = sp::getDouble(nh, "acc_lim_x", l.acc_lim_x);
  l.acc_lim_theta = sp::getDouble(nh, "acc_lim_theta", l.acc_lim_theta);
  l.decel_lim_x = sp::getDouble(nh, "decel_lim_x", l.decel_lim_x);
  l.decel_lim_theta = sp::getDouble(nh, "decel_lim_theta", l.decel_lim_theta);
  auto& r = p.rollout;
  r.sim_time = sp::getDouble(nh, "sim_time", r.sim_time);
  r.sim_granularity = sp::getDouble(nh, "sim_granularity", r.sim_granularity);
  r.angular_sim_granularity = sp::getDouble(nh, "angular_sim_granularity", r.angular_sim_granularity);
  p.vx_samples = sp::getInt(nh, "vx_samples", p.vx_samples);
  p.vth_samples = sp::getInt(nh, "vth_samples", p.vth_samples);
  auto& w = p.weights;
  w.heading = sp::getDouble(nh, "heading_weight", w.heading);
  w.clearance = sp::getDouble(nh, "clearance_weight", w.clearance);
  w.velocity = sp::getDouble(nh, "velocity_weight", w.velocity);
  w.social = sp::getDouble(nh, "social_weight", w.social);
  w.path = sp::getDouble(nh, "path_weight", w.path);
  w.predicted_social = sp::getDouble(nh, "predicted_social_weight", w.predicted_social);
  w.smoothness = sp::getDouble(nh, "smoothness_weight", w.smoothness);
  w.passing = sp::getDouble(nh, "passing_weight", w.passing);
  w.progress = sp::getDouble(nh, "progress_weight", w.progress);
  auto& g = p.goal;
  g.xy_goal_tolerance = sp::getDouble(nh, "xy_goal_tolerance", g.xy_goal_tolerance);
  g.yaw_goal_tolerance = sp::getDouble(nh, "yaw_goal_tolerance", g.yaw_goal_tolerance);
  g.latch_xy_goal_tolerance = sp::getBool(nh, "latch_xy_goal_tolerance", g.latch_xy_goal_tolerance);
  g.rotate_gain = sp::getDouble(nh, "rotate_gain", g.rotate_gain);
  p.clearance_max = sp::getDouble(nh, "clearance_max", p.clearance_max);
  p.carrot_distance = sp::getDouble(nh, "carrot_distance", p.carrot_distance);
  p.social_norm_floor = sp::getDouble(nh, "social_norm_floor", p.social_norm_floor);
  p.path_norm_floor = sp::getDouble(nh, "path_norm_floor", p.path_norm_floor);
  p.progress_norm_floor = sp::getDouble(nh, "progress_norm_floor", p.progress_norm_floor);
  p.oscillation_reset_dist = sp::getDouble(nh, "oscillation_reset_dist", p.oscillation_reset_dist);
  p.oscillation_reset_angle = sp::getDouble(nh, "oscillation_reset_angle", p.oscillation_reset_angle);
  p.unknown_is_lethal = sp::getBool(nh, "unknown_is_lethal", p.unknown_is_lethal);
  p.passing_offset = sp::getDouble(nh, "passing_offset", p.passing_offset);
  p.yield_distance = sp::getDouble(nh, "yield_distance", p.yield_distance);
  p.jerk_lim_theta = sp::getDouble(nh, "jerk_lim_theta", p.jerk_lim_theta);
  p.evade_people = sp::getBool(nh, "evade_people", p.evade_people);
  p.stall.stall_time = sp::getDouble(nh, "stall_time", p.stall.stall_time);
  p.stall.relax_factor = sp::getDouble(nh, "stall_relax_factor", p.stall.relax_factor);
  p.stall.min_scale = sp::getDouble(nh, "stall_min_scale", p.stall.min_scale);
  p.stall.resume_distance = sp::getDouble(nh, "stall_resume_distance", p.stall.resume_distance);
  auto& pr = p.prediction;
  pr.horizon = sp::getDouble(nh, "prediction_horizon", pr.horizon);
  pr.margin = sp::getDouble(nh, "predicted_social_margin", pr.margin);
  pr.norm_floor = sp::getDouble(nh, "predicted_social_norm_floor", pr.norm_floor);
  p.control_period = control_period;
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(nh.getNamespace() + ": " + e.what());
  }
  return p;
}

core::GlobalPlannerParams loadGlobalPlannerParams(const ros::NodeHandle& nh)
{
  sp::checkKeys(nh, { "neutral_cost", "cost_factor", "allow_unknown", "shortcut_path" }, {});
  core::GlobalPlannerParams p;
  p.neutral_cost = sp::getDouble(nh, "neutral_cost", p.neutral_cost);
  p.cost_factor = sp::getDouble(nh, "cost_factor", p.cost_factor);
  p.allow_unknown = sp::getBool(nh, "allow_unknown", p.allow_unknown);
  p.shortcut_path = sp::getBool(nh, "shortcut_path", p.shortcut_path);
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(nh.getNamespace() + ": " + e.what());
  }
  return p;
}

void NavigatorParams::validate() const
{
  using core::requireParam;
  requireParam(controller_frequency >= 0.1 && controller_frequency <= 100.0, "controller_frequency",
               controller_frequency, "in [0.1, 100] (Hz)");
  requireParam(planner_frequency >= 0.0, "planner_frequency", planner_frequency, ">= 0 (Hz)");
  requireParam(odom_timeout > 0.0, "odom_timeout", odom_timeout, "> 0 (s)");
  requireParam(scan_timeout >= 0.0, "scan_timeout", scan_timeout, ">= 0 (s)");
  requireParam(costmap_timeout > 0.0, "costmap_timeout", costmap_timeout, "> 0 (s)");
  requireParam(controller_patience > 0.0, "controller_patience", controller_patience, "> 0 (s)");
  requireParam(planner_patience > 0.0, "planner_patience", planner_patience, "> 0 (s)");
  requireParam(people_timeout > 0.0, "people_timeout", people_timeout, "> 0 (s)");
  requireParam(people_watchdog_timeout >= 0.0 && std::isfinite(people_watchdog_timeout), "people_watchdog_timeout",
               people_watchdog_timeout, ">= 0 (s, 0 = off)");
  core::ReplanPolicy{ replan_hysteresis }.validate();
  requireParam(blocked_goal_radius >= 0.0, "blocked_goal_radius", blocked_goal_radius, ">= 0 (m)");
  requireParam(people_blocked_patience > 0.0, "people_blocked_patience", people_blocked_patience, "> 0 (s)");
  if (people_topic.empty())
    throw std::invalid_argument("parameter 'people_topic' must not be empty");
}

NavigatorParams loadNavigatorParams(const ros::NodeHandle& nh)
{
  sp::checkKeys(nh,
                { "controller_frequency", "planner_frequency", "odom_timeout", "scan_timeout", "costmap_timeout",
                  "controller_patience", "planner_patience", "publish_candidates", "global_costmap", "local_costmap",
                  "DWASocialPlannerROS", "global_planner", "people_topic", "people_timeout", "people_watchdog_timeout", "replan_hysteresis",
                  "blocked_goal_radius", "people_blocked_patience" },
                {});
  NavigatorParams p;
  p.controller_frequency = sp::getDouble(nh, "controller_frequency", p.controller_frequency);
  p.planner_frequency = sp::getDouble(nh, "planner_frequency", p.planner_frequency);
  p.odom_timeout = sp::getDouble(nh, "odom_timeout", p.odom_timeout);
  p.scan_timeout = sp::getDouble(nh, "scan_timeout", p.scan_timeout);
  p.costmap_timeout = sp::getDouble(nh, "costmap_timeout", p.costmap_timeout);
  p.controller_patience = sp::getDouble(nh, "controller_patience", p.controller_patience);
  p.planner_patience = sp::getDouble(nh, "planner_patience", p.planner_patience);
  p.publish_candidates = sp::getBool(nh, "publish_candidates", p.publish_candidates);
  p.people_topic = sp::getString(nh, "people_topic", p.people_topic);
  p.people_timeout = sp::getDouble(nh, "people_timeout", p.people_timeout);
  p.people_watchdog_timeout = sp::getDouble(nh, "people_watchdog_timeout", p.people_watchdog_timeout);
  p.replan_hysteresis = sp::getDouble(nh, "replan_hysteresis", p.replan_hysteresis);
  p.blocked_goal_radius = sp::getDouble(nh, "blocked_goal_radius", p.blocked_goal_radius);
  p.people_blocked_patience = sp::getDouble(nh, "people_blocked_patience", p.people_blocked_patience);
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(nh.getNamespace() + ": " + e.what());
  }
  return p;
}

core::PlannerParams applyReconfigure(core::PlannerParams p, const dwa_social::DWASocialConfig& c)
{
  p.weights.heading = c.heading_weight;
  p.weights.clearance = c.clearance_weight;
  p.weights.velocity = c.velocity_weight;
  p.weights.social = c.social_weight;
  p.weights.path = c.path_weight;
  p.weights.predicted_social = c.predicted_social_weight;
  p.weights.smoothness = c.smoothness_weight;
  p.weights.passing = c.passing_weight;
  p.limits.max_vel_x = c.max_vel_x;
  p.limits.max_vel_theta = c.max_vel_theta;
  p.rollout.sim_time = c.sim_time;
  p.vx_samples = c.vx_samples;
  p.vth_samples = c.vth_samples;
  return p;
}

}  // namespace ros_glue
}  // namespace dwa_social
