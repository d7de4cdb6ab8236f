// Parameters of the DWA planner (mirrored by config/navigator.yaml and the README table).
#pragma once

#include <string>
#include <vector>

#include "dwa_social/core/back_up.h"
#include "dwa_social/core/kinematic_limits.h"
#include "dwa_social/core/people_prediction.h"
#include "dwa_social/core/rollout.h"
#include "dwa_social/core/social_speed_limit.h"
#include "dwa_social/core/stall_relaxation.h"

namespace dwa_social
{
namespace core
{
//! Every critic critic_factory.h makes, in the default scoring order (defined in critic_factory.cpp).
const std::vector<std::string>& knownCritics();

//! Weights of G = alpha heading + beta dist + gamma velocity - delta social - epsilon path
//! - zeta predicted_social - eta smoothness - kappa passing + lambda progress: each critic's
//! `<name>/scale` (legacy and dynamic_reconfigure name `<name>_weight`).
struct CriticWeights
{
  double heading = 0.5;  // alpha, >= 0
  double clearance = 0.2;  // beta, >= 0
  double velocity = 1.0;  // gamma, >= 0
  double social = 8.0;  // delta, >= 0
  double path = 0.6;  // epsilon, >= 0 (0 disables the path-alignment term)
  double predicted_social = 8.0;  // zeta, >= 0 (0 disables the predictive social critic and its rejection)
  double smoothness = 0.5;  // eta, >= 0: |w - previous command| (0 disables)
  double passing = 2.5;  // kappa, >= 0: keep to the right of an oncoming person (0 disables)
  double progress = 0.0;  // lambda, >= 0: advance along the global plan, m (0 disables)
};

struct GoalParams
{
  double xy_goal_tolerance = 0.15;  // m, > 0
  double yaw_goal_tolerance = 0.2;  // rad, (0, pi]
  bool latch_xy_goal_tolerance = true;  // once within xy tolerance, only rotate (never drive off again)
  double rotate_gain = 1.5;  // 1/s, in-place rotation w = gain * yaw error (then limited), > 0
};

struct PlannerParams
{
  KinematicLimits limits;
  RolloutParams rollout;
  int vx_samples = 6;  // samples of v in the window, >= 1
  int vth_samples = 20;  // samples of w in the window, >= 1
  double control_period = 0.1;  // s, 1 / controller_frequency: the V_d window, > 0
  //! The critics scored, by name, in scoring order (DWB's `critics` list; critic_factory.h); every name
  //! known and listed once. Default: all of knownCritics().
  std::vector<std::string> critics = knownCritics();
  CriticWeights weights;
  GoalParams goal;
  double clearance_max = 1.0;  // m, "dist" when no obstacle is nearer (Fox's large constant), > 0
  double carrot_distance = 1.0;  // m, heading target this far along the global plan, > 0
  //! The heading target is the farthest point up to carrot_distance the robot can reach in a straight
  //! line (visible_carrot.h); false: always carrot_distance along. Default true since session 15 (with
  //! social_count_wall_halo false: session 13's candidate D, re-run with the loop guard).
  bool carrot_line_of_sight = true;
  //! rad, [0, pi): a forward trajectory (v > 0) whose end pose faces farther than this from the route's
  //! direction (robot -> heading target, seen from the robot) and farther than the robot does now is
  //! rejected (HeadingCritic; nothing within 0.05 m of the target): the robot may not drive a
  //! loop or turn its back on its route, but may always turn in place or arc back toward it; the evasion
  //! (evasion.h) may still take such a trajectory. 0 = off.
  double heading_max_angle = 2.0;
  double social_norm_floor = 150.0;  // cost*s, social term normalised by max(largest, floor), >= 0
  //! The social term counts the centre cell's wall halo (inflation cost) too (CostmapView::setCountWallHalo).
  //! Default false since session 15: walls are the clearance critic's, personal spaces the social one's.
  bool social_count_wall_halo = false;
  double path_norm_floor = 0.5;  // m, path term normalised by max(largest, floor), >= 0
  double progress_norm_floor = 0.25;  // m, progress term normalised by max(largest |progress|, floor), >= 0
  double oscillation_reset_dist = 0.05;  // m, travel that re-allows a direction flip, > 0
  double oscillation_reset_angle = 0.2;  // rad, rotation that re-allows a flip, > 0
  bool unknown_is_lethal = true;  // NO_INFORMATION / off-map cells stop trajectories
  double passing_offset = 1.0;  // m, wanted offset to the left of an oncoming person (the robot's right), > 0
  //! m, when every candidate is rejected and a tracked person is this close (or a rejection is the
  //! predicted_social one), the planner waits (kWaitingForPeople, zero command) instead of failing; >= 0
  //! (0: never wait).
  double yield_distance = 2.0;
  //! rad/s^3, angular jerk limit of the command: while the robot moves (>= 0.1 m/s) the sampled w is kept
  //! within the angularJerkWindow of the last two commands (dropped for a cycle when that leaves no
  //! admissible trajectory); 0 = off, >= 0.
  double jerk_lim_theta = 0.0;
  //! Command hysteresis (objective G units, the weighted sum of normalised critic terms): the best
  //! trajectory that keeps the last commanded turn rate (the exact sample velocity_samples.h anchors) is
  //! chosen unless another one scores more than this much higher. Near-ties between neighbouring turn
  //! rates no longer flip the command for a cycle (the one-cycle blips that make the angular jerk); a
  //! real reason to turn (a person, the plan) wins by more. >= 0, 0 = off; 0.02 keeps a command against
  //! a goal ~5 deg off at 3.5 m (dev suite, seed 1: social success 22/27 -> 26/27, dwa_social/README.md).
  double command_hysteresis = 0.02;
  //! Evade a person predicted to walk into the robot instead of stopping in its way (evasion.h).
  bool evade_people = true;
  //! s, how far ahead the evasion judges the predicted distances, each trajectory continued straight past
  //! its rollout (a walker closing at 1 m/s is then seen this long before contact); 0 = the rollout only
  //! (sim_time), >= 0. Default 3 s since session 9: with walkers left to the prediction a standing robot
  //! stepped aside for an inattentive walker in time (head_on seeds 3 and 5: 24/24 against 19/24).
  double evasion_look_ahead = 3.0;
  //! m/s, the evasion may also back away at up to this speed (a walker turning into a robot that stands
  //! or creeps forward, where every forward way out leads across his path); the reversing trajectories
  //! must be free of the footprint and admissible like any other. 0 = forward only, >= 0; within the
  //! base's own reverse limit. Not used when min_vel_x < 0 (the window samples reversing itself).
  double evasion_reverse_speed = 0.0;
  //! s, the evasion samples each trajectory's predicted distances at least this often, interpolating
  //! between rollout poses farther apart (standing still is one pose at sim_time, so a walker crossing
  //! through the robot before it is missed); 0 = at the poses only. Opt-in: on the crowd tuning worlds
  //! 0.1 s gave more successes and fewer contacts but more of them the robot's (session 10); in session 15
  //! it passed its rule and tied with the shipped change, which had fewer robot-caused contacts
  //! (dwa_social/README.md).
  double evasion_time_step = 0.0;
  //! m, hysteresis of the evasion: once evading, the robot returns to the normal command only when it
  //! keeps every predicted person beyond the too-close distance + this margin (starting an evasion still
  //! needs a person predicted within the too-close distance). 0 = no hysteresis (the evasion flaps: of
  //! 155 evasions on session 14's tuning worlds, 78 lasted one control cycle), [0, 2]. Opt-in: 0.2 passed
  //! its rule in session 15 but won fewer episodes than the shipped change (dwa_social/README.md).
  double evasion_release_margin = 0.0;
  //! The forward speed limit near people ahead (social_speed_limit.h; people_slow_distance,
  //! people_slow_speed); off by default.
  SocialSpeedLimitParams social_speed;
  //! Relaxing the social critics' weights when the robot stands still while following (stall_relaxation.h).
  StallRelaxationParams stall;
  //! Backing up out of a corner where every forward trajectory runs into an obstacle (back_up.h).
  BackUpParams back_up;
  PredictionParams prediction;  // predictive social critic (personal_space: the social layer's values)

  //! @throws std::invalid_argument naming the parameter and the allowed range.
  void validate() const;
};

}  // namespace core
}  // namespace dwa_social
