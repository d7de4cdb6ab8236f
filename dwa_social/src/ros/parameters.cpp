#include "dwa_social/ros/parameters.h"

#include <cmath>
#include <map>
#include <vector>

#include "dwa_social/core/command_smoother.h"
#include "dwa_social/core/critic_factory.h"

#include "dwa_social/core/replan_policy.h"
#include "dwa_social/core/validation.h"
#include "social_layer/ros/parameters.h"
#include "social_layer/ros/people_conversion.h"

namespace dwa_social
{
namespace ros_glue
{
namespace sp = social_layer::params;

namespace
{
// A critic's own parameters: `<critic>/<key>` in the YAML.
struct CriticParam
{
  const char* critic;
  const char* key;
  double core::PlannerParams::*field;  // a direct member of PlannerParams, or nullptr for the scale
  double core::CriticWeights::*weight;  // the scale's member of CriticWeights, or nullptr
};

const std::vector<CriticParam>& criticParams()
{
  using P = core::PlannerParams;
  using W = core::CriticWeights;
  static const std::vector<CriticParam> table = {
    { "oscillation", "reset_dist", &P::oscillation_reset_dist, nullptr },
    { "oscillation", "reset_angle", &P::oscillation_reset_angle, nullptr },
    { "heading", "scale", nullptr, &W::heading },
    { "heading", "carrot_distance", &P::carrot_distance, nullptr },
    { "heading", "max_angle", &P::heading_max_angle, nullptr },
    { "clearance", "scale", nullptr, &W::clearance },
    { "velocity", "scale", nullptr, &W::velocity },
    { "social", "scale", nullptr, &W::social },
    { "social", "norm_floor", &P::social_norm_floor, nullptr },
    { "path", "scale", nullptr, &W::path },
    { "path", "norm_floor", &P::path_norm_floor, nullptr },
    { "predicted_social", "scale", nullptr, &W::predicted_social },
    { "smoothness", "scale", nullptr, &W::smoothness },
    { "passing", "scale", nullptr, &W::passing },
    { "passing", "offset", &P::passing_offset, nullptr },
    { "progress", "scale", nullptr, &W::progress },
    { "progress", "norm_floor", &P::progress_norm_floor, nullptr },
  };
  return table;
}

// The `critics` list: a YAML sequence of critic names.
std::vector<std::string> getStringList(const ros::NodeHandle& nh, const std::string& key,
                                       const std::vector<std::string>& default_value)
{
  XmlRpc::XmlRpcValue v;
  if (!nh.hasParam(key) || !nh.getParam(key, v))
    return default_value;
  const std::string name = sp::fullName(nh, key);
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument("parameter " + name + " must be a list of names");
  std::vector<std::string> out;
  for (int i = 0; i < v.size(); ++i)
  {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument("parameter " + name + " must be a list of names (entry " + std::to_string(i) +
                                  " is not a string)");
    out.push_back(static_cast<std::string>(v[i]));
  }
  return out;
}
}  // namespace

const std::set<std::string>& legacyWeightKeys()
{
  // dynamic_reconfigure's names of the scales (cfg/DWASocial.cfg), which it also writes back to the
  // parameter server; read only when `<critic>/scale` is absent.
  static const std::set<std::string> keys = { "heading_weight", "clearance_weight", "velocity_weight",
                                              "social_weight", "path_weight", "predicted_social_weight",
                                              "smoothness_weight", "passing_weight", "progress_weight" };
  return keys;
}

const std::set<std::string>& plannerKeys()
{
  static const std::set<std::string> keys = [] {
    std::set<std::string> k = {
      "min_vel_x", "max_vel_x", "max_vel_theta", "acc_lim_x", "acc_lim_theta", "decel_lim_x", "decel_lim_theta",
      "sim_time", "sim_granularity", "angular_sim_granularity", "time_granularity", "vx_samples", "vth_samples", "xy_goal_tolerance",
      "yaw_goal_tolerance", "latch_xy_goal_tolerance", "rotate_gain", "clearance_max", "unknown_is_lethal",
      "prediction_horizon", "predicted_social_margin", "yield_distance",
      "jerk_lim_theta", "command_hysteresis", "evasion_look_ahead", "evasion_reverse_speed", "evasion_time_step",
      "evasion_release_margin", "people_slow_distance", "people_slow_speed", "stall_time", "stall_relax_factor",
      "stall_min_scale", "stall_resume_distance",
      "stall_progress_time", "stall_progress_distance", "back_up_after", "back_up_distance", "back_up_speed",
      "back_up_max", "evade_people", "critics"
    };
    for (const std::string& c : core::knownCritics())
      k.insert(c);
    k.insert(legacyWeightKeys().begin(), legacyWeightKeys().end());
    return k;
  }();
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
  r.time_granularity = sp::getDouble(nh, "time_granularity", r.time_granularity);
  p.vx_samples = sp::getInt(nh, "vx_samples", p.vx_samples);
  p.vth_samples = sp::getInt(nh, "vth_samples", p.vth_samples);
  p.critics = getStringList(nh, "critics", p.critics);
  // Each critic's namespace: `<critic>/scale` (else the legacy / dynamic_reconfigure `<critic>_weight`)
  // and its own parameters; unknown keys there are refused like everywhere.
  std::map<std::string, std::set<std::string>> critic_keys;
  for (const CriticParam& c : criticParams())
    critic_keys[c.critic].insert(c.key);
  critic_keys["social"].insert("count_wall_halo");  // a bool, read below
  critic_keys["heading"].insert("line_of_sight");  // a bool, read below
  critic_keys["predicted_social"].insert("norm_floor");  // PredictionParams::norm_floor, read below
  critic_keys["predicted_social"].insert("velocity_scale");  // PredictionParams::velocity_scale, read below
  for (const auto& entry : critic_keys)
    sp::checkKeys(ros::NodeHandle(nh, entry.first), entry.second, {});
  for (const CriticParam& c : criticParams())
  {
    const ros::NodeHandle cnh(nh, c.critic);
    if (c.weight)
    {
      double& w = p.weights.*c.weight;
      w = sp::getDouble(nh, std::string(c.critic) + "_weight", w);
      w = sp::getDouble(cnh, c.key, w);
    }
    else
    {
      double& v = p.*c.field;
      v = sp::getDouble(cnh, c.key, v);
    }
  }
  auto& g = p.goal;
  g.xy_goal_tolerance = sp::getDouble(nh, "xy_goal_tolerance", g.xy_goal_tolerance);
  g.yaw_goal_tolerance = sp::getDouble(nh, "yaw_goal_tolerance", g.yaw_goal_tolerance);
  g.latch_xy_goal_tolerance = sp::getBool(nh, "latch_xy_goal_tolerance", g.latch_xy_goal_tolerance);
  g.rotate_gain = sp::getDouble(nh, "rotate_gain", g.rotate_gain);
  p.clearance_max = sp::getDouble(nh, "clearance_max", p.clearance_max);
  p.unknown_is_lethal = sp::getBool(nh, "unknown_is_lethal", p.unknown_is_lethal);
  p.yield_distance = sp::getDouble(nh, "yield_distance", p.yield_distance);
  p.jerk_lim_theta = sp::getDouble(nh, "jerk_lim_theta", p.jerk_lim_theta);
  p.command_hysteresis = sp::getDouble(nh, "command_hysteresis", p.command_hysteresis);
  p.evade_people = sp::getBool(nh, "evade_people", p.evade_people);
  p.evasion_look_ahead = sp::getDouble(nh, "evasion_look_ahead", p.evasion_look_ahead);
  p.evasion_reverse_speed = sp::getDouble(nh, "evasion_reverse_speed", p.evasion_reverse_speed);
  p.evasion_time_step = sp::getDouble(nh, "evasion_time_step", p.evasion_time_step);
  p.evasion_release_margin = sp::getDouble(nh, "evasion_release_margin", p.evasion_release_margin);
  p.social_speed.slow_distance = sp::getDouble(nh, "people_slow_distance", p.social_speed.slow_distance);
  p.social_speed.slow_speed = sp::getDouble(nh, "people_slow_speed", p.social_speed.slow_speed);
  p.stall.stall_time = sp::getDouble(nh, "stall_time", p.stall.stall_time);
  p.stall.relax_factor = sp::getDouble(nh, "stall_relax_factor", p.stall.relax_factor);
  p.stall.min_scale = sp::getDouble(nh, "stall_min_scale", p.stall.min_scale);
  p.stall.resume_distance = sp::getDouble(nh, "stall_resume_distance", p.stall.resume_distance);
  p.stall.progress_time = sp::getDouble(nh, "stall_progress_time", p.stall.progress_time);
  p.stall.progress_distance = sp::getDouble(nh, "stall_progress_distance", p.stall.progress_distance);
  p.back_up.after = sp::getDouble(nh, "back_up_after", p.back_up.after);
  p.back_up.distance = sp::getDouble(nh, "back_up_distance", p.back_up.distance);
  p.back_up.speed = sp::getDouble(nh, "back_up_speed", p.back_up.speed);
  p.back_up.max_per_goal = sp::getInt(nh, "back_up_max", p.back_up.max_per_goal);
  auto& pr = p.prediction;
  pr.horizon = sp::getDouble(nh, "prediction_horizon", pr.horizon);
  pr.margin = sp::getDouble(nh, "predicted_social_margin", pr.margin);
  pr.norm_floor = sp::getDouble(ros::NodeHandle(nh, "predicted_social"), "norm_floor", pr.norm_floor);
  p.social_count_wall_halo = sp::getBool(ros::NodeHandle(nh, "social"), "count_wall_halo", p.social_count_wall_halo);
  p.carrot_line_of_sight = sp::getBool(ros::NodeHandle(nh, "heading"), "line_of_sight", p.carrot_line_of_sight);
  pr.velocity_scale = sp::getDouble(ros::NodeHandle(nh, "predicted_social"), "velocity_scale", pr.velocity_scale);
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
  core::smoothingSubsteps(controller_frequency, smoothing_frequency);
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
  makeRoom().validate();
  if (people_topic.empty())
    throw std::invalid_argument("parameter 'people_topic' must not be empty");
}

NavigatorParams loadNavigatorParams(const ros::NodeHandle& nh)
{
  sp::checkKeys(nh,
                { "controller_frequency", "smoothing_frequency", "planner_frequency", "odom_timeout", "scan_timeout", "costmap_timeout",
                  "controller_patience", "planner_patience", "publish_candidates", "global_costmap", "local_costmap",
                  "DWASocialPlannerROS", "global_planner", "people_topic", "people_timeout", "people_watchdog_timeout", "replan_hysteresis",
                  "blocked_goal_radius", "people_blocked_patience", "make_room_after", "make_room_distance" },
                {});
  NavigatorParams p;
  p.controller_frequency = sp::getDouble(nh, "controller_frequency", p.controller_frequency);
  p.smoothing_frequency = sp::getDouble(nh, "smoothing_frequency", p.smoothing_frequency);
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
  p.make_room_after = sp::getDouble(nh, "make_room_after", p.make_room_after);
  p.make_room_distance = sp::getDouble(nh, "make_room_distance", p.make_room_distance);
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

dwa_social::DWASocialConfig toConfig(const core::PlannerParams& p)
{
  dwa_social::DWASocialConfig c = dwa_social::DWASocialConfig::__getDefault__();
  c.heading_weight = p.weights.heading;
  c.clearance_weight = p.weights.clearance;
  c.velocity_weight = p.weights.velocity;
  c.social_weight = p.weights.social;
  c.path_weight = p.weights.path;
  c.predicted_social_weight = p.weights.predicted_social;
  c.smoothness_weight = p.weights.smoothness;
  c.passing_weight = p.weights.passing;
  c.max_vel_x = p.limits.max_vel_x;
  c.max_vel_theta = p.limits.max_vel_theta;
  c.sim_time = p.rollout.sim_time;
  c.vx_samples = p.vx_samples;
  c.vth_samples = p.vth_samples;
  return c;
}

social_layer::core::PersonalSpaceParams costmapPersonalSpace(const ros::NodeHandle& costmap_nh,
                                                             const std::string& plugin_type, const std::string& host)
{
  return costmapSocialLayerParams(costmap_nh, plugin_type, host).personal_space;
}

social_layer::core::SocialLayerParams costmapSocialLayerParams(const ros::NodeHandle& costmap_nh,
                                                               const std::string& plugin_type, const std::string& host)
{
  XmlRpc::XmlRpcValue plugins;
  if (costmap_nh.getParam("plugins", plugins) && plugins.getType() == XmlRpc::XmlRpcValue::TypeArray)
    for (int i = 0; i < plugins.size(); ++i)
    {
      XmlRpc::XmlRpcValue& pl = plugins[i];
      if (pl.getType() == XmlRpc::XmlRpcValue::TypeStruct && pl.hasMember("type") && pl.hasMember("name") &&
          pl["type"].getType() == XmlRpc::XmlRpcValue::TypeString &&
          pl["name"].getType() == XmlRpc::XmlRpcValue::TypeString && static_cast<std::string>(pl["type"]) == plugin_type)
      {
        const ros::NodeHandle layer_nh(costmap_nh, static_cast<std::string>(pl["name"]));
        ROS_INFO("%s: people prediction uses the personal-space parameters of '%s'", host.c_str(),
                 layer_nh.getNamespace().c_str());
        return social_layer::loadSocialLayerParams(layer_nh);
      }
    }
  ROS_WARN("%s: the costmap '%s' has no %s; the people prediction uses the default personal-space parameters",
           host.c_str(), costmap_nh.getNamespace().c_str(), plugin_type.c_str());
  return social_layer::core::SocialLayerParams{};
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
