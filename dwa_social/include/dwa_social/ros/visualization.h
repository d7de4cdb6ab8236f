// Messages for rviz and tuning, shared by the navigator and the nav_core adapter:
//  - a nav_msgs/Path from core poses / points,
//  - ~candidate_trajectories: one LINE_STRIP per candidate, coloured by G (red = worst admissible,
//    green = best), rejected ones thin and grey,
//  - ~critic_scores (std_msgs/Float64MultiArray), layout:
//      dim[0] label "heading,clearance,...,command" (one row per critic in scoring order, then "command")
//      dim[1] label "raw,normalised,contribution" (size 3)
//    critic rows: raw value, normalised value, signed weighted contribution to G of the chosen
//    trajectory; the "command" row: v (m/s), w (rad/s), G. Empty data when nothing was chosen.
#pragma once

#include <string>

#include <nav_msgs/Path.h>
#include <std_msgs/Float64MultiArray.h>
#include <visualization_msgs/MarkerArray.h>

#include "dwa_social/core/planner.h"

namespace dwa_social
{
namespace ros_glue
{
nav_msgs::Path toPath(const core::Path2& path, const std_msgs::Header& header);
nav_msgs::Path toPath(const core::Trajectory& traj, const std_msgs::Header& header);
visualization_msgs::MarkerArray candidateMarkers(const core::Planner& planner, const std_msgs::Header& header);
std_msgs::Float64MultiArray criticScores(const core::Planner& planner, const core::PlanResult& result);
//! The same breakdown for the runner-up: the best admissible candidate the chosen one beat
//! (ScoreTable::runnerUp; its own v, w and G in the command row); no data when there is none.
std_msgs::Float64MultiArray runnerUpScores(const core::Planner& planner, const core::PlanResult& result);

}  // namespace ros_glue
}  // namespace dwa_social
