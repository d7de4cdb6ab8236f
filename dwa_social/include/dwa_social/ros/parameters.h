// Loading the core parameter structs from the ROS parameter server (strict: wrong types, bad values and
// unknown keys are errors naming the full parameter name). Shared by the navigator and the nav_core
// adapter so both read the same keys.
#pragma once

#include <set>
#include <string>

#include <ros/ros.h>

#include "dwa_social/DWASocialConfig.h"
#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/planner_params.h"

namespace dwa_social
{
namespace ros_glue
{
//! Keys of the DWA planner namespace (e.g. ~DWASocialPlannerROS).
const std::set<std::string>& plannerKeys();

//! Read the DWA parameters under `nh`; `control_period` (s) comes from the host's controller_frequency.
//! prediction.personal_space keeps its defaults: the host sets the social layer's values.
//! `host_keys` are further keys the host reads itself from the same namespace (not refused).
//! @throws std::invalid_argument naming the parameter.
core::PlannerParams loadPlannerParams(const ros::NodeHandle& nh, double control_period,
                                      const std::set<std::string>& host_keys = {});

//! The live-tunable subset of `p` replaced by a dynamic_reconfigure config (shared by the navigator and
//! the nav_core adapter; the caller validates through Planner::setParams).
core::PlannerParams applyReconfigure(core::PlannerParams p, const dwa_social::DWASocialConfig& c);

//! Read the global planner parameters under `nh` (e.g. ~global_planner). @throws std::invalid_argument.
core::GlobalPlannerParams loadGlobalPlannerParams(const ros::NodeHandle& nh);

//! Navigator parameters (directly under ~).
struct NavigatorParams
{
  double controller_frequency = 10.0;  // Hz, DWA cycles, > 0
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
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

//! @throws std::invalid_argument naming the parameter (also for unknown keys under ~).
NavigatorParams loadNavigatorParams(const ros::NodeHandle& private_nh);

}  // namespace ros_glue
}  // namespace dwa_social
