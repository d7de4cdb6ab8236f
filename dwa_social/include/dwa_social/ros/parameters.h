// Loading the core parameter structs from the ROS parameter server (strict: wrong types, bad values and
// unknown keys are errors naming the full parameter name). Shared by the navigator and the nav_core
// adapter so both read the same keys.
#pragma once

#include <set>
#include <string>

#include <ros/ros.h>

#include "dwa_social/DWASocialConfig.h"
#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/make_room.h"
#include "dwa_social/core/planner_params.h"
#include "social_layer/core/personal_space_params.h"
#include "social_layer/core/social_layer.h"

namespace dwa_social
{
namespace ros_glue
{
//! Keys of the DWA planner namespace (e.g. ~DWASocialPlannerROS): the flat ones, `critics`, one
//! namespace per critic (`<critic>/scale`, `<critic>/<param>`) and legacyWeightKeys().
const std::set<std::string>& plannerKeys();
//! `<critic>_weight`: dynamic_reconfigure's names of the scales (it writes them back to the parameter
//! server), read as a critic's scale only when `<critic>/scale` is absent.
const std::set<std::string>& legacyWeightKeys();

//! Read the DWA parameters under `nh`; `control_period` (s) comes from the host's controller_frequency.
//! prediction.personal_space keeps its defaults: the host sets the social layer's values.
//! `host_keys` are further keys the host reads itself from the same namespace (not refused).
//! @throws std::invalid_argument naming the parameter.
core::PlannerParams loadPlannerParams(const ros::NodeHandle& nh, double control_period,
                                      const std::set<std::string>& host_keys = {});

//! The live-tunable subset of `p` as a dynamic_reconfigure config (the server's start: a valid YAML
//! value is never replaced by a .cfg default).
dwa_social::DWASocialConfig toConfig(const core::PlannerParams& p);

//! The personal-space model of the people prediction: the parameters of the first plugin of type
//! `plugin_type` listed under `costmap_nh`'s `plugins` (the social layer's YAML keys), or the model's
//! defaults when there is none (a warning naming `host`). @throws std::invalid_argument naming a bad key.
social_layer::core::PersonalSpaceParams costmapPersonalSpace(const ros::NodeHandle& costmap_nh,
                                                             const std::string& plugin_type,
                                                             const std::string& host);
//! All of that layer's parameters (personal space and the plausibility limits), defaults without one.
social_layer::core::SocialLayerParams costmapSocialLayerParams(const ros::NodeHandle& costmap_nh,
                                                               const std::string& plugin_type,
                                                               const std::string& host);

//! The live-tunable subset of `p` replaced by a dynamic_reconfigure config (shared by the navigator and
//! the nav_core adapter; the caller validates through Planner::setParams).
core::PlannerParams applyReconfigure(core::PlannerParams p, const dwa_social::DWASocialConfig& c);

//! Read the global planner parameters under `nh` (e.g. ~global_planner). @throws std::invalid_argument.
core::GlobalPlannerParams loadGlobalPlannerParams(const ros::NodeHandle& nh);

//! Navigator parameters (directly under ~).
struct NavigatorParams
{
  double controller_frequency = 10.0;  // Hz, DWA cycles, > 0
  //! Hz, cmd_vel between DWA cycles (core::CommandSmoother): a whole multiple of controller_frequency;
  //! = controller_frequency holds each command for the period (no smoothing). 20 Hz since session 11 (the
  //! tuning suites' angular jerk a third lower, dwa_social/README.md)
  double smoothing_frequency = 20.0;
  double planner_frequency = 1.0;  // Hz, global replanning (0 = only on a new goal or a blocked path), >= 0
  double odom_timeout = 0.5;  // s, odom older than this stops the robot, > 0
  double scan_timeout = 0.5;  // s, scan older than this stops the robot, 0 = no scan watchdog, >= 0
  double costmap_timeout = 1.0;  // s, local costmap older than this stops the robot, > 0
  double controller_patience = 5.0;  // s without a valid command before the goal is aborted, > 0
  double planner_patience = 5.0;  // s without a global plan before the goal is aborted, > 0
  bool publish_candidates = true;  // publish ~candidate_trajectories (markers)
  std::string people_topic = "people";  // human_tracker/People for the DWA's people prediction
  double people_timeout = 1.0;  // s, people older than this are not predicted, > 0
  //! s, once a People message has arrived, none for this long stops the robot (watchdog); 0 = off, >= 0
  double people_watchdog_timeout = 0.5;
  double replan_hysteresis = 0.5;  // fraction of the followed plan's excess cost a new plan must save, [0, 1)
  double blocked_goal_radius = 0.8;  // m, a tracked person this close to the goal blocks it (wait, not abort), >= 0
  double people_blocked_patience = 60.0;  // s the robot waits while people block the goal or the route, > 0
  double make_room_after = 3.0;  // s of that wait before making room for the nearest person, >= 0 (0 = never)
  double make_room_distance = 2.5;  // m, making room drives until the nearest person is this far, > 0
  //! make_room_after / make_room_distance as the core's struct (supervisor, makeRoomTarget, validation).
  core::MakeRoomParams makeRoom() const { return { make_room_after, make_room_distance }; }
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

//! @throws std::invalid_argument naming the parameter (also for unknown keys under ~).
NavigatorParams loadNavigatorParams(const ros::NodeHandle& private_nh);

}  // namespace ros_glue
}  // namespace dwa_social
