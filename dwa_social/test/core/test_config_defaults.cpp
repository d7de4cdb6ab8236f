// config/navigator.yaml mirrors the parameter structs: every DWA and global-planner key there equals
// the struct default (so the YAML documents the real defaults), and every struct key appears in it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/planner_params.h"

namespace
{
// The "key: value" lines of one top-level block (2-space indented) of the YAML, and of its nested
// namespaces (4-space indented, as "namespace/key": a critic's parameters); comments skipped.
std::map<std::string, std::string> block(const std::string& path, const std::string& name)
{
  std::ifstream in(path);
  std::map<std::string, std::string> out;
  std::string line, ns;
  bool inside = false;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    if (line[0] != ' ')
    {
      inside = line.rfind(name + ":", 0) == 0;
      continue;
    }
    const std::size_t indent = line.find_first_not_of(' ');
    if (!inside || indent == std::string::npos || line[indent] == '#' || (indent != 2 && indent != 4))
      continue;
    const auto colon = line.find(':');
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    const std::string key = line.substr(indent, colon - indent);
    if (indent == 2)
    {
      ns = value.empty() ? key : "";  // "heading:" opens a namespace
      if (!value.empty())
        out[key] = value;
    }
    else if (!ns.empty())
      out[ns + "/" + key] = value;
  }
  return out;
}

double num(const std::map<std::string, std::string>& m, const std::string& key)
{
  const auto it = m.find(key);
  if (it == m.end())
  {
    ADD_FAILURE() << "navigator.yaml lacks " << key;
    return std::nan("");
  }
  if (it->second == "true")
    return 1.0;
  if (it->second == "false")
    return 0.0;
  return std::stod(it->second);
}
}  // namespace

TEST(ConfigDefaults, NavigatorYamlPlannerBlockEqualsPlannerParamsDefaults)
{
  const auto y = block(std::string(DWA_SOCIAL_CONFIG_DIR) + "/navigator.yaml", "DWASocialPlannerROS");
  ASSERT_FALSE(y.empty()) << "no DWASocialPlannerROS block in " << DWA_SOCIAL_CONFIG_DIR;
  const dwa_social::core::PlannerParams d;
  const std::map<std::string, double> expected = {
    { "min_vel_x", d.limits.min_vel_x },
    { "max_vel_x", d.limits.max_vel_x },
    { "max_vel_theta", d.limits.max_vel_theta },
    { "acc_lim_x", d.limits.acc_lim_x },
    { "acc_lim_theta", d.limits.acc_lim_theta },
    { "decel_lim_x", d.limits.decel_lim_x },
    { "decel_lim_theta", d.limits.decel_lim_theta },
    { "sim_time", d.rollout.sim_time },
    { "sim_granularity", d.rollout.sim_granularity },
    { "angular_sim_granularity", d.rollout.angular_sim_granularity },
    { "time_granularity", d.rollout.time_granularity },
    { "vx_samples", d.vx_samples },
    { "vth_samples", d.vth_samples },
    { "heading/scale", d.weights.heading },
    { "clearance/scale", d.weights.clearance },
    { "velocity/scale", d.weights.velocity },
    { "social/scale", d.weights.social },
    { "path/scale", d.weights.path },
    { "xy_goal_tolerance", d.goal.xy_goal_tolerance },
    { "yaw_goal_tolerance", d.goal.yaw_goal_tolerance },
    { "latch_xy_goal_tolerance", d.goal.latch_xy_goal_tolerance ? 1.0 : 0.0 },
    { "rotate_gain", d.goal.rotate_gain },
    { "clearance_max", d.clearance_max },
    { "heading/carrot_distance", d.carrot_distance },
    { "social/norm_floor", d.social_norm_floor },
    { "path/norm_floor", d.path_norm_floor },
    { "oscillation/reset_dist", d.oscillation_reset_dist },
    { "oscillation/reset_angle", d.oscillation_reset_angle },
    { "unknown_is_lethal", d.unknown_is_lethal ? 1.0 : 0.0 },
    { "predicted_social/scale", d.weights.predicted_social },
    { "prediction_horizon", d.prediction.horizon },
    { "predicted_social_margin", d.prediction.margin },
    { "predicted_social/norm_floor", d.prediction.norm_floor },
    { "predicted_social/velocity_scale", d.prediction.velocity_scale },
    { "smoothness/scale", d.weights.smoothness },
    { "passing/scale", d.weights.passing },
    { "passing/offset", d.passing_offset },
    { "yield_distance", d.yield_distance },
    { "jerk_lim_theta", d.jerk_lim_theta },
    { "command_hysteresis", d.command_hysteresis },
    { "evasion_look_ahead", d.evasion_look_ahead },
    { "evasion_reverse_speed", d.evasion_reverse_speed },
    { "evasion_time_step", d.evasion_time_step },
    { "evasion_release_margin", d.evasion_release_margin },
    { "people_slow_distance", d.social_speed.slow_distance },
    { "people_slow_speed", d.social_speed.slow_speed },
    { "progress/scale", d.weights.progress },
    { "progress/norm_floor", d.progress_norm_floor },
    { "stall_time", d.stall.stall_time },
    { "stall_relax_factor", d.stall.relax_factor },
    { "stall_min_scale", d.stall.min_scale },
    { "stall_resume_distance", d.stall.resume_distance },
    { "stall_progress_time", d.stall.progress_time },
    { "stall_progress_distance", d.stall.progress_distance },
    { "back_up_after", d.back_up.after },
    { "back_up_distance", d.back_up.distance },
    { "back_up_speed", d.back_up.speed },
    { "back_up_max", static_cast<double>(d.back_up.max_per_goal) },
    { "evade_people", d.evade_people ? 1.0 : 0.0 },
    { "social/count_wall_halo", d.social_count_wall_halo ? 1.0 : 0.0 },
    { "heading/line_of_sight", d.carrot_line_of_sight ? 1.0 : 0.0 },
    { "heading/max_angle", d.heading_max_angle },
  };
  // The critic list: today's objective in scoring order (the struct's default).
  ASSERT_EQ(y.count("critics"), 1u) << "navigator.yaml lacks critics";
  std::string list;
  for (const std::string& c : d.critics)
    list += (list.empty() ? "[" : ", ") + c;
  EXPECT_EQ(y.at("critics"), list + "]");
  EXPECT_EQ(y.size(), expected.size() + 1) << "navigator.yaml has keys the struct does not know (or lacks some)";
  for (const auto& kv : expected)
    EXPECT_DOUBLE_EQ(num(y, kv.first), kv.second) << kv.first;
}

TEST(ConfigDefaults, NavigatorYamlGlobalPlannerBlockEqualsDefaults)
{
  const auto y = block(std::string(DWA_SOCIAL_CONFIG_DIR) + "/navigator.yaml", "global_planner");
  const dwa_social::core::GlobalPlannerParams d;
  EXPECT_EQ(y.size(), 4u);
  EXPECT_DOUBLE_EQ(num(y, "neutral_cost"), d.neutral_cost);
  EXPECT_DOUBLE_EQ(num(y, "cost_factor"), d.cost_factor);
  EXPECT_DOUBLE_EQ(num(y, "allow_unknown"), d.allow_unknown ? 1.0 : 0.0);
  EXPECT_DOUBLE_EQ(num(y, "shortcut_path"), d.shortcut_path ? 1.0 : 0.0);
}
