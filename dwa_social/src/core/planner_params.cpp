#include "dwa_social/core/planner_params.h"

#include <cmath>

#include "dwa_social/core/critic_factory.h"
#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void PlannerParams::validate() const
{
  limits.validate();
  rollout.validate();
  requireParam(vx_samples >= 1 && vx_samples <= 1000, "vx_samples", vx_samples, "in [1, 1000]");
  requireParam(vth_samples >= 1 && vth_samples <= 1000, "vth_samples", vth_samples, "in [1, 1000]");
  requireParam(control_period > 0.0 && control_period <= 10.0, "controller_frequency", 1.0 / control_period,
               "in [0.1, inf) (Hz)");
  requireParam(weights.heading >= 0.0, "heading_weight", weights.heading, ">= 0");
  requireParam(weights.clearance >= 0.0, "clearance_weight", weights.clearance, ">= 0");
  requireParam(weights.velocity >= 0.0, "velocity_weight", weights.velocity, ">= 0");
  requireParam(weights.social >= 0.0, "social_weight", weights.social, ">= 0");
  requireParam(weights.path >= 0.0, "path_weight", weights.path, ">= 0");
  requireParam(weights.predicted_social >= 0.0, "predicted_social_weight", weights.predicted_social, ">= 0");
  requireParam(weights.smoothness >= 0.0, "smoothness_weight", weights.smoothness, ">= 0");
  requireParam(weights.passing >= 0.0, "passing_weight", weights.passing, ">= 0");
  requireParam(weights.progress >= 0.0, "progress_weight", weights.progress, ">= 0");
  requireParam(progress_norm_floor >= 0.0, "progress_norm_floor", progress_norm_floor, ">= 0 (m)");
  requireParam(passing_offset > 0.0 && passing_offset <= 10.0, "passing_offset", passing_offset, "in (0, 10] (m)");
  requireParam(yield_distance >= 0.0, "yield_distance", yield_distance, ">= 0 (m)");
  requireParam(jerk_lim_theta >= 0.0, "jerk_lim_theta", jerk_lim_theta, ">= 0 (rad/s^3)");
  requireParam(evasion_look_ahead >= 0.0 && evasion_look_ahead <= 60.0, "evasion_look_ahead", evasion_look_ahead,
               "in [0, 60] (s)");
  requireParam(evasion_time_step >= 0.0 && evasion_time_step <= 10.0, "evasion_time_step", evasion_time_step,
               "in [0, 10] (s)");
  requireParam(evasion_reverse_speed >= 0.0 && evasion_reverse_speed <= 2.0, "evasion_reverse_speed",
               evasion_reverse_speed, "in [0, 2] (m/s)");
  requireParam(evasion_release_margin >= 0.0 && evasion_release_margin <= 2.0, "evasion_release_margin",
               evasion_release_margin, "in [0, 2] (m)");
  social_speed.validate();
  requireParam(command_hysteresis >= 0.0 && std::isfinite(command_hysteresis), "command_hysteresis",
               command_hysteresis, ">= 0 (objective units)");
  requireParam(goal.xy_goal_tolerance > 0.0, "xy_goal_tolerance", goal.xy_goal_tolerance, "> 0 (m)");
  requireParam(goal.yaw_goal_tolerance > 0.0 && goal.yaw_goal_tolerance <= M_PI, "yaw_goal_tolerance",
               goal.yaw_goal_tolerance, "in (0, pi] (rad)");
  requireParam(goal.rotate_gain > 0.0, "rotate_gain", goal.rotate_gain, "> 0 (1/s)");
  requireParam(clearance_max > 0.0, "clearance_max", clearance_max, "> 0 (m)");
  requireParam(carrot_distance > 0.0, "carrot_distance", carrot_distance, "> 0 (m)");
  requireParam(heading_max_angle >= 0.0 && heading_max_angle < M_PI, "heading/max_angle", heading_max_angle,
               "in [0, pi) (rad; 0 = off)");
  requireParam(social_norm_floor >= 0.0, "social_norm_floor", social_norm_floor, ">= 0 (cost*s)");
  requireParam(path_norm_floor >= 0.0, "path_norm_floor", path_norm_floor, ">= 0 (m)");
  requireParam(oscillation_reset_dist > 0.0, "oscillation_reset_dist", oscillation_reset_dist, "> 0 (m)");
  requireParam(oscillation_reset_angle > 0.0, "oscillation_reset_angle", oscillation_reset_angle, "> 0 (rad)");
  validateCriticList(critics);
  prediction.validate();
  stall.validate();
  back_up.validate();
}

}  // namespace core
}  // namespace dwa_social
