// Global plan -> the local costmap's frame, the one conversion of the navigator and the nav_core adapter:
// planar poses and paths through a (planar) transform, and the lookup of the latest transform with a
// reason when there is none.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2_ros/buffer_interface.h>

#include "dwa_social/core/global_path.h"
#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace ros_glue
{
//! x, y and yaw of a pose.
core::Pose2 toPose2(const geometry_msgs::Pose& pose);
//! A planar pose through the planar part (x, y, yaw) of `t`.
core::Pose2 transformPose(const geometry_msgs::TransformStamped& t, const core::Pose2& p);
//! Every vertex of `path` through the planar part of `t`.
core::Path2 transformPath(const geometry_msgs::TransformStamped& t, const core::Path2& path);
//! The vertices of a nav_core plan (frames ignored: the caller transforms).
core::Path2 toPath2(const std::vector<geometry_msgs::PoseStamped>& plan);

//! A plan (path and goal in `plan_frame`) seen in `target_frame` by the latest transform (waiting up to
//! `timeout`). False with `reason` when there is no transform.
bool planInFrame(const tf2_ros::BufferInterface& tf, const std::string& target_frame, const std::string& plan_frame,
                 const core::Path2& path, const core::Pose2& goal, const ros::Duration& timeout, core::Path2& path_out,
                 core::Pose2& goal_out, std::string& reason);

}  // namespace ros_glue
}  // namespace dwa_social
